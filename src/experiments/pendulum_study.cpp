#include "experiments/pendulum_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>
#include <thread>

#include "experiments/jobs.hpp"
#include "experiments/pendulum_report.hpp"
#include "io/atomic_file.hpp"
#include "io/error.hpp"
#include "io/output_dir.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    std::size_t used = 0;
    unsigned long long value = 0;
    try {
      if (item.empty() || item[0] == '-' || item[0] == '+') throw std::invalid_argument(item);
      value = std::stoull(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) {
      throw UserError("--seeds: '" + item + "' in '" + text + "' is not a non-negative integer");
    }
    if (!seen.insert(value).second) throw UserError("--seeds: seed " + item + " appears twice");
    seeds.push_back(value);
    start = comma + 1;
  }
  return seeds;
}

std::vector<std::string> parse_agent_list(const std::string& text) {
  std::vector<std::string> agents{kAgentUnconstrained, kAgentExtendedTermination};
  std::size_t start = 0;
  while (!text.empty() && start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    if (item != kAgentUnconstrained && item != kAgentExtendedTermination && item != kAgentExtendedState) {
      throw UserError("--agents: unknown agent '" + item + "' (known: phi_inf, phi_e0, phi_e0_state)");
    }
    if (std::find(agents.begin(), agents.end(), item) == agents.end()) agents.push_back(item);
    start = comma + 1;
  }
  return agents;
}

namespace {

json study_identity(const PendulumStudyOptions& o) {
  return {{"study", "pendulum"}, {"profile", o.profile.name},  {"seeds", o.seeds},
          {"agents", o.agents},  {"margin", o.margin},        {"config", fs::absolute(o.config_path).string()},
          {"overrides", o.profile.overrides}, {"inference_episodes", o.profile.inference_episodes}};
}

// A study directory is either new, or holds this very study (then it resumes), or is refused.
void claim_study_dir(const PendulumStudyOptions& o) {
  const fs::path identity_path = o.out_dir / "study.json";
  const json identity = study_identity(o);
  if (fs::exists(identity_path)) {
    json existing;
    try {
      std::ifstream(identity_path) >> existing;
    } catch (const std::exception&) {
      throw UserError(identity_path.string() + " is not valid JSON: is this a study directory?");
    }
    if (existing != identity) {
      throw UserError(o.out_dir.string() + " holds a different study (" + existing.dump() +
                      "); choose another --out");
    }
    return;
  }
  if (io::directory_has_entries(o.out_dir)) {
    throw UserError(o.out_dir.string() + " is not empty and holds no pendulum study; choose another --out");
  }
  std::error_code error;
  fs::create_directories(o.out_dir, error);
  if (error) throw UserError("cannot create " + o.out_dir.string() + ": " + error.message());
  io::write_file_atomic(identity_path, identity.dump(2) + "\n");
}

struct StageContext {
  const PendulumStudyOptions& options;
  fs::path etank;
  std::string blas_threads;  // so that parallel seeds do not oversubscribe the cores
};

fs::path run_dir(const PendulumStudyOptions& o, const std::string& stage, const std::string& agent,
                 std::uint64_t seed) {
  return o.out_dir / stage / agent / fmt::format("seed_{}", seed);
}

fs::path done_marker(const fs::path& dir) { return dir.parent_path() / ("." + dir.filename().string() + ".done"); }

Job make_job(const StageContext& c, std::string name, std::vector<std::string> args) {
  args.insert(args.begin(), c.etank.string());
  std::string log_name = name;
  for (char& ch : log_name) ch = (ch == ' ') ? '_' : ch;
  return Job{std::move(name), std::move(args), c.options.out_dir / "logs" / (log_name + ".log"),
             {"OPENBLAS_NUM_THREADS=" + c.blas_threads}};
}

// Runs the jobs whose output is not yet complete; a failed job stops the study with its log's tail.
void run_stage(const StageContext& c, const std::string& title, std::vector<std::pair<Job, fs::path>> work) {
  std::vector<Job> pending;
  std::vector<fs::path> outputs;
  for (auto& [job, output] : work) {
    if (fs::exists(done_marker(output))) continue;
    pending.push_back(job);
    outputs.push_back(output);
  }
  if (pending.empty()) {
    fmt::print("[{}] already done\n", title);
    return;
  }
  fmt::print("[{}] {} job(s), {} in parallel\n", title, pending.size(), c.options.jobs);
  std::fflush(stdout);
  const auto results = run_jobs(pending, c.options.jobs, [](const JobResult& r) {
    fmt::print("  {} {} ({:.0f} s)\n", r.exit_code == 0 ? "done  " : "FAILED", r.name, r.wall_s);
    std::fflush(stdout);
  });
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (results[i].exit_code != 0) {
      throw UserError(fmt::format("study stage '{}' failed: {} exited with {}: {} (log: {})", title,
                                  results[i].name, results[i].exit_code, log_tail(pending[i].log_path, 2),
                                  pending[i].log_path.string()));
    }
    io::write_file_atomic(done_marker(outputs[i]), "");
  }
}

std::vector<std::string> train_args(const StageContext& c, const fs::path& dir, std::uint64_t seed) {
  // An interrupted run resumes from its latest checkpoint; a run killed before its first one restarts.
  if (fs::exists(dir / "checkpoints")) return {"train", "--resume", dir.string()};
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  std::vector<std::string> args{"train", "--config", c.options.config_path.string(), "--out", dir.string(),
                                "--seed", std::to_string(seed)};
  for (const auto& o : c.options.profile.overrides) {
    args.push_back("--set");
    args.push_back(o);
  }
  return args;
}

void train_agents(const StageContext& c, const std::string& agent, const std::string& tank_mode) {
  std::vector<std::pair<Job, fs::path>> work;
  for (auto seed : c.options.seeds) {
    const fs::path dir = run_dir(c.options, "train", agent, seed);
    auto args = train_args(c, dir, seed);
    if (args[1] != "--resume") {
      args.insert(args.end(), {"--tank", tank_mode});
      // The authors clipped normalised observations at 1 except with the tank level in the observation.
      if (tank_mode == "extended_state") args.insert(args.end(), {"--set", "normalization.observation_clip=.inf"});
      if (tank_mode != "off") {
        const double e0 = read_recommended_initial_energy(run_dir(c.options, "task_energy", kAgentUnconstrained, seed));
        args.insert(args.end(), {"--tank-init", fmt::format("{}", e0)});
      }
    }
    work.emplace_back(make_job(c, fmt::format("train {} seed {}", agent, seed), args), dir);
  }
  run_stage(c, "train " + agent, std::move(work));
}

// A job that runs an agent's trained policy in inference: `command` is task-energy or evaluate. Its output
// directory is written atomically by the command, so an unfinished one is simply removed and redone.
std::pair<Job, fs::path> inference_job(const StageContext& c, const std::string& command, const std::string& stage,
                                       const std::string& agent, std::uint64_t seed, std::uint64_t seed_offset,
                                       std::vector<std::string> extra_args) {
  const fs::path dir = run_dir(c.options, stage, agent, seed);
  std::error_code ignored;
  if (!fs::exists(done_marker(dir))) fs::remove_all(dir, ignored);
  std::vector<std::string> args{command, "--env", "pendulum", "--policy",
                                run_dir(c.options, "train", agent, seed).string(), "--episodes",
                                std::to_string(c.options.profile.inference_episodes), "--seed",
                                std::to_string(seed_offset + seed), "--out", dir.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  return {make_job(c, fmt::format("{} {} seed {}", command, agent, seed), args), dir};
}

void measure_task_energy(const StageContext& c, const std::string& agent) {
  std::vector<std::pair<Job, fs::path>> work;
  for (auto seed : c.options.seeds) {
    work.push_back(inference_job(c, "task-energy", "task_energy", agent, seed, 1000,
                                 {"--margin", fmt::format("{}", c.options.margin)}));
  }
  run_stage(c, "task energy " + agent, std::move(work));
}

void evaluate_agents(const StageContext& c) {
  std::vector<std::pair<Job, fs::path>> work;
  for (const auto& agent : c.options.agents) {
    for (auto seed : c.options.seeds) {
      // Tank off: the inference curves show the energy each policy really spends (ê_k), unclipped.
      work.push_back(inference_job(c, "evaluate", "eval", agent, seed, 2000, {"--tank", "off", "--log-steps"}));
    }
  }
  run_stage(c, "evaluate", std::move(work));
}

}  // namespace

void run_pendulum_study(const PendulumStudyOptions& options) {
  if (options.seeds.empty()) throw UserError("--seeds: at least one seed is needed");
  if (!fs::exists(options.config_path)) throw UserError("config file " + options.config_path.string() + " not found");
  claim_study_dir(options);
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const StageContext context{options, current_executable(), std::to_string(std::max(1, cores / options.jobs))};
  train_agents(context, kAgentUnconstrained, "off");
  measure_task_energy(context, kAgentUnconstrained);
  train_agents(context, kAgentExtendedTermination, "extended_termination");
  if (std::find(options.agents.begin(), options.agents.end(), kAgentExtendedState) != options.agents.end()) {
    train_agents(context, kAgentExtendedState, "extended_state");
  }
  evaluate_agents(context);
  write_pendulum_report(options);
}

}  // namespace etank::experiments
