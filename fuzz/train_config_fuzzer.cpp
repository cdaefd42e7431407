// libFuzzer entry for fuzz/train_config_harness.hpp.
#include <cstdint>

#include "fuzz/train_config_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  return etank::fuzzing::run_or_abort([&] { etank::fuzzing::check_train_config_input(input); });
}
