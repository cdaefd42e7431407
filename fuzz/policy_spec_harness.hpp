#pragma once
// Harness for `--policy SPEC` (experiments::make_policy) against the Pendulum's spec. Checks: only
// UserError escapes; an accepted policy has the environment's action size and acts on the Pendulum's reset
// observation with finite actions in [-1, 1].
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "stack/registry.hpp"
#include "experiments/policy_factory.hpp"
#include "fuzz/fuzz_contract.hpp"

namespace etank::fuzzing {

struct PendulumForPolicies {
  std::unique_ptr<core::Env> env = stack::make_env(stack::EnvConfig{});
  std::vector<double> observation;
  PendulumForPolicies() {
    const auto reset = env->reset(0);
    observation.assign(reset.observation.begin(), reset.observation.end());
  }
};

// A file-backed spec may name any path; devices and FIFOs would block the loader, not test it.
inline bool names_a_special_file(std::string_view spec) {
  if (spec.starts_with("torchscript:")) spec.remove_prefix(12);
  std::error_code error;
  const auto status = std::filesystem::status(std::filesystem::path(spec), error);
  return !error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
         !std::filesystem::is_directory(status);
}

inline void check_policy_spec_input(std::string_view spec) {
  static PendulumForPolicies pendulum;
  if (spec.find('\0') != std::string_view::npos || names_a_special_file(spec)) return;
  expect_success_or_user_error([&] {
    const core::EnvSpec& env = pendulum.env->spec();
    auto policy = experiments::make_policy(spec, env, /*seed=*/7);
    if (policy->action_size() != env.action_size) finding("policy of the wrong action size");
    std::vector<double> action(env.action_size);
    policy->reset(11);
    policy->act(pendulum.observation, action);
    for (double a : action)
      if (!(std::isfinite(a) && std::fabs(a) <= 1.0)) finding("action outside [-1, 1]");
  });
}

}  // namespace etank::fuzzing
