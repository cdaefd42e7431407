// libFuzzer entry for fuzz/force_field_harness.hpp.
#include <cstdint>

#include "fuzz/force_field_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  return etank::fuzzing::run_or_abort([&] { etank::fuzzing::check_force_field_input(input); });
}
