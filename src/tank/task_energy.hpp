#pragma once
// Task energy e* (eq:taskenergy): with the no_refill rule ê_k never decreases, so the energy a policy needs
// for one episode is ê_N, and the task energy of a policy is the largest ê_N seen over a set of episodes run
// without the tank gate (the paper uses 100). Sec. IV-A: initialise the tank "slightly above" e* so that a
// depletion flags an abnormal run.
#include <cstddef>
#include <vector>

namespace etank::tank {

/// e* over a set of episodes. Keeps one double per episode (add_episode may allocate; it is called once per
/// episode, not per step).
class TaskEnergyEstimator {
 public:
  /// Records one episode's energy spent ê_N [J]. \throws std::invalid_argument if negative or non-finite.
  void add_episode(double energy_spent_j);

  std::size_t episodes() const { return spent_j_.size(); }  ///< episodes recorded
  /// e* = max ê_N [J]. This and the two below throw std::logic_error when no episode was recorded.
  double task_energy_j() const;
  double mean_j() const;  ///< mean ê_N [J]
  double p95_j() const;   ///< 95th percentile of ê_N [J], linear interpolation between order statistics (allocates a copy)

 private:
  std::vector<double> spent_j_;  // one entry per episode, not per step
};

/// e* · (1 + relative_margin) [J]: the initial energy "slightly above e*". \throws std::invalid_argument for a
/// negative or non-finite e* or margin, or when the result is not positive (e* = 0: nothing to budget).
double initial_energy_above(double task_energy_j, double relative_margin);

}  // namespace etank::tank
