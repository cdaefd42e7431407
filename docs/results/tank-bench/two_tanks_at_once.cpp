// Is the limited two-port tick bound by its dependency path or by its instruction count? One tank's ticks, or
// two independent tanks' ticks in the same loop (README.md, fourth round): a path-bound tick overlaps with
// the other tank's, a count-bound one does not and takes twice as long. The bench's two-port config.
//   g++ -O3 -DNDEBUG -std=c++20 -fno-semantic-interposition -Isrc docs/results/tank-bench/two_tanks_at_once.cpp \
//       src/tank/*.cpp -o /tmp/two_tanks && /tmp/two_tanks 20000000 1 && /tmp/two_tanks 20000000 2
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "tank/multi_port_tank.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s TICKS TANKS(1|2)\n", argv[0]);
    return 2;
  }
  const long ticks = std::atol(argv[1]);
  const bool two = std::atoi(argv[2]) == 2;
  etank::tank::TankConfig config;
  config.initial_energy_j = 1e300;
  config.power_limit_w = 1e-3;
  etank::tank::MultiPortTank first(config, {{"arm", 6, 1e-3}, {"gripper", 1, 1e-3}});
  etank::tank::MultiPortTank second(config, {{"arm", 6, 1e-3}, {"gripper", 1, 1e-3}});
  std::vector<double> w(7, 0.5), w_bar(7), w_bar_second(7), qdot(7, 0.01), dq(7, 0.0001);
  double net_j = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < ticks; ++i) {
    first.gate(w, qdot, w_bar);
    net_j += first.update_with_displacement(w_bar, dq);
    if (two) {
      second.gate(w, qdot, w_bar_second);
      net_j += second.update_with_displacement(w_bar_second, dq);
    }
    asm volatile("" ::: "memory");
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d tank(s): %.2f ns per loop iteration (net %.3g J)\n", two ? 2 : 1, ns / ticks, net_j);
  return 0;
}
