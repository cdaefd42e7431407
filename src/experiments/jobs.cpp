#include "experiments/jobs.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <map>
#include <system_error>
#include <thread>

#include "io/error.hpp"

extern char** environ;

namespace etank::experiments {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn(const Job& job) {
  std::error_code ignored;
  fs::create_directories(job.log_path.parent_path(), ignored);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> argv;
  for (const auto& arg : job.argv) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  std::vector<std::string> environment = job.extra_environment;
  for (char** entry = environ; *entry; ++entry) {
    const std::string current(*entry);
    const std::string name = current.substr(0, current.find('='));
    bool replaced = false;
    for (const auto& extra : job.extra_environment) replaced |= extra.rfind(name + "=", 0) == 0;
    if (!replaced) environment.push_back(current);
  }
  std::vector<char*> envp;
  for (auto& entry : environment) envp.push_back(entry.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    throw UserError("cannot start " + job.name + " (" + job.argv[0] + "): " + std::generic_category().message(error));
  }
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::vector<JobResult> run_jobs(const std::vector<Job>& jobs, int parallel, const JobListener& on_finish,
                                const JobWatch& watch) {
  using namespace std::chrono_literals;
  if (parallel < 1) parallel = 1;
  std::vector<JobResult> results(jobs.size());
  struct Running {
    std::size_t index;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  int forwarded_signal = 0;
  auto last_heartbeat = Clock::now();
  const auto stop_signal = [&] { return watch.stop_signal ? watch.stop_signal() : 0; };
  while ((next < jobs.size() && stop_signal() == 0) || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel && stop_signal() == 0) {
      const pid_t pid = spawn(jobs[next]);
      running[pid] = {next, Clock::now()};
      results[next].name = jobs[next].name;
      results[next].started = true;
      ++next;
    }
    if (const int signal = stop_signal(); signal != 0 && forwarded_signal == 0) {
      for (const auto& [pid, job] : running) ::kill(pid, signal);
      forwarded_signal = signal;
    }
    if (watch.heartbeat && Clock::now() - last_heartbeat >= watch.heartbeat_interval) {
      watch.heartbeat();
      last_heartbeat = Clock::now();
    }
    int status = 0;
    // Polled rather than blocking, so that a stop request and the heartbeat are seen while children run.
    const pid_t done = ::waitpid(-1, &status, WNOHANG);
    if (done < 0) break;  // no children left (should not happen while running is non-empty)
    if (done == 0) {
      std::this_thread::sleep_for(20ms);
      continue;
    }
    auto it = running.find(done);
    if (it == running.end()) continue;  // a child we did not start
    JobResult& result = results[it->second.index];
    result.exit_code = exit_code_of(status);
    result.wall_s = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running.erase(it);
    if (on_finish) on_finish(result);
  }
  for (std::size_t i = next; i < jobs.size(); ++i) results[i].name = jobs[i].name;
  return results;
}

fs::path current_executable() {
  std::error_code error;
  fs::path path = fs::read_symlink("/proc/self/exe", error);
  if (error) throw UserError("cannot locate the etank executable: " + error.message());
  return path;
}

std::string log_tail(const fs::path& log_path, int lines) {
  std::ifstream in(log_path);
  std::deque<std::string> tail;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    tail.push_back(line);
    if (static_cast<int>(tail.size()) > lines) tail.pop_front();
  }
  std::string text;
  for (const auto& l : tail) text += (text.empty() ? "" : " | ") + l;
  return text;
}

}  // namespace etank::experiments
