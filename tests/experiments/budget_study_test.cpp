// The energy-budget study end to end on the smoke profile (seconds of training per run): every stage runs,
// the budgets and the penalty the runs recorded follow from φ∞'s measured gait, the recharging tank keeps its
// bound in training and in inference, and the report's figures and verdicts are written. Then bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../cli/cli_runner.hpp"
#include "config/train_config.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::run_etank;

std::string cheetah_config() { return std::string(etank::test::source_dir()) + "/configs/cheetah.yaml"; }

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(std::ifstream(path)); }

const nlohmann::json* find_run(const nlohmann::json& summary, const std::string& agent) {
  for (const auto& run : summary.at("runs"))
    if (run.at("agent") == agent) return &run;
  return nullptr;
}

TEST(BudgetStudyEndToEnd, SmokeProfileBudgetsFollowTheMeasurementAndTheTankKeepsItsBound) {
  const fs::path dir = fs::temp_directory_path() / ("etank_budget_study_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto first = run_etank("reproduce budget --profile smoke --jobs 2 --out " + dir.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;

  // φ∞'s gait, as the runs read it: P∞ = mean ê / (mean steps × 0.05 s), v∞ its mean forward speed.
  const auto measured = read_json(dir / "eval" / "phi_inf" / "seed_0" / "summary.json");
  const double p_inf_w = measured.at("mean_energy_spent_j").get<double>() / (measured.at("mean_steps").get<double>() * 0.05);
  EXPECT_TRUE(measured.at("metrics").contains("mean_forward_velocity_m_s"));  // v∞, the report's reference
  ASSERT_GT(p_inf_w, 0.0);
  const auto tank_run = config::load_train_config((dir / "train" / "phi_P" / "scale_0.5" / "seed_0" / "config.yaml").string());
  EXPECT_NEAR(tank_run.tank.recharge_w, 0.5 * p_inf_w, 1e-9 * p_inf_w);
  ASSERT_TRUE(tank_run.tank.max_energy_j.has_value());
  EXPECT_NEAR(*tank_run.tank.max_energy_j, 1.0 * 0.5 * p_inf_w, 1e-9 * p_inf_w);  // smoke: capacity 1 s
  EXPECT_DOUBLE_EQ(tank_run.tank.initial_energy_j, *tank_run.tank.max_energy_j);
  EXPECT_EQ(tank_run.tank.mode, core::TankMode::extended_state);
  const auto penalty_run =
      config::load_train_config((dir / "train" / "phi_lambda" / "scale_1" / "seed_0" / "config.yaml").string());
  EXPECT_NEAR(penalty_run.env.power_penalty_per_w, 1.0 / p_inf_w, 1e-9 / p_inf_w);

  const auto summary = read_json(dir / "summary.json");
  const auto* tank = find_run(summary, "phi_P");
  ASSERT_NE(tank, nullptr) << summary.dump(1);
  // The recharging tank's guarantee: over W at most e_max + P_in·W, plus the gate's overshoot in the step where
  // the level crosses ε — at most one step's outflow (README, the recharging tank).
  const double bound_j = tank->at("bound_j").get<double>();
  EXPECT_NEAR(bound_j, 0.5 * p_inf_w * (1.0 + 1.0), 1e-9 * p_inf_w);
  const double window_j = tank->at("inference_max_window_energy_j").get<double>();
  EXPECT_GT(window_j, 0.0);
  EXPECT_LE(window_j, bound_j + tank->at("inference_largest_step_outflow_j").get<double>() + 1e-9) << tank->dump(1);
  EXPECT_GT(tank->at("training_max_window_energy_j").get<double>(), 0.0) << tank->dump(1);
  // Without a budget φ∞ draws more than a tank refilled at half its mean power allows: the check can fail.
  EXPECT_GT(find_run(summary, "phi_inf")->at("inference_max_window_energy_j").get<double>(), bound_j);
  ASSERT_NE(find_run(summary, "phi_lambda"), nullptr);
  ASSERT_NE(find_run(summary, "phi_inf"), nullptr);
  for (const char* figure : {"speed_vs_power.png", "window_energy.png"})
    EXPECT_GT(fs::file_size(dir / "figures" / figure), 2000u) << figure;
  std::ifstream md(dir / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("**Who keeps the bound**"), std::string::npos) << text;

  // Running it again resumes: nothing is trained again.
  const auto before = fs::last_write_time(dir / "train" / "phi_P" / "scale_0.5" / "seed_0" / "progress.csv");
  const auto again = run_etank("reproduce budget --profile smoke --jobs 2 --out " + dir.string());
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(fs::last_write_time(dir / "train" / "phi_P" / "scale_0.5" / "seed_0" / "progress.csv"), before);
  fs::remove_all(dir);
}

TEST(BudgetStudyInput, BadArgumentsAreOneLineErrors) {
  const fs::path dir = fs::temp_directory_path() / ("etank_budget_bad_" + std::to_string(::getpid()));
  const auto profile = run_etank("reproduce budget --profile paper --out " + dir.string());
  EXPECT_NE(profile.exit_code, 0);
  EXPECT_EQ(testing_support::line_count(profile.output), 1u) << profile.output;
  EXPECT_NE(profile.output.find("unknown budget study profile 'paper'"), std::string::npos) << profile.output;
  EXPECT_FALSE(fs::exists(dir));
  const auto missing = run_etank("train --config " + cheetah_config() + " --out " + dir.string() +
                                 " --tank-recharge-from /nonexistent --tank extended_state");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_EQ(testing_support::line_count(missing.output), 1u) << missing.output;
  EXPECT_NE(missing.output.find("/nonexistent/summary.json"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir));
  const auto scale_alone = run_etank("train --config " + cheetah_config() + " --out " + dir.string() +
                                     " --power-penalty-scale 2");
  EXPECT_NE(scale_alone.exit_code, 0);
  EXPECT_NE(scale_alone.output.find("--power-penalty-scale scales the measurement of --power-penalty-from"),
            std::string::npos)
      << scale_alone.output;
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace etank
