#pragma once
// Helpers for the reliability tests: scratch directories, a content snapshot of a directory tree (to prove
// a failed command wrote nothing), and a real training-run directory made through the learner's own API.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "config/train_config.hpp"
#include "stack/registry.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/replay_buffer.hpp"

namespace etank::testing_support {
namespace fs = std::filesystem;

inline fs::path fresh_directory(const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("etank-reliability-" + std::to_string(::getpid())) / name;
  fs::remove_all(path);
  fs::create_directories(path);
  return path;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// Every entry under root (hidden ones included) with its content, so any new, removed or rewritten file
// or directory shows up as a difference.
inline std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> entries;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string relative = fs::relative(entry.path(), root).string();
    entries[relative] = entry.is_regular_file() ? read_text(entry.path()) : std::string("<dir>");
  }
  return entries;
}

inline config::TrainConfig tiny_train_config() {
  config::TrainConfig config;
  config.sac.hidden_layers = {8};
  config.sac.batch_size = 8;
  config.sac.buffer_capacity = 64;
  config.schedule.training_episodes = 2;
  config.schedule.training_episode_steps = 20;
  config.schedule.train_freq = 10;
  config.schedule.learning_starts = 10;
  config.schedule.gradient_steps = 5;
  config.evaluation.every_episodes = 0;
  config.evaluation.policy = config::RunPolicy::last;  // the directory holds checkpoints/latest only
  return config;
}

// A run directory as `etank train` leaves it (config.yaml + checkpoints/latest) for the Pendulum.
inline fs::path make_run_directory(const fs::path& run, const config::TrainConfig& config = tiny_train_config()) {
  const auto env = stack::make_env(stack::EnvConfig{});
  const auto& spec = env->spec();
  rl::SacAgent agent(config, spec.observation_size, spec.action_size, 1);
  rl::ReplayBuffer buffer(static_cast<std::size_t>(config.sac.buffer_capacity), spec.observation_size,
                          spec.action_size);
  const std::vector<double> observation(spec.observation_size, 0.1), action(spec.action_size, 0.2);
  buffer.add({observation, action, -1.0, observation, false, false});
  fs::create_directories(run / "checkpoints");
  write_text(run / "config.yaml", config::to_yaml(config));
  rl::save_checkpoint(run / "checkpoints" / "latest", agent, nlohmann::json{{"epoch", 0}}, &buffer);
  return run;
}

}  // namespace etank::testing_support
