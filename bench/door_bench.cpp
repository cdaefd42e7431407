// DoorOpening agent steps per second with the tank and passivity monitor in the loop, against raw MuJoCo loops
// of the same model in the same run. Every loop does 10 Euler substeps per agent step and resets every 500.
//   BM_DoorRawMujoco        ctrl = 0; mj_step ×10 (physics alone; the unactuated arm falls onto the table)
//   BM_DoorRawTransducer    mj_step1, joint-velocity transducer, mj_step2 ×10: the same physics the env runs
//   BM_DoorEnv/mode         stack::make_env("door")->step(a): transducer, gate, tank update per substep, port
//                           work, observation, reward, metrics, E_{k+1} and the residual per agent step
//   BM_DoorExpertEpisode    the same with the scripted expert choosing the actions (Jacobian + DLS per step)
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "envs/door.hpp"
#include "envs/door_expert.hpp"
#include "stack/registry.hpp"
#include "sim/joint_velocity_transducer.hpp"
#include "sim/model.hpp"

namespace {

using namespace etank;

constexpr int kEpisodeSteps = 500;
constexpr int kSubsteps = 10;
constexpr int kArmJoints = 7;

std::vector<double> episode_actions() {
  std::mt19937_64 rng(0);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  std::vector<double> actions(kEpisodeSteps * kArmJoints);
  for (double& a : actions) a = uniform(rng);
  return actions;
}

struct RawDoor {
  sim::ModelPtr model = sim::load_model(sim::find_asset(envs::kDoorAsset));
  sim::DataPtr data = sim::make_data(*model);
  sim::JointVelocityTransducer transducer{*model, config()};
  std::vector<double> ctrl = std::vector<double>(model->nu);

  static sim::JointVelocityConfig config() {
    sim::JointVelocityConfig c;
    for (int i = 1; i <= kArmJoints; ++i) c.velocity_actuators.push_back("joint" + std::to_string(i));
    c.held_controls = {{"finger_left", 20.0}, {"finger_right", 20.0}};
    return c;
  }
  void reset() {
    mj_resetData(model.get(), data.get());
    const double q0[kArmJoints] = {0.0, 0.196, 0.0, -2.618, 0.0, 2.94, 0.785};
    for (int j = 0; j < kArmJoints; ++j) data->qpos[j] = q0[j];
    mj_forward(model.get(), data.get());
  }
  void run_episode_uncontrolled() {
    reset();
    for (int k = 0; k < kEpisodeSteps; ++k) {
      for (int s = 0; s < kSubsteps; ++s) mj_step(model.get(), data.get());
    }
    benchmark::DoNotOptimize(data->qpos[0]);
  }
  void run_episode_with_transducer(const std::vector<double>& actions) {
    reset();
    for (int k = 0; k < kEpisodeSteps; ++k) {
      const std::span<const double> action(actions.data() + k * kArmJoints, kArmJoints);
      for (int s = 0; s < kSubsteps; ++s) {
        mj_step1(model.get(), data.get());
        transducer.compute_controls(*model, *data, action, ctrl);
        mju_copy(data->ctrl, ctrl.data(), model->nu);
        mj_step2(model.get(), data.get());
      }
    }
    benchmark::DoNotOptimize(data->qpos[0]);
  }
};

void BM_DoorRawMujoco(benchmark::State& state) {
  RawDoor raw;
  for (auto _ : state) raw.run_episode_uncontrolled();
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_DoorRawMujoco)->Unit(benchmark::kMillisecond);

void BM_DoorRawTransducer(benchmark::State& state) {
  RawDoor raw;
  const std::vector<double> actions = episode_actions();
  for (auto _ : state) raw.run_episode_with_transducer(actions);
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_DoorRawTransducer)->Unit(benchmark::kMillisecond);

std::unique_ptr<core::Env> make_door(core::TankMode mode) {
  stack::EnvConfig config;
  config.name = "door";
  config.tank_mode = mode;
  config.tank.initial_energy_j = 1e9;  // never depletes: the gate stays open, every substep is accounted
  return stack::make_env(config);
}

void BM_DoorEnv(benchmark::State& state) {
  const auto mode = static_cast<core::TankMode>(state.range(0));
  auto env = make_door(mode);
  state.SetLabel(std::string(core::to_string(mode)));
  const std::vector<double> actions = episode_actions();
  std::uint64_t seed = 0;
  for (auto _ : state) {
    env->reset(seed++);
    double reward_sum = 0.0;
    for (int k = 0; k < kEpisodeSteps; ++k) {
      reward_sum += env->step(std::span<const double>(actions.data() + k * kArmJoints, kArmJoints)).reward;
    }
    benchmark::DoNotOptimize(reward_sum);
  }
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_DoorEnv)
    ->Arg(static_cast<int>(core::TankMode::off))
    ->Arg(static_cast<int>(core::TankMode::inference))
    ->Unit(benchmark::kMillisecond);

void BM_DoorExpertEpisode(benchmark::State& state) {
  auto env = make_door(core::TankMode::inference);
  envs::DoorExpert expert(sim::find_asset(envs::kDoorAsset));
  std::vector<double> observation, action(kArmJoints);
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const auto reset = env->reset(seed);
    expert.reset(seed++);
    observation.assign(reset.observation.begin(), reset.observation.end());
    for (int k = 0; k < kEpisodeSteps; ++k) {
      expert.act(observation, action);
      const auto step = env->step(action);
      observation.assign(step.observation.begin(), step.observation.end());
    }
    benchmark::DoNotOptimize(observation.data());
  }
  state.SetItemsProcessed(state.iterations() * kEpisodeSteps);
}
BENCHMARK(BM_DoorExpertEpisode)->Unit(benchmark::kMillisecond);

}  // namespace
