#pragma once
// Checks the sampled PBC objective (eq:passivityEnvDisc) step by step:
//   r_k = (𝓔_{k+1} − 𝓔_k) − W_k  <=  0,   with 𝓔_k = E_k + e_k
// where E_k is the mechanical energy of the plant (kinetic + potential) [J], e_k the tank level [J] and
// W_k the work the s-environment injected through its port (F, ẋ) over the interval [J].
// In exact arithmetic the theorem gives r_k = −R_{k+1} − (refused refill) <= 0; in simulation r_k carries
// the integrator's error, so a step counts as a violation only above a tolerance.
#include <cstddef>

namespace etank::tank {

/// The residuals of one episode. Never allocates; only the constructor throws.
class PassivityMonitor {
 public:
  /// \throws std::invalid_argument unless tolerance_j [J] is finite and >= 0.
  explicit PassivityMonitor(double tolerance_j);

  /// Records one interval: storages 𝓔_k and 𝓔_{k+1} [J] and the port work W_k [J].
  /// \return its residual r_k [J]. A NaN residual counts as a violation and sticks in the maximum.
  double record(double storage_before_j, double storage_after_j, double port_work_j);

  double max_residual_j() const { return max_residual_j_; }  ///< [J]; -inf before the first record; NaN sticks
  std::size_t violations() const { return violations_; }     ///< steps with r_k > tolerance
  std::size_t steps() const { return steps_; }               ///< intervals recorded
  double tolerance_j() const { return tolerance_j_; }        ///< [J]
  void reset();                                              ///< a new episode; keeps the tolerance

 private:
  double tolerance_j_;
  double max_residual_j_;
  std::size_t violations_ = 0;
  std::size_t steps_ = 0;
};

}  // namespace etank::tank
