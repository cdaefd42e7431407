#include "wrappers/force_field.hpp"

#include <fmt/format.h>

#include <charconv>
#include <system_error>

#include "io/error.hpp"
#include "wrappers/force_text.hpp"

namespace etank::wrappers {
namespace {

constexpr std::string_view kForm = "BODY:FX,FY,FZ[@STEP], forces in N";

int resolve_body(const sim::MujocoEnv& physics, const std::string& body) {
  try {
    return physics.body_id(body);
  } catch (const UserError& error) {
    throw UserError(fmt::format("--force: {}", error.what()));
  }
}

}  // namespace

ForceFieldConfig parse_force_field(std::string_view text) {
  const ForceText parsed = parse_force_text(text, '@', "--force", kForm);
  ForceFieldConfig config;
  config.body = parsed.body;
  config.force_n = parsed.components;
  if (parsed.has_tail) {
    int start = 0;
    const std::string_view step = parsed.tail;
    const auto [end, error] = std::from_chars(step.data(), step.data() + step.size(), start);
    if (step.empty() || error != std::errc() || end != step.data() + step.size() || start < 0)
      malformed_force_text(text, fmt::format("step '{}' is not a non-negative integer", step), "--force", kForm);
    config.start_step = start;
  }
  return config;
}

std::string to_string(const ForceFieldConfig& config) {
  return fmt::format("{}:{},{},{}@{}", config.body, config.force_n[0], config.force_n[1], config.force_n[2],
                     config.start_step);
}

ForceField::ForceField(std::unique_ptr<core::Env> inner, const ForceFieldConfig& config)
    : EnvWrapper(std::move(inner)),
      physics_(mujoco_env_below(*inner_, "--force")),
      body_id_(resolve_body(physics_, config.body)),
      start_step_(config.start_step) {
  if (body_id_ == 0) throw UserError("--force: the world body cannot be pushed; name a moving body");
  for (int axis = 0; axis < 3; ++axis) {
    force_n_[axis] = config.force_n[axis];
    torque_nm_[axis] = config.torque_nm[axis];
  }
}

core::ResetResult ForceField::reset(std::optional<std::uint64_t> seed) {
  step_ = 0;
  return inner_->reset(seed);  // MujocoEnv::reset clears every external wrench
}

core::StepResult ForceField::step(std::span<const double> action) {
  if (step_ >= start_step_) physics_.set_external_wrench(body_id_, force_n_, torque_nm_);
  ++step_;
  return inner_->step(action);
}

}  // namespace etank::wrappers
