#include "rl/divergence_guard.hpp"

#include "io/error.hpp"

namespace etank::rl {

void DivergenceGuard::check_update(const std::string& where, const UpdateStats& stats) const {
  if (!std::isfinite(stats.critic_loss)) stop(where, fmt::format("the critic loss is {}", stats.critic_loss));
  if (!std::isfinite(stats.actor_loss)) stop(where, fmt::format("the actor loss is {}", stats.actor_loss));
  if (!(std::isfinite(stats.alpha) && stats.alpha > 0.0))
    stop(where, fmt::format("the entropy coefficient alpha is {}", stats.alpha));
}

void DivergenceGuard::check_learner(int epoch, const Learner& learner) const {
  for (const auto& [name, tensor] : learner.state())
    if (tensor.is_floating_point() && !torch::isfinite(tensor).all().item<bool>())
      stop(fmt::format("the end of epoch {}", epoch), fmt::format("learner entry '{}' holds non-finite values", name));
}

void DivergenceGuard::stop(const std::string& where, const std::string& what) const {
  const std::string kept = last_checkpoint_epoch_ > 0
                               ? fmt::format("the last good checkpoint ({}, epoch {}) is unchanged",
                                             (checkpoints_ / "latest").string(), last_checkpoint_epoch_)
                               : std::string("no checkpoint had been written yet");
  throw UserError(fmt::format("training stopped at {}: {}; {}", where, what, kept));
}

}  // namespace etank::rl
