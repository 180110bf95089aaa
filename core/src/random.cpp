#include "imitate/core/random.hpp"

#include <algorithm>

#include "imitate/core/random_fill.hpp"

#include <cmath>

namespace imitate {

double Rng::normal() {
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// fillNormals and skipNormals must stay in step with normal(): the same uniforms in the same
// order, and the same expression in this translation unit (the same floating-point flags).
void fillNormals(Rng& rng, double* out, std::size_t count) {
  constexpr std::size_t kBlock = 16;
  double u1[kBlock], u2[kBlock];
  for (std::size_t i = 0; i < count; i += kBlock) {
    const std::size_t m = std::min(kBlock, count - i);
    for (std::size_t k = 0; k < m; ++k) {
      double a = rng.uniform();
      while (a <= 0.0) a = rng.uniform();
      u1[k] = a;
      u2[k] = rng.uniform();
    }
    for (std::size_t k = 0; k < m; ++k)
      out[i + k] = std::sqrt(-2.0 * std::log(u1[k])) * std::cos(2.0 * M_PI * u2[k]);
  }
}

void skipNormals(Rng& rng, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    double a = rng.uniform();
    while (a <= 0.0) a = rng.uniform();
    rng.next();  // u2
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
