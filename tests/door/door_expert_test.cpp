// The scripted expert opens the door from observations alone, and the tank at its e* under the periodic
// force field keeps every step passive (eq:passivityEnvDisc) and bounds the energy, while without the gate
// the same field drives the energy far beyond e*.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "envs/door.hpp"
#include "envs/door_expert.hpp"
#include "experiments/door_study.hpp"
#include "sim/model.hpp"
#include "stack/registry.hpp"

namespace etank {
namespace {

struct EpisodeOutcome {
  double max_hinge_rad = 0.0;
  double energy_spent_j = 0.0;
  double max_residual_j = -1e300;
  double residual_sum_j = 0.0;  // Σ r_k = 𝓔_N − 𝓔_0 − Σ W_k
  bool depleted = false;
  bool actions_normalised = true;
};

EpisodeOutcome run_expert(std::uint64_t seed, bool gate, double initial_energy_j, double field_amplitude_n,
                          int max_steps = 500, bool stop_on_success = false) {
  stack::EnvConfig config;
  config.name = "door";
  config.tank.initial_energy_j = initial_energy_j;
  config.tank_mode = gate ? core::TankMode::inference : core::TankMode::off;
  config.max_episode_steps = max_steps;
  if (field_amplitude_n > 0.0) {
    wrappers::PeriodicForce force;
    force.amplitude_n = field_amplitude_n;
    config.periodic_force = force;
  }
  const std::unique_ptr<core::Env> env = stack::make_env(config);
  envs::DoorExpert expert(sim::find_asset(envs::kDoorAsset));
  expert.reset(seed);
  const auto reset = env->reset(seed);
  std::vector<double> observation(reset.observation.begin(), reset.observation.end());
  std::vector<double> action(7);
  EpisodeOutcome outcome;
  for (int k = 0; k < max_steps; ++k) {
    expert.act(observation, action);
    for (double a : action) outcome.actions_normalised &= std::abs(a) <= 1.0 && std::isfinite(a);
    const auto step = env->step(action);
    observation.assign(step.observation.begin(), step.observation.end());
    outcome.max_hinge_rad = std::max(outcome.max_hinge_rad, step.info.metrics[0]);
    outcome.max_residual_j = std::max(outcome.max_residual_j, step.info.passivity_residual_j);
    outcome.residual_sum_j += step.info.passivity_residual_j;
    outcome.depleted |= step.info.tank_depleted;
    outcome.energy_spent_j = step.info.energy_spent_j;
    if (stop_on_success && step.info.metrics[2] > 0.0) break;
  }
  return outcome;
}

TEST(DoorExpert, OpensTheDoorAtFixedSeeds) {
  for (std::uint64_t seed : {0u, 1u, 2u, 3u, 4u, 5u}) {
    const EpisodeOutcome outcome = run_expert(seed, false, 1e6, 0.0, 500, true);
    EXPECT_GT(outcome.max_hinge_rad, envs::kDoorSuccessHingeRad) << "seed " << seed;
    EXPECT_TRUE(outcome.actions_normalised) << "seed " << seed;
  }
}

TEST(DoorExpert, NeedsTheLatchTurned) {
  // The expert's first phases alone (approach) never open the door: 60 steps end before any pressing.
  const EpisodeOutcome outcome = run_expert(0, false, 1e6, 0.0, 60);
  EXPECT_LT(outcome.max_hinge_rad, 0.02);
}

TEST(DoorExpert, TankAtTaskEnergyUnderTheForceFieldIsPassiveAndBoundsTheEnergy) {
  // e* of the expert over a few nominal episodes, then the field: 20 N at 1 Hz on the hand.
  double task_energy_j = 0.0;
  for (std::uint64_t seed : {10u, 11u, 12u}) {
    task_energy_j = std::max(task_energy_j, run_expert(seed, false, 1e6, 0.0).energy_spent_j);
  }
  ASSERT_GT(task_energy_j, 1.0);
  // Soft contacts (penetration energy outside MuJoCo's E) release energy in the impacts of the limp arm after
  // depletion: up to 1.23 J in one step over the 100 episodes of `etank reproduce door`. Nominal steps stay
  // below 0.01 J. The sum over the episode (below) is the sharp check: storage never exceeds the port work.
  constexpr double kImpactToleranceJ = 1.5;
  for (std::uint64_t seed : {0u, 1u}) {
    const EpisodeOutcome with_tank = run_expert(seed, true, task_energy_j, 20.0);
    EXPECT_TRUE(with_tank.depleted) << "seed " << seed << ": the field must be strong enough to deplete the tank";
    EXPECT_LE(with_tank.max_residual_j, kImpactToleranceJ) << "seed " << seed;
    EXPECT_LE(with_tank.residual_sum_j, 1e-6) << "seed " << seed << ": storage grew beyond the port work";
    // Gate at the start of an interval: the depleting interval may overshoot by its own energy only.
    EXPECT_LE(with_tank.energy_spent_j, task_energy_j + 0.5) << "seed " << seed;

    const EpisodeOutcome without_tank = run_expert(seed, false, task_energy_j, 20.0);
    EXPECT_GT(without_tank.energy_spent_j, 3.0 * task_energy_j) << "seed " << seed;
  }
}

}  // namespace
}  // namespace etank
