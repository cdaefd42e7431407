#include "tank/energy_books.hpp"

#include <stdexcept>
#include <string>

namespace etank::tank {

void EnergyBooks::overflow() { throw std::overflow_error("energy books: more than 2^62 J booked in one episode"); }

void EnergyBooks::refuse(double energy_j) {
  throw std::overflow_error("energy books: cannot book " + std::to_string(energy_j) +
                            " J (must be finite, >= 0 and <= 2^62 J)");
}

}  // namespace etank::tank
