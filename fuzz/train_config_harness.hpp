#pragma once
// Harness for config::parse_train_config with overrides. Input: YAML text, then optionally a NUL byte
// followed by overrides separated by newlines ("section.key=value"). Checks: only UserError escapes, and an
// accepted config survives to_yaml → parse_train_config unchanged (a run's config.yaml is read back on
// --resume).
#include <string>
#include <string_view>
#include <vector>

#include "config/train_config.hpp"
#include "fuzz/fuzz_contract.hpp"

namespace etank::fuzzing {

inline std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    lines.emplace_back(text.substr(0, newline));
    if (newline == std::string_view::npos) break;
    text.remove_prefix(newline + 1);
  }
  return lines;
}

inline void check_train_config_input(std::string_view input) {
  const std::size_t nul = input.find('\0');
  const std::string yaml(input.substr(0, nul));
  const std::vector<std::string> overrides =
      nul == std::string_view::npos ? std::vector<std::string>{} : split_lines(input.substr(nul + 1));
  expect_success_or_user_error([&] {
    const config::TrainConfig parsed = config::parse_train_config(yaml, "fuzz", overrides);
    const std::string written = config::to_yaml(parsed);
    std::string reread;
    try {
      reread = config::to_yaml(config::parse_train_config(written, "fuzz-roundtrip"));
    } catch (const UserError& error) {
      finding(std::string("an accepted config does not read back: ") + error.what() + "\n" + written);
    }
    if (reread != written) finding("to_yaml → parse_train_config changed the config:\n" + written + "\n" + reread);
  });
}

}  // namespace etank::fuzzing
