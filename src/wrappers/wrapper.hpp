#pragma once
// Gymnasium-style wrapper: owns the wrapped environment and forwards everything; a subclass overrides only
// the one behaviour it adds.
#include <memory>
#include <optional>
#include <span>
#include <utility>

#include "envs/env.hpp"

namespace etank::wrappers {

class EnvWrapper : public envs::Env {
 public:
  explicit EnvWrapper(std::unique_ptr<envs::Env> inner) : inner_(std::move(inner)) {}
  const envs::EnvSpec& spec() const override { return inner_->spec(); }
  envs::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override {
    return inner_->reset(seed);
  }
  envs::StepResult step(std::span<const double> action) override { return inner_->step(action); }

  envs::Env& inner() { return *inner_; }
  const envs::Env& inner() const { return *inner_; }

 protected:
  std::unique_ptr<envs::Env> inner_;
};

}  // namespace etank::wrappers
