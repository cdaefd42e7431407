#include "tank/task_energy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace etank::tank {

void TaskEnergyEstimator::add_episode(double energy_spent_j) {
  if (!std::isfinite(energy_spent_j) || energy_spent_j < 0.0) {
    throw std::invalid_argument("task energy: episode energy " + std::to_string(energy_spent_j) +
                                " J must be finite and >= 0");
  }
  spent_j_.push_back(energy_spent_j);
}

namespace {
void require_episodes(std::size_t n) {
  if (n == 0) throw std::logic_error("task energy: no episode recorded");
}
}  // namespace

double TaskEnergyEstimator::task_energy_j() const {
  require_episodes(spent_j_.size());
  return *std::max_element(spent_j_.begin(), spent_j_.end());
}

double TaskEnergyEstimator::mean_j() const {
  require_episodes(spent_j_.size());
  return std::accumulate(spent_j_.begin(), spent_j_.end(), 0.0) / static_cast<double>(spent_j_.size());
}

double TaskEnergyEstimator::p95_j() const {
  require_episodes(spent_j_.size());
  std::vector<double> sorted = spent_j_;
  std::sort(sorted.begin(), sorted.end());
  const double rank = 0.95 * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = rank - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

double initial_energy_above(double task_energy_j, double relative_margin) {
  if (!std::isfinite(task_energy_j) || task_energy_j < 0.0) {
    throw std::invalid_argument("task energy e* = " + std::to_string(task_energy_j) +
                                " J must be finite and >= 0");
  }
  if (!std::isfinite(relative_margin) || relative_margin < 0.0) {
    throw std::invalid_argument("task energy margin " + std::to_string(relative_margin) +
                                " must be finite and >= 0");
  }
  const double e0 = task_energy_j * (1.0 + relative_margin);
  if (!(e0 > 0.0)) {
    throw std::invalid_argument("task energy e* is 0 J: the policy spent no energy, there is no budget to set");
  }
  return e0;
}

}  // namespace etank::tank
