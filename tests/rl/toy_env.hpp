#pragma once
// A tiny analytic environment for learner tests (no MuJoCo): a point on [-1, 1] that the action moves by
// 0.2·a per step; reward 1 − |x'|; the episode terminates when |x'| < 0.05 and is cut after 20 steps.
// "Energy" |a|·0.01 J per step stands in for the tank accounting.
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "config/train_config.hpp"
#include "envs/env.hpp"

namespace etank::testing_support {

class ToyEnv final : public envs::Env {
 public:
  ToyEnv() {
    spec_.name = "toy";
    spec_.observation_size = 1;
    spec_.action_size = 1;
    spec_.max_episode_steps = 20;
    spec_.control_dt_s = 0.02;
  }
  const envs::EnvSpec& spec() const override { return spec_; }
  envs::ResetResult reset(std::optional<std::uint64_t> seed) override {
    if (seed) rng_.seed(*seed);
    std::uniform_real_distribution<double> start(-1.0, 1.0);
    x_ = start(rng_);
    steps_ = 0;
    spent_j_ = 0.0;
    observation_[0] = x_;
    return {observation_, {}};
  }
  envs::StepResult step(std::span<const double> action) override {
    if (action.size() != 1 || !std::isfinite(action[0])) throw std::invalid_argument("toy: bad action");
    x_ = std::clamp(x_ + 0.2 * action[0], -1.0, 1.0);
    steps_ += 1;
    observation_[0] = x_;
    envs::StepResult result;
    result.observation = observation_;
    result.reward = 1.0 - std::abs(x_);
    result.terminated = std::abs(x_) < 0.05;
    result.truncated = !result.terminated && steps_ >= spec_.max_episode_steps;
    result.info.delta_e_j = 0.01 * std::abs(action[0]);
    spent_j_ += result.info.delta_e_j;
    result.info.energy_spent_j = spent_j_;
    result.info.tank_level_j = 1.0 - spent_j_;
    return result;
  }

 private:
  envs::EnvSpec spec_;
  std::mt19937_64 rng_{0};
  double x_ = 0.0, spent_j_ = 0.0;
  int steps_ = 0;
  double observation_[1] = {0.0};
};

// A small SAC schedule for ToyEnv: 200 steps per epoch, 100 of warm-up, 100 updates per epoch, two
// evaluation episodes after each epoch.
inline config::TrainConfig toy_train_config(int epochs) {
  config::TrainConfig c;
  c.env.name = "toy";
  c.sac.hidden_layers = {32, 32};
  c.sac.batch_size = 32;
  c.sac.buffer_capacity = 5000;
  c.sac.actor_lr = 3e-3;
  c.sac.critic_lr = 3e-3;
  c.schedule.epochs = epochs;
  c.schedule.steps_per_epoch = 200;
  c.schedule.steps_per_trajectory = 20;
  c.schedule.steps_before_training = 100;
  c.schedule.gradient_steps = 100;
  c.run.seed = 3;
  c.run.eval_episodes = 2;
  return c;
}

}  // namespace etank::testing_support
