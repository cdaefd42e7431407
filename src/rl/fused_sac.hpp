#pragma once
// The fused SAC learner (`sac.learner: fused`): SacLearner's update — the same maths in the same order
// (entropy coefficient, critic, actor, soft target update; rl/sac.hpp) — with its forward and backward
// passes written for the fixed MLP shapes instead of recorded by autograd:
//  - each network's parameters (and gradients, Adam moments, the target critic) in one flat buffer, so Adam
//    and the Polyak update are a few vectorised operations (rl/flat_parameters.hpp);
//  - every activation and gradient preallocated: an update allocates nothing;
//  - the products as BLAS calls on those arrays: the actor's passes on s and s' as one pass of 2B rows, layer 0
//    of both critics as one GEMM, both critics' input gradients summed in one (rl/fused_critic.hpp).
// The torch modules of SacLearner (Actor, TwinCritic) are kept, their parameters pointing into the flat
// buffers: checkpoints hold the same named entries as SacLearner's (either learner resumes the other's
// runs), TorchScript exports the same module. The seed draws the same initial parameters and noise.
#include <torch/torch.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "rl/blas_gemm.hpp"
#include "rl/flat_parameters.hpp"
#include "rl/fused_actor.hpp"
#include "rl/fused_critic.hpp"
#include "rl/learner.hpp"
#include "rl/sac.hpp"

namespace etank::rl {

class FusedSacLearner final : public Learner {
 public:
  FusedSacLearner(SacSettings settings, std::uint64_t seed);

  config::LearnerKind kind() const override { return config::LearnerKind::fused; }
  BatchView batch() override;
  SacBatch& batch_tensors() { return batch_; }
  UpdateStats update(double actor_lr, double critic_lr) override;
  // As SacLearner::update_with_noise: standard-normal noise of shape noise_shape().
  UpdateStats update_with_noise(const torch::Tensor& unit_noise, double actor_lr, double critic_lr);
  std::vector<std::int64_t> noise_shape() const { return actor_->noise_shape(2 * settings_.batch_size); }
  std::int64_t updates() const override { return updates_; }
  double alpha() const override;
  double log_alpha() const { return log_alpha_.item<double>(); }

  void act(std::span<const float> observation, std::span<const float> noise, bool deterministic,
           std::span<float> action) override;
  void exploration_std(std::span<float> sigma) override;
  const ActorImpl& actor_module() override { return *actor_; }
  // The modules, their parameters aliasing the flat buffers (for tests).
  const Actor& actor() const { return actor_; }
  const TwinCritic& critic() const { return critic_; }
  const TwinCritic& critic_target() const { return critic_target_; }

  std::map<std::string, torch::Tensor> state() const override;
  void load_state(const std::map<std::string, torch::Tensor>& state) override;

  // One update (noise from the generator) with every matrix product it makes recorded: the benchmark
  // replays them to time the update's GEMM floor.
  std::vector<GemmCall> record_update_products(double actor_lr, double critic_lr);
  const Gemm& gemm() const { return gemm_; }

 private:
  // Writes [observations | actions] of B rows into the critic's input.
  void set_critic_input(const float* observations, const float* actions);
  void update_alpha(const float* log_probs, double learning_rate);
  void bellman_target(const float* next_log_probs, float alpha);  // into target_, from the target critic
  double critic_step(double learning_rate);                        // returns L_Q
  double actor_step(const float* unit_noise, float alpha, double learning_rate);  // returns L_π

  SacSettings settings_;
  at::Generator generator_;
  Actor actor_;
  TwinCritic critic_, critic_target_;
  FlatParameters actor_flat_, critic_flat_, target_flat_;
  torch::Tensor actor_gradient_, critic_gradient_;
  FlatAdam actor_adam_, critic_adam_, alpha_adam_;
  SoftUpdate soft_update_;
  torch::Tensor log_alpha_, log_alpha_gradient_;  // [1]
  Gemm gemm_;
  FusedActor fused_actor_;
  FusedTwinCritic fused_critic_;
  SacBatch batch_;
  torch::Tensor noise_;
  std::vector<float> target_, action_gradient_;  // y [B]; dL_π/dã [B, A]
  std::int64_t updates_ = 0;
};

}  // namespace etank::rl
