// End-to-end checks of the etank binary: exit codes and messages a user sees.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "cli_runner.hpp"
#include "tank/tank_fields.hpp"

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

// Each tank flag reaches the tank: a value the tank refuses is one line naming the flag and the setting, and
// nothing is written.
TEST(Cli, EveryTankFlagIsCheckedByTheTankNamingTheFlag) {
  const std::string out = ::testing::TempDir() + "etank_cli_tank_flags";
  tank::for_each_tank_field([&](const auto& setting) {
    using Value = typename std::remove_cvref_t<decltype(setting)>::value_type;
    const std::string bad = tank::is_tank_choice<Value> ? "sometimes" : "-1";
    const std::string flag(setting.flag);
    const auto r = testing_support::run_etank("evaluate --episodes 1 --out " + out + " " + flag + " " + bad);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.output;
    EXPECT_EQ(r.output.rfind("etank: error: " + flag + ": ", 0), 0u) << flag << ": " << r.output;
    EXPECT_EQ(testing_support::line_count(r.output), 1u) << r.output;
    if constexpr (!tank::is_tank_choice<Value>) {
      EXPECT_NE(r.output.find(std::string(setting.key) + " = -1"), std::string::npos) << r.output;
    }
  });
  EXPECT_NE(testing_support::run_command("test -e " + out).exit_code, 0) << "nothing is written";
}

}  // namespace
}  // namespace etank
