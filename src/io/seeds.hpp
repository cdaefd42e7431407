#pragma once
// Independent random streams from one user seed: splitmix64 (Steele, Lea, Flood 2014), the finaliser that
// std::mt19937_64 users commonly seed from. Seeds are always passed explicitly; nothing here has state.
#include <cstdint>

namespace etank::io {

inline constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += kGoldenGamma;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Seed of stream `stream` derived from `seed` (stream 0 = splitmix64(seed)).
inline std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(seed + kGoldenGamma * stream);
}

}  // namespace etank::io
