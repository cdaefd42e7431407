#pragma once
// Replay buffer: contiguous storage allocated once (capacity × sizes), a ring that overwrites the oldest
// transition when full, and a sampler that writes a batch straight into caller-owned float arrays (the
// learner's batch tensors) with no allocation per sample. Observations and rewards are stored raw and
// normalised at sampling time with the current statistics (as SB3 does with VecNormalize).
//
// terminated and truncated are kept apart: only terminated stops bootstrapping (continues = 1 − terminated);
// a transition cut by the time limit still bootstraps from its next observation.
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <random>
#include <span>
#include <vector>

#include "rl/normalization.hpp"

namespace etank::rl {

struct Transition {
  std::span<const double> observation;
  std::span<const double> action;
  double reward = 0.0;
  std::span<const double> next_observation;
  bool terminated = false;
  bool truncated = false;
};

// Destination of one sampled batch of B transitions, all row-major float arrays.
struct BatchView {
  float* observations;       // [2B × O]: rows 0..B−1 = s, rows B..2B−1 = s'
  float* actions;            // [B × A]
  float* rewards;            // [B]
  float* continues;          // [B]: 1 − terminated
  std::size_t batch_size;
};

class ReplayBuffer {
 public:
  ReplayBuffer(std::size_t capacity, std::size_t observation_size, std::size_t action_size);

  void add(const Transition& transition);
  void sample(std::mt19937_64& rng, const BatchView& batch, const ObservationNormalizer& observations,
              const RewardScaler& rewards) const;

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  std::size_t position() const { return next_; }  // where the next transition goes
  std::size_t observation_size() const { return observation_size_; }
  std::size_t action_size() const { return action_size_; }

  // Raw stored values (for tests and checks).
  std::span<const float> observation(std::size_t index) const;
  float reward(std::size_t index) const { return rewards_[index]; }
  bool terminated(std::size_t index) const { return terminated_[index] != 0; }
  bool truncated(std::size_t index) const { return truncated_[index] != 0; }

  // Binary form (sizes, ring position, the filled part of every array). read() throws UserError when the
  // stream is short or its sizes differ from this buffer's.
  void write(std::ostream& out) const;
  void read(std::istream& in);

 private:
  std::size_t capacity_, observation_size_, action_size_;
  std::size_t size_ = 0, next_ = 0;
  std::vector<float> observations_, next_observations_, actions_, rewards_;
  std::vector<std::uint8_t> terminated_, truncated_;
};

}  // namespace etank::rl
