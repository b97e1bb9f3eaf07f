#pragma once
// The random numbers of the RANSAC engine: splitmix64, small, fast, and the
// same sequence on every platform (the standard distributions are not
// specified bit for bit), so a seed gives the same model everywhere.
#include <cstdint>

namespace wb::geometry {

struct RansacRng {
  std::uint64_t state;
  explicit RansacRng(std::uint64_t seed) : state(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n) for n < 2^32 (Lemire's multiply-shift; bias < n / 2^32).
  std::uint32_t below(std::uint32_t n) { return std::uint32_t(((next() >> 32) * std::uint64_t(n)) >> 32); }
};

}  // namespace wb::geometry
