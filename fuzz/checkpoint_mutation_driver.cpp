// The checkpoint loader under seeded mutation for SECONDS (GCC + ASan/UBSan build; libFuzzer needs clang,
// whose C++20 mode cannot compile libtorch 1.13's headers here). No coverage feedback: mutations of a real
// checkpoint (fuzz/checkpoint_mutations.hpp) and of the corpus files given as further arguments.
//   checkpoint_mutation_fuzzer SECONDS [FILE...]
// Prints the executions and exits 1 with the mutation index on a finding. ETANK_FUZZ_WRITE_SEED=FILE writes
// the seed (a real save_checkpoint) to FILE instead.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/checkpoint_harness.hpp"
#include "fuzz/checkpoint_mutations.hpp"

int main(int argc, char** argv) {
  if (const char* seed_path = std::getenv("ETANK_FUZZ_WRITE_SEED")) {  // refresh fuzz/corpus/checkpoint/
    etank::fuzzing::write_bytes(seed_path, etank::fuzzing::checkpoint_seed_input());
    return 0;
  }
  const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  std::vector<std::string> seeds = {etank::fuzzing::checkpoint_seed_input()};
  for (int i = 2; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    seeds.push_back(bytes.str());
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  // ETANK_FUZZ_FIRST_MUTATION=N resumes the sequence past a finding (the mutations are numbered).
  const char* first = std::getenv("ETANK_FUZZ_FIRST_MUTATION");
  const std::uint64_t first_mutation = first ? std::strtoull(first, nullptr, 10) : 0;
  std::uint64_t executions = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    const std::uint64_t mutation = first_mutation + executions;
    const std::string& seed = seeds[mutation % seeds.size()];
    // A sanitizer report aborts the process: the last mutation printed is where it happened.
    std::fprintf(stderr, "mutation %llu\n", static_cast<unsigned long long>(mutation));
    try {
      etank::fuzzing::check_checkpoint_input(etank::fuzzing::mutate_checkpoint_input(seed, mutation));
    } catch (const etank::fuzzing::Finding& finding) {
      std::printf("finding at mutation %llu: %s\n", static_cast<unsigned long long>(mutation), finding.what());
      return 1;
    }
    ++executions;
  }
  std::printf("checkpoint mutations: %.0f s, %llu executions, no finding\n", seconds,
              static_cast<unsigned long long>(executions));
  return 0;
}
