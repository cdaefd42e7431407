#pragma once
// A transducer turns the agent's normalised action into actuator controls, once per physics substep —
// where a real robot's torque loop would run. It sees the state at the start of the substep: MuJoCo's
// position and velocity stages are already computed (qpos, qvel, qfrc_bias, site poses are current), so a
// state-feedback transducer (e.g. the Door's joint-velocity P controller, τ = kp(q̇_d − q̇) + gravity
// compensation) reads them directly. The controls are then held constant over the substep (also across the
// RK4 stages), which is the sample-and-hold assumption of the tank's exact energy (eq:defek).
#include <mujoco/mujoco.h>

#include <cstddef>
#include <span>

namespace etank::sim {

class Transducer {
 public:
  virtual ~Transducer() = default;
  virtual std::size_t action_size() const = 0;
  // Writes model.nu actuator controls for this substep. Must not allocate (called at the physics rate).
  virtual void compute_controls(const mjModel& model, const mjData& data, std::span<const double> action,
                                std::span<double> ctrl) = 0;
  // Called at every environment reset, before the first substep: a transducer with memory (an integral term,
  // a gripper command integrated over substeps) starts each episode afresh. Stateless ones need nothing.
  virtual void reset() {}
};

// action → ctrl one to one: the normalised action is the actuator control, and MuJoCo applies gear,
// ctrlrange and forcerange (so for the Pendulum's motor, torque = 5 N·m · action).
class IdentityTransducer final : public Transducer {
 public:
  explicit IdentityTransducer(std::size_t actuator_count) : actuator_count_(actuator_count) {}
  std::size_t action_size() const override { return actuator_count_; }
  void compute_controls(const mjModel& model, const mjData& data, std::span<const double> action,
                        std::span<double> ctrl) override;

 private:
  std::size_t actuator_count_;
};

}  // namespace etank::sim
