// A 1 kHz joint-impedance controller on a simulated 1-DoF arm (a pendulum), its torque passivized by etank's
// energy tank — what a ros2_control-style torque loop would do with etank::tank.
//
//   plant      I q̈ = τ − b q̇ − m g l sin q       (integrated in 10 substeps per control period, τ held)
//   controller τ = kp (q_d − q) − kd q̇ + m g l sin q   (impedance around q_d with gravity compensation)
//   tank       τ̄ = gate(τ); after the period, update(τ̄, q_before, q_after): the energy the torque put in
//
// 1. The task energy e*: the nominal controller run once with the tank measuring but not gating.
// 2. The nominal controller gated by a tank of e0 = 1.2 e*: it reaches q_d, the tank is never empty.
// 3. A destabilising controller (the damping's sign flipped, kd < 0): without the tank the arm's energy grows
//    without bound; with the same tank the controller can put in only what leaves the tank (e0, plus the one
//    period in which it runs empty), so the arm's energy stays below E(0) + spent (checked each period by the
//    passivity monitor: Δ(E + e) <= 0).
// 4. A lost encoder reading: the tank's update refuses the NaN, latches the fault, and every later gate
//    passes +0.0 — how a torque loop reads the tick's status.
// Exit status 0 when every check holds.
#include <etank/tank/energy_tank.hpp>
#include <etank/tank/passivity_monitor.hpp>
#include <etank/tank/task_energy.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace {

// The arm: a 1 kg point mass on a 0.5 m massless link, viscous joint friction.
constexpr double kMassKg = 1.0;
constexpr double kLengthM = 0.5;
constexpr double kGravityMps2 = 9.81;
constexpr double kInertiaKgm2 = kMassKg * kLengthM * kLengthM;
constexpr double kFrictionNmsPerRad = 0.05;
constexpr double kGravityTorqueNm = kMassKg * kGravityMps2 * kLengthM;  // m g l

constexpr double kControlPeriodS = 1e-3;  // 1 kHz
constexpr int kPlantSubsteps = 10;
constexpr double kDurationS = 8.0;
constexpr double kTargetRad = 1.0;

struct ArmState {
  double q_rad = 0.0;
  double qdot_rad_s = 0.0;
};

double mechanical_energy_j(const ArmState& s) {
  return 0.5 * kInertiaKgm2 * s.qdot_rad_s * s.qdot_rad_s + kGravityTorqueNm * (1.0 - std::cos(s.q_rad));
}

// One control period with the torque held constant (zero-order hold), semi-implicit Euler substeps.
ArmState advance(ArmState s, double torque_nm) {
  const double h = kControlPeriodS / kPlantSubsteps;
  for (int i = 0; i < kPlantSubsteps; ++i) {
    const double qddot = (torque_nm - kFrictionNmsPerRad * s.qdot_rad_s - kGravityTorqueNm * std::sin(s.q_rad)) /
                         kInertiaKgm2;
    s.qdot_rad_s += h * qddot;
    s.q_rad += h * s.qdot_rad_s;
  }
  return s;
}

struct Gains {
  double kp_nm_per_rad;
  double kd_nms_per_rad;
};

double impedance_torque_nm(const Gains& gains, const ArmState& s) {
  return gains.kp_nm_per_rad * (kTargetRad - s.q_rad) - gains.kd_nms_per_rad * s.qdot_rad_s +
         kGravityTorqueNm * std::sin(s.q_rad);
}

struct RunResult {
  ArmState final_state;
  double initial_energy_j = 0.0;
  double final_energy_j = 0.0;
  double peak_energy_j = 0.0;
  double spent_j = 0.0;
  bool depleted = false;
  double max_residual_j = 0.0;
  std::size_t violations = 0;
  etank::tank::TickStatus fault = etank::tank::TickStatus::ok;  // the tank's latched fault, if any
  int fault_period = -1;                                         // the period it latched in
  bool zero_torque_after_fault = true;                           // every later τ̄ was +0.0
};

// The period in which the joint encoder's reading is lost (NaN), for the fault scenario; -1: none.
constexpr int kNoGlitch = -1;

// Runs the loop for kDurationS; gate = false: the tank measures the energy but passes every torque.
RunResult run(const char* title, const Gains& gains, std::optional<etank::tank::EnergyTank> tank, bool gate,
              bool print_table, int glitch_period = kNoGlitch) {
  // The integrator's energy error per period, well above its ~1e-7 J and far below any real injection.
  etank::tank::PassivityMonitor monitor(1e-5);
  ArmState state;
  RunResult result;
  result.initial_energy_j = mechanical_energy_j(state);
  result.peak_energy_j = result.initial_energy_j;
  if (print_table) {
    std::printf("\n%s\n%7s %9s %12s %11s %10s %10s\n", title, "t[s]", "q[rad]", "tau_bar[Nm]", "E_arm[J]",
                "level[J]", "spent[J]");
  }
  const int periods = static_cast<int>(std::lround(kDurationS / kControlPeriodS));
  for (int k = 0; k < periods; ++k) {
    const std::array<double, 1> tau = {impedance_torque_nm(gains, state)};
    std::array<double, 1> tau_bar = tau;
    // noexcept and allocation-free: safe in a real-time loop. The status says whether torque passed (ok),
    // the tank is empty (depleted), or a fault: then τ̄ is already +0.0 and the tank stays closed until
    // reset(), so even a loop that went on would apply nothing. A ros2_control controller would return
    // return_type::ERROR here; this one records the fault and carries on to show the closed gate.
    if (tank && gate) {
      const etank::tank::TickStatus gated = tank->gate(tau, tau_bar);
      if (result.fault_period >= 0) {  // closed since an earlier period's fault
        result.zero_torque_after_fault = result.zero_torque_after_fault && etank::tank::is_fault(gated) &&
                                         tau_bar[0] == 0.0 && !std::signbit(tau_bar[0]);
      }
    }

    const ArmState next = advance(state, tau_bar[0]);
    const std::array<double, 1> q_before = {state.q_rad};
    std::array<double, 1> q_after = {next.q_rad};
    if (k == glitch_period) q_after[0] = NAN;  // the encoder's reading is lost
    const double level_before_j = tank ? tank->level() : 0.0;
    if (tank) {
      const etank::tank::TankUpdate booked = tank->update(tau_bar, q_before, q_after);
      if (etank::tank::is_fault(booked.status) && result.fault_period < 0) {
        result.fault = tank->fault();  // the first cause; later calls report fault_latched
        result.fault_period = k;
      }
    }
    const double level_after_j = tank ? tank->level() : 0.0;
    if (tank) monitor.record(mechanical_energy_j(state) + level_before_j, mechanical_energy_j(next) + level_after_j, 0.0);
    state = next;
    result.peak_energy_j = std::max(result.peak_energy_j, mechanical_energy_j(state));

    if (print_table && (k + 1) % 1000 == 0) {
      std::printf("%7.1f %9.4f %12.4f %11.4f %10.4f %10.4f%s\n", (k + 1) * kControlPeriodS, state.q_rad, tau_bar[0],
                  mechanical_energy_j(state), tank ? tank->level() : NAN, tank ? tank->spent() : NAN,
                  tank && tank->depleted() ? "  depleted" : "");
    }
  }
  result.final_state = state;
  result.final_energy_j = mechanical_energy_j(state);
  if (tank) {
    result.spent_j = tank->spent();
    result.depleted = tank->depleted();
    result.max_residual_j = monitor.max_residual_j();
    result.violations = monitor.violations();
  }
  return result;
}

etank::tank::EnergyTank make_tank(double initial_energy_j) {
  etank::tank::TankConfig config;
  config.initial_energy_j = initial_energy_j;
  config.threshold_j = 0.0;
  config.rule = etank::tank::UpdateRule::no_refill;  // validated by the constructor (throws on bad fields)
  return etank::tank::EnergyTank(config);
}

}  // namespace

int main() {
  const Gains nominal{20.0, 2.0};
  const Gains destabilising{20.0, -0.2};  // the damping's sign flipped: the controller pumps energy in
  bool ok = true;

  // 1. Task energy: the tank with a budget no run reaches, measuring only.
  etank::tank::TaskEnergyEstimator estimator;
  const RunResult measured = run("", nominal, make_tank(1e9), /*gate=*/false, /*print_table=*/false);
  estimator.add_episode(measured.spent_j);
  const double task_energy_j = estimator.task_energy_j();
  const double e0_j = etank::tank::initial_energy_above(task_energy_j, 0.2);
  std::printf("task energy e* = %.4f J (nominal controller, %.0f s at %.0f Hz); tank e0 = 1.2 e* = %.4f J\n",
              task_energy_j, kDurationS, 1.0 / kControlPeriodS, e0_j);

  // 2. Nominal, gated.
  const RunResult gated = run("nominal impedance controller, gated (kp = 20 N·m/rad, kd = 2 N·m·s/rad)", nominal,
                              make_tank(e0_j), true, true);
  const double error_rad = std::abs(gated.final_state.q_rad - kTargetRad);
  std::printf("nominal: |q - q_d| = %.5f rad at %.0f s, spent %.4f J of %.4f J, depleted: %s, passivity "
              "violations: %zu\n",
              error_rad, kDurationS, gated.spent_j, e0_j, gated.depleted ? "yes" : "no", gated.violations);
  ok = ok && error_rad < 1e-3 && !gated.depleted && gated.violations == 0;

  // 3. Destabilising, without and with the tank.
  const RunResult unbounded = run("destabilising controller (kd = -0.2 N·m·s/rad), no tank", destabilising,
                                  std::nullopt, false, true);
  const RunResult bounded = run("destabilising controller (kd = -0.2 N·m·s/rad), gated by the same tank",
                                destabilising, make_tank(e0_j), true, true);
  // What the tank guarantees: the arm's energy never exceeds E(0) + ê, the energy that left the tank; ê exceeds
  // e0 only by the energy of the period in which the tank ran empty (the gate acts at the start of a period).
  const double bound_j = bounded.initial_energy_j + bounded.spent_j;
  std::printf("destabilising without the tank: arm energy %.1f J at %.0f s (peak %.1f J)\n", unbounded.final_energy_j,
              kDurationS, unbounded.peak_energy_j);
  std::printf("destabilising with the tank: peak arm energy %.4f J <= E(0) + spent = %.4f J: %s (e0 = %.4f J, "
              "last period's overshoot %.4f J, max residual %.2e J, passivity violations: %zu)\n",
              bounded.peak_energy_j, bound_j, bounded.peak_energy_j <= bound_j ? "bounded" : "NOT BOUNDED", e0_j,
              bounded.spent_j - e0_j, bounded.max_residual_j, bounded.violations);
  ok = ok && unbounded.peak_energy_j > 10.0 * bound_j && bounded.peak_energy_j <= bound_j && bounded.violations == 0;

  // 4. A lost encoder reading (NaN) at t = 2 s: the update refuses it and latches the fault, and from the next
  //    period on the gate passes nothing (+0.0) until reset(). The interval with the bad reading cannot be
  //    accounted, so the passivity check is not asked of this run.
  const int glitch_period = static_cast<int>(std::lround(2.0 / kControlPeriodS));
  const RunResult glitch = run("", nominal, make_tank(e0_j), true, false, glitch_period);
  std::printf("encoder glitch at t = %.1f s: tank fault %s in period %d, zero torque from then on: %s\n",
              glitch_period * kControlPeriodS, std::string(etank::tank::to_string(glitch.fault)).c_str(),
              glitch.fault_period, glitch.zero_torque_after_fault ? "yes" : "NO");
  ok = ok && glitch.fault == etank::tank::TickStatus::fault_nonfinite_position &&
       glitch.fault_period == glitch_period && glitch.zero_torque_after_fault;

  std::printf("%s\n", ok ? "all checks passed" : "CHECK FAILED");
  return ok ? 0 : 1;
}
