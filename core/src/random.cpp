#include "imitate/core/random.hpp"

#include <algorithm>

#include <cmath>

namespace imitate {

namespace {
constexpr int kShift = 156;  // MT19937-64's middle word offset m
constexpr std::uint64_t kUpper = 0xFFFFFFFF80000000ull, kLower = 0x7FFFFFFFull;
constexpr std::uint64_t kMatrix = 0xB5026F5AA96619E9ull;

// One word of the state recurrence: x = upper bit of `hi` with the lower 31 of `lo`, then
// far ^ (x >> 1) ^ (odd x ? a : 0), the conditional as a mask (no 64-bit compare, which SSE2
// lacks, so the loop vectorises).
inline std::uint64_t twist(std::uint64_t hi, std::uint64_t lo, std::uint64_t far) {
  const std::uint64_t x = (hi & kUpper) | (lo & kLower);
  return far ^ (x >> 1) ^ ((0u - (x & 1u)) & kMatrix);
}
}  // namespace

Mt19937_64::Mt19937_64(std::uint64_t seed) {
  state_[0] = seed;
  for (int i = 1; i < kStateSize; ++i)
    state_[i] = 6364136223846793005ull * (state_[i - 1] ^ (state_[i - 1] >> 62)) +
                static_cast<std::uint64_t>(i);
  index_ = kStateSize;
}

void Mt19937_64::refill() {
  constexpr int n = kStateSize;
  int i = 0;
  for (; i < n - kShift; ++i) state_[i] = twist(state_[i], state_[i + 1], state_[i + kShift]);
  for (; i < n - 1; ++i) state_[i] = twist(state_[i], state_[i + 1], state_[i + kShift - n]);
  state_[n - 1] = twist(state_[n - 1], state_[0], state_[kShift - 1]);
  for (int k = 0; k < n; ++k) {
    std::uint64_t y = state_[k];
    y ^= (y >> 29) & 0x5555555555555555ull;
    y ^= (y << 17) & 0x71D67FFFEDA60000ull;
    y ^= (y << 37) & 0xFFF7EEE000000000ull;
    y ^= y >> 43;
    out_[k] = y;
  }
  index_ = 0;
}

double Rng::normal() {
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// normals() and skipNormals() must stay in step with normal(): the same uniforms in the same
// order, and the same expression in this translation unit (the same floating-point flags).
void Rng::normals(double* out, std::size_t count) {
  constexpr std::size_t kBlock = 16;
  double u1[kBlock], u2[kBlock];
  for (std::size_t i = 0; i < count; i += kBlock) {
    const std::size_t m = std::min(kBlock, count - i);
    for (std::size_t k = 0; k < m; ++k) {
      double a = uniform();
      while (a <= 0.0) a = uniform();
      u1[k] = a;
      u2[k] = uniform();
    }
    for (std::size_t k = 0; k < m; ++k)
      out[i + k] = std::sqrt(-2.0 * std::log(u1[k])) * std::cos(2.0 * M_PI * u2[k]);
  }
}

void Rng::skipNormals(std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    double a = uniform();
    while (a <= 0.0) a = uniform();
    next();  // u2
  }
}

namespace {
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
}  // namespace

std::uint64_t deriveSeed(std::uint64_t base, std::string_view label) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : label) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return splitmix64(splitmix64(base) ^ h);
}

std::uint64_t deriveSeed(std::uint64_t base, std::uint64_t index) {
  return splitmix64(splitmix64(base) ^ splitmix64(index + 0x632BE59BD9B4E019ull));
}

}  // namespace imitate
