// Pendulum agent steps per second with the tank and passivity monitor in the loop, against a raw mj_step loop
// of the same model in the same run. Both loops do 2 RK4 substeps per agent step and reset every 500 steps.
//   BM_RawMujoco         ctrl = a; mj_step ×2
//   BM_PendulumEnv/mode  stack::make_env(...)->step(a): transducer, gate, tank update per substep, port work,
//                        observation, reward, metrics, E_{k+1} and the residual per agent step
//   BM_Overhead          both loops interleaved episode by episode (robust to a busy machine); reports
//                        overhead_pct = (t_env / t_raw − 1) · 100
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>
#include <vector>

#include "stack/registry.hpp"
#include "sim/model.hpp"

namespace {

using namespace etank;

constexpr int kEpisodeSteps = 500;
constexpr int kSubsteps = 2;

std::vector<double> episode_actions() {
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> actions(kEpisodeSteps);
  for (double& a : actions) a = uniform(rng);
  return actions;
}

struct RawPendulum {
  sim::ModelPtr model = sim::load_model(sim::find_asset("pendulum.xml"));
  sim::DataPtr data = sim::make_data(*model);

  void run_episode(const std::vector<double>& actions) {
    mj_resetData(model.get(), data.get());
    data->qpos[0] = -1.5;
    mj_forward(model.get(), data.get());
    for (double a : actions) {
      data->ctrl[0] = a;
      for (int s = 0; s < kSubsteps; ++s) mj_step(model.get(), data.get());
    }
    benchmark::DoNotOptimize(data->qpos[0]);
  }
};

std::unique_ptr<core::Env> make_pendulum(core::TankMode mode) {
  stack::EnvConfig config;
  config.tank_mode = mode;
  config.tank.initial_energy_j = 1e9;  // never depletes: the gate stays open, every substep is accounted
  return stack::make_env(config);
}

void run_env_episode(core::Env& env, const std::vector<double>& actions, std::uint64_t seed) {
  env.reset(seed);
  double reward_sum = 0.0;
  for (double a : actions) {
    const double action[1] = {a};
    reward_sum += env.step(action).reward;
  }
  benchmark::DoNotOptimize(reward_sum);
}

void BM_RawMujoco(benchmark::State& state) {
  RawPendulum raw;
  const std::vector<double> actions = episode_actions();
  for (auto _ : state) raw.run_episode(actions);
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_RawMujoco)->Unit(benchmark::kMicrosecond);

void BM_PendulumEnv(benchmark::State& state) {
  const auto mode = static_cast<core::TankMode>(state.range(0));
  auto env = make_pendulum(mode);
  state.SetLabel(std::string(core::to_string(mode)));
  const std::vector<double> actions = episode_actions();
  std::uint64_t seed = 0;
  for (auto _ : state) run_env_episode(*env, actions, seed++);
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_PendulumEnv)
    ->Arg(static_cast<int>(core::TankMode::off))
    ->Arg(static_cast<int>(core::TankMode::inference))
    ->Arg(static_cast<int>(core::TankMode::extended_state))
    ->Unit(benchmark::kMicrosecond);

void BM_Overhead(benchmark::State& state) {
  RawPendulum raw;
  auto env = make_pendulum(core::TankMode::inference);
  const std::vector<double> actions = episode_actions();
  using Clock = std::chrono::steady_clock;
  Clock::duration raw_time{}, env_time{};
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    raw.run_episode(actions);
    const auto t1 = Clock::now();
    run_env_episode(*env, actions, seed++);
    const auto t2 = Clock::now();
    raw_time += t1 - t0;
    env_time += t2 - t1;
  }
  const double raw_s = std::chrono::duration<double>(raw_time).count();
  const double env_s = std::chrono::duration<double>(env_time).count();
  state.counters["raw_steps_per_s"] = state.iterations() * kEpisodeSteps / raw_s;
  state.counters["env_steps_per_s"] = state.iterations() * kEpisodeSteps / env_s;
  state.counters["overhead_pct"] = (env_s / raw_s - 1.0) * 100.0;
}
BENCHMARK(BM_Overhead)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
