// The energy-budget study's plan (experiments/budget_study.hpp) at the smoke and quick profiles: its stages
// wait for what they read, every run has its own directory, and the runs carry the flags that make them φ∞,
// φ_P or φ_λ.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "experiments/budget_study.hpp"
#include "io/error.hpp"

namespace etank::experiments {
namespace {

BudgetStudyOptions options(const std::string& profile, std::vector<std::uint64_t> seeds) {
  BudgetStudyOptions o;
  o.profile = budget_profile(profile);
  o.seeds = std::move(seeds);
  o.config_path = "configs/cheetah.yaml";
  o.out_dir = "/tmp/budget";
  return o;
}

bool has(const std::vector<std::string>& args, const std::string& flag, const std::string& value) {
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag && args[i + 1] == value) return true;
  return false;
}

TEST(BudgetPlan, StagesWaitForTheMeasurementTheyRead) {
  const StudyPlan plan = budget_study_plan(options("smoke", {0}));
  check_plan(plan);
  std::vector<std::string> names;
  for (const auto& stage : plan.stages) names.push_back(stage.name);
  EXPECT_EQ(names, (std::vector<std::string>{"train phi_inf", "evaluate phi_inf", "train phi_P", "train phi_lambda",
                                             "evaluate", "report"}));
  EXPECT_EQ(find_stage(plan, "train phi_P").after, std::vector<std::string>{"evaluate phi_inf"});
  EXPECT_EQ(find_stage(plan, "train phi_lambda").after, std::vector<std::string>{"evaluate phi_inf"});
  EXPECT_EQ(find_stage(plan, "evaluate").after, (std::vector<std::string>{"train phi_P", "train phi_lambda"}));
}

TEST(BudgetPlan, EveryRunHasItsOwnDirectoryAndTheFlagsOfItsMethod) {
  const BudgetStudyOptions o = options("quick", {0, 1});
  const StudyPlan plan = budget_study_plan(o);
  std::set<std::string> outputs;
  std::size_t tasks = 0;
  for (const auto& stage : plan.stages) {
    for (const auto& task : stage.tasks) {
      outputs.insert(task.output.string());
      tasks += 1;
    }
  }
  EXPECT_EQ(outputs.size(), tasks) << "two tasks write the same directory";
  // 2 seeds × (φ∞ + 3 budgets + 3 penalties), trained and evaluated, and the report.
  EXPECT_EQ(tasks, 2u * 7u * 2u + 1u);

  const std::string measured = budget_run_dir(o, "eval", kBudgetAgentUnconstrained, "", 1).string();
  const auto& tank_runs = find_stage(plan, "train phi_P").tasks;
  ASSERT_EQ(tank_runs.size(), 6u);
  const auto tank_run = std::find_if(tank_runs.begin(), tank_runs.end(), [](const StudyTask& t) {
    return t.name == "train phi_P scale_0.5 seed 1";
  });
  ASSERT_NE(tank_run, tank_runs.end());
  EXPECT_TRUE(has(tank_run->args, "--tank", "extended_state"));
  EXPECT_TRUE(has(tank_run->args, "--tank-recharge-from", measured));
  EXPECT_TRUE(has(tank_run->args, "--tank-recharge-scale", "0.5"));
  EXPECT_TRUE(has(tank_run->args, "--tank-capacity-s", "2"));
  EXPECT_TRUE(has(tank_run->args, "--set", "run.energy_window_s=5"));
  EXPECT_TRUE(has(tank_run->args, "--set", "sac.hidden_layers=[64,64]"));
  EXPECT_EQ(tank_run->resume_args, (std::vector<std::string>{"train", "--resume", tank_run->output.string()}));

  const auto& penalty_runs = find_stage(plan, "train phi_lambda").tasks;
  ASSERT_EQ(penalty_runs.size(), 6u);
  EXPECT_TRUE(has(penalty_runs.front().args, "--tank", "off"));
  EXPECT_TRUE(has(penalty_runs.front().args, "--power-penalty-from",
                  budget_run_dir(o, "eval", kBudgetAgentUnconstrained, "", 0).string()));

  // Every policy is evaluated in the environment it trained in (φ_P: its tank), with its steps logged.
  for (const auto& stage : {"evaluate", "evaluate phi_inf"}) {
    for (const auto& task : find_stage(plan, stage).tasks) {
      EXPECT_EQ(std::count(task.args.begin(), task.args.end(), "--env-from-run"), 1) << task.name;
      EXPECT_EQ(std::count(task.args.begin(), task.args.end(), "--log-steps"), 1) << task.name;
      EXPECT_EQ(std::count(task.args.begin(), task.args.end(), "--tank"), 0) << task.name;
    }
  }
}

TEST(BudgetPlan, UnknownProfileNamesTheKnownOnes) {
  try {
    budget_profile("paper");
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("known: quick, full, smoke"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace etank::experiments
