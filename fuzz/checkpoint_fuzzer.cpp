// libFuzzer entry for the checkpoint loader (fuzz/checkpoint_harness.hpp).
// ETANK_FUZZ_WRITE_SEED=FILE writes a seed input from a real save_checkpoint and exits: scripts/fuzz uses it
// to refresh fuzz/corpus/checkpoint/ when the checkpoint format changes.
#include <cstdint>
#include <cstdlib>

#include "fuzz/checkpoint_harness.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* seed_path = std::getenv("ETANK_FUZZ_WRITE_SEED")) {
    etank::fuzzing::write_bytes(seed_path, etank::fuzzing::checkpoint_seed_input());
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  return etank::fuzzing::run_or_abort([&] { etank::fuzzing::check_checkpoint_input(input); });
}
