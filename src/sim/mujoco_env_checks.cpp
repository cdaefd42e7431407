// MujocoEnv's checks at construction, of the model against the tank: which joints it accounts and whether the
// actuators drive them so that zero control means zero torque, the tank ports against the task's joint
// groups, and the actuators a scaling gate needs. Each refusal is one UserError naming the actuator, port or
// joint group. The stepping loop is in mujoco_env.cpp.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <string>

#include "io/error.hpp"
#include "sim/mujoco_env.hpp"

namespace etank::sim {
namespace {

// A NaN with a payload no arithmetic produces: an entry still holding it was not written.
constexpr std::uint64_t kUnwrittenBits = 0x7ff8'e7a4'c0de'0001ULL;

bool unwritten(double value) { return std::bit_cast<std::uint64_t>(value) == kUnwrittenBits; }

// Runs `write` on the first `declared` entries of `buffer` (prefilled with the marker) and names the first
// shortfall or overrun.
template <typename Write>
void check_writes(std::span<double> buffer, std::size_t declared, const std::string& task, const char* method,
                  const char* what, Write write) {
  std::fill(buffer.begin(), buffer.end(), std::bit_cast<double>(kUnwrittenBits));
  write(buffer.first(declared));
  const auto first_unwritten = std::find_if(buffer.begin(), buffer.begin() + declared, unwritten);
  if (first_unwritten != buffer.begin() + declared) {
    throw UserError(fmt::format("task '{}': {} left {} {} unwritten; its TaskSpec declares {} (fix the spec or the "
                                "method)",
                                task, method, what, first_unwritten - buffer.begin(), declared));
  }
  const auto overrun = std::find_if_not(buffer.begin() + declared, buffer.end(), unwritten);
  if (overrun != buffer.end()) {
    throw UserError(fmt::format("task '{}': {} wrote {} {}, past the {} its TaskSpec declares (fix the spec or the "
                                "method)",
                                task, method, what, overrun - buffer.begin(), declared));
  }
}

const char* actuator_name(const mjModel& model, int actuator) {
  const char* name = mj_id2name(&model, mjOBJ_ACTUATOR, actuator);
  return name != nullptr ? name : "(unnamed)";
}

}  // namespace

// Collects the accounted joints and refuses actuators the gate could not switch off exactly.
void MujocoEnv::collect_accounted_joints() {
  for (int a = 0; a < model_->nu; ++a) {
    if (model_->actuator_trntype[a] != mjTRN_JOINT) {
      throw UserError(
          fmt::format("actuator '{}' does not drive a joint directly; the tank accounts joint "
                      "torques, so only joint transmissions are supported",
                      actuator_name(*model_, a)));
    }
    if (model_->actuator_dyntype[a] != mjDYN_NONE || model_->actuator_biastype[a] != mjBIAS_NONE) {
      throw UserError(
          fmt::format("actuator '{}' has activation dynamics or a bias term, so zero control "
                      "would not mean zero torque (the tank gate needs that): use a motor",
                      actuator_name(*model_, a)));
    }
    const int joint = model_->actuator_trnid[2 * a];
    const int type = model_->jnt_type[joint];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      throw UserError(
          fmt::format("actuator '{}' drives a ball or free joint; only hinge and slide joints "
                      "are supported",
                      actuator_name(*model_, a)));
    }
    const int dof = model_->jnt_dofadr[joint];
    const auto found = std::find(accounted_dofs_.begin(), accounted_dofs_.end(), dof);
    actuator_joint_.push_back(static_cast<int>(found - accounted_dofs_.begin()));
    if (found == accounted_dofs_.end()) {
      accounted_dofs_.push_back(dof);
      accounted_qpos_.push_back(model_->jnt_qposadr[joint]);
    }
  }
}

// The ports must be the task's joint groups, each once, in the task's order, with its joint count: a port
// is then exactly a slice of the accounted joints (the tank's torque vector), and a typo or a stale count
// is one line naming it rather than energy booked to the wrong joints.
void MujocoEnv::check_tank_ports(const std::vector<tank::TankPort>& ports, const TaskSpec& task) const {
  const std::string& env = task.name;
  const std::vector<JointGroup>& groups = task.joint_groups;
  auto listing = [&] {
    std::string text;
    for (const JointGroup& group : groups) {
      text += fmt::format("{}{}:{}", text.empty() ? "" : ",", group.name, group.joints.size());
    }
    return text;
  };
  if (groups.empty()) {
    throw UserError(fmt::format("tank ports {}: environment '{}' has no joint groups to give a port",
                                tank::to_string(ports), env));
  }
  // The task's own declaration, checked against its model: each group a consecutive slice of the accounted
  // joints, in order (a custom --model file may have other joints).
  std::size_t next = 0;
  for (const JointGroup& group : groups) {
    for (const std::string& joint_name : group.joints) {
      const int joint = mj_name2id(model_.get(), mjOBJ_JOINT, joint_name.c_str());
      const int dof = joint >= 0 ? model_->jnt_dofadr[joint] : -1;
      if (next >= accounted_dofs_.size() || accounted_dofs_[next] != dof) {
        throw UserError(fmt::format("tank ports: joint group '{}' of environment '{}' names joint '{}', which is "
                                    "not actuated joint {} of its model",
                                    group.name, env, joint_name, next));
      }
      ++next;
    }
  }
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const tank::TankPort& port = ports[i];
    const auto named = std::find_if(groups.begin(), groups.end(), [&](const JointGroup& g) { return g.name == port.name; });
    if (named == groups.end()) {
      throw UserError(fmt::format("tank port '{}': environment '{}' has no joint group of that name (its ports: {})",
                                  port.name, env, listing()));
    }
    if (i >= groups.size() || groups[i].name != port.name) {
      throw UserError(fmt::format("tank port '{}' is out of order: environment '{}' takes its ports in the order {}",
                                  port.name, env, listing()));
    }
    if (port.dofs != named->joints.size()) {
      throw UserError(fmt::format("tank port '{}:{}': group '{}' of environment '{}' has {} joints ({})", port.name,
                                  port.dofs, port.name, env, named->joints.size(), fmt::join(named->joints, ", ")));
    }
  }
  if (ports.size() < groups.size()) {
    throw UserError(fmt::format("tank ports {} leave group '{}' of environment '{}' unaccounted: list every group, "
                                "in order ({})",
                                tank::to_string(ports), groups[ports.size()].name, env, listing()));
  }
  if (next != accounted_dofs_.size()) {
    throw UserError(fmt::format("tank ports: the joint groups of environment '{}' cover {} of its {} actuated joints",
                                env, next, accounted_dofs_.size()));
  }
}

// A spec that disagrees with its methods would hand a learner garbage (an unwritten component) or overwrite
// memory (a component past the end); checked at every reset, where a step's cost does not matter.
void MujocoEnv::check_task_writes() {
  check_writes(write_check_, observation_.size(), spec_.name, "observe", "observation component",
               [&](std::span<double> out) { observe(*data_, out); });
  check_writes(write_check_, metrics_.size(), spec_.name, "compute_metrics", "metric",
               [&](std::span<double> out) { compute_metrics(*data_, out); });
}

// A scaling gate needs the torque as a linear function of the control: a fixed gain (motors).
void MujocoEnv::check_shaped_gate_actuators() const {
  for (int a = 0; a < model_->nu; ++a) {
    if (model_->actuator_gaintype[a] != mjGAIN_FIXED || model_->actuator_gainprm[a * mjNGAIN] == 0.0) {
      throw UserError(
          fmt::format("actuator '{}' has no fixed non-zero gain: a smooth tank band or power limit scales "
                      "the torque through the control, which needs torque = gain · control (use a motor)",
                      actuator_name(*model_, a)));
    }
  }
}

}  // namespace etank::sim
