#pragma once
// The training loop's own state between epochs, saved in every checkpoint beside the learner: the counters, the
// three random streams and the best evaluation so far. A resumed run continues from it exactly as if it had
// never stopped (same streams, same best-checkpoint decisions).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <random>

namespace etank::rl {

struct LoopState {
  int epoch = 0;  // epochs completed
  std::int64_t env_steps = 0, grad_steps = 0;
  double wall_s = 0.0;  // training wall time over every session [s]
  double best_score = -std::numeric_limits<double>::infinity();
  std::mt19937_64 env_rng, sample_rng, explore_rng;
};

nlohmann::json to_json(const LoopState& state);
/// \throws UserError naming the key when a random state is unreadable; nlohmann's errors for a missing key.
void from_json(const nlohmann::json& j, LoopState& state);

}  // namespace etank::rl
