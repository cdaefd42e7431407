// libFuzzer entry for fuzz/policy_spec_harness.hpp.
#include <cstdint>

#include "fuzz/policy_spec_harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  return etank::fuzzing::run_or_abort([&] { etank::fuzzing::check_policy_spec_input(input); });
}
