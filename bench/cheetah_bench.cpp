// Cheetah agent steps per second with the tank and passivity monitor in the loop, against a raw mj_step loop of
// the same model in the same run. Every loop does 5 Euler substeps per agent step, 1000 steps per episode, the
// same uniform random torques (what `--policy random` does).
//   BM_CheetahRawMujoco          ctrl = a; mj_step ×5
//   BM_CheetahEnv/mode/ports     stack::make_env("cheetah")->step(a): gate, tank update per substep (one tank,
//                                or the legs as ports back:3,front:3), the task's substep hook, observation,
//                                reward, metrics, E_{k+1} and the residual per agent step
//   BM_CheetahOverhead           both loops interleaved episode by episode from the same initial state (the
//                                same trajectory, bit for bit: tests/envs), tank in inference mode; reports
//                                overhead_pct = (t_env / t_raw − 1) · 100 in wall time (as sim_bench) and
//                                cpu_overhead_pct in this thread's CPU time, the steadier one on a loaded machine
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "envs/cheetah.hpp"
#include "sim/model.hpp"
#include "stack/registry.hpp"
#include "tank/tank_ports.hpp"

namespace {

using namespace etank;

constexpr int kEpisodeSteps = 1000;
constexpr int kSubsteps = 5;
constexpr int kMotors = 6;

std::vector<double> episode_actions() {
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> actions(kEpisodeSteps * kMotors);
  for (double& a : actions) a = uniform(rng);
  return actions;
}

struct RawCheetah {
  sim::ModelPtr model = sim::load_model(sim::find_asset(envs::kCheetahAsset));
  sim::DataPtr data = sim::make_data(*model);

  void start_from(const mjData& initial) {
    mj_resetData(model.get(), data.get());
    mju_copy(data->qpos, initial.qpos, model->nq);
    mju_copy(data->qvel, initial.qvel, model->nv);
    mj_forward(model.get(), data.get());
  }
  void run_episode(const std::vector<double>& actions) {
    for (int k = 0; k < kEpisodeSteps; ++k) {
      mju_copy(data->ctrl, actions.data() + k * kMotors, kMotors);
      for (int s = 0; s < kSubsteps; ++s) mj_step(model.get(), data.get());
    }
    benchmark::DoNotOptimize(data->qpos[0]);
  }
};

std::unique_ptr<core::Env> make_cheetah(core::TankMode mode, bool leg_ports) {
  stack::EnvConfig config;
  config.name = "cheetah";
  config.tank_mode = mode;
  config.tank.initial_energy_j = 1e12;  // never depletes: the gate stays open, every substep is accounted
  if (leg_ports) config.tank_ports = tank::parse_tank_ports("back:3,front:3");
  return stack::make_env(config);
}

double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

const mjData& data_of(core::Env& env) { return dynamic_cast<const sim::MujocoEnv&>(env.unwrapped()).data(); }

double run_env_episode(core::Env& env, const std::vector<double>& actions) {
  double reward_sum = 0.0;
  for (int k = 0; k < kEpisodeSteps; ++k) {
    reward_sum += env.step(std::span<const double>(actions.data() + k * kMotors, kMotors)).reward;
  }
  return reward_sum;
}

void BM_CheetahRawMujoco(benchmark::State& state) {
  RawCheetah raw;
  auto initial_states = make_cheetah(core::TankMode::off, false);
  const std::vector<double> actions = episode_actions();
  std::uint64_t seed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    initial_states->reset(seed++);
    raw.start_from(data_of(*initial_states));
    state.ResumeTiming();
    raw.run_episode(actions);
  }
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_CheetahRawMujoco)->Unit(benchmark::kMillisecond);

void BM_CheetahEnv(benchmark::State& state) {
  const auto mode = static_cast<core::TankMode>(state.range(0));
  const bool leg_ports = state.range(1) != 0;
  auto env = make_cheetah(mode, leg_ports);
  state.SetLabel(std::string(core::to_string(mode)) + (leg_ports ? " back:3,front:3" : ""));
  const std::vector<double> actions = episode_actions();
  std::uint64_t seed = 0;
  for (auto _ : state) {
    env->reset(seed++);
    benchmark::DoNotOptimize(run_env_episode(*env, actions));
  }
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_CheetahEnv)
    ->Args({static_cast<int>(core::TankMode::off), 0})
    ->Args({static_cast<int>(core::TankMode::inference), 0})
    ->Args({static_cast<int>(core::TankMode::extended_state), 0})
    ->Args({static_cast<int>(core::TankMode::inference), 1})
    ->Unit(benchmark::kMillisecond);

void BM_CheetahOverhead(benchmark::State& state) {
  RawCheetah raw;
  auto env = make_cheetah(core::TankMode::inference, false);
  const std::vector<double> actions = episode_actions();
  using Clock = std::chrono::steady_clock;
  Clock::duration raw_time{}, env_time{};
  double raw_cpu_s = 0.0, env_cpu_s = 0.0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    env->reset(seed++);
    raw.start_from(data_of(*env));
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_s();
    raw.run_episode(actions);
    const auto t1 = Clock::now();
    const double c1 = thread_cpu_s();
    benchmark::DoNotOptimize(run_env_episode(*env, actions));
    const auto t2 = Clock::now();
    const double c2 = thread_cpu_s();
    raw_time += t1 - t0;
    env_time += t2 - t1;
    raw_cpu_s += c1 - c0;
    env_cpu_s += c2 - c1;
  }
  const double raw_s = std::chrono::duration<double>(raw_time).count();
  const double env_s = std::chrono::duration<double>(env_time).count();
  const double steps = static_cast<double>(state.iterations()) * kEpisodeSteps;
  state.counters["raw_steps_per_s"] = steps / raw_s;
  state.counters["env_steps_per_s"] = steps / env_s;
  state.counters["overhead_pct"] = (env_s / raw_s - 1.0) * 100.0;
  state.counters["raw_cpu_steps_per_s"] = steps / raw_cpu_s;
  state.counters["env_cpu_steps_per_s"] = steps / env_cpu_s;
  state.counters["cpu_overhead_pct"] = (env_cpu_s / raw_cpu_s - 1.0) * 100.0;
}
BENCHMARK(BM_CheetahOverhead)->Unit(benchmark::kMillisecond)->MinTime(3.0);

}  // namespace
