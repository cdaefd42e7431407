#pragma once
// Hand-written policies (torch-free): baselines for evaluation, e* estimation and tests.
//   ZeroPolicy      a = 0
//   RandomPolicy    a ~ U[-1, 1]^A, reseeded from the episode seed at every reset
//   ConstantPolicy  a = v (one value per action dimension)
//   SinePolicy      a = A sin(2π f t), t = steps since reset · control_dt
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "core/policy.hpp"

namespace etank::policies {

class ZeroPolicy final : public core::Policy {
 public:
  explicit ZeroPolicy(std::size_t action_size) : action_size_(action_size) {}
  std::size_t action_size() const override { return action_size_; }
  void act(std::span<const double> observation, std::span<double> action) override;

 private:
  std::size_t action_size_;
};

class RandomPolicy final : public core::Policy {
 public:
  RandomPolicy(std::size_t action_size, std::uint64_t seed) : action_size_(action_size), rng_(seed) {}
  std::size_t action_size() const override { return action_size_; }
  void reset(std::uint64_t episode_seed) override { rng_.seed(episode_seed); }
  void act(std::span<const double> observation, std::span<double> action) override;

 private:
  std::size_t action_size_;
  std::mt19937_64 rng_;
};

class ConstantPolicy final : public core::Policy {
 public:
  explicit ConstantPolicy(std::vector<double> action) : action_(std::move(action)) {}
  std::size_t action_size() const override { return action_.size(); }
  void act(std::span<const double> observation, std::span<double> action) override;

 private:
  std::vector<double> action_;
};

class SinePolicy final : public core::Policy {
 public:
  SinePolicy(std::size_t action_size, double amplitude, double frequency_hz, double control_dt_s)
      : action_size_(action_size),
        amplitude_(amplitude),
        frequency_hz_(frequency_hz),
        control_dt_s_(control_dt_s) {}
  std::size_t action_size() const override { return action_size_; }
  void reset(std::uint64_t episode_seed) override;
  void act(std::span<const double> observation, std::span<double> action) override;

 private:
  std::size_t action_size_;
  double amplitude_;
  double frequency_hz_;
  double control_dt_s_;
  long long step_ = 0;
};

}  // namespace etank::policies
