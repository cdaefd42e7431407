#include "experiments/pendulum_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>

#include "experiments/study_files.hpp"
#include "experiments/study_identity.hpp"
#include "experiments/pendulum_report.hpp"
#include "io/error.hpp"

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

fs::path run_dir(const PendulumStudyOptions& o, const std::string& stage, const std::string& agent,
                 std::uint64_t seed) {
  return o.out_dir / stage / agent / fmt::format("seed_{}", seed);
}

// One training run per seed. It is resumed from its checkpoints when it has any; φ_e0's e0 is read from the
// task-energy stage's file when the run starts, so the plan is complete before any stage has run.
StudyStage train_stage(const PendulumStudyOptions& o, const std::string& agent, const std::string& tank_mode,
                       std::vector<std::string> after) {
  StudyStage stage{"train " + agent, {}, std::move(after)};
  for (auto seed : o.seeds) {
    const fs::path dir = run_dir(o, "train", agent, seed);
    std::vector<std::string> args{"train", "--config", o.config_path.string(), "--out", dir.string(),
                                  "--seed", std::to_string(seed)};
    for (const auto& override_text : o.profile.overrides) args.insert(args.end(), {"--set", override_text});
    args.insert(args.end(), {"--tank", tank_mode});
    // The authors clipped normalised observations at 1 except with the tank level in the observation.
    if (tank_mode == "extended_state") args.insert(args.end(), {"--set", "normalization.observation_clip=.inf"});
    if (tank_mode != "off") {
      args.insert(args.end(),
                  {"--tank-init-from", run_dir(o, "task_energy", kAgentUnconstrained, seed).string()});
    }
    stage.tasks.push_back({fmt::format("train {} seed {}", agent, seed), dir, args, {"train", "--resume", dir.string()}});
  }
  return stage;
}

// A task that runs an agent's trained policy in inference: `command` is task-energy or evaluate. Its output
// directory is written atomically by the command, so an unfinished one is simply removed and redone.
StudyTask inference_task(const PendulumStudyOptions& o, const std::string& command, const std::string& stage,
                         const std::string& agent, std::uint64_t seed, std::uint64_t seed_offset,
                         std::vector<std::string> extra_args) {
  const fs::path dir = run_dir(o, stage, agent, seed);
  std::vector<std::string> args{command, "--env", "pendulum", "--policy", run_dir(o, "train", agent, seed).string(),
                                "--episodes", std::to_string(o.profile.inference_episodes), "--seed",
                                std::to_string(seed_offset + seed), "--out", dir.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  return {fmt::format("{} {} seed {}", command, agent, seed), dir, args, {}};
}

StudyStage task_energy_stage(const PendulumStudyOptions& o) {
  StudyStage stage{std::string("task energy ") + kAgentUnconstrained, {}, {std::string("train ") + kAgentUnconstrained}};
  for (auto seed : o.seeds) {
    stage.tasks.push_back(inference_task(o, "task-energy", "task_energy", kAgentUnconstrained, seed, kTaskEnergySeedOffset,
                                         {"--margin", fmt::format("{}", o.margin)}));
  }
  return stage;
}

StudyStage evaluate_stage(const PendulumStudyOptions& o, std::vector<std::string> after) {
  StudyStage stage{"evaluate", {}, std::move(after)};
  for (const auto& agent : o.agents) {
    for (auto seed : o.seeds) {
      // Tank off: the inference curves show the energy each policy really spends (ê_k), unclipped.
      stage.tasks.push_back(inference_task(o, "evaluate", "eval", agent, seed, kEvaluationSeedOffset, {"--tank", "off", "--log-steps"}));
    }
  }
  return stage;
}

}  // namespace

StudyPlan pendulum_study_plan(const PendulumStudyOptions& o) {
  StudyPlan plan{fs::absolute(o.out_dir), o.command, {}};
  const std::string task_energy = std::string("task energy ") + kAgentUnconstrained;
  plan.stages.push_back(train_stage(o, kAgentUnconstrained, "off", {}));
  plan.stages.push_back(task_energy_stage(o));
  std::vector<std::string> trained{std::string("train ") + kAgentExtendedTermination};
  plan.stages.push_back(train_stage(o, kAgentExtendedTermination, "extended_termination", {task_energy}));
  if (std::find(o.agents.begin(), o.agents.end(), kAgentExtendedState) != o.agents.end()) {
    plan.stages.push_back(train_stage(o, kAgentExtendedState, "extended_state", {task_energy}));
    trained.push_back(std::string("train ") + kAgentExtendedState);
  }
  plan.stages.push_back(evaluate_stage(o, trained));
  plan.stages.push_back(
      {"report", {{"report", plan.study_dir / "summary.md", {"report", plan.study_dir.string()}, {}}}, {"evaluate"}});
  return plan;
}

LaunchOutcome run_pendulum_study(const PendulumStudyOptions& options, Launcher& launcher) {
  if (options.seeds.empty()) throw UserError("--seeds: at least one seed is needed");
  if (!fs::exists(options.config_path)) throw UserError("config file " + options.config_path.string() + " not found");
  launcher.check();
  claim_study_dir(options.out_dir, study_identity(options));
  return launcher.launch(pendulum_study_plan(options));
}

PendulumStudyOptions pendulum_study_from_dir(const fs::path& study_dir) {
  const json identity = read_study_identity(study_dir);
  PendulumStudyOptions o;
  try {
    o.profile = pendulum_profile(identity.at("profile").get<std::string>());
    o.profile.overrides = identity.at("overrides").get<std::vector<std::string>>();
    o.profile.inference_episodes = identity.at("inference_episodes").get<int>();
    o.seeds = identity.at("seeds").get<std::vector<std::uint64_t>>();
    o.agents = identity.at("agents").get<std::vector<std::string>>();
    o.margin = identity.at("margin").get<double>();
    o.config_path = identity.at("config").get<std::string>();
  } catch (const json::exception& e) {
    throw UserError((study_dir / "study.json").string() + " is not a Pendulum study: " + e.what());
  }
  o.out_dir = study_dir;
  return o;
}

}  // namespace etank::experiments
