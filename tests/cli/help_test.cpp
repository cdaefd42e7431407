// Every command's --help tells the truth: the defaults it shows are the ones that apply, the options that exist
// are listed, and no choice is offered that the command refuses.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "tank/energy_tank.hpp"
#include "tank/tank_fields.hpp"

namespace etank {
namespace {

using testing_support::run_etank;

std::string help_of(const std::string& command) {
  const auto r = run_etank(command + " --help");
  EXPECT_EQ(r.exit_code, 0) << command << ": " << r.output;
  return r.output;
}

bool mentions(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Help, TrainShowsNoDefaultThatTheConfigOverrides) {
  const std::string help = help_of("train");
  // The config file decides env, tank and tolerance; the flag structs' defaults must not appear as if they applied.
  EXPECT_FALSE(mentions(help, "TEXT=pendulum")) << help;
  EXPECT_FALSE(mentions(help, "TEXT=off")) << help;
  EXPECT_FALSE(mentions(help, "1e+12")) << help;
  EXPECT_TRUE(mentions(help, "the config's tank.initial_energy_j")) << help;
  EXPECT_TRUE(mentions(help, "the config's run.threads")) << help;
  EXPECT_TRUE(mentions(help, "--overwrite")) << help;
  EXPECT_FALSE(mentions(help, "(default: none) (default:")) << help;
}

TEST(Help, EvaluateListsEveryPolicyKindAndItsDefaults) {
  const std::string help = help_of("evaluate");
  for (const char* kind : {"zero", "random", "constant:", "sine:", "scripted:door", "training run", "torchscript:"})
    EXPECT_TRUE(mentions(help, kind)) << kind << "\n" << help;
  EXPECT_TRUE(mentions(help, "--env TEXT=pendulum")) << "evaluate's own defaults apply and are shown\n" << help;
}

TEST(Help, TaskEnergyOffersOnlyTheModeItAcceptsAndShowsItsDefaults) {
  const std::string help = help_of("task-energy");
  EXPECT_FALSE(mentions(help, "extended_termination")) << help;
  EXPECT_FALSE(mentions(help, "--tank-init")) << "the budget is fixed out of reach while e* is measured\n" << help;
  for (const char* shown : {"--episodes INT=100", "--seed UINT:SEED=0", "--margin FLOAT=0.05"})
    EXPECT_TRUE(mentions(help, shown)) << shown << "\n" << help;
}

// The flags are tank/tank_fields.hpp's list: each setting has its flag on every command that builds a tank,
// evaluate showing the tank's own default, train naming the config key that decides instead.
TEST(Help, EveryTankSettingHasItsFlagWithTheTanksDefault) {
  const std::string evaluate = help_of("evaluate");
  const std::string train = help_of("train");
  tank::for_each_tank_field([&](const auto& setting) {
    const std::string flag(setting.flag);
    EXPECT_TRUE(mentions(evaluate, flag + " ")) << flag << "\n" << evaluate;
    EXPECT_TRUE(mentions(train, flag + " ")) << flag << "\n" << train;
    EXPECT_TRUE(mentions(train, "the config's tank." + std::string(setting.key))) << setting.key << "\n" << train;
  });
  // The one default of e0, as the CLI prints a double (CLI11: a stream's default format).
  std::ostringstream e0;
  e0 << tank::TankConfig{}.initial_energy_j;
  EXPECT_EQ(e0.str(), "1e+12");
  EXPECT_TRUE(mentions(evaluate, "--tank-init FLOAT=" + e0.str())) << evaluate;
  EXPECT_TRUE(mentions(evaluate, "--tank-rule TEXT=no_refill")) << evaluate;
}

TEST(Help, ReproduceAndTankDemoShowTheirDefaults) {
  const std::string pendulum = help_of("reproduce pendulum");
  EXPECT_TRUE(mentions(pendulum, "--profile TEXT=quick")) << pendulum;
  EXPECT_TRUE(mentions(pendulum, "--set")) << pendulum;
  EXPECT_TRUE(mentions(pendulum, "--jobs INT:INT in [1 - 64]=2")) << pendulum;
  const std::string door = help_of("reproduce door");
  EXPECT_TRUE(mentions(door, "--policy TEXT=scripted:door")) << door;
  const std::string demo = help_of("tank demo");
  EXPECT_TRUE(mentions(demo, "=no_refill")) << demo;
  EXPECT_TRUE(mentions(demo, "--tank-init FLOAT=0.5")) << demo;
}

}  // namespace
}  // namespace etank
