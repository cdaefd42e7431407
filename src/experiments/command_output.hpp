#pragma once
// Runs a program (found on PATH) to completion and captures what it prints: how launchers talk to
// schedulers' command-line tools (sbatch, squeue, sinfo).
#include <optional>
#include <string>
#include <vector>

namespace etank::experiments {

struct CommandOutput {
  int exit_code = -1;  // 127 when the program could not be started
  std::string out;     // standard output
  std::string err;     // standard error
};

CommandOutput run_and_capture(const std::vector<std::string>& argv);

// The full path of `program` on PATH, or nothing.
std::optional<std::string> find_on_path(const std::string& program);

// `text` quoted for a POSIX shell (single quotes), for command lines handed to `sh -c`.
std::string shell_quote(const std::string& text);

}  // namespace etank::experiments
