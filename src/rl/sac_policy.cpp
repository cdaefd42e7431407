#include "rl/sac_policy.hpp"

#include <fmt/format.h>

#include <random>

#include "config/train_config.hpp"
#include "io/error.hpp"
#include "rl/agent.hpp"
#include "rl/checkpoint.hpp"
#include "rl/run_files.hpp"

namespace etank::rl {
namespace fs = std::filesystem;
namespace {

class SacPolicy final : public core::Policy {
 public:
  SacPolicy(std::unique_ptr<SacAgent> agent, std::uint64_t seed, bool deterministic)
      : agent_(std::move(agent)), rng_(seed), deterministic_(deterministic) {}

  std::size_t action_size() const override { return agent_->action_size(); }
  void reset(std::uint64_t episode_seed) override {
    rng_.seed(episode_seed);
    if (!deterministic_) agent_->reset_exploration(rng_);
  }
  void act(std::span<const double> observation, std::span<double> action) override {
    agent_->act(observation, action, deterministic_, rng_);
  }

 private:
  std::unique_ptr<SacAgent> agent_;
  std::mt19937_64 rng_;
  bool deterministic_;
};

}  // namespace

// The run a checkpoint belongs to: the nearest directory above it with a config.yaml (checkpoints/latest and
// checkpoints/evaluated/epoch_N alike); the grandparent when there is none, so the error names where it looked.
fs::path run_of_checkpoint(const fs::path& checkpoint) {
  for (fs::path dir = checkpoint.parent_path(); !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
    if (fs::exists(dir / kRunConfigFile)) return dir;
  return checkpoint.parent_path().parent_path();
}

bool is_run_or_checkpoint(const fs::path& path) {
  return fs::exists(path / "manifest.json") || (fs::exists(path / "config.yaml") && fs::is_directory(path / "checkpoints"));
}

std::unique_ptr<core::Policy> load_run_policy(const fs::path& path, const core::EnvSpec& env, std::uint64_t seed,
                                        bool deterministic) {
  const bool checkpoint_dir = fs::exists(path / "manifest.json");
  const fs::path run = checkpoint_dir ? run_of_checkpoint(path) : path;
  if (!fs::exists(run / kRunConfigFile))
    throw UserError(fmt::format("policy {}: no {} (not a training run directory)", path.string(), kRunConfigFile));
  const config::TrainConfig config = read_run_config(run);
  const fs::path checkpoint = checkpoint_dir ? path : run_policy_checkpoint(run, config);
  auto agent = std::make_unique<SacAgent>(config, env.observation_size, env.action_size, seed);
  try {
    load_checkpoint(checkpoint, *agent, nullptr);
  } catch (const UserError& error) {
    throw UserError(fmt::format("policy {} (for environment '{}', {} observations, {} actions): {}", path.string(),
                                env.name, env.observation_size, env.action_size, error.what()));
  }
  return std::make_unique<SacPolicy>(std::move(agent), seed, deterministic);
}

}  // namespace etank::rl
