#include "tank/energy_window.hpp"

#include <cmath>
#include <stdexcept>

namespace etank::tank {

EnergyWindow::EnergyWindow(std::size_t window_intervals) : prefix_(window_intervals + 1, 0.0) {
  if (window_intervals < 1) throw std::invalid_argument("energy window: at least one interval is needed");
}

double EnergyWindow::add(double delta_e_j) noexcept {
  const std::size_t ring = prefix_.size();
  const double before = prefix_[count_ % ring];  // P_{k−1}
  ++count_;
  const double now = before + delta_e_j;          // P_k
  prefix_[count_ % ring] = now;
  // The window's start: P_{k−N}, or 0 while fewer than N intervals have been booked.
  const double start = count_ >= ring - 1 ? prefix_[(count_ + 1) % ring] : 0.0;
  const double window_j = now - start;
  if (std::isnan(window_j) || std::isnan(max_j_)) {
    max_j_ = std::nan("");
  } else if (window_j > max_j_) {
    max_j_ = window_j;
  }
  return window_j;
}

void EnergyWindow::reset() noexcept {
  count_ = 0;
  prefix_[0] = 0.0;
}

}  // namespace etank::tank
