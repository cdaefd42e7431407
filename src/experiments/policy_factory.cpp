#include "experiments/policy_factory.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

#include "envs/door.hpp"
#include "envs/door_expert.hpp"
#include "io/error.hpp"
#include "policies/scripted_policies.hpp"
#ifdef ETANK_HAVE_RL
#include "rl/sac_policy.hpp"
#include "rl/torchscript.hpp"
#endif

namespace etank::experiments {
namespace {

constexpr const char* kKnownPolicies =
    "zero, random, constant:V[,V...], sine:AMPLITUDE,FREQ_HZ, scripted:door, RUN_DIR (a training run), "
    "torchscript:FILE.pt";

std::vector<double> parse_numbers(std::string_view policy, std::string_view list) {
  std::vector<double> values;
  while (true) {
    const std::size_t comma = list.find(',');
    const std::string_view field = list.substr(0, comma);
    double value = 0.0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || error != std::errc() || end != field.data() + field.size() || !std::isfinite(value)) {
      throw UserError(fmt::format("policy '{}': '{}' is not a finite number", policy, field));
    }
    values.push_back(value);
    if (comma == std::string_view::npos) return values;
    list = list.substr(comma + 1);
  }
}

void require_normalised(std::string_view policy, double value) {
  if (std::abs(value) > 1.0) {
    throw UserError(fmt::format("policy '{}': {} is outside [-1, 1] (actions are normalised)", policy, value));
  }
}

std::unique_ptr<core::Policy> make_constant(std::string_view spec, std::string_view args, const core::EnvSpec& env) {
  std::vector<double> values = parse_numbers(spec, args);
  for (double value : values) require_normalised(spec, value);
  if (values.size() == 1) values.assign(env.action_size, values[0]);
  if (values.size() != env.action_size) {
    throw UserError(fmt::format("policy '{}': {} values given, but environment '{}' has {} action "
                                "dimensions (give one value, or one per dimension)",
                                spec, values.size(), env.name, env.action_size));
  }
  return std::make_unique<policies::ConstantPolicy>(std::move(values));
}

std::unique_ptr<core::Policy> make_sine(std::string_view spec, std::string_view args, const core::EnvSpec& env) {
  const std::vector<double> values = parse_numbers(spec, args);
  if (values.size() != 2) {
    throw UserError(fmt::format("policy '{}': expected sine:AMPLITUDE,FREQ_HZ (2 values), got {}", spec,
                                values.size()));
  }
  require_normalised(spec, values[0]);
  if (values[1] < 0.0) throw UserError(fmt::format("policy '{}': frequency {} Hz is negative", spec, values[1]));
  return std::make_unique<policies::SinePolicy>(env.action_size, values[0], values[1], env.control_dt_s);
}

// The Door's scripted expert (envs/door_expert.hpp); it reads the arm's kinematics from the Door model.
std::unique_ptr<core::Policy> make_door_expert(const core::EnvSpec& env) {
  if (env.name != "door") {
    throw UserError(fmt::format("policy 'scripted:door' drives the door environment, not '{}'", env.name));
  }
  return std::make_unique<envs::DoorExpert>(sim::find_asset(envs::kDoorAsset));
}

}  // namespace

std::unique_ptr<core::Policy> make_policy(std::string_view spec, const core::EnvSpec& env, std::uint64_t seed) {
  const std::size_t colon = spec.find(':');
  const std::string_view kind = spec.substr(0, colon);
  const std::string_view args = colon == std::string_view::npos ? std::string_view() : spec.substr(colon + 1);
  const bool has_args = colon != std::string_view::npos;

  if (kind == "zero" && !has_args) return std::make_unique<policies::ZeroPolicy>(env.action_size);
  if (kind == "random" && !has_args) return std::make_unique<policies::RandomPolicy>(env.action_size, seed);
  if (kind == "constant" && has_args) return make_constant(spec, args, env);
  if (kind == "sine" && has_args) return make_sine(spec, args, env);
#ifdef ETANK_HAVE_RL
  if (kind == "torchscript" && has_args) return rl::load_torchscript_policy(std::string(args), env);
  if (rl::is_run_or_checkpoint(std::filesystem::path(spec))) return rl::load_run_policy(std::string(spec), env, seed);
#endif
  if (spec == "scripted:door") return make_door_expert(env);
  // A path that is not a run: say what is wrong with it rather than "unknown policy".
  const std::filesystem::path path(spec);
  if (!has_args && (spec.find('/') != std::string_view::npos || spec.starts_with('.'))) {
    if (!std::filesystem::exists(path))
      throw UserError(fmt::format("policy '{}': no such directory (a run directory written by etank train, or "
                                  "torchscript:FILE.pt)", spec));
    throw UserError(fmt::format("policy '{}': not a training run directory (it has no config.yaml and "
                                "checkpoints/) nor a checkpoint directory (no manifest.json)", spec));
  }
  throw UserError(fmt::format("unknown policy '{}' (known: {})", spec, kKnownPolicies));
}

}  // namespace etank::experiments
