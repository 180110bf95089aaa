// Seeded random numbers whose streams are fully specified (MT19937-64, the engine
// std::mt19937_64 names, plus our own transforms), so the same seed gives the same numbers with
// any standard library. There is no global generator: every function that needs randomness
// takes an Rng&.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace imitate {

/// MT19937-64 (Matsumoto and Nishimura's 64-bit Mersenne Twister; the same sequence as
/// std::mt19937_64 for the same seed, which a test checks). Our own so that its state refill
/// and tempering run as loops the compiler vectorises on plain x86-64 (SSE2), a whole block of
/// outputs at a time: about 3x the throughput of libstdc++'s engine there.
class Mt19937_64 {
 public:
  static constexpr int kStateSize = 312;
  explicit Mt19937_64(std::uint64_t seed);
  std::uint64_t operator()() {
    if (index_ >= kStateSize) refill();
    return out_[index_++];
  }

 private:
  void refill();
  std::uint64_t state_[kStateSize];
  std::uint64_t out_[kStateSize];  // the tempered outputs of the current state
  int index_;
};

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
  /// out[0..count) = `count` calls of normal(), bit for bit, in order: the uniforms are drawn in
  /// short blocks and transformed afterwards, so that the transforms overlap. Allocation-free.
  void normals(double* out, std::size_t count);
  /// Advances the stream exactly as `count` calls of normal() would (the same engine outputs,
  /// including Box-Muller's redraw of a zero first uniform) without computing the values.
  void skipNormals(std::size_t count);

 private:
  Mt19937_64 engine_;
  std::uint64_t seed_;
};

/// A well-mixed 64-bit value from a base seed and a label (splitmix64 over FNV-1a of the label),
/// used to derive independent per-cell and per-purpose seeds.
std::uint64_t deriveSeed(std::uint64_t base, std::string_view label);
std::uint64_t deriveSeed(std::uint64_t base, std::uint64_t index);

}  // namespace imitate
