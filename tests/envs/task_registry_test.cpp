// The task registry and task plugins (envs/task_registry.hpp, envs/task_plugin.hpp): names are unique and say
// who took them, a plugin's tasks join all or none, a path that is missing or not a plugin is one line naming
// it; and the environment layer refuses a task whose observe/compute_metrics disagree with its TaskSpec.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "envs/task_plugin.hpp"
#include "envs/task_registry.hpp"
#include "envs/tasks.hpp"
#include "io/error.hpp"
#include "sim/model.hpp"
#include "stack/registry.hpp"

namespace etank {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

// A task whose TaskSpec declares `declared_observation` values and one metric, and whose methods write
// `written_observation` and `written_metrics` values: the sizes disagree unless they match.
struct Writes {
  std::size_t declared_observation = 3;
  std::size_t written_observation = 3;
  std::size_t written_metrics = 1;
};

class MiswrittenTask final : public sim::MujocoEnv {
 public:
  MiswrittenTask(sim::ModelPtr model, Writes writes, const sim::PhysicsOptions& physics)
      : sim::MujocoEnv(std::move(model), spec_of(writes), physics,
                       [](const mjModel& m) { return std::make_unique<sim::IdentityTransducer>(m.nu); }),
        writes_(writes) {}

 private:
  static sim::TaskSpec spec_of(Writes writes) {
    sim::TaskSpec spec;
    spec.name = "miswritten";
    spec.observation_size = writes.declared_observation;
    spec.max_episode_steps = 10;
    spec.metric_names = {"one"};
    return spec;
  }
  void reset_state(mjData&, std::mt19937_64&) override {}
  void observe(const mjData&, std::span<double> observation) const override {
    // Past the span's end on purpose (the guard after the buffer catches it): observation.data() because the
    // span's operator[] may assert on the index.
    for (std::size_t i = 0; i < writes_.written_observation; ++i) observation.data()[i] = 0.5;
  }
  double reward(const mjData&, std::span<const double>) const override { return 0.0; }
  void compute_metrics(const mjData&, std::span<double> metrics) const override {
    for (std::size_t i = 0; i < writes_.written_metrics; ++i) metrics.data()[i] = 1.0;
  }
  Writes writes_;
};

std::string reset_error(Writes writes) {
  MiswrittenTask task(sim::load_model(sim::find_asset("pendulum.xml")), writes, {});
  try {
    task.reset(0);
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

TEST(TaskWrites, ATaskWritingWhatItDeclaresResets) { EXPECT_EQ(reset_error({}), ""); }

TEST(TaskWrites, AnObservationComponentLeftUnwrittenIsRefused) {
  EXPECT_EQ(reset_error({.declared_observation = 3, .written_observation = 2}),
            "task 'miswritten': observe left observation component 2 unwritten; its TaskSpec declares 3 (fix the "
            "spec or the method)");
}

TEST(TaskWrites, AnObservationPastTheDeclaredSizeIsRefused) {
  EXPECT_TRUE(Contains(reset_error({.declared_observation = 3, .written_observation = 5}),
                       "observe wrote observation component 3, past the 3 its TaskSpec declares"));
}

TEST(TaskWrites, MetricsMustMatchTheMetricNames) {
  EXPECT_TRUE(Contains(reset_error({.written_metrics = 0}), "compute_metrics left metric 0 unwritten"));
  EXPECT_TRUE(Contains(reset_error({.written_metrics = 2}), "compute_metrics wrote metric 1, past the 1"));
}

envs::TaskDefinition pendulum_named(std::string name, std::string origin = "the test") {
  return {std::move(name), "pendulum.xml", envs::task_registry().definitions().front().make, std::move(origin)};
}

TEST(TaskRegistry, ANameRegisteredTwiceIsRefusedNamingBothOrigins) {
  envs::TaskRegistry registry;
  registry.add(pendulum_named("swing", "first"));
  try {
    registry.add(pendulum_named("swing", "second"));
    FAIL() << "a second 'swing' was accepted";
  } catch (const UserError& error) {
    EXPECT_STREQ(error.what(), "task 'swing' from second is already registered (by first): task names must be unique");
  }
  EXPECT_EQ(registry.names(), std::vector<std::string>{"swing"});
}

TEST(TaskRegistry, ABuiltInNameCannotBeTaken) {
  try {
    envs::register_task(pendulum_named("pendulum"));
    FAIL() << "a second 'pendulum' was accepted";
  } catch (const UserError& error) {
    EXPECT_TRUE(Contains(error.what(), "is already registered (by built-in)"));
  }
}

TEST(TaskRegistry, NamesFactoriesAndModelsAreChecked) {
  envs::TaskRegistry registry;
  EXPECT_THROW(registry.add(pendulum_named("Has Space")), UserError);
  EXPECT_THROW(registry.add(pendulum_named("")), UserError);
  EXPECT_THROW(registry.add({"no_factory", "pendulum.xml", nullptr}), UserError);
  EXPECT_THROW(registry.add({"no_model", "", envs::task_registry().definitions().front().make}), UserError);
  EXPECT_TRUE(registry.names().empty());
}

TEST(TaskRegistry, AddAllAddsNoneWhenOneClashes) {
  envs::TaskRegistry registry;
  registry.add(pendulum_named("b"));
  envs::TaskRegistry staged;
  staged.add(pendulum_named("a"));
  staged.add(pendulum_named("b"));
  EXPECT_THROW(registry.add_all(staged), UserError);
  EXPECT_EQ(registry.names(), std::vector<std::string>{"b"});
}

TEST(TaskRegistry, ARegisteredTaskIsBuiltByTheStackWithItsWrappers) {
  envs::register_task(pendulum_named("pendulum_again"));
  stack::EnvConfig config;
  config.name = "pendulum_again";
  config.max_episode_steps = 7;
  auto env = stack::make_env(config);
  EXPECT_EQ(env->spec().observation_size, 3u);
  env->reset(0);
  const double action[1] = {0.0};
  for (int k = 1; k < 7; ++k) EXPECT_FALSE(env->step(action).truncated) << k;
  EXPECT_TRUE(env->step(action).truncated);  // the stack's TimeLimit
  config.name = "nowhere";
  try {
    stack::make_env(config);
    FAIL();
  } catch (const UserError& error) {
    EXPECT_TRUE(Contains(error.what(), "unknown environment 'nowhere' (known: pendulum, door, cheetah"));
    EXPECT_TRUE(Contains(error.what(), "pendulum_again"));
  }
}

std::string plugin_error(const fs::path& path, envs::TaskRegistry& registry) {
  try {
    envs::load_task_plugin(path, registry);
  } catch (const UserError& error) {
    return error.what();
  }
  return "";
}

TEST(TaskPlugin, TheExamplePluginRegistersItsTask) {
  envs::TaskRegistry registry;
  EXPECT_EQ(envs::load_task_plugin(ETANK_TEST_REACHER_PLUGIN, registry), std::vector<std::string>{"reacher"});
  auto reacher = registry.make("reacher", {});
  EXPECT_EQ(reacher->spec().observation_size, 8u);
  EXPECT_EQ(reacher->spec().action_size, 2u);
  EXPECT_EQ(reacher->reset(1).observation.size(), 8u);
}

TEST(TaskPlugin, LoadedTwiceItsTaskNameIsRegisteredTwice) {
  envs::TaskRegistry registry;
  envs::load_task_plugin(ETANK_TEST_REACHER_PLUGIN, registry);
  EXPECT_EQ(plugin_error(ETANK_TEST_REACHER_PLUGIN, registry),
            fmt::format("task 'reacher' from plugin '{0}' is already registered (by plugin '{0}'): task names must be "
                        "unique",
                        ETANK_TEST_REACHER_PLUGIN));
  EXPECT_EQ(registry.names().size(), 1u);
}

TEST(TaskPlugin, AMissingPathIsNamed) {
  envs::TaskRegistry registry;
  EXPECT_EQ(plugin_error("/nonexistent/libnothing.so", registry), "plugin '/nonexistent/libnothing.so': no such file");
}

TEST(TaskPlugin, AFileThatIsNoLibraryIsNamed) {
  const fs::path text = fs::temp_directory_path() / ("etank_not_a_plugin_" + std::to_string(::getpid()) + ".so");
  std::ofstream(text) << "not an ELF file\n";
  envs::TaskRegistry registry;
  const std::string error = plugin_error(text, registry);
  fs::remove(text);
  EXPECT_TRUE(Contains(error, "plugin '" + text.string() + "': not a loadable shared library ("));
  EXPECT_EQ(error.find('\n'), std::string::npos);
}

TEST(TaskPlugin, ALibraryWithoutTheEntryPointIsNotAPlugin) {
  envs::TaskRegistry registry;
  EXPECT_TRUE(Contains(plugin_error(ETANK_TEST_NOT_A_PLUGIN, registry),
                       "not an etank task plugin (it defines no etank_register_tasks"));
  EXPECT_TRUE(registry.names().empty());
}

}  // namespace
}  // namespace etank
