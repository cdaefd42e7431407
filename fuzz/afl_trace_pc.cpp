// Coverage for afl-fuzz from GCC's own instrumentation, for the AFL++ build (fuzz/afl.cmake).
// Debian 12's afl++ 4.04c-4 GCC plugin was built against gcc 12.2.0-14 and refuses the installed
// 12.2.0-14+deb12u1 ("GCC and plugin have incompatible versions, expected GCC 12.2.0, is 12.2.0"), so
// afl-g++-fast cannot compile anything here. Instead every etank library is compiled with
// -fsanitize-coverage=trace-pc (GCC calls __sanitizer_cov_trace_pc at the start of every basic block), and
// this callback hands a 16-bit id of the block to AFL++'s runtime (/usr/lib/afl/afl-compiler-rt.o), whose
// __afl_trace does what the plugin's out-of-line mode does: map[prev ^ id]++, prev = id >> 1 (AFL's edges).
// The id is a hash of the block's address relative to this function, so it is the same in every fork.
#include <cstdint>

extern "C" void __afl_trace(std::uint32_t location);  // afl-compiler-rt.o

extern "C" __attribute__((no_sanitize_coverage, no_sanitize_address)) void __sanitizer_cov_trace_pc() {
  const auto block = reinterpret_cast<std::uintptr_t>(__builtin_return_address(0)) -
                     reinterpret_cast<std::uintptr_t>(&__sanitizer_cov_trace_pc);
  // Fibonacci hashing to the top 16 bits: AFL++ 4.04c's map (MAP_SIZE) has 65536 entries.
  __afl_trace(static_cast<std::uint32_t>((static_cast<std::uint64_t>(block) * 0x9E3779B97F4A7C15ull) >> 48));
}
