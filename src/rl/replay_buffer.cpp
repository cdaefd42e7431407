#include "rl/replay_buffer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <istream>
#include <ostream>

#include "io/error.hpp"

namespace etank::rl {
namespace {

template <class T>
void write_array(std::ostream& out, const std::vector<T>& values, std::size_t count) {
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(count * sizeof(T)));
}

template <class T>
void read_array(std::istream& in, std::vector<T>& values, std::size_t count) {
  in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(count * sizeof(T)));
  if (!in) throw UserError("replay buffer: the saved buffer is truncated");
}

}  // namespace

ReplayBuffer::ReplayBuffer(std::size_t capacity, std::size_t observation_size, std::size_t action_size)
    : capacity_(capacity),
      observation_size_(observation_size),
      action_size_(action_size),
      observations_(capacity * observation_size),
      next_observations_(capacity * observation_size),
      actions_(capacity * action_size),
      rewards_(capacity),
      terminated_(capacity),
      truncated_(capacity) {
  assert(capacity > 0);
}

void ReplayBuffer::add(const Transition& t) {
  assert(t.observation.size() == observation_size_ && t.next_observation.size() == observation_size_);
  assert(t.action.size() == action_size_);
  std::copy(t.observation.begin(), t.observation.end(), observations_.begin() + next_ * observation_size_);
  std::copy(t.next_observation.begin(), t.next_observation.end(),
            next_observations_.begin() + next_ * observation_size_);
  std::copy(t.action.begin(), t.action.end(), actions_.begin() + next_ * action_size_);
  rewards_[next_] = static_cast<float>(t.reward);
  terminated_[next_] = t.terminated ? 1 : 0;
  truncated_[next_] = t.truncated ? 1 : 0;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

std::span<const float> ReplayBuffer::observation(std::size_t index) const {
  return {observations_.data() + index * observation_size_, observation_size_};
}

void ReplayBuffer::sample(std::mt19937_64& rng, const BatchView& batch, const ObservationNormalizer& observations,
                          const RewardScaler& rewards) const {
  assert(size_ > 0);
  std::uniform_int_distribution<std::size_t> pick(0, size_ - 1);
  const std::size_t o = observation_size_, a = action_size_, b = batch.batch_size;
  for (std::size_t row = 0; row < b; ++row) {
    const std::size_t i = pick(rng);
    observations.normalize(std::span<const float>(observations_.data() + i * o, o),
                           std::span<float>(batch.observations + row * o, o));
    observations.normalize(std::span<const float>(next_observations_.data() + i * o, o),
                           std::span<float>(batch.observations + (b + row) * o, o));
    std::copy_n(actions_.data() + i * a, a, batch.actions + row * a);
    batch.rewards[row] = static_cast<float>(rewards.scale(rewards_[i]));
    batch.continues[row] = terminated_[i] ? 0.0f : 1.0f;
  }
}

void ReplayBuffer::write(std::ostream& out) const {
  const std::uint64_t header[5] = {capacity_, observation_size_, action_size_, size_, next_};
  out.write(reinterpret_cast<const char*>(header), sizeof(header));
  write_array(out, observations_, size_ * observation_size_);
  write_array(out, next_observations_, size_ * observation_size_);
  write_array(out, actions_, size_ * action_size_);
  write_array(out, rewards_, size_);
  write_array(out, terminated_, size_);
  write_array(out, truncated_, size_);
}

void ReplayBuffer::read(std::istream& in) {
  std::uint64_t header[5] = {};
  in.read(reinterpret_cast<char*>(header), sizeof(header));
  if (!in) throw UserError("replay buffer: the saved buffer is truncated");
  if (header[0] != capacity_ || header[1] != observation_size_ || header[2] != action_size_)
    throw UserError(fmt::format("replay buffer: saved with capacity {} and sizes {}/{}, but this run needs {} and {}/{}",
                                header[0], header[1], header[2], capacity_, observation_size_, action_size_));
  if (header[3] > capacity_ || header[4] >= capacity_)
    throw UserError("replay buffer: the saved ring position is out of range");
  size_ = header[3];
  next_ = header[4];
  read_array(in, observations_, size_ * observation_size_);
  read_array(in, next_observations_, size_ * observation_size_);
  read_array(in, actions_, size_ * action_size_);
  read_array(in, rewards_, size_);
  read_array(in, terminated_, size_);
  read_array(in, truncated_, size_);
}

}  // namespace etank::rl
