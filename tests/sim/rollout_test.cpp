// The rollout runner and its files: determinism, per-episode books, policies by name, NaN actions.
#include "experiments/rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "stack/registry.hpp"
#include "experiments/policy_factory.hpp"
#include "experiments/rollout_files.hpp"
#include "io/error.hpp"
#include "test_support.hpp"

namespace etank {
namespace {

using testing_support::pendulum_config;

struct Files {
  std::string episodes_csv;
  std::string steps_csv;
};

Files rollout_files(const char* policy_spec, std::uint64_t seed,
                    core::TankMode mode = core::TankMode::inference) {
  auto env = stack::make_env(pendulum_config(mode, 1.0));
  auto policy = experiments::make_policy(policy_spec, env->spec(), seed);
  std::ostringstream steps;
  experiments::StepsCsvSink sink(steps, env->spec());
  experiments::RolloutOptions options;
  options.episodes = 3;
  options.seed = seed;
  options.step_sink = &sink;
  const experiments::RolloutResult result = experiments::run_rollout(*env, *policy, options);
  std::ostringstream episodes;
  experiments::write_episodes_csv(episodes, result);
  return {episodes.str(), steps.str()};
}

TEST(Rollout, SameSeedGivesIdenticalFiles) {
  const Files first = rollout_files("random", 4);
  const Files second = rollout_files("random", 4);
  EXPECT_EQ(first.episodes_csv, second.episodes_csv);
  EXPECT_EQ(first.steps_csv, second.steps_csv);
  const Files other = rollout_files("random", 5);
  EXPECT_NE(first.steps_csv, other.steps_csv);
}

TEST(Rollout, EpisodeRecordsMatchTheSteps) {
  auto env = stack::make_env(pendulum_config(core::TankMode::extended_termination, 0.5));
  auto policy = experiments::make_policy("constant:1", env->spec(), 0);
  experiments::RolloutOptions options;
  options.episodes = 2;
  int callbacks = 0;
  options.on_episode_done = [&](const experiments::EpisodeRecord& record, int total) {
    EXPECT_EQ(record.episode, callbacks++);
    EXPECT_EQ(total, 2);
  };
  const experiments::RolloutResult result = experiments::run_rollout(*env, *policy, options);
  ASSERT_EQ(result.episodes.size(), 2u);
  EXPECT_EQ(callbacks, 2);
  for (const experiments::EpisodeRecord& e : result.episodes) {
    EXPECT_TRUE(e.terminated);  // full torque empties 0.5 J long before 500 steps
    EXPECT_FALSE(e.truncated);
    EXPECT_TRUE(e.depleted);
    EXPECT_EQ(e.depletion_step, e.steps - 1);  // the depleting step is the last one
    EXPECT_NEAR(e.energy_spent_j, 0.5 - e.tank_final_j, 1e-12);
    EXPECT_GT(e.return_sum, 0.0);
    EXPECT_LE(e.return_sum, e.steps);  // rewards are in (0, 1]
    ASSERT_EQ(e.metric_means.size(), 1u);
    EXPECT_GT(e.metric_means[0], 0.0);
    EXPECT_LE(e.max_passivity_residual_j, 1e-6);
  }
  EXPECT_NE(result.episodes[0].seed, result.episodes[1].seed);
  const experiments::RolloutSummary summary = experiments::summarize(result);
  EXPECT_EQ(summary.depletions, 2);
  EXPECT_EQ(summary.terminations, 2);
  EXPECT_DOUBLE_EQ(summary.task_energy_j,
                   std::max(result.episodes[0].energy_spent_j, result.episodes[1].energy_spent_j));
}

TEST(Rollout, UndepletedEpisodesReportMinusOneAsDepletionStep) {
  auto env = stack::make_env(pendulum_config(core::TankMode::inference, 100.0));
  auto policy = experiments::make_policy("zero", env->spec(), 0);
  experiments::RolloutOptions options;
  const experiments::RolloutResult result = experiments::run_rollout(*env, *policy, options);
  EXPECT_EQ(result.episodes[0].depletion_step, -1);
  EXPECT_FALSE(result.episodes[0].depleted);
  EXPECT_EQ(result.episodes[0].steps, 500);
  EXPECT_TRUE(result.episodes[0].truncated);
  EXPECT_EQ(result.episodes[0].energy_spent_j, 0.0);
}

class NanAfter final : public core::Policy {
 public:
  explicit NanAfter(int steps) : steps_(steps) {}
  std::size_t action_size() const override { return 1; }
  void reset(std::uint64_t) override { count_ = 0; }
  void act(std::span<const double>, std::span<double> action) override {
    action[0] = count_++ >= steps_ ? std::numeric_limits<double>::quiet_NaN() : 0.1;
  }

 private:
  int steps_;
  int count_ = 0;
};

TEST(Rollout, NonFiniteActionIsAUserErrorNamingEpisodeAndStep) {
  auto env = stack::make_env(pendulum_config(core::TankMode::off, 1.0));
  NanAfter policy(7);
  experiments::RolloutOptions options;
  options.policy_name = "nan-test";
  try {
    experiments::run_rollout(*env, policy, options);
    FAIL();
  } catch (const UserError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("nan-test"), std::string::npos) << message;
    EXPECT_NE(message.find("episode 0"), std::string::npos) << message;
    EXPECT_NE(message.find("step 7"), std::string::npos) << message;
  }
}

TEST(Rollout, FilesHaveTheDocumentedColumns) {
  const Files files = rollout_files("sine:0.5,1", 0);
  const std::string episodes_header = files.episodes_csv.substr(0, files.episodes_csv.find('\n'));
  EXPECT_EQ(episodes_header,
            "episode,seed,steps,return,energy_spent,tank_final,depleted,depletion_step,terminated,truncated,"
            "max_passivity_residual,max_mech_energy,mean_position_error");
  const std::string steps_header = files.steps_csv.substr(0, files.steps_csv.find('\n'));
  EXPECT_EQ(
      steps_header,
      "episode,step,t,reward,delta_e,tank,energy_spent,mech_energy,port_work,passivity_residual,q_0,qdot_0,"
      "tau_0");
}

TEST(PolicyFactory, BuildsTheScriptedPolicies) {
  core::EnvSpec spec;
  spec.name = "two";
  spec.action_size = 2;
  spec.control_dt_s = 0.02;
  std::vector<double> action(2);
  const double observation[1] = {0.0};

  experiments::make_policy("zero", spec, 0)->act(observation, action);
  EXPECT_EQ(action, (std::vector<double>{0.0, 0.0}));
  experiments::make_policy("constant:0.25", spec, 0)->act(observation, action);
  EXPECT_EQ(action, (std::vector<double>{0.25, 0.25}));
  experiments::make_policy("constant:0.25,-1", spec, 0)->act(observation, action);
  EXPECT_EQ(action, (std::vector<double>{0.25, -1.0}));

  auto sine = experiments::make_policy("sine:0.8,2.5", spec, 0);
  sine->reset(0);
  for (int k = 0; k < 5; ++k) {
    sine->act(observation, action);
    EXPECT_NEAR(action[0], 0.8 * std::sin(2.0 * M_PI * 2.5 * 0.02 * k), 1e-15);
  }

  auto random = experiments::make_policy("random", spec, 0);
  random->reset(17);
  random->act(observation, action);
  const std::vector<double> first = action;
  random->act(observation, action);
  EXPECT_NE(first, action);
  random->reset(17);  // reseeded from the episode seed: the same stream again
  random->act(observation, action);
  EXPECT_EQ(first, action);
  for (double a : first) {
    EXPECT_GE(a, -1.0);
    EXPECT_LE(a, 1.0);
  }
}

TEST(PolicyFactory, BadSpecificationsAreUserErrors) {
  core::EnvSpec spec;
  spec.name = "two";
  spec.action_size = 2;
  spec.control_dt_s = 0.02;
  for (const char* text : {"greedy", "constant", "constant:", "constant:1,2,3", "constant:2", "constant:x",
                           "constant:nan", "sine:1", "sine:2,1", "sine:0.5,-1", "zero:1", "random:3", ""}) {
    EXPECT_THROW(experiments::make_policy(text, spec, 0), UserError) << text;
  }
  try {
    experiments::make_policy("constant:0.1,0.2,0.3", spec, 0);
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("3 values"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace etank
