#pragma once
// Task energy e* (eq:taskenergy): with the no_refill rule ê_k never decreases, so the energy a policy needs
// for one episode is ê_N, and the task energy of a policy is the largest ê_N seen over a set of episodes run
// without the tank gate (the paper uses 100). Sec. IV-A: initialise the tank "slightly above" e* so that a
// depletion flags an abnormal run.
#include <cstddef>
#include <vector>

namespace etank::tank {

class TaskEnergyEstimator {
 public:
  // Records one episode's energy spent ê_N [J]; throws std::invalid_argument if negative or non-finite.
  void add_episode(double energy_spent_j);

  std::size_t episodes() const { return spent_j_.size(); }
  // All three throw std::logic_error when no episode was recorded.
  double task_energy_j() const;  // e* = max ê_N
  double mean_j() const;
  double p95_j() const;          // 95th percentile, linear interpolation between order statistics

 private:
  std::vector<double> spent_j_;  // one entry per episode, not per step
};

// e* · (1 + relative_margin): the initial energy "slightly above e*". Throws std::invalid_argument for a
// negative or non-finite e* or margin, or when the result is not positive (e* = 0: nothing to budget).
double initial_energy_above(double task_energy_j, double relative_margin);

}  // namespace etank::tank
