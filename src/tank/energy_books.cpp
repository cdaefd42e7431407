#include "tank/energy_books.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace etank::tank {
namespace {

using Quanta = EnergyBooks::Quanta;
constexpr double kLargestBookedJ = 0x1p62;  // one booking; books hold up to 2⁶³ J
constexpr Quanta kBookCapacity = static_cast<Quanta>(1) << 126;

Quanta quanta_of(double energy_j, bool round_up) {
  if (!(energy_j >= 0.0 && energy_j <= kLargestBookedJ)) {
    throw std::overflow_error("energy books: cannot book " + std::to_string(energy_j) +
                              " J (must be finite, >= 0 and <= 2^62 J)");
  }
  const double scaled = energy_j * EnergyBooks::kQuantaPerJoule;  // exact: a power of two
  const double whole = round_up ? std::ceil(scaled) : std::floor(scaled);
  return static_cast<Quanta>(whole);
}

void require_capacity(Quanta book) {
  if (book > kBookCapacity || book < -kBookCapacity) {
    throw std::overflow_error("energy books: more than 2^62 J booked in one episode");
  }
}

}  // namespace

double EnergyBooks::draw(double energy_j) {
  const Quanta q = quanta_of(energy_j, /*round_up=*/true);
  spent_ += q;
  change_ -= q;
  require_capacity(spent_);
  return to_joules(q);
}

double EnergyBooks::refill(double energy_j) {
  const Quanta q = quanta_of(energy_j, /*round_up=*/false);
  refilled_ += q;
  change_ += q;
  require_capacity(refilled_);
  return to_joules(q);
}

}  // namespace etank::tank
