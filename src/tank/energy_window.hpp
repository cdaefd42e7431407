#pragma once
// The most energy a tank let out over any window of N consecutive intervals of one episode:
//   max_k Σ_{i=k−N+1..k} Δe_i   [J]
// — what an energy budget bounds (a recharging tank keeps it <= e_max + P_in·N·T). Windows shorter than N at
// the episode's start count as they are. Kept as prefix sums in a ring of N + 1 values, so a window's sum is a
// difference of two prefix sums, without the drift of a running add-and-subtract.
// Allocates only in the constructor; add() and reset() never allocate or throw.
#include <cstddef>
#include <vector>

namespace etank::tank {

class EnergyWindow {
 public:
  /// \throws std::invalid_argument unless window_intervals >= 1.
  explicit EnergyWindow(std::size_t window_intervals);

  /// Books one interval's outflow Δe [J] (>= 0 from a tank; a NaN sticks in the maximum).
  /// \return the energy over the window ending at this interval [J].
  double add(double delta_e_j) noexcept;
  void reset() noexcept;  ///< a new episode: the windows restart; the maximum is kept (see clear_max)
  void clear_max() noexcept { max_j_ = 0.0; }  ///< starts a new maximum (e.g. a new epoch)

  double max_j() const noexcept { return max_j_; }  ///< [J]; 0 before the first interval
  std::size_t window_intervals() const noexcept { return prefix_.size() - 1; }

 private:
  std::vector<double> prefix_;  // prefix sums P_{k−N..k}, P_{-1} = 0, ring-indexed by interval count
  std::size_t count_ = 0;       // intervals booked since reset()
  double max_j_ = 0.0;
};

}  // namespace etank::tank
