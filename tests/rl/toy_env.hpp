#pragma once
// A tiny analytic environment for learner tests (no MuJoCo): a point on [-1, 1] that the action moves by
// 0.2·a per step; reward 1 − |x'|; the episode terminates when |x'| < 0.05 and is cut after max_episode_steps.
// "Energy" |a|·0.01 J per step stands in for the tank accounting; a ported ToyEnv reports it through two tank
// ports, "push" (a > 0) and "pull" (a < 0), as a ported tank does.
#include <algorithm>
#include <memory>
#include <cmath>
#include <random>
#include <stdexcept>

#include "config/train_config.hpp"
#include "core/env.hpp"

namespace etank::testing_support {

class ToyEnv final : public core::Env {
 public:
  explicit ToyEnv(int max_episode_steps = 20, bool ported = false) {
    if (ported) spec_.tank_port_names = {"push", "pull"};
    spec_.name = "toy";
    spec_.observation_size = 1;
    spec_.action_size = 1;
    spec_.max_episode_steps = max_episode_steps;
    spec_.control_dt_s = 0.02;
  }
  const core::EnvSpec& spec() const override { return spec_; }
  core::ResetResult reset(std::optional<std::uint64_t> seed) override {
    if (seed) rng_.seed(*seed);
    std::uniform_real_distribution<double> start(-1.0, 1.0);
    x_ = start(rng_);
    steps_ = 0;
    spent_j_ = 0.0;
    port_spent_j_[0] = port_spent_j_[1] = 0.0;
    observation_[0] = x_;
    core::ResetResult result{observation_, {}};
    result.info.tank_port_spent_j = port_spent();
    return result;
  }
  core::StepResult step(std::span<const double> action) override {
    if (action.size() != 1 || !std::isfinite(action[0])) throw std::invalid_argument("toy: bad action");
    x_ = std::clamp(x_ + 0.2 * action[0], -1.0, 1.0);
    steps_ += 1;
    observation_[0] = x_;
    core::StepResult result;
    result.observation = observation_;
    result.reward = 1.0 - std::abs(x_);
    result.terminated = std::abs(x_) < 0.05;
    result.truncated = !result.terminated && steps_ >= spec_.max_episode_steps;
    result.info.delta_e_j = 0.01 * std::abs(action[0]);
    spent_j_ += result.info.delta_e_j;
    result.info.energy_spent_j = spent_j_;
    result.info.tank_level_j = 1.0 - spent_j_;
    port_spent_j_[action[0] > 0.0 ? 0 : 1] += result.info.delta_e_j;
    result.info.tank_port_spent_j = port_spent();
    return result;
  }

 private:
  core::EnvSpec spec_;
  std::mt19937_64 rng_{0};
  std::span<const double> port_spent() const {
    return {port_spent_j_, spec_.tank_port_names.size()};
  }

  double x_ = 0.0, spent_j_ = 0.0;
  double port_spent_j_[2] = {0.0, 0.0};
  int steps_ = 0;
  double observation_[1] = {0.0};
};

// A small SAC schedule for ToyEnv in SB3's terms: epochs (training episodes) of 200 steps, rollouts of 20 steps
// each followed by 10 updates once more than 100 steps are collected, two evaluation episodes after every epoch.
inline config::TrainConfig toy_train_config(int epochs) {
  config::TrainConfig c;
  c.env.name = "toy";
  c.sac.hidden_layers = {32, 32};
  c.sac.batch_size = 32;
  c.sac.buffer_capacity = 5000;
  c.sac.actor_lr = 3e-3;
  c.sac.critic_lr = 3e-3;
  c.schedule.training_episodes = epochs;
  c.schedule.training_episode_steps = 200;
  c.schedule.learning_starts = 100;
  c.schedule.train_freq = 20;
  c.schedule.gradient_steps = 10;
  c.evaluation.every_episodes = 1;
  c.evaluation.episodes = 2;
  c.evaluation.episode_steps = 20;
  c.run.seed = 3;
  return c;
}

// The factory a trainer is given: a ToyEnv cut at the requested episode length.
inline std::unique_ptr<core::Env> make_toy_env(int max_episode_steps) {
  return std::make_unique<ToyEnv>(max_episode_steps);
}

}  // namespace etank::testing_support
