// Seeded random numbers whose streams are fully specified (std::mt19937_64 plus our own
// transforms), so the same seed gives the same numbers with any standard library. There is no
// global generator: every function that needs randomness takes an Rng&.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace imitate {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed), seed_(seed) {}
  std::uint64_t seed() const { return seed_; }
  std::uint64_t next() { return engine_(); }
  /// Uniform on [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal by the Box-Muller transform (no cached second value, so a stream position
  /// depends only on how many draws came before).
  double normal();

 private:
  std::mt19937_64 engine_;
  std::uint64_t seed_;
};

/// A well-mixed 64-bit value from a base seed and a label (splitmix64 over FNV-1a of the label),
/// used to derive independent per-cell and per-purpose seeds.
std::uint64_t deriveSeed(std::uint64_t base, std::string_view label);
std::uint64_t deriveSeed(std::uint64_t base, std::uint64_t index);

}  // namespace imitate
