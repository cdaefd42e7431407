#pragma once
// Mutations of a checkpoint input for the GCC side, where libFuzzer cannot run (libtorch's headers do not
// build with clang 14 here): truncations, byte flips, byte insertions and part swaps, drawn from a seeded
// generator so a failing mutation is replayable from its index.
#include <random>
#include <string>

namespace etank::fuzzing {

inline std::string mutate_checkpoint_input(const std::string& seed, std::uint64_t mutation_index) {
  std::mt19937_64 rng(0x5EEDull * 1000003ull + mutation_index);
  std::string input = seed;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int edit = 0; edit < edits && !input.empty(); ++edit) {
    const std::size_t at = rng() % input.size();
    switch (rng() % 5) {
      case 0: input.resize(at); break;                                           // truncate
      case 1: input[at] = static_cast<char>(input[at] ^ (1u << (rng() % 8))); break;  // flip a bit
      case 2: input[at] = static_cast<char>(rng()); break;                      // overwrite a byte
      case 3: input.insert(at, 1 + rng() % 8, static_cast<char>(rng())); break;  // insert bytes
      default: input.erase(at, 1 + rng() % 16); break;                           // delete bytes
    }
  }
  return input;
}

}  // namespace etank::fuzzing
