#include "wrappers/force_field.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <system_error>

#include "io/error.hpp"

namespace etank::wrappers {
namespace {

[[noreturn]] void malformed(std::string_view text, std::string_view why) {
  throw UserError(
      fmt::format("malformed --force '{}': {} (expected BODY:FX,FY,FZ[@STEP], forces in N)", text, why));
}

double parse_number(std::string_view text, std::string_view field) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (field.empty() || error != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
    malformed(text, fmt::format("'{}' is not a finite number", field));
  }
  return value;
}

int resolve_body(const sim::MujocoEnv& physics, const std::string& body) {
  try {
    return physics.body_id(body);
  } catch (const UserError& error) {
    throw UserError(fmt::format("--force: {}", error.what()));
  }
}

}  // namespace

ForceFieldConfig parse_force_field(std::string_view text) {
  ForceFieldConfig config;
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0) malformed(text, "missing 'BODY:'");
  config.body = std::string(text.substr(0, colon));
  std::string_view rest = text.substr(colon + 1);
  if (const std::size_t at = rest.find('@'); at != std::string_view::npos) {
    const std::string_view step = rest.substr(at + 1);
    int start = 0;
    const auto [end, error] = std::from_chars(step.data(), step.data() + step.size(), start);
    if (step.empty() || error != std::errc() || end != step.data() + step.size() || start < 0) {
      malformed(text, fmt::format("step '{}' is not a non-negative integer", step));
    }
    config.start_step = start;
    rest = rest.substr(0, at);
  }
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t comma = rest.find(',');
    if ((axis < 2) != (comma != std::string_view::npos))
      malformed(text, "need exactly three force components");
    config.force_n[axis] = parse_number(text, rest.substr(0, comma));
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  return config;
}

std::string to_string(const ForceFieldConfig& config) {
  return fmt::format("{}:{},{},{}@{}", config.body, config.force_n[0], config.force_n[1], config.force_n[2],
                     config.start_step);
}

ForceField::ForceField(std::unique_ptr<envs::Env> inner, sim::MujocoEnv& physics,
                       const ForceFieldConfig& config)
    : EnvWrapper(std::move(inner)),
      physics_(physics),
      body_id_(resolve_body(physics, config.body)),
      start_step_(config.start_step) {
  if (body_id_ == 0) throw UserError("--force: the world body cannot be pushed; name a moving body");
  for (int axis = 0; axis < 3; ++axis) {
    force_n_[axis] = config.force_n[axis];
    torque_nm_[axis] = config.torque_nm[axis];
  }
}

envs::ResetResult ForceField::reset(std::optional<std::uint64_t> seed) {
  step_ = 0;
  return inner_->reset(seed);  // MujocoEnv::reset clears every external wrench
}

envs::StepResult ForceField::step(std::span<const double> action) {
  if (step_ >= start_step_) physics_.set_external_wrench(body_id_, force_n_, torque_nm_);
  ++step_;
  return inner_->step(action);
}

}  // namespace etank::wrappers
