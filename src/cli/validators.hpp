#pragma once
// Checks of flag values that CLI11's own would phrase badly (its NonNegativeNumber prints the range of a double).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <string>

namespace etank::cli {

// A seed: a non-negative integer (CLI11 would otherwise wrap "-1" to 18446744073709551615).
inline CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) {
          return std::isdigit(c) != 0;
        });
        return digits ? std::string() : "'" + text + "' is not a non-negative integer";
      },
      "SEED", "seed");
}

}  // namespace etank::cli
