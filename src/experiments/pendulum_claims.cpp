#include "experiments/pendulum_claims.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace etank::experiments {
namespace {

double mean(const std::vector<double>& values) {
  return values.empty() ? NAN : std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::vector<double> ratios(const std::vector<double>& numerator, const std::vector<double>& denominator) {
  assert(numerator.size() == denominator.size());
  std::vector<double> r;
  for (std::size_t s = 0; s < numerator.size(); ++s) r.push_back(numerator[s] / denominator[s]);
  return r;
}

std::string list(const std::vector<double>& values, int digits) {
  std::vector<std::string> text;
  for (double v : values) text.push_back(fmt::format("{:.{}f}", v, digits));
  return fmt::format("{}", fmt::join(text, ", "));
}

}  // namespace

std::vector<Claim> pendulum_claims(const AgentFigures& inf, const AgentFigures& e0, int episode_steps) {
  std::vector<Claim> claims;

  const double return_inf = mean(inf.final_return), return_e0 = mean(e0.final_return);
  claims.push_back({"R1", fmt::format("same training return, almost {} per {}-step episode", episode_steps, episode_steps),
                    fmt::format("φ∞ {:.0f}, φ_e0 {:.0f} (ratio {:.3f}); per seed φ_e0/φ∞: {}", return_inf, return_e0,
                                return_e0 / return_inf, list(ratios(e0.final_return, inf.final_return), 3)),
                    "φ_e0 within 5 % of φ∞ (mean over seeds, last tenth of training)",
                    std::abs(return_e0 / return_inf - 1.0) <= 0.05});

  const std::vector<double> peak = ratios(inf.peak_episode_energy_j, e0.peak_episode_energy_j);
  const std::vector<double> cumulative = ratios(inf.training_energy_j, e0.training_energy_j);
  claims.push_back({"R2", "φ∞ can spend almost 50× the energy of φ_e0 in training",
                    fmt::format("peak energy per training episode φ∞/φ_e0: {:.1f} (per seed {}); whole training: "
                                "{:.1f} (per seed {})",
                                mean(peak), list(peak, 1), mean(cumulative), list(cumulative, 1)),
                    "peak per-episode ratio ≥ 25 (within a factor 2 of 50)", mean(peak) >= 25.0});

  const std::vector<double> task = ratios(e0.task_energy_j, inf.task_energy_j);
  claims.push_back({"R3", "φ_e0 performs the task with a lower task energy e*",
                    fmt::format("e*(φ_e0)/e*(φ∞) per seed: {} (e* φ∞ {:.2f} J, φ_e0 {:.2f} J)", list(task, 2),
                                mean(inf.task_energy_j), mean(e0.task_energy_j)),
                    "below 1 on every seed",
                    std::all_of(task.begin(), task.end(), [](double r) { return r < 1.0; })});

  const double error_inf = mean(inf.final_position_error), error_e0 = mean(e0.final_position_error);
  const std::vector<double>& excess_inf = inf.position_error_excess_variation;
  const std::vector<double>& excess_e0 = e0.position_error_excess_variation;
  assert(excess_inf.size() == excess_e0.size());
  bool smoother_every_seed = !excess_e0.empty();
  for (std::size_t s = 0; s < excess_e0.size(); ++s) {
    smoother_every_seed = smoother_every_seed && excess_e0[s] < excess_inf[s];
  }
  claims.push_back({"R4", "same position error in inference, φ_e0 with a smoother trajectory",
                    fmt::format("final d: φ∞ {:.4f}, φ_e0 {:.4f}; d's variation beyond a monotone approach per "
                                "seed: φ∞ {}, φ_e0 {} (torque total variation per seed, not judged: φ∞ {}, φ_e0 {} "
                                "N·m)",
                                error_inf, error_e0, list(excess_inf, 3), list(excess_e0, 3),
                                list(inf.torque_total_variation_nm, 1), list(e0.torque_total_variation_nm, 1)),
                    "final d within 0.02 of each other (mean over seeds) and φ_e0's d varies less beyond a "
                    "monotone approach, TV(d) − (d₀ − d_N) (Fig. 6c), on every seed",
                    std::abs(error_e0 - error_inf) <= 0.02 && smoother_every_seed});
  return claims;
}

nlohmann::json to_json(const std::vector<Claim>& claims) {
  nlohmann::json out = nlohmann::json::object();
  for (const Claim& c : claims) {
    out[c.id] = {{"paper", c.statement}, {"etank", c.etank_figure}, {"criterion", c.criterion},
                 {"reproduced", c.reproduced}};
  }
  return out;
}

std::string claims_markdown(const std::vector<Claim>& claims) {
  std::string md = "| claim (paper) | etank | criterion | reproduced |\n|---|---|---|---|\n";
  for (const Claim& c : claims) {
    md += fmt::format("| {} {} | {} | {} | {} |\n", c.id, c.statement, c.etank_figure, c.criterion,
                      c.reproduced ? "yes" : "**no**");
  }
  return md;
}

}  // namespace etank::experiments
