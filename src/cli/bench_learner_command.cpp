// `etank bench learner`: the fused SAC learner's update against its GEMM floor, the autograd learner and the
// plain libtorch loop, training at one update per env step, and (--processes N) N processes side by side
// against one alone — all in one run, so that the ratios share the machine's load and BLAS kernel.
// rl/learner_speed.* measures; this file parses, starts the child processes and prints.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/validators.hpp"
#include "experiments/jobs.hpp"
#include "io/error.hpp"
#include "rl/learner_speed.hpp"
#include "runtime/blas.hpp"
#include "runtime/platform.hpp"
#include "stack/registry.hpp"

namespace etank::cli {
namespace {

namespace fs = std::filesystem;

struct LearnerBenchOptions {
  rl::LearnerSpeedOptions speed;
  int blas_threads = 1;
  int processes = 1;
  bool fused_update_only = false;  // hidden: what each child process of --processes runs
};

// "wall 29.9 ms [29.1–31] spread 1.07 | CPU 8.003 ms [7.9–8.1] spread 1.03" (4 significant digits: tiny test
// sizes take microseconds)
std::string times_text(const rl::RepetitionTimes& times) {
  const rl::TimeSummary wall = rl::summarize(times.wall_ms), cpu = rl::summarize(times.cpu_ms);
  return fmt::format("wall {:.4g} ms [{:.4g}–{:.4g}] spread {:.2f} | CPU {:.4g} ms [{:.4g}–{:.4g}] spread {:.2f}",
                     wall.median, wall.min, wall.max, wall.spread(), cpu.median, cpu.min, cpu.max, cpu.spread());
}

double median_of(const std::vector<double>& values) { return rl::summarize(values).median; }

// Ratio of the medians, wall and CPU.
std::string ratio_text(const rl::RepetitionTimes& numerator, const rl::RepetitionTimes& denominator) {
  return fmt::format("wall {:.3f}, CPU {:.3f}", median_of(numerator.wall_ms) / median_of(denominator.wall_ms),
                     median_of(numerator.cpu_ms) / median_of(denominator.cpu_ms));
}

void print_row(const std::string& label, const rl::RepetitionTimes& times) {
  fmt::print("{:<38} {}\n", label, times_text(times));
}

nlohmann::json to_json(const rl::RepetitionTimes& times) {
  return {{"wall_ms", times.wall_ms},
          {"cpu_ms", times.cpu_ms},
          {"first_start_ms", times.first_start_ms},
          {"last_end_ms", times.last_end_ms}};
}

rl::RepetitionTimes times_from_json(const nlohmann::json& json) {
  rl::RepetitionTimes times;
  times.wall_ms = json.at("wall_ms").get<std::vector<double>>();
  times.cpu_ms = json.at("cpu_ms").get<std::vector<double>>();
  times.first_start_ms = json.at("first_start_ms").get<double>();
  times.last_end_ms = json.at("last_end_ms").get<double>();
  if (times.wall_ms.empty() || times.wall_ms.size() != times.cpu_ms.size())
    throw std::runtime_error("a child's times are empty or of unequal lengths");
  return times;
}

// The argument list of a child process that measures the fused update alone, with the parent's settings.
std::vector<std::string> child_argv(const LearnerBenchOptions& o) {
  return {experiments::current_executable().string(),
          "bench",
          "learner",
          "--fused-update-only",
          "--batch",
          std::to_string(o.speed.batch_size),
          "--hidden",
          fmt::format("{}", fmt::join(o.speed.hidden_layers, ",")),
          "--repetitions",
          std::to_string(o.speed.repetitions),
          "--updates",
          std::to_string(o.speed.updates_per_repetition),
          "--warmup",
          std::to_string(o.speed.warmup_updates),
          "--blas-threads",
          std::to_string(o.blas_threads),
          "--seed",
          std::to_string(o.speed.seed)};
}

// A scratch directory for the children's logs, removed when it goes out of scope.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern = (fs::temp_directory_path() / "etank-bench-learner-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw UserError("cannot create a scratch directory in " + pattern);
    path_ = pattern;
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Runs `count` children at once; each prints its times as the last line of its log.
std::vector<rl::RepetitionTimes> run_children(const LearnerBenchOptions& o, int count, const fs::path& logs) {
  std::vector<experiments::Job> jobs;
  for (int i = 0; i < count; ++i)
    jobs.push_back({fmt::format("bench learner child {} of {}", i + 1, count), child_argv(o),
                    logs / fmt::format("child-{}-of-{}.log", i + 1, count), {}});
  const std::vector<experiments::JobResult> results = experiments::run_jobs(jobs, count);
  std::vector<rl::RepetitionTimes> times;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (results[i].exit_code != 0)
      throw UserError(fmt::format("{} exited with {}: {}", jobs[i].name, results[i].exit_code,
                                  experiments::log_tail(jobs[i].log_path, 2)));
    std::ifstream log(jobs[i].log_path);
    std::string line, last;
    while (std::getline(log, line))
      if (!line.empty()) last = line;
    try {
      times.push_back(times_from_json(nlohmann::json::parse(last)));
    } catch (const std::exception& error) {
      throw UserError(fmt::format("{} printed no times ({}): {}", jobs[i].name, error.what(), last));
    }
  }
  return times;
}

// Fraction of the longest measuring window during which every child was measuring.
double common_window_fraction(const std::vector<rl::RepetitionTimes>& children) {
  double start = children.front().first_start_ms, end = children.front().last_end_ms, longest = 0.0;
  for (const auto& child : children) {
    start = std::max(start, child.first_start_ms);
    end = std::min(end, child.last_end_ms);
    longest = std::max(longest, child.last_end_ms - child.first_start_ms);
  }
  return longest > 0.0 ? std::max(0.0, end - start) / longest : 0.0;
}

void print_side_by_side(const LearnerBenchOptions& o) {
  const ScratchDirectory scratch;
  // "Alone" is a child process too, so that both sides start and measure exactly alike.
  const rl::RepetitionTimes alone = run_children(o, 1, scratch.path()).front();
  const std::vector<rl::RepetitionTimes> together = run_children(o, o.processes, scratch.path());
  fmt::print("fused update, {} processes at once vs 1 alone (child processes; all {} measured together during {:.0f} % "
             "of the longest window):\n",
             o.processes, o.processes, 100.0 * common_window_fraction(together));
  print_row("alone", alone);
  for (std::size_t i = 0; i < together.size(); ++i) {
    print_row(fmt::format("process {} of {}", i + 1, together.size()), together[i]);
    // Speed is 1/time: the fraction of the solo speed is the solo time over this process's time.
    fmt::print("{:<38} {} (issue target >= 0.85)\n", fmt::format("process {} speed / alone", i + 1),
               ratio_text(alone, together[i]));
  }
}

void run(const LearnerBenchOptions& o) {
  const bool openblas = runtime::set_blas_threads(o.blas_threads);
  // Printed after the thread count is set: the line says what the measurement ran with.
  fmt::print("{}\n", runtime::platform_summary_line());
  auto env = stack::make_env(stack::EnvConfig{});  // Pendulum: 3 observations, 1 action
  const auto& spec = env->spec();
  if (o.fused_update_only) {
    const rl::RepetitionTimes times = rl::measure_fused_update(o.speed, spec.observation_size, spec.action_size);
    fmt::print("{}\n", to_json(times).dump());
    return;
  }
  fmt::print("learner speed, {} sizes ({} observations, {} action(s)), batch {}, hidden [{}], {} BLAS thread(s){}: "
             "{} repetitions × {} updates after {} warm-up\n",
             spec.name, spec.observation_size, spec.action_size, o.speed.batch_size,
             fmt::join(o.speed.hidden_layers, ", "), o.blas_threads, openblas ? "" : " (not OpenBLAS: not set)",
             o.speed.repetitions, o.speed.updates_per_repetition, o.speed.warmup_updates);
  fmt::print("per update (training: per env step), median [min–max] over the repetitions, spread = max/min\n");
  const rl::LearnerSpeed speed = rl::measure_learner_speed(o.speed, *env);
  print_row("fused update", speed.fused_update);
  print_row(fmt::format("GEMM floor ({} products, {:.4g} GFLOP)", speed.gemm_calls_per_update,
                        speed.gemm_gflop_per_update),
            speed.gemm_floor);
  print_row("autograd learner update", speed.autograd_update);
  print_row("plain libtorch loop", speed.plain_loop);
  print_row("training step (fused, 1 update/step)", speed.training_step);
  fmt::print("{:<38} {} (issue target <= 1.25)\n", "fused / GEMM floor", ratio_text(speed.fused_update, speed.gemm_floor));
  fmt::print("{:<38} {} (issue target <= 0.6)\n", "fused / plain loop", ratio_text(speed.fused_update, speed.plain_loop));
  fmt::print("{:<38} {}\n", "fused / autograd learner", ratio_text(speed.fused_update, speed.autograd_update));
  const double wall_rate = 1e3 / median_of(speed.training_step.wall_ms),
               cpu_rate = 1e3 / median_of(speed.training_step.cpu_ms);
  fmt::print("{:<38} wall {:.1f}, CPU {:.1f}\n", "training env steps/s", wall_rate, cpu_rate);
  // The update-bound rate is 1/(update time): what training would reach if collection and sampling were free.
  fmt::print("{:<38} {} (issue target >= 0.85)\n", "training rate / update-bound rate",
             ratio_text(speed.fused_update, speed.training_step));
  if (o.processes > 1) print_side_by_side(o);
}

}  // namespace

void add_bench_learner_command(CLI::App& bench) {
  auto o = std::make_shared<LearnerBenchOptions>();
  auto* cmd = bench.add_subcommand(
      "learner",
      "SAC learner speed in one run, times in ms per update (median [min–max] over repetitions, spread = max/min; "
      "wall and process CPU time): the fused update, its GEMM floor (exactly its matrix products replayed), the "
      "autograd learner, the plain libtorch loop; training env steps/s at one update per step (fused learner, "
      "Pendulum, replay sampling) and its fraction of 1/(update time); with --processes N, N copies of the fused "
      "update side by side vs one alone. First line: the platform, with the OpenBLAS kernel that ran.");
  cmd->add_option("--repetitions", o->speed.repetitions, "Timed repetitions of each measurement")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--updates", o->speed.updates_per_repetition,
                  "Updates (training: env steps) per repetition; the times are per update")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--warmup", o->speed.warmup_updates, "Untimed updates of each kind before the first repetition")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--batch", o->speed.batch_size, "Transitions per update (the Pendulum runs: 256)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536));
  cmd->add_option("--hidden", o->speed.hidden_layers, "Hidden layer sizes of the actor and critics, e.g. 256,256")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--blas-threads", o->blas_threads, "OpenBLAS threads of this process (and of each child)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--processes", o->processes,
                  "Also run the fused update in this many child processes at once and compare with one alone "
                  "(1: not)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--seed", o->speed.seed, "Seed of the learners' parameters, noise and replay sampling")
      ->capture_default_str()
      ->check(seed_value());
  cmd->add_flag("--fused-update-only", o->fused_update_only,
                "Measure the fused update alone and print its times as JSON (what --processes children run)")
      ->group("");
  cmd->callback([o] { run(*o); });
}

}  // namespace etank::cli
