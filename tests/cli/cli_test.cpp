// End-to-end checks of the etank binary: exit codes and messages a user sees.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace etank {
namespace {

TEST(Cli, VersionAndHelp) {
  const auto version = testing_support::run_etank("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("etank 0."), std::string::npos) << version.output;
  const auto help = testing_support::run_etank("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("tank"), std::string::npos);
}

TEST(Cli, TankDemoPrintsTheEnergyTable) {
  const auto demo = testing_support::run_etank("tank demo --steps 30 --tank-init 0.3");
  ASSERT_EQ(demo.exit_code, 0) << demo.output;
  EXPECT_NE(demo.output.find("level[J]"), std::string::npos);
  EXPECT_NE(demo.output.find("depleted"), std::string::npos) << "0.3 J cannot last 30 intervals";
}

TEST(Cli, ImpossibleTankSettingsAreOneLineErrors) {
  const auto negative = testing_support::run_etank("tank demo --tank-init -1");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.output.find("initial_energy_j = -1"), std::string::npos) << negative.output;
  EXPECT_EQ(testing_support::line_count(negative.output), 1u) << negative.output;
  const auto bad_rule = testing_support::run_etank("tank demo --tank-rule refill");
  EXPECT_NE(bad_rule.exit_code, 0);
  const auto no_command = testing_support::run_etank("");
  EXPECT_NE(no_command.exit_code, 0);
}

}  // namespace
}  // namespace etank
