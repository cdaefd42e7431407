#pragma once
// The files a rollout leaves behind (column names are part of the interface, see issue 3):
//   episodes.csv  episode, seed, steps, return, energy_spent, [energy_spent_<port>...,] tank_final, depleted,
//                 depletion_step, terminated, truncated, max_passivity_residual, max_mech_energy, mean_<metric>...
//   steps.csv     episode, step, t, reward, delta_e, tank, energy_spent, [energy_spent_<port>...,] mech_energy,
//                 port_work, passivity_residual, q_0.., qdot_0.., tau_0.. (q after the step, tau the mean joint
//                 torque applied during it, one column per accounted joint)
//   summary.json  the arguments, episode count, returns, e* estimate, depletions, largest residual, and with
//                 named ports "tank_ports": {<port>: {mean_energy_spent_j, max_energy_spent_j}}
// energy_spent_<port> (one per named tank port, in the tank's order) appear only for a tank with ports.
// Energies in J, torques in N·m (or N), angles in rad, time in s.
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "core/env.hpp"
#include "experiments/rollout.hpp"
#include "io/csv.hpp"

namespace etank::experiments {

void write_episodes_csv(std::ostream& out, const RolloutResult& result);

class StepsCsvSink final : public StepSink {
 public:
  StepsCsvSink(std::ostream& out, const core::EnvSpec& spec);
  void on_step(const StepRecord& record) override;

 private:
  io::CsvWriter csv_;
};

nlohmann::json summary_json(const RolloutResult& result, const nlohmann::json& arguments);

}  // namespace etank::experiments
