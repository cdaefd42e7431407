#pragma once
// Gymnasium-style wrapper: owns the wrapped environment and forwards everything; a subclass overrides only
// the one behaviour it adds.
#include <memory>
#include <optional>
#include <span>
#include <utility>

#include "core/env.hpp"

namespace etank::wrappers {

class EnvWrapper : public core::Env {
 public:
  explicit EnvWrapper(std::unique_ptr<core::Env> inner) : inner_(std::move(inner)) {}
  const core::EnvSpec& spec() const override { return inner_->spec(); }
  core::ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) override {
    return inner_->reset(seed);
  }
  core::StepResult step(std::span<const double> action) override { return inner_->step(action); }
  core::Env& unwrapped() override { return inner_->unwrapped(); }

  core::Env& inner() { return *inner_; }
  const core::Env& inner() const { return *inner_; }

 protected:
  std::unique_ptr<core::Env> inner_;
};

}  // namespace etank::wrappers
