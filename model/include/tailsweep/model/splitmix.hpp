// SplitMix64 (Steele, Lea and Flood 2014), the one pseudo-random mixer of
// the project: per-point trim seeds and random designs both draw from it.
#pragma once

#include <cstdint>

namespace tailsweep::model {

/// The SplitMix64 output for state `x`: x advanced by the golden gamma, mixed.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// A SplitMix64 stream: next() returns the mix of the state, then advances
/// the state by the golden gamma.
struct SplitMix64 {
  std::uint64_t state;
  constexpr std::uint64_t next() {
    const std::uint64_t x = splitmix64(state);
    state += 0x9E3779B97F4A7C15ull;
    return x;
  }
  /// A uniform draw in [0, 1) from the top 53 bits.
  constexpr double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

}  // namespace tailsweep::model
