#pragma once
// The paper's four claims about Fig. 6, each beside etank's figure and a stated criterion, so that a study
// says plainly which claims it reproduces:
//   R1  both agents converge to the same training return ("almost 2500" per 2500-step episode)
//   R2  φ∞ "can arrive to spend a level of energy that is almost 50 times greater" than φ_e0 in training
//   R3  φ_e0 learns the task with a lower task energy e* than φ∞
//   R4  both reach the same position error in inference, φ_e0 with a smoother trajectory
// A claim about the learned policy (R3, R4's smoothness) must hold on every seed: one seed is one draw.
// R4's "trajectory" is Fig. 6c's, the position error d_k over time; its smoothness is judged by how far d moves
// beyond a monotone approach. The torque's variation is reported beside it (a controller engineer's
// smoothness, not the paper's words).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace etank::experiments {

// What the claims are computed from, per seed (same seed order for both agents).
struct AgentFigures {
  std::vector<double> final_return;          // mean epoch return over the last tenth of training
  std::vector<double> peak_episode_energy_j; // largest mean ê per training episode over the epochs
  std::vector<double> training_energy_j;     // energy that left the tank over the whole training
  std::vector<double> task_energy_j;         // e*: max ê_N over the inference episodes
  std::vector<double> final_position_error;  // d over the last 50 inference steps
  std::vector<double> torque_total_variation_nm;        // Σ_k |τ_{k+1} − τ_k| per inference episode [N·m]
  std::vector<double> position_error_excess_variation;  // TV(d) − (d_0 − d_N) per inference episode
};

struct Claim {
  std::string id, statement, etank_figure, criterion;
  bool reproduced = false;
};

std::vector<Claim> pendulum_claims(const AgentFigures& phi_inf, const AgentFigures& phi_e0, int episode_steps);
nlohmann::json to_json(const std::vector<Claim>& claims);
std::string claims_markdown(const std::vector<Claim>& claims);  // a table: claim | etank | criterion | verdict

}  // namespace etank::experiments
