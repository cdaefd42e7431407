// The Cheetah task (envs/cheetah.*) on the base environment: Gymnasium HalfCheetah-v5's structure and defaults,
// its energy books against MuJoCo's own energy and work, its tank ports, and the tank modes it takes.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "envs/cheetah.hpp"
#include "io/error.hpp"
#include "sim/model.hpp"
#include "stack/registry.hpp"

namespace etank {
namespace {

constexpr int kSubsteps = 5;
constexpr double kControlPeriodS = 0.05;
constexpr std::array<double, 6> kGears = {120, 90, 60, 120, 60, 30};

std::unique_ptr<sim::MujocoEnv> make_cheetah_env(tank::UpdateRule rule = tank::UpdateRule::no_refill,
                                                 bool gate = false, double initial_energy_j = 1e9) {
  sim::PhysicsOptions options;
  options.tank.initial_energy_j = initial_energy_j;
  options.tank.rule = rule;
  options.gate_enabled = gate;
  return envs::make_cheetah(sim::find_asset(envs::kCheetahAsset), options);
}

std::vector<std::array<double, 6>> random_actions(int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<std::array<double, 6>> actions(count);
  for (auto& action : actions)
    for (double& a : action) a = uniform(rng);
  return actions;
}

std::vector<double> copy_of(std::span<const double> values) { return {values.begin(), values.end()}; }

TEST(CheetahEnv, SpecIsGymnasiumsHalfCheetah) {
  const auto env = make_cheetah_env();
  const core::EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.name, "cheetah");
  EXPECT_EQ(spec.observation_size, 17u);
  EXPECT_EQ(spec.action_size, 6u);
  EXPECT_EQ(spec.joint_count, 6u);
  EXPECT_DOUBLE_EQ(spec.physics_dt_s, 0.01);
  EXPECT_DOUBLE_EQ(spec.control_dt_s, kControlPeriodS);
  EXPECT_EQ(spec.max_episode_steps, 1000);
  EXPECT_EQ(spec.reward_min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(spec.metric_names, (std::vector<std::string>{"forward_velocity_m_s", "positive_power_w"}));
  EXPECT_TRUE(spec.tank_port_names.empty());
}

// What observe and compute_metrics write is what the spec announces, at reset and at every step.
TEST(CheetahEnv, ObservationMetricsAndJointLogsHaveTheAnnouncedSizes) {
  auto env = make_cheetah_env();
  const core::ResetResult reset = env->reset(0);
  EXPECT_EQ(reset.observation.size(), env->spec().observation_size);
  EXPECT_EQ(reset.info.metrics.size(), env->spec().metric_names.size());
  const std::array<double, 6> action = {0.5, -0.5, 0.2, -0.2, 0.9, -0.9};
  const core::StepResult step = env->step(action);
  EXPECT_EQ(step.observation.size(), 17u);
  EXPECT_EQ(step.info.metrics.size(), 2u);
  EXPECT_EQ(step.info.q.size(), 6u);
  EXPECT_EQ(step.info.qdot.size(), 6u);
  EXPECT_EQ(step.info.tau.size(), 6u);
}

TEST(CheetahEnv, RegisteredAsCheetah) {
  stack::EnvConfig config;
  config.name = "cheetah";
  EXPECT_EQ(stack::make_env(config)->spec().name, "cheetah");
  const auto names = stack::known_env_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "cheetah"), names.end());
}

// The numbers of Gymnasium's half_cheetah.xml, as MuJoCo compiled them from etank's own MJCF.
TEST(CheetahModel, HasThePublishedStructure) {
  const sim::ModelPtr model = sim::load_model(sim::find_asset(envs::kCheetahAsset));
  ASSERT_EQ(model->nq, 9);
  ASSERT_EQ(model->nv, 9);
  ASSERT_EQ(model->nu, 6);
  EXPECT_DOUBLE_EQ(model->opt.timestep, 0.01);
  EXPECT_EQ(model->opt.integrator, mjINT_EULER);
  EXPECT_TRUE(model->opt.enableflags & mjENBL_ENERGY) << "the MJCF enables MuJoCo's energy itself";
  EXPECT_NEAR(mj_getTotalmass(model.get()), 14.0, 1e-12);
  const std::array<const char*, 9> joints = {"rootx", "rootz", "rooty", "bthigh", "bshin",
                                             "bfoot", "fthigh", "fshin", "ffoot"};
  const std::array<int, 9> types = {mjJNT_SLIDE, mjJNT_SLIDE, mjJNT_HINGE, mjJNT_HINGE, mjJNT_HINGE,
                                    mjJNT_HINGE, mjJNT_HINGE, mjJNT_HINGE, mjJNT_HINGE};
  const std::array<double, 6> low = {-0.52, -0.785, -0.4, -1.0, -1.2, -0.5};
  const std::array<double, 6> high = {1.05, 0.785, 0.785, 0.7, 0.87, 0.5};
  const std::array<double, 6> stiffness = {240, 180, 120, 180, 120, 60};
  const std::array<double, 6> damping = {6, 4.5, 3, 4.5, 3, 1.5};
  for (int j = 0; j < 9; ++j) {
    SCOPED_TRACE(joints[j]);
    ASSERT_EQ(mj_name2id(model.get(), mjOBJ_JOINT, joints[j]), j);
    EXPECT_EQ(model->jnt_type[j], types[j]);
    EXPECT_EQ(model->jnt_qposadr[j], j);
    if (j < 3) {
      EXPECT_FALSE(model->jnt_limited[j]);
      EXPECT_EQ(model->jnt_stiffness[j], 0.0);
      EXPECT_EQ(model->dof_damping[j], 0.0);
      EXPECT_EQ(model->dof_armature[j], 0.0);
      continue;
    }
    const int leg = j - 3;
    EXPECT_TRUE(model->jnt_limited[j]);
    EXPECT_DOUBLE_EQ(model->jnt_range[2 * j], low[leg]);
    EXPECT_DOUBLE_EQ(model->jnt_range[2 * j + 1], high[leg]);
    EXPECT_DOUBLE_EQ(model->jnt_stiffness[j], stiffness[leg]);
    EXPECT_DOUBLE_EQ(model->dof_damping[j], damping[leg]);
    EXPECT_DOUBLE_EQ(model->dof_armature[j], 0.1);
    EXPECT_EQ(model->actuator_trnid[2 * leg], j);
    EXPECT_DOUBLE_EQ(model->actuator_gear[6 * leg], kGears[leg]);
    EXPECT_DOUBLE_EQ(model->actuator_ctrlrange[2 * leg], -1.0);
    EXPECT_DOUBLE_EQ(model->actuator_ctrlrange[2 * leg + 1], 1.0);
  }
}

TEST(CheetahEnv, ResetAddsGymnasiumsNoiseToEveryCoordinate) {
  auto env = make_cheetah_env();
  constexpr int kResets = 400;
  std::array<double, 9> qpos_sum{}, qpos_squares{}, qvel_sum{}, qvel_squares{};
  const mjModel& model = env->model();
  for (int seed = 0; seed < kResets; ++seed) {
    env->reset(seed);
    for (int i = 0; i < 9; ++i) {
      const double position_noise = env->data().qpos[i] - model.qpos0[i];
      ASSERT_LE(std::abs(position_noise), 0.1) << "coordinate " << i;
      qpos_sum[i] += position_noise;
      qpos_squares[i] += position_noise * position_noise;
      qvel_sum[i] += env->data().qvel[i];
      qvel_squares[i] += env->data().qvel[i] * env->data().qvel[i];
    }
  }
  const double uniform_std = 0.1 / std::sqrt(3.0);
  for (int i = 0; i < 9; ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(qpos_sum[i] / kResets, 0.0, 4.0 * uniform_std / std::sqrt(kResets));
    EXPECT_NEAR(std::sqrt(qpos_squares[i] / kResets), uniform_std, 0.15 * uniform_std);
    EXPECT_NEAR(qvel_sum[i] / kResets, 0.0, 4.0 * 0.1 / std::sqrt(kResets));
    EXPECT_NEAR(std::sqrt(qvel_squares[i] / kResets), 0.1, 0.015);
  }
}

TEST(CheetahEnv, ObservationIsQposWithoutRootXThenQvel) {
  auto env = make_cheetah_env();
  env->reset(3);
  for (const auto& action : random_actions(20, 1)) {
    const core::StepResult step = env->step(action);
    const mjData& data = env->data();
    for (int i = 0; i < 8; ++i) ASSERT_EQ(step.observation[i], data.qpos[i + 1]) << i;
    for (int i = 0; i < 9; ++i) ASSERT_EQ(step.observation[8 + i], data.qvel[i]) << i;
  }
}

// Gymnasium's reward with its weights: (x_after − x_before) / dt − 0.1 ‖a‖², and the forward velocity metric.
TEST(CheetahEnv, RewardIsForwardVelocityMinusATenthOfTheSquaredControl) {
  auto env = make_cheetah_env();
  env->reset(4);
  double largest_speed = 0.0;
  for (const auto& action : random_actions(200, 2)) {
    const double x_before = env->data().qpos[0];
    const core::StepResult step = env->step(action);
    const double velocity = (env->data().qpos[0] - x_before) / kControlPeriodS;
    double control_cost = 0.0;
    for (double a : action) control_cost += 0.1 * a * a;
    ASSERT_NEAR(step.reward, velocity - control_cost, 1e-12);
    ASSERT_EQ(step.info.metrics[0], velocity);
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(step.info.tau[i], kGears[i] * action[i], 1e-12);
    largest_speed = std::max(largest_speed, std::abs(velocity));
  }
  EXPECT_GT(largest_speed, 0.1) << "the torso moved, so the velocity term was exercised";
}

TEST(CheetahEnv, SameSeedSameEpisode) {
  auto a = make_cheetah_env();
  auto b = make_cheetah_env();
  const std::vector<double> first = copy_of(a->reset(11).observation);
  EXPECT_EQ(first, copy_of(b->reset(11).observation));
  EXPECT_NE(first, copy_of(b->reset(12).observation));
  b->reset(11);
  for (const auto& action : random_actions(100, 5)) {
    const core::StepResult sa = a->step(action);
    const std::vector<double> obs_a = copy_of(sa.observation);
    const double reward_a = sa.reward, spent_a = sa.info.energy_spent_j, power_a = sa.info.metrics[1];
    const core::StepResult sb = b->step(action);
    ASSERT_EQ(obs_a, copy_of(sb.observation));
    ASSERT_EQ(reward_a, sb.reward);
    ASSERT_EQ(spent_a, sb.info.energy_spent_j);
    ASSERT_EQ(power_a, sb.info.metrics[1]);
  }
}

// A plain mj_step loop on its own copy of the model from the environment's initial state: the trajectory,
// MuJoCo's energy after each agent step (fresh mj_forward), and the actuator work per step.
struct RawStep {
  std::vector<double> qpos;
  double mech_energy_j = 0.0;
  double work_j = 0.0;                // Σ_substeps τᵀΔq
  double positive_work_j = 0.0;       // Σ_substeps max(0, τᵀΔq): the no_refill tank's outflow
  double joint_positive_work_j = 0.0; // Σ_substeps Σ_i max(0, τ_i Δq_i)
};

std::vector<RawStep> run_raw(const mjData& initial, const std::vector<std::array<double, 6>>& actions) {
  const sim::ModelPtr model = sim::load_model(sim::find_asset(envs::kCheetahAsset));
  const sim::DataPtr data = sim::make_data(*model);
  const sim::DataPtr scratch = sim::make_data(*model);  // MuJoCo's energy of a state, without touching data
  mju_copy(data->qpos, initial.qpos, model->nq);
  mju_copy(data->qvel, initial.qvel, model->nv);
  mj_forward(model.get(), data.get());
  std::vector<RawStep> steps;
  for (const auto& action : actions) {
    RawStep step;
    mju_copy(data->ctrl, action.data(), 6);
    for (int s = 0; s < kSubsteps; ++s) {
      std::array<double, 9> q_before;
      std::copy(data->qpos, data->qpos + 9, q_before.begin());
      mj_step(model.get(), data.get());
      double substep_work = 0.0;
      for (int j = 3; j < 9; ++j) {
        const double joint_work = data->qfrc_actuator[j] * (data->qpos[j] - q_before[j]);
        substep_work += joint_work;
        step.joint_positive_work_j += std::max(0.0, joint_work);
      }
      step.work_j += substep_work;
      step.positive_work_j += std::max(0.0, substep_work);
    }
    step.qpos.assign(data->qpos, data->qpos + 9);
    mj_copyData(scratch.get(), model.get(), data.get());
    mj_forward(model.get(), scratch.get());
    step.mech_energy_j = scratch->energy[0] + scratch->energy[1];
    steps.push_back(std::move(step));
  }
  return steps;
}

// Actuators off: the books add nothing, so r_k is MuJoCo's own ΔE, along the very trajectory of a plain
// mj_step loop. This seed starts clear of the floor; the cheetah falls, lands and settles, and the springs,
// dampers, soft contacts and limits (Euler at 0.01 s) dissipate: r_k <= 5e-9 J at every step (measured).
TEST(CheetahEnergy, WithZeroActionTheResidualIsMujocosEnergyChange) {
  auto env = make_cheetah_env(tank::UpdateRule::exact);
  double energy_before = env->reset(8).info.mech_energy_j;
  const std::vector<std::array<double, 6>> actions(1000, std::array<double, 6>{});
  const std::vector<RawStep> raw = run_raw(env->data(), actions);
  double largest_residual = -1e300, residual_sum = 0.0;
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const core::StepResult step = env->step(actions[k]);
    ASSERT_EQ(copy_of({env->data().qpos, 9}), raw[k].qpos) << "step " << k;
    ASSERT_EQ(step.info.delta_e_j, 0.0);
    for (double tau : step.info.tau) ASSERT_EQ(tau, 0.0);
    ASSERT_NEAR(step.info.mech_energy_j, raw[k].mech_energy_j, 1e-9) << "step " << k;
    ASSERT_NEAR(step.info.passivity_residual_j, step.info.mech_energy_j - energy_before, 1e-9) << "step " << k;
    ASSERT_LE(step.info.passivity_residual_j, 1e-6) << "step " << k;
    ASSERT_EQ(step.info.metrics[1], 0.0) << "no positive power without torque";
    largest_residual = std::max(largest_residual, step.info.passivity_residual_j);
    residual_sum += step.info.passivity_residual_j;
    energy_before = step.info.mech_energy_j;
  }
  RecordProperty("largest_residual_j", ::testing::PrintToString(largest_residual));
  EXPECT_LT(residual_sum, -1.0) << "the fall onto the floor and the dampers dissipate";
  EXPECT_EQ(env->passivity_monitor().violations(), 0u);
}

// Gymnasium's reset noise (root z ± 0.1 m, every angle ± 0.1 rad) starts a foot inside the floor in about one
// reset in five (186 of 1000 seeds, up to 8 cm deep); the soft contact pushes it out in the first step and
// that releases energy MuJoCo's E never held: r_0 up to 7.6 J (86 of 1000 seeds above 1e-6 J). Nothing else
// makes the passive cheetah gain energy: from a clear start, and after the first step, r_k <= 1e-6 J.
TEST(CheetahEnergy, OnlyAFootStartingInTheFloorMakesTheZeroActionResidualPositive) {
  auto env = make_cheetah_env();
  const std::array<double, 6> zero{};
  int penetrating_starts = 0, positive_first_steps = 0;
  double largest_first_j = -1e300, largest_later_j = -1e300;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    env->reset(seed);
    double deepest_m = 0.0;
    for (int c = 0; c < env->data().ncon; ++c) deepest_m = std::min(deepest_m, env->data().contact[c].dist);
    const bool penetrating = deepest_m < 0.0;
    penetrating_starts += penetrating;
    for (int k = 0; k < 100; ++k) {
      const double residual_j = env->step(zero).info.passivity_residual_j;
      if (k == 0) {
        largest_first_j = std::max(largest_first_j, residual_j);
        if (residual_j > 1e-6) {
          ++positive_first_steps;
          ASSERT_TRUE(penetrating) << "seed " << seed << ": r_0 = " << residual_j << " J from a clear start";
        }
      } else {
        largest_later_j = std::max(largest_later_j, residual_j);
        ASSERT_LE(residual_j, 1e-6) << "seed " << seed << ", step " << k;
      }
    }
  }
  RecordProperty("penetrating_starts", penetrating_starts);
  RecordProperty("largest_first_step_residual_j", ::testing::PrintToString(largest_first_j));
  RecordProperty("largest_later_residual_j", ::testing::PrintToString(largest_later_j));
  EXPECT_GT(positive_first_steps, 0) << "the published noise does start feet in the floor";
  EXPECT_LT(penetrating_starts, 80) << "about one start in five, not most";
}

// With random torques, the tank is fed exactly what MuJoCo applied: Δe per step is the raw loop's actuator work
// (the exact rule) or its positive part per substep (no_refill), and r_k = Δ(E + e) − W is MuJoCo's passive
// energy change ΔE − τᵀΔq, ≤ 0 at every step (measured ≤ −4.7 J: the joint dampers dominate).
class CheetahBooks : public ::testing::TestWithParam<tank::UpdateRule> {};

TEST_P(CheetahBooks, TankAndResidualCloseAgainstTheRawLoopAtEveryStep) {
  const tank::UpdateRule rule = GetParam();
  auto env = make_cheetah_env(rule);
  double energy_before = env->reset(9).info.mech_energy_j;
  const std::vector<std::array<double, 6>> actions = random_actions(400, 7);
  const std::vector<RawStep> raw = run_raw(env->data(), actions);
  double spent = 0.0;
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const core::StepResult step = env->step(actions[k]);
    const RawStep& expected = raw[k];
    ASSERT_EQ(copy_of({env->data().qpos, 9}), expected.qpos) << "step " << k;
    const double expected_delta_e = rule == tank::UpdateRule::exact ? expected.work_j : expected.positive_work_j;
    ASSERT_NEAR(step.info.delta_e_j, expected_delta_e, 1e-9 * std::max(1.0, std::abs(expected_delta_e))) << k;
    // e falls by the actuator work (exact rule), so Δ(E + e) = ΔE − W_actuators; W of external wrenches is 0.
    const double level_change = rule == tank::UpdateRule::exact ? -expected.work_j : -expected.positive_work_j;
    ASSERT_NEAR(step.info.passivity_residual_j, expected.mech_energy_j - energy_before + level_change, 1e-8) << k;
    ASSERT_LE(step.info.passivity_residual_j, 1e-6) << "step " << k;
    ASSERT_NEAR(step.info.metrics[1], expected.joint_positive_work_j / kControlPeriodS,
                1e-9 * std::max(1.0, expected.joint_positive_work_j))
        << "step " << k;
    ASSERT_GE(step.info.metrics[1] * kControlPeriodS, expected.positive_work_j - 1e-9) << "joint by joint >= tank";
    spent += std::max(0.0, step.info.delta_e_j);
    energy_before = step.info.mech_energy_j;
  }
  EXPECT_GT(spent, 1000.0) << "random torques inject kilojoules over 20 s";
}

INSTANTIATE_TEST_SUITE_P(Rules, CheetahBooks, ::testing::Values(tank::UpdateRule::no_refill, tank::UpdateRule::exact));

stack::EnvConfig cheetah_config(core::TankMode mode, double initial_energy_j = 1e9) {
  stack::EnvConfig config;
  config.name = "cheetah";
  config.tank_mode = mode;
  config.tank.initial_energy_j = initial_energy_j;
  return config;
}

const sim::MujocoEnv& task_of(core::Env& env) { return dynamic_cast<const sim::MujocoEnv&>(env.unwrapped()); }

// --tank-ports back:3,front:3: the two legs' books add up to the tank's exactly (integer quanta) at every step,
// and the physics is the plain tank's without the gate.
TEST(CheetahTankPorts, TheLegsBooksAddUpExactlyToTheTanks) {
  stack::EnvConfig config = cheetah_config(core::TankMode::off);
  config.tank_ports = tank::parse_tank_ports("back:3,front:3");
  auto ported = stack::make_env(config);
  auto plain = stack::make_env(cheetah_config(core::TankMode::off));
  ASSERT_EQ(ported->spec().tank_port_names, (std::vector<std::string>{"back", "front"}));
  const tank::ConfiguredTank& tank = task_of(*ported).energy_tank();
  ported->reset(2);
  plain->reset(2);
  for (const auto& action : random_actions(300, 3)) {
    const core::StepResult a = plain->step(action);
    const std::vector<double> plain_observation = copy_of(a.observation);
    const double plain_spent = a.info.energy_spent_j;
    const core::StepResult b = ported->step(action);
    ASSERT_EQ(copy_of(b.observation), plain_observation);
    ASSERT_EQ(tank.port_books(0).spent_quanta() + tank.port_books(1).spent_quanta(), tank.books().spent_quanta());
    ASSERT_EQ(b.info.tank_port_spent_j.size(), 2u);
    ASSERT_EQ(b.info.tank_port_spent_j[0], tank.port_books(0).spent_j());
    ASSERT_EQ(b.info.tank_port_spent_j[1], tank.port_books(1).spent_j());
    // Each leg pays its own positive work: a leg absorbing energy does not pay for the other's.
    ASSERT_GE(b.info.energy_spent_j, plain_spent - 1e-9);
  }
  EXPECT_GT(tank.port_spent(0), 100.0);
  EXPECT_GT(tank.port_spent(1), 100.0);
}

std::string ports_error(const char* text) {
  stack::EnvConfig config = cheetah_config(core::TankMode::inference);
  config.tank_ports = tank::parse_tank_ports(text);
  try {
    stack::make_env(config);
  } catch (const UserError& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(CheetahTankPorts, PortsThatAreNotTheLegsAreRefusedNamingThem) {
  EXPECT_EQ(ports_error("back:3,front:3@200"), "(accepted)");
  EXPECT_NE(ports_error("back:2,front:4").find("'back:2': group 'back' of environment 'cheetah' has 3 joints "
                                               "(bthigh, bshin, bfoot)"),
            std::string::npos);
  EXPECT_NE(ports_error("front:3,back:3").find("'front' is out of order"), std::string::npos);
  EXPECT_NE(ports_error("back:3").find("leave group 'front'"), std::string::npos);
  EXPECT_NE(ports_error("arm:6").find("its ports: back:3,front:3"), std::string::npos);
}

// Rewards go negative, so Extended Termination is refused, in one line naming the task and the way out.
TEST(CheetahTankModes, ExtendedTerminationIsRefusedInOneLine) {
  try {
    stack::make_env(cheetah_config(core::TankMode::extended_termination, 100.0));
    FAIL() << "accepted";
  } catch (const UserError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("environment 'cheetah' has rewards down to -inf"), std::string::npos) << message;
    EXPECT_NE(message.find("use --tank extended_state"), std::string::npos) << message;
  }
}

// Extended State: the level fraction is the 18th observation, and once the budget is spent the gate holds
// every motor at zero torque for the rest of the episode.
TEST(CheetahTankModes, ExtendedStateAppendsTheLevelAndTheGateCutsTheMotors) {
  auto env = stack::make_env(cheetah_config(core::TankMode::extended_state, 200.0));
  ASSERT_EQ(env->spec().observation_size, 18u);
  const core::ResetResult reset = env->reset(1);
  EXPECT_DOUBLE_EQ(reset.observation[17], 1.0);
  int depleted_at = -1;
  const std::vector<std::array<double, 6>> actions = random_actions(300, 4);
  for (std::size_t k = 0; k < actions.size(); ++k) {
    const core::StepResult step = env->step(actions[k]);
    ASSERT_EQ(step.observation.size(), 18u);
    ASSERT_NEAR(step.observation[17], step.info.tank_level_j / 200.0, 1e-12);
    ASSERT_FALSE(step.terminated);
    if (depleted_at >= 0) {
      for (double tau : step.info.tau) ASSERT_EQ(tau, 0.0) << "step " << k;
      ASSERT_EQ(step.info.delta_e_j, 0.0);
      ASSERT_EQ(step.info.metrics[1], 0.0);
      // At rest on soft contacts E creeps by micro-joules (≤ 8e-6 J per step over 40 gated random episodes).
      ASSERT_LE(step.info.passivity_residual_j, 1e-4);
    } else if (step.info.tank_depleted) {
      depleted_at = static_cast<int>(k);
    }
  }
  ASSERT_GE(depleted_at, 0) << "random torques spend 200 J within 15 s";
  EXPECT_LT(depleted_at, 100);
}

TEST(CheetahModel, AModelWithoutTheLegMotorsIsRefusedNamingWhatIsMissing) {
  stack::EnvConfig config = cheetah_config(core::TankMode::off);
  config.model_file = "pendulum.xml";
  try {
    stack::make_env(config);
    FAIL() << "accepted";
  } catch (const UserError& error) {
    EXPECT_NE(std::string(error.what()).find("rootx"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace etank
