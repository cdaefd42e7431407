#pragma once
// Runs the built etank binary (path baked in by CMake) and captures stdout+stderr and the exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include "support/test_paths.hpp"

namespace etank::testing_support {

struct CommandResult {
  int exit_code = -1;
  std::string output;
};

inline CommandResult run_command(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

inline CommandResult run_etank(const std::string& arguments) {
  return run_command(std::string(etank::test::etank_binary()) + " " + arguments);
}

inline std::size_t line_count(const std::string& text) {
  std::size_t lines = 0;
  for (char c : text) lines += (c == '\n');
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines;
}

}  // namespace etank::testing_support
