// The one list of the tank's settings (tank/tank_fields.hpp): each setting named once and unambiguously, each
// member pointer the setting it names, every error of validate() naming a setting of the list, and the one
// default of e0. The surfaces that walk the list have their own tests: YAML (rl_config_test), the CLI
// (cli_help_test, cli_test), Python (python/tests/test_tank_fields.py).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <type_traits>

#include "tank/energy_tank.hpp"
#include "tank/tank_fields.hpp"

namespace etank::tank {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A value the setting does not have by default, each of its type.
double other_than(double value) { return value + 1.5; }
std::optional<double> other_than(const std::optional<double>& value) { return value ? *value + 1.5 : 2.5; }
UpdateRule other_than(UpdateRule value) { return value == UpdateRule::exact ? UpdateRule::no_refill : UpdateRule::exact; }
GateProfile other_than(GateProfile value) {
  return value == GateProfile::cosine ? GateProfile::linear : GateProfile::cosine;
}

TEST(TankFields, NameEverySettingOnceWithAFlagOfTheTankFamily) {
  std::set<std::string> keys, flags;
  for_each_tank_field([&](const auto& setting) {
    EXPECT_TRUE(keys.insert(std::string(setting.key)).second) << setting.key << " is listed twice";
    EXPECT_TRUE(flags.insert(std::string(setting.flag)).second) << setting.flag << " is listed twice";
    EXPECT_TRUE(setting.flag.starts_with("--tank-")) << setting.flag;
    EXPECT_FALSE(setting.help.empty()) << setting.key;
    // A quantity's key ends in its unit (initial_energy_j, power_limit_w): the units every surface prints.
    if (setting.unit == "J") {
      EXPECT_TRUE(setting.key.ends_with("_j")) << setting.key;
    } else if (setting.unit == "W") {
      EXPECT_TRUE(setting.key.ends_with("_w")) << setting.key;
    }
  });
  EXPECT_EQ(keys.size(), tank_field_count());
}

TEST(TankFields, EachMemberIsItsOwnSettingOfTankConfig) {
  // Changing one setting through its member changes the config, and no other setting: two entries pointing at
  // one member, or an entry at the wrong member, fails here.
  for_each_tank_field([&](const auto& changed) {
    TankConfig config;
    config.*changed.member = other_than(config.*changed.member);
    EXPECT_NE(config, TankConfig{}) << changed.key;
    for_each_tank_field([&](const auto& other) {
      if (other.key == changed.key) return;
      EXPECT_EQ(config.*other.member, TankConfig{}.*other.member) << changed.key << " moved " << other.key;
    });
  });
}

TEST(TankFields, DefaultsAreTankConfigsAndE0IsEffectivelyUnlimited) {
  for_each_tank_field([&](const auto& setting) {
    EXPECT_EQ(setting.default_value(), TankConfig{}.*setting.member) << setting.key;
  });
  // The one default of e0 (energy_tank.hpp says why): the training config, the CLI and Python read it from here.
  EXPECT_EQ(TankConfig{}.initial_energy_j, 1e12);
  EXPECT_NO_THROW(validate(TankConfig{}));
}

// Every rule of validate() refuses with a TankConfigError whose key is a setting of the list and whose message
// starts with it, so that each surface can name the setting its own way.
TEST(TankFields, ValidationErrorsNameASettingOfTheList) {
  struct Case {
    const char* key;
    TankConfig config;
  };
  const auto with = [](auto change) {
    TankConfig config;
    config.initial_energy_j = 2.0;
    change(config);
    return config;
  };
  const Case cases[] = {
      {"initial_energy_j", with([](TankConfig& c) { c.initial_energy_j = kNaN; })},
      {"initial_energy_j", with([](TankConfig& c) { c.threshold_j = 2.0; })},
      {"threshold_j", with([](TankConfig& c) { c.threshold_j = -1.0; })},
      {"max_energy_j", with([](TankConfig& c) { c.max_energy_j = 3.0; })},
      {"max_energy_j", with([](TankConfig& c) { c.rule = UpdateRule::exact; c.max_energy_j = 1.0; })},
      {"smooth_band_j", with([](TankConfig& c) { c.smooth_band_j = -0.5; })},
      {"power_limit_w", with([](TankConfig& c) { c.power_limit_w = 0.0; })},
      {"refill_stop_j", with([](TankConfig& c) { c.refill_stop_j = 1.0; })},
      {"refill_stop_j", with([](TankConfig& c) { c.rule = UpdateRule::exact; c.refill_stop_j = 0.0; })},
      {"recharge_w", with([](TankConfig& c) { c.recharge_w = -1.0; })},
      {"recharge_w", with([](TankConfig& c) { c.recharge_w = 1.0; })},  // no e_max to recharge up to
      {"max_energy_j", with([](TankConfig& c) { c.recharge_w = 1.0; c.max_energy_j = 1e30; })},
  };
  for (const Case& c : cases) {
    try {
      validate(c.config);
      ADD_FAILURE() << c.key << ": accepted";
    } catch (const TankConfigError& error) {
      EXPECT_EQ(error.key(), c.key) << error.what();
      EXPECT_EQ(std::string(error.what()).rfind(std::string("tank ") + c.key + " = " + error.value() + " ", 0), 0u)
          << error.what();
      bool listed = false;
      for_each_tank_field([&](const auto& setting) { listed = listed || setting.key == error.key(); });
      EXPECT_TRUE(listed) << error.key() << " is not a setting of tank_fields.hpp";
    }
  }
}

}  // namespace
}  // namespace etank::tank
