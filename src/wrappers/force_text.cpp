#include "wrappers/force_text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <system_error>

#include "io/error.hpp"
#include "sim/mujoco_env.hpp"

namespace etank::wrappers {

sim::MujocoEnv& mujoco_env_below(core::Env& env, std::string_view who) {
  auto* physics = dynamic_cast<sim::MujocoEnv*>(&env.unwrapped());
  if (physics == nullptr)
    throw UserError(fmt::format("{}: environment '{}' is not a MuJoCo environment, so it has no bodies to push", who,
                                env.spec().name));
  return *physics;
}

void malformed_force_text(std::string_view text, std::string_view why, std::string_view flag, std::string_view form) {
  throw UserError(fmt::format("malformed {} '{}': {} (expected {})", flag, text, why, form));
}

ForceText parse_force_text(std::string_view text, char tail_separator, std::string_view flag, std::string_view form) {
  ForceText parsed;
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0) malformed_force_text(text, "missing 'BODY:'", flag, form);
  parsed.body = std::string(text.substr(0, colon));
  std::string_view rest = text.substr(colon + 1);
  if (const std::size_t at = rest.find(tail_separator); at != std::string_view::npos) {
    parsed.has_tail = true;
    parsed.tail = rest.substr(at + 1);
    rest = rest.substr(0, at);
  }
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t comma = rest.find(',');
    if ((axis < 2) != (comma != std::string_view::npos))
      malformed_force_text(text, "need exactly three force components", flag, form);
    const std::string_view field = rest.substr(0, comma);
    double value = 0.0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || end != field.data() + field.size() || !std::isfinite(value))
      malformed_force_text(text, fmt::format("'{}' is not a finite number", field), flag, form);
    parsed.components[axis] = value;
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  return parsed;
}

}  // namespace etank::wrappers
