// `etank bench learner` end to end at tiny sizes: every figure is printed, in the documented form, and every
// ratio is a finite positive number. No timing thresholds: speed is measured by benchmarks, not asserted here.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace etank {
namespace {

using testing_support::run_etank;

const std::string kNumber = R"(([0-9]+(?:\.[0-9]+)?(?:e[-+][0-9]+)?))";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The line starting with `label` followed by the spaces of the label column.
std::string line_of(const std::vector<std::string>& lines, const std::string& label) {
  for (const auto& line : lines)
    if (line.rfind(label, 0) == 0) return line;
  ADD_FAILURE() << "no line starts with '" << label << "'";
  return "";
}

void expect_positive_finite(double value, const std::string& what) {
  EXPECT_TRUE(std::isfinite(value) && value > 0.0) << what << " = " << value;
}

// "LABEL  wall M ms [MIN–MAX] spread S | CPU M ms [MIN–MAX] spread S"
void expect_times_row(const std::vector<std::string>& lines, const std::string& label) {
  const std::string line = line_of(lines, label);
  const std::string clock = "(wall|CPU) " + kNumber + " ms \\[" + kNumber + "–" + kNumber + "\\] spread " + kNumber;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(line, match, std::regex(clock + " \\| " + clock + "$"))) << line;
  for (int c = 0; c < 2; ++c) {
    const double median = std::stod(match[2 + 5 * c]), low = std::stod(match[3 + 5 * c]),
                 high = std::stod(match[4 + 5 * c]), spread = std::stod(match[5 + 5 * c]);
    const std::string what = label + " " + match[1 + 5 * c].str();
    expect_positive_finite(median, what + " median");
    expect_positive_finite(low, what + " min");
    EXPECT_LE(low, median) << line;
    EXPECT_LE(median, high) << line;
    EXPECT_GE(spread, 1.0) << line;
    EXPECT_TRUE(std::isfinite(spread)) << line;
  }
}

// "LABEL  wall R, CPU R"
void expect_ratio_row(const std::vector<std::string>& lines, const std::string& label) {
  const std::string line = line_of(lines, label);
  std::smatch match;
  ASSERT_TRUE(std::regex_search(line, match, std::regex("wall " + kNumber + ", CPU " + kNumber))) << line;
  expect_positive_finite(std::stod(match[1]), label + " wall");
  expect_positive_finite(std::stod(match[2]), label + " CPU");
}

TEST(BenchLearnerCli, PrintsEveryFigureWithFinitePositiveRatios) {
  const auto r =
      run_etank("bench learner --repetitions 2 --updates 3 --warmup 1 --batch 8 --hidden 8,8 --processes 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::string> lines = lines_of(r.output);
  ASSERT_FALSE(lines.empty());
  // First line: the platform with the BLAS kernel that ran and the thread count the measurement used.
  EXPECT_NE(lines.front().find("BLAS"), std::string::npos) << lines.front();
  EXPECT_NE(lines.front().find("1 BLAS thread(s)"), std::string::npos) << lines.front();
  EXPECT_NE(r.output.find("batch 8, hidden [8, 8]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 repetitions × 3 updates after 1 warm-up"), std::string::npos) << r.output;
  for (const char* label : {"fused update ", "GEMM floor (", "autograd learner update ", "plain libtorch loop ",
                            "training step (fused, 1 update/step) ", "alone ", "process 1 of 2 ", "process 2 of 2 "})
    expect_times_row(lines, label);
  for (const char* label : {"fused / GEMM floor ", "fused / plain loop ", "fused / autograd learner ",
                            "training env steps/s ", "training rate / update-bound rate ", "process 1 speed / alone ",
                            "process 2 speed / alone "})
    expect_ratio_row(lines, label);
  std::smatch match;
  const std::string floor = line_of(lines, "GEMM floor (");
  ASSERT_TRUE(std::regex_search(floor, match, std::regex("\\(([0-9]+) products, " + kNumber + " GFLOP\\)"))) << floor;
  EXPECT_GT(std::stoi(match[1]), 0) << floor;
  expect_positive_finite(std::stod(match[2]), "GFLOP per update");
  const std::string together = line_of(lines, "fused update, 2 processes at once vs 1 alone");
  ASSERT_TRUE(std::regex_search(together, match, std::regex("during ([0-9]+) %"))) << together;
  EXPECT_LE(std::stoi(match[1]), 100) << together;
}

TEST(BenchLearnerCli, WithoutProcessesPrintsNoSideBySideRows) {
  const auto r = run_etank("bench learner --repetitions 1 --updates 1 --warmup 0 --batch 4 --hidden 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("processes at once"), std::string::npos) << r.output;
  expect_times_row(lines_of(r.output), "fused update ");
}

TEST(BenchLearnerCli, HelpGivesTheUnitsAndDefaults) {
  const auto r = run_etank("bench learner --help");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* part : {"ms per update", "env steps/s", "max/min", "--repetitions INT:INT in [1 - 1000]=5",
                           "--batch", "=256", "--hidden", "--processes", "--blas-threads"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  EXPECT_EQ(r.output.find("--fused-update-only"), std::string::npos) << "the children's flag is hidden\n" << r.output;
}

}  // namespace
}  // namespace etank
