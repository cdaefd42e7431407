#include "experiments/sweep_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "experiments/pendulum_study.hpp"
#include "experiments/study_identity.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Splits at commas outside brackets, so that "[64,64],[256,256]" is two values.
std::vector<std::string> split_top_level(const std::string& text) {
  std::vector<std::string> items(1);
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      items.emplace_back();
    } else {
      items.back() += c;
    }
  }
  return items;
}

std::vector<std::string> training_overrides(const SweepOptions& o, const SweepPoint& point) {
  std::vector<std::string> all = o.profile.overrides;
  all.insert(all.end(), point.assignments.begin(), point.assignments.end());
  return all;
}

StudyTask train_task(const SweepOptions& o, const std::string& agent, const SweepPoint& point,
                     const std::string& scale, std::uint64_t seed, std::vector<std::string> tank_args) {
  const fs::path dir = sweep_run_dir(o, "train", agent, point, scale, seed);
  std::vector<std::string> args{"train", "--config", o.config_path.string(), "--out", dir.string(), "--seed",
                                std::to_string(seed)};
  for (const auto& assignment : training_overrides(o, point)) args.insert(args.end(), {"--set", assignment});
  args.insert(args.end(), tank_args.begin(), tank_args.end());
  const std::string where = point.name + (scale.empty() ? "" : " " + scale);
  return {fmt::format("train {} {} seed {}", agent, where, seed), dir, args, {"train", "--resume", dir.string()}};
}

StudyTask inference_task(const SweepOptions& o, const std::string& command, const std::string& stage,
                         const std::string& agent, const SweepPoint& point, const std::string& scale,
                         std::uint64_t seed, std::vector<std::string> extra) {
  const fs::path dir = sweep_run_dir(o, stage, agent, point, scale, seed);
  std::vector<std::string> args{command, "--env", "pendulum", "--policy",
                                sweep_run_dir(o, "train", agent, point, scale, seed).string(), "--episodes",
                                std::to_string(o.profile.inference_episodes), "--seed",
                                std::to_string((stage == "eval" ? kEvaluationSeedOffset : kTaskEnergySeedOffset) + seed), "--out", dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const std::string where = point.name + (scale.empty() ? "" : " " + scale);
  return {fmt::format("{} {} {} seed {}", command, agent, where, seed), dir, args, {}};
}

const std::vector<std::string> kEvaluateArgs{"--tank", "off", "--log-steps"};  // ê unclipped, as in Fig. 6

StudyPlan plain_grid_plan(const SweepOptions& o, StudyPlan plan) {
  StudyStage train{"train", {}, {}}, evaluate{"evaluate", {}, {"train"}};
  for (const auto& point : sweep_points(o.grids)) {
    for (auto seed : o.seeds) {
      train.tasks.push_back(train_task(o, kSweepAgentPlain, point, "", seed, {}));
      evaluate.tasks.push_back(inference_task(o, "evaluate", "eval", kSweepAgentPlain, point, "", seed, kEvaluateArgs));
    }
  }
  plan.stages = {train, evaluate};
  return plan;
}

StudyPlan energy_budget_plan(const SweepOptions& o, StudyPlan plan) {
  StudyStage train_inf{"train phi_inf", {}, {}}, task_energy{"task energy phi_inf", {}, {"train phi_inf"}};
  StudyStage train_e0{"train phi_e0", {}, {"task energy phi_inf"}}, evaluate{"evaluate", {}, {"train phi_e0"}};
  for (const auto& point : sweep_points(o.grids)) {
    for (auto seed : o.seeds) {
      train_inf.tasks.push_back(train_task(o, kAgentUnconstrained, point, "", seed, {"--tank", "off"}));
      task_energy.tasks.push_back(inference_task(o, "task-energy", "task_energy", kAgentUnconstrained, point, "", seed,
                                                 {"--margin", "0"}));
      evaluate.tasks.push_back(
          inference_task(o, "evaluate", "eval", kAgentUnconstrained, point, "", seed, kEvaluateArgs));
      const fs::path measured = sweep_run_dir(o, "task_energy", kAgentUnconstrained, point, "", seed);
      for (double scale : o.e0_scales) {
        train_e0.tasks.push_back(train_task(o, kAgentExtendedTermination, point, scale_name(scale), seed,
                                            {"--tank", "extended_termination", "--tank-init-from", measured.string(),
                                             "--tank-init-scale", fmt::format("{}", scale)}));
        evaluate.tasks.push_back(inference_task(o, "evaluate", "eval", kAgentExtendedTermination, point,
                                                scale_name(scale), seed, kEvaluateArgs));
      }
    }
  }
  plan.stages = {train_inf, task_energy, train_e0, evaluate};
  return plan;
}

json sweep_identity(const SweepOptions& o) {
  json grids = json::array();
  for (const auto& g : o.grids) grids.push_back({{"key", g.key}, {"values", g.values}});
  return {{"study", "sweep"},
          {"profile", o.profile.name},
          {"seeds", o.seeds},
          {"grids", grids},
          {"e0_scales", o.e0_scales},
          {"config", fs::absolute(o.config_path).string()},
          {"overrides", o.profile.overrides},
          {"inference_episodes", o.profile.inference_episodes}};
}

}  // namespace

SweepGrid parse_grid(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw UserError("--grid " + text + ": expected KEY=V1,V2,… (e.g. sac.actor_lr=0.001,0.003)");
  SweepGrid grid{text.substr(0, equals), split_top_level(text.substr(equals + 1))};
  if (grid.key.find('.') == std::string::npos)
    throw UserError("--grid " + text + ": '" + grid.key + "' is not a section.key config name");
  std::set<std::string> seen;
  for (const auto& v : grid.values) {
    if (v.empty()) throw UserError("--grid " + text + ": an empty value (two commas, or one at an end)");
    if (!seen.insert(v).second) throw UserError("--grid " + text + ": value " + v + " appears twice");
  }
  return grid;
}

std::vector<double> parse_e0_scales(const std::string& text) {
  std::vector<double> scales;
  for (const auto& item : split_top_level(text)) {
    std::size_t used = 0;
    double value = NAN;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value))
      throw UserError("--e0-scale: '" + item + "' in '" + text + "' is not a number");
    if (value <= 0.0) throw UserError("--e0-scale: " + item + " is not positive (e0 = scale × e*(φ∞) must be > 0 J)");
    if (std::find(scales.begin(), scales.end(), value) != scales.end())
      throw UserError("--e0-scale: " + item + " appears twice");
    scales.push_back(value);
  }
  return scales;
}

std::vector<SweepPoint> sweep_points(const std::vector<SweepGrid>& grids) {
  std::vector<SweepPoint> points{{{}, ""}};
  for (const auto& grid : grids) {
    std::vector<SweepPoint> next;
    for (const auto& p : points) {
      for (const auto& v : grid.values) {
        SweepPoint q = p;
        q.assignments.push_back(grid.key + "=" + v);
        q.name += (q.name.empty() ? "" : "+") + slug(grid.key + "=" + v);
        next.push_back(q);
      }
    }
    points = std::move(next);
  }
  if (grids.empty()) points.front().name = "base";
  return points;
}

std::string scale_name(double scale) { return fmt::format("scale_{}", scale); }

fs::path sweep_run_dir(const SweepOptions& o, const std::string& stage, const std::string& agent,
                       const SweepPoint& point, const std::string& scale, std::uint64_t seed) {
  fs::path dir = o.out_dir / stage / agent / point.name;
  if (!scale.empty()) dir /= scale;
  return dir / fmt::format("seed_{}", seed);
}

StudyPlan sweep_plan(const SweepOptions& o) {
  StudyPlan plan{fs::absolute(o.out_dir), o.command, {}};
  plan = o.e0_scales.empty() ? plain_grid_plan(o, plan) : energy_budget_plan(o, plan);
  plan.stages.push_back(
      {"report", {{"report", plan.study_dir / "summary.md", {"report", plan.study_dir.string()}, {}}}, {"evaluate"}});
  return plan;
}

LaunchOutcome run_sweep(const SweepOptions& options, Launcher& launcher) {
  if (options.seeds.empty()) throw UserError("--seeds: at least one seed is needed");
  if (options.grids.empty() && options.e0_scales.empty())
    throw UserError("etank sweep needs something to sweep: --grid KEY=V1,V2 and/or --e0-scale S1,S2");
  if (!fs::exists(options.config_path)) throw UserError("config file " + options.config_path.string() + " not found");
  std::set<std::string> keys;
  for (const auto& g : options.grids) {
    if (!keys.insert(g.key).second) throw UserError("--grid: " + g.key + " is swept twice");
    if (g.key == "tank.initial_energy_j" && !options.e0_scales.empty())
      throw UserError("--grid tank.initial_energy_j and --e0-scale both set e0: give one of them");
  }
  launcher.check();
  claim_study_dir(options.out_dir, sweep_identity(options));
  return launcher.launch(sweep_plan(options));
}

SweepOptions sweep_from_dir(const fs::path& study_dir) {
  const json identity = read_study_identity(study_dir);
  SweepOptions o;
  try {
    o.profile = pendulum_profile(identity.at("profile").get<std::string>());
    o.profile.overrides = identity.at("overrides").get<std::vector<std::string>>();
    o.profile.inference_episodes = identity.at("inference_episodes").get<int>();
    o.seeds = identity.at("seeds").get<std::vector<std::uint64_t>>();
    for (const auto& g : identity.at("grids"))
      o.grids.push_back({g.at("key").get<std::string>(), g.at("values").get<std::vector<std::string>>()});
    o.e0_scales = identity.at("e0_scales").get<std::vector<double>>();
    o.config_path = identity.at("config").get<std::string>();
  } catch (const json::exception& e) {
    throw UserError((study_dir / "study.json").string() + " is not a sweep: " + e.what());
  }
  o.out_dir = study_dir;
  return o;
}

}  // namespace etank::experiments
