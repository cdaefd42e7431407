#include "experiments/pendulum_profiles.hpp"

#include "io/error.hpp"

namespace etank::experiments {

StudyProfile pendulum_profile(const std::string& name) {
  // quick: the README's main job — minutes on 2 cores, enough training for the energy effect to show.
  // paper: Table I as configs/pendulum.yaml holds it. smoke: the integration test's few-second budget.
  if (name == "paper") return {"paper", {}, 100, "0,7,11,17,29"};
  if (name == "quick") {
    // The configured schedule needs ~500k updates per run; quick keeps SAC + gSDE + the tank and trades only
    // speed: narrower networks, 500-step training episodes with one update per env step spread over each
    // rollout, faster soft updates, more initial exploration (the settings tests/rl/learning_test.cpp shows to
    // swing the Pendulum up within 25 000 steps).
    return {"quick",
            {"sac.hidden_layers=[64,64]", "sac.batch_size=128", "sac.lr_schedule=constant", "sac.actor_lr=0.001",
             "sac.critic_lr=0.001", "sac.tau=0.01", "sac.target_update_period=1", "schedule.training_episodes=50",
             "schedule.training_episode_steps=500", "schedule.learning_starts=1000", "schedule.train_freq=500",
             "schedule.gradient_steps=500", "schedule.update_order=interleaved", "exploration.sde_resample=episode",
             "evaluation.every_episodes=0", "evaluation.policy=last", "normalization.rewards=false",
             "normalization.observation_clip=10", "exploration.action_noise_std=0", "exploration.log_std_init=-1",
             "run.checkpoint_every_epochs=10"},
            30,
            "0,7,11"};
  }
  if (name == "smoke") {
    return {"smoke",
            {"schedule.training_episodes=2", "schedule.training_episode_steps=500", "schedule.learning_starts=250",
             "schedule.train_freq=100", "schedule.gradient_steps=4", "evaluation.every_episodes=1",
             "sac.batch_size=32", "sac.buffer_capacity=5000"},
            3,
            "0,1"};
  }
  throw UserError("unknown study profile '" + name + "' (known: quick, paper, smoke)");
}

}  // namespace etank::experiments
