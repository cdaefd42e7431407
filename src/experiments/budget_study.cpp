#include "experiments/budget_study.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "experiments/study_identity.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// The arguments every training run of the study shares: the config, the profile, the training window of the
// bound check. A run resumes from its checkpoints; P∞ and v∞ are read from φ∞'s evaluation when it starts.
std::vector<std::string> train_args(const BudgetStudyOptions& o, const fs::path& dir, std::uint64_t seed) {
  std::vector<std::string> args{"train", "--config", o.config_path.string(), "--out", dir.string(), "--seed",
                                std::to_string(seed)};
  for (const auto& override_text : o.profile.overrides) args.insert(args.end(), {"--set", override_text});
  args.insert(args.end(), {"--set", fmt::format("run.energy_window_s={}", o.profile.window_s)});
  return args;
}

StudyTask train_task(const BudgetStudyOptions& o, const std::string& agent, const std::string& setting,
                     std::uint64_t seed, const std::vector<std::string>& budget_args) {
  const fs::path dir = budget_run_dir(o, "train", agent, setting, seed);
  const std::string where = setting.empty() ? "" : " " + setting;
  return {fmt::format("train {}{} seed {}", agent, where, seed), dir, with(train_args(o, dir, seed), budget_args),
          {"train", "--resume", dir.string()}};
}

// Every policy runs in the environment it trained in (--env-from-run): φ_P with its tank and the level in its
// observation, φ∞ and φ_λ with the tank off (their outflow measured unclipped; φ_λ's return is its penalised
// one), so the study runs on whatever task the config names. Every evaluation logs its steps: the report's
// windows are read from them.
StudyTask evaluate_task(const BudgetStudyOptions& o, const std::string& agent, const std::string& setting,
                        std::uint64_t seed) {
  const fs::path dir = budget_run_dir(o, "eval", agent, setting, seed);
  std::vector<std::string> args{"evaluate", "--policy", budget_run_dir(o, "train", agent, setting, seed).string(),
                                "--episodes", std::to_string(o.profile.inference_episodes), "--seed",
                                std::to_string(kBudgetEvaluationSeedOffset + seed), "--out", dir.string(),
                                "--log-steps", "--env-from-run"};
  const std::string where = setting.empty() ? "" : " " + setting;
  return {fmt::format("evaluate {}{} seed {}", agent, where, seed), dir, args, {}};
}

json budget_identity(const BudgetStudyOptions& o) {
  return {{"study", "budget"},
          {"profile", o.profile.name},
          {"seeds", o.seeds},
          {"config", fs::absolute(o.config_path).string()},
          {"overrides", o.profile.overrides},
          {"power_scales", o.profile.power_scales},
          {"penalty_scales", o.profile.penalty_scales},
          {"capacity_s", o.profile.capacity_s},
          {"window_s", o.profile.window_s},
          {"inference_episodes", o.profile.inference_episodes}};
}

}  // namespace

std::string budget_setting_name(double scale) { return fmt::format("scale_{}", scale); }

fs::path budget_run_dir(const BudgetStudyOptions& o, const std::string& stage, const std::string& agent,
                        const std::string& setting, std::uint64_t seed) {
  fs::path dir = o.out_dir / stage / agent;
  if (!setting.empty()) dir /= setting;
  return dir / fmt::format("seed_{}", seed);
}

StudyPlan budget_study_plan(const BudgetStudyOptions& o) {
  StudyPlan plan{fs::absolute(o.out_dir), o.command, {}};
  const std::string measured = std::string("evaluate ") + kBudgetAgentUnconstrained;
  StudyStage train_inf{std::string("train ") + kBudgetAgentUnconstrained, {}, {}};
  StudyStage measure{measured, {}, {train_inf.name}};
  StudyStage train_tank{std::string("train ") + kBudgetAgentTank, {}, {measured}};
  StudyStage train_penalty{std::string("train ") + kBudgetAgentPenalty, {}, {measured}};
  StudyStage evaluate{"evaluate", {}, {train_tank.name, train_penalty.name}};
  for (auto seed : o.seeds) {
    train_inf.tasks.push_back(train_task(o, kBudgetAgentUnconstrained, "", seed, {"--tank", "off"}));
    measure.tasks.push_back(evaluate_task(o, kBudgetAgentUnconstrained, "", seed));
    const std::string from = budget_run_dir(o, "eval", kBudgetAgentUnconstrained, "", seed).string();
    for (double scale : o.profile.power_scales) {
      const std::string setting = budget_setting_name(scale);
      train_tank.tasks.push_back(train_task(
          o, kBudgetAgentTank, setting, seed,
          {"--tank", "extended_state", "--tank-recharge-from", from, "--tank-recharge-scale", fmt::format("{}", scale),
           "--tank-capacity-s", fmt::format("{}", o.profile.capacity_s)}));
      evaluate.tasks.push_back(evaluate_task(o, kBudgetAgentTank, setting, seed));
    }
    for (double scale : o.profile.penalty_scales) {
      const std::string setting = budget_setting_name(scale);
      train_penalty.tasks.push_back(train_task(
          o, kBudgetAgentPenalty, setting, seed,
          {"--tank", "off", "--power-penalty-from", from, "--power-penalty-scale", fmt::format("{}", scale)}));
      evaluate.tasks.push_back(evaluate_task(o, kBudgetAgentPenalty, setting, seed));
    }
  }
  plan.stages = {train_inf, measure, train_tank, train_penalty, evaluate};
  plan.stages.push_back(
      {"report", {{"report", plan.study_dir / "summary.md", {"report", plan.study_dir.string()}, {}}}, {"evaluate"}});
  return plan;
}

LaunchOutcome run_budget_study(const BudgetStudyOptions& options, Launcher& launcher) {
  if (options.seeds.empty()) throw UserError("--seeds: at least one seed is needed");
  if (!fs::exists(options.config_path)) throw UserError("config file " + options.config_path.string() + " not found");
  launcher.check();
  claim_study_dir(options.out_dir, budget_identity(options));
  return launcher.launch(budget_study_plan(options));
}

BudgetStudyOptions budget_study_from_dir(const fs::path& study_dir) {
  const json identity = read_study_identity(study_dir);
  BudgetStudyOptions o;
  try {
    o.profile = budget_profile(identity.at("profile").get<std::string>());
    o.profile.overrides = identity.at("overrides").get<std::vector<std::string>>();
    o.profile.power_scales = identity.at("power_scales").get<std::vector<double>>();
    o.profile.penalty_scales = identity.at("penalty_scales").get<std::vector<double>>();
    o.profile.capacity_s = identity.at("capacity_s").get<double>();
    o.profile.window_s = identity.at("window_s").get<double>();
    o.profile.inference_episodes = identity.at("inference_episodes").get<int>();
    o.seeds = identity.at("seeds").get<std::vector<std::uint64_t>>();
    o.config_path = identity.at("config").get<std::string>();
  } catch (const json::exception& e) {
    throw UserError((study_dir / "study.json").string() + " is not an energy-budget study: " + e.what());
  }
  o.out_dir = study_dir;
  return o;
}

}  // namespace etank::experiments
