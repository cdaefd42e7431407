// The Pendulum study end to end on the smoke profile: every artefact exists and parses, the figures are
// PNGs, and the summary agrees with the CSVs it was computed from. Then the study's bad inputs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../cli/cli_runner.hpp"
#include "io/csv.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;
using testing_support::run_etank;

// One study run feeds every check: ctest runs each test in its own process, so separate tests would each
// pay for a whole study.
class PendulumStudy {
 public:
  PendulumStudy() {
    dir_ = new fs::path(fs::temp_directory_path() / ("etank_study_test_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    first_run_ = new testing_support::CommandResult(
        run_etank("reproduce pendulum --profile smoke --seeds 0,1 --jobs 2 --out " + dir_->string()));
  }
  ~PendulumStudy() {
    fs::remove_all(*dir_);
    delete dir_;
    delete first_run_;
  }
  void runs_every_stage_and_writes_every_artefact();
  void summary_agrees_with_the_csvs_behind_it();
  void re_run_resumes_without_redoing_finished_stages();
  void a_different_study_in_the_same_directory_is_refused();

  static std::vector<double> numbers(const fs::path& csv, const std::string& name) {
    const auto table = io::read_csv(csv.string());
    std::vector<double> v;
    for (const auto& row : table.rows) v.push_back(std::stod(row[table.column(name)]));
    return v;
  }
  static nlohmann::json summary() { return nlohmann::json::parse(std::ifstream(*dir_ / "summary.json")); }

  static fs::path* dir_;
  static testing_support::CommandResult* first_run_;
};
fs::path* PendulumStudy::dir_ = nullptr;
testing_support::CommandResult* PendulumStudy::first_run_ = nullptr;

void PendulumStudy::runs_every_stage_and_writes_every_artefact() {
  ASSERT_EQ(first_run_->exit_code, 0) << first_run_->output;
  for (const char* figure : {"fig6a_training_return.png", "fig6a_training_return_per_seed.png",
                             "fig6b_training_energy.png", "fig6c_inference_position_error.png",
                             "fig6d_inference_energy.png", "training_epoch_energy.png", "training_episode_return.png"}) {
    const fs::path png = *dir_ / "figures" / figure;
    ASSERT_TRUE(fs::exists(png)) << png;
    std::ifstream in(png, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
    EXPECT_GT(fs::file_size(png), 2000u) << png;
  }
  for (const char* agent : {"phi_inf", "phi_e0"}) {
    for (const char* seed : {"seed_0", "seed_1"}) {
      EXPECT_TRUE(fs::exists(*dir_ / "train" / agent / seed / "progress.csv"));
      EXPECT_TRUE(fs::exists(*dir_ / "eval" / agent / seed / "steps.csv"));
    }
  }
  EXPECT_TRUE(fs::exists(*dir_ / "summary.md"));
}

void PendulumStudy::summary_agrees_with_the_csvs_behind_it() {
  ASSERT_EQ(first_run_->exit_code, 0) << first_run_->output;
  const auto s = summary();
  for (const char* agent : {"phi_inf", "phi_e0"}) {
    double energy = 0.0, final_return = 0.0;
    std::vector<double> task_energy, peak;
    for (const char* seed : {"seed_0", "seed_1"}) {
      const fs::path train = *dir_ / "train" / agent / seed / "progress.csv";
      for (double e : numbers(train, "epoch_energy_spent")) energy += e / 2.0;
      // Two epochs: the last tenth of training is the last epoch.
      final_return += numbers(train, "epoch_return").back() / 2.0;
      const auto per_episode = numbers(train, "mean_episode_energy");
      peak.push_back(*std::max_element(per_episode.begin(), per_episode.end()));
      const auto spent = numbers(*dir_ / "eval" / agent / seed / "episodes.csv", "energy_spent");
      task_energy.push_back(*std::max_element(spent.begin(), spent.end()));
    }
    const auto& a = s["agents"][agent];
    EXPECT_NEAR(a["training_energy_j"].get<double>(), energy, 1e-9 * (1 + energy)) << agent;
    EXPECT_NEAR(a["final_return"].get<double>(), final_return, 1e-9 * (1 + final_return)) << agent;
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(a["task_energy_j_per_seed"][i].get<double>(), task_energy[i], 1e-9 * (1 + task_energy[i]));
      EXPECT_NEAR(a["peak_episode_energy_j_per_seed"][i].get<double>(), peak[i], 1e-9 * (1 + peak[i]));
    }
  }
  const double ratio = s["ratios"]["training_energy_inf_over_e0"].get<double>();
  EXPECT_NEAR(ratio, s["agents"]["phi_inf"]["training_energy_j"].get<double>() /
                         s["agents"]["phi_e0"]["training_energy_j"].get<double>(), 1e-12 * ratio);
  // Each of the paper's four claims is stated with etank's figure, a criterion and a verdict.
  for (const char* claim : {"R1", "R2", "R3", "R4"}) {
    ASSERT_TRUE(s["claims"].contains(claim)) << claim;
    EXPECT_TRUE(s["claims"][claim]["reproduced"].is_boolean()) << claim;
    EXPECT_FALSE(s["claims"][claim]["etank"].get<std::string>().empty()) << claim;
  }
  // The BLAS kernel every training run ran on is recorded.
  const auto& kernels = s.at("training_blas_kernels").at("phi_e0").at("seed_1");
  ASSERT_EQ(kernels.size(), 1u);
  EXPECT_FALSE(kernels.at(0).get<std::string>().empty());
  // φ_e0 trained with e0 = e*(φ∞) from the task-energy stage of its seed.
  const auto e0 = s.at("training_e0_j_per_seed");
  const auto config = *dir_ / "train" / "phi_e0" / "seed_0" / "config.yaml";
  std::ifstream in(config);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("extended_termination"), std::string::npos) << text;
  EXPECT_GT(e0[0].get<double>(), 0.0);
}

void PendulumStudy::re_run_resumes_without_redoing_finished_stages() {
  ASSERT_EQ(first_run_->exit_code, 0) << first_run_->output;
  const auto again = run_etank("reproduce pendulum --profile smoke --seeds 0,1 --jobs 2 --out " + dir_->string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("[train phi_inf] already done"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("[evaluate] already done"), std::string::npos) << again.output;
}

void PendulumStudy::a_different_study_in_the_same_directory_is_refused() {
  ASSERT_EQ(first_run_->exit_code, 0) << first_run_->output;
  const auto other = run_etank("reproduce pendulum --profile smoke --seeds 0,2 --out " + dir_->string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.output.find("holds a different study"), std::string::npos) << other.output;
}

TEST(PendulumStudyEndToEnd, SmokeProfileArtefactsSummaryResumeAndRefusal) {
  PendulumStudy study;
  {
    SCOPED_TRACE("every stage and artefact");
    study.runs_every_stage_and_writes_every_artefact();
  }
  {
    SCOPED_TRACE("summary vs CSVs");
    study.summary_agrees_with_the_csvs_behind_it();
  }
  {
    SCOPED_TRACE("resume");
    study.re_run_resumes_without_redoing_finished_stages();
  }
  {
    SCOPED_TRACE("a different study");
    study.a_different_study_in_the_same_directory_is_refused();
  }
}

TEST(PendulumStudyInput, BadArgumentsAreOneLineErrors) {
  const std::string out = (fs::temp_directory_path() / "etank_study_never_written").string();
  for (const std::string args : {"--profile fast", "--seeds 0,x", "--seeds 0,,1", "--seeds 1,1", "--seeds -3",
                                 "--agents phi_2"}) {
    const auto r = run_etank("reproduce pendulum --out " + out + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_EQ(testing_support::line_count(r.output), 1u) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
}  // namespace etank
