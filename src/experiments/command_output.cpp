#include "experiments/command_output.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

extern char** environ;

namespace etank::experiments {

namespace fs = std::filesystem;

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate.string();
  }
  return std::nullopt;
}

std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

namespace {

std::string read_all(int fd) {
  std::string text;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(fd, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

}  // namespace

CommandOutput run_and_capture(const std::vector<std::string>& argv) {
  CommandOutput result;
  const auto program = find_on_path(argv.at(0));
  if (!program) {
    result.exit_code = 127;
    result.err = argv.at(0) + ": not found on PATH";
    return result;
  }
  // Standard error goes to a temporary file so that a chatty program cannot block on a full second pipe.
  char err_template[] = "/tmp/etank-command-XXXXXX";
  const int err_fd = ::mkstemp(err_template);
  int out_pipe[2];
  if (err_fd < 0 || ::pipe(out_pipe) != 0) {
    if (err_fd >= 0) {
      ::close(err_fd);
      ::unlink(err_template);
    }
    result.err = "cannot create a pipe for " + argv[0];
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program->c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  if (error == 0) {
    result.out = read_all(out_pipe[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  } else {
    result.exit_code = 127;
  }
  ::close(out_pipe[0]);
  ::lseek(err_fd, 0, SEEK_SET);
  result.err += read_all(err_fd);
  ::close(err_fd);
  ::unlink(err_template);
  return result;
}

}  // namespace etank::experiments
