#pragma once
// The environment contract (Gymnasium semantics, kept tiny):
//   reset(seed)  → observation, info
//   step(action) → observation, reward, terminated, truncated, info
// terminated = a true terminal state (no bootstrapping from it); truncated = the episode was cut (time limit).
//
// Actions are normalised to [-1, 1]^A; the environment's transducer turns them into joint torques at the
// physics rate. Spans in the results point into buffers the environment owns: they stay valid until the next
// reset()/step() call, so a step allocates nothing.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace etank::core {

struct EnvSpec {
  std::string name;
  std::size_t observation_size = 0;
  std::size_t action_size = 0;                   // every action component lies in [-1, 1]
  double reward_min = 0.0;                       // bounds of one step's reward
  double reward_max = 1.0;
  double physics_dt_s = 0.0;                     // MuJoCo timestep
  double control_dt_s = 0.0;                     // agent step = control_dt_s / physics_dt_s substeps
  int max_episode_steps = 0;                     // time limit, in agent steps
  std::size_t joint_count = 0;                   // actuated joints the tank accounts
  std::vector<std::string> tank_port_names;      // the tank's named ports, in order (empty: a plain tank)
  std::vector<std::string> metric_names;         // task metrics reported per step, e.g. "position_error"
};

// Energy and diagnostics of one agent step. Energies in joules.
struct StepInfo {
  static constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();
  double delta_e_j = 0.0;                        // energy that left the tank in this step (sum of substeps)
  double tank_level_j = 0.0;                     // e_{k+1}
  double energy_spent_j = 0.0;                   // ê_{k+1}, since the last reset
  std::span<const double> tank_port_spent_j;     // ê_{k+1} of each spec().tank_port_names (they add up to
                                                 // energy_spent_j exactly in the tank's books); empty if none
  bool tank_depleted = false;                    // level <= ε
  double mech_energy_j = kNotAvailable;          // E_{k+1}: MuJoCo's potential + kinetic energy
  double port_work_j = 0.0;                      // W_k: work of external wrenches (force field) in this step
  double passivity_residual_j = kNotAvailable;   // r_k = (𝓔_{k+1} − 𝓔_k) − W_k
  std::span<const double> q;                     // joint positions after the step [rad]
  std::span<const double> qdot;                  // joint velocities after the step [rad/s]
  std::span<const double> tau;                   // mean joint torque applied during the step [N·m]
  std::span<const double> metrics;               // one value per spec().metric_names
};

struct ResetResult {
  std::span<const double> observation;
  StepInfo info;
};

struct StepResult {
  std::span<const double> observation;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  StepInfo info;
};

class Env {
 public:
  virtual ~Env() = default;
  virtual const EnvSpec& spec() const = 0;
  // With a seed the environment's random stream restarts from it; without one it continues (as Gymnasium).
  virtual ResetResult reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  // Throws std::invalid_argument for a wrong-sized or non-finite action (naming the component).
  virtual StepResult step(std::span<const double> action) = 0;
  // The environment at the bottom of a stack of wrappers (Gymnasium's env.unwrapped): itself unless wrapped.
  virtual Env& unwrapped() { return *this; }
};

}  // namespace etank::core
