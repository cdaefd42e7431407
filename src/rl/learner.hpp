#pragma once
// What the training loop and the agent need from a SAC learner, whatever does its arithmetic: the autograd
// reference (SacLearner, rl/sac.hpp) or a fused implementation of the same maths. Chosen by `sac.learner` and
// recorded in every checkpoint; both read and write the same checkpoint tensors, so a run can be continued or
// evaluated by either.
#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>

#include "config/train_config.hpp"
#include "rl/networks.hpp"
#include "rl/replay_buffer.hpp"

namespace etank::rl {

struct UpdateStats {
  double critic_loss = 0.0;
  double actor_loss = 0.0;
  double alpha = 0.0;    // the coefficient used in this step (before its own update)
  double entropy = 0.0;  // −mean log π(ã|s)
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual config::LearnerKind kind() const = 0;

  // Where the replay buffer writes the next update's batch (normalised), in the learner's own memory.
  virtual BatchView batch() = 0;
  // One gradient step on batch(), drawing its exploration noise from the learner's own generator.
  virtual UpdateStats update(double actor_lr, double critic_lr) = 0;
  virtual std::int64_t updates() const = 0;
  virtual double alpha() const = 0;

  // Collection and inference at batch 1: the action for one normalised observation, deterministic (tanh of
  // the mean) or with `noise` — gSDE's exploration matrix W [F × A] fixed for a stretch of steps, or Gaussian
  // unit noise [A].
  virtual void act(std::span<const float> observation, std::span<const float> noise, bool deterministic,
                   std::span<float> action) = 0;
  // gSDE's σ expanded to [F × A] (W = σ ⊙ ξ); undefined for Gaussian exploration (asserted).
  virtual void exploration_std(std::span<float> sigma) = 0;
  // The current actor as a torch module, e.g. for TorchScript export (valid until the next update).
  virtual const ActorImpl& actor_module() = 0;

  // Everything a checkpoint needs to continue training exactly: parameters, targets, Adam moments and
  // steps, counters and the generator state. load_state throws UserError naming a missing or mis-shaped entry.
  virtual std::map<std::string, torch::Tensor> state() const = 0;
  virtual void load_state(const std::map<std::string, torch::Tensor>& state) = 0;
};

}  // namespace etank::rl
