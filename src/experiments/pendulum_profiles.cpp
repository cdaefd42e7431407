#include "experiments/pendulum_profiles.hpp"

#include "io/error.hpp"

namespace etank::experiments {

StudyProfile pendulum_profile(const std::string& name) {
  // quick: the README's main job — minutes on 2 cores. paper: Table I as configs/pendulum.yaml holds it (and
  // every evaluated checkpoint kept). smoke: the integration test's few-second budget.
  // The paper profile keeps every evaluated checkpoint (no buffer: a few MB each) so that "best" can be chosen
  // again afterwards, e.g. with the authors' evaluation normalisation; training itself is the config's.
  if (name == "paper") return {"paper", {"run.keep_evaluated_checkpoints=true"}, 100, "0,7,11,17,29"};
  if (name == "quick") {
    // The authors' schedule (configs/pendulum.yaml: 2500-step training episodes, 500-step rollouts each
    // followed by 500 updates, best of periodic evaluations, their normalisation and learning rates, the fused
    // learner) with two changes: [64, 64] networks (≈ 0.24 ms per training step instead of ≈ 6) and 100
    // training episodes instead of 200, evaluated every 10 instead of every 20 (ten evaluations, as the paper's
    // run has). 100 episodes rather than 25: at 25, φ_e0 was still behind φ∞ on 5 of 6 seed × kernel runs.
    return {"quick",
            {"sac.hidden_layers=[64,64]", "schedule.training_episodes=100", "evaluation.every_episodes=10"},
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
