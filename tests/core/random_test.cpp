// Tests of imitate::Rng and deriveSeed: reproducible streams, the documented ranges and moments,
// and pinned derived seeds so that an accidental change of the mixing is caught.
#include "imitate/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace imitate {
namespace {

TEST(Rng, SameSeedGivesSameStream) {
  Rng a(12345), b(12345);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.next(), b.next()) << "draw " << i;
    ASSERT_EQ(a.uniform(), b.uniform()) << "draw " << i;
    ASSERT_EQ(a.normal(), b.normal()) << "draw " << i;
  }
  EXPECT_EQ(a.seed(), 12345u);
}

TEST(Rng, DifferentSeedsGiveDifferentStreams) {
  Rng a(1), b(2);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += a.next() == b.next() ? 1 : 0;
  EXPECT_EQ(equal, 0);
}

// The engine is MT19937-64 (std::mt19937_64), whose 10000th output from the default seed 5489 is
// fixed by the C++ standard ([rand.predef]): an independent check that the stream is the specified
// one.
TEST(Rng, EngineIsTheStandardMersenneTwister64) {
  Rng rng(5489u);
  std::uint64_t v = 0;
  for (int i = 0; i < 10000; ++i) v = rng.next();
  EXPECT_EQ(v, 9981545732273789042ull);
}

// Our engine against the standard library's, output for output, over several state refills and
// seeds (0, small, large, all ones).
TEST(Rng, EngineEqualsStdMt19937_64) {
  for (const std::uint64_t seed : {0ull, 1ull, 5489ull, 0x123456789abcdefull, ~0ull}) {
    Mt19937_64 ours(seed);
    std::mt19937_64 theirs(seed);
    for (int i = 0; i < 5000; ++i) ASSERT_EQ(ours(), theirs()) << "seed " << seed << " draw " << i;
  }
}

// The bulk draws are the one-at-a-time ones, bit for bit, and leave the stream at the same place,
// for counts around the block size (16).
TEST(Rng, NormalsAndSkipNormalsMatchNormal) {
  for (const std::size_t count : {0u, 1u, 4u, 15u, 16u, 17u, 33u, 800u}) {
    Rng one(99), bulk(99), skip(99);
    std::vector<double> out(count + 1, -7.0);
    bulk.normals(out.data(), count);
    skip.skipNormals(count);
    for (std::size_t i = 0; i < count; ++i) {
      const double v = one.normal();
      ASSERT_EQ(std::memcmp(&v, &out[i], sizeof v), 0) << "count " << count << " draw " << i;
    }
    EXPECT_EQ(out[count], -7.0) << "wrote past the end";
    const std::uint64_t next = one.next();
    EXPECT_EQ(bulk.next(), next) << "count " << count;
    EXPECT_EQ(skip.next(), next) << "count " << count;
  }
}

TEST(Rng, UniformIsInUnitIntervalAndFlat) {
  Rng rng(7);
  constexpr int kDraws = 100000;
  constexpr int kBins = 10;
  std::vector<int> bins(kBins, 0);
  double sum = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ++bins[static_cast<int>(u * kBins)];
  }
  // Mean 1/2, std of the mean sqrt(1/12 / 1e5) = 9.1e-4: 5 sigma.
  EXPECT_NEAR(sum / kDraws, 0.5, 5 * 9.1e-4);
  // Each bin count is Binomial(1e5, 0.1): std 95; 5 sigma.
  for (int b = 0; b < kBins; ++b) EXPECT_NEAR(bins[b], kDraws / kBins, 5 * 95) << "bin " << b;
}

TEST(Rng, UniformRangeMapsLinearly) {
  Rng a(99), b(99);
  for (int i = 0; i < 100; ++i) {
    const double u = a.uniform();
    const double v = b.uniform(-3.0, 5.0);
    EXPECT_DOUBLE_EQ(v, -3.0 + 8.0 * u);
    EXPECT_GE(v, -3.0);
    EXPECT_LT(v, 5.0);
  }
}

TEST(Rng, NormalHasUnitMomentsOver1e5Draws) {
  Rng rng(2024);
  constexpr int kDraws = 100000;
  double s1 = 0.0, s2 = 0.0, s4 = 0.0;
  int beyond2 = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double z = rng.normal();
    ASSERT_TRUE(std::isfinite(z));
    s1 += z;
    s2 += z * z;
    s4 += z * z * z * z;
    beyond2 += std::abs(z) > 2.0 ? 1 : 0;
  }
  const double mean = s1 / kDraws;
  const double var = s2 / kDraws - mean * mean;
  // std of the mean 1/sqrt(1e5) = 3.2e-3; std of the sample variance sqrt(2/1e5) = 4.5e-3.
  EXPECT_NEAR(mean, 0.0, 5 * 3.2e-3);
  EXPECT_NEAR(std::sqrt(var), 1.0, 5 * 0.5 * 4.5e-3);
  // Kurtosis 3 (std of the estimate sqrt(96/1e5) = 0.031): a check of the shape, not just the
  // first two moments.
  EXPECT_NEAR(s4 / kDraws, 3.0, 5 * 0.031);
  // P(|z| > 2) = 0.0455 (std 6.6e-4).
  EXPECT_NEAR(static_cast<double>(beyond2) / kDraws, 0.0455, 5 * 6.6e-4);
}

TEST(DeriveSeed, DiffersForDifferentLabelsAndIndices) {
  std::set<std::uint64_t> seen;
  const std::vector<std::string> labels = {"",      "a",      "b",     "ab",   "ba",
                                           "start", "start1", "noise", "Noise"};
  for (const auto& l : labels) EXPECT_TRUE(seen.insert(deriveSeed(42, l)).second) << l;
  for (std::uint64_t i = 0; i < 200; ++i) EXPECT_TRUE(seen.insert(deriveSeed(42, i)).second) << i;
  // The base matters too.
  EXPECT_NE(deriveSeed(1, "noise"), deriveSeed(2, "noise"));
  EXPECT_NE(deriveSeed(1, std::uint64_t{3}), deriveSeed(2, std::uint64_t{3}));
}

TEST(DeriveSeed, IsStable) {
  EXPECT_EQ(deriveSeed(42, "noise"), deriveSeed(42, "noise"));
  EXPECT_EQ(deriveSeed(42, std::uint64_t{5}), deriveSeed(42, std::uint64_t{5}));
  // Literal values computed once with an independent Python implementation of the documented
  // mixing (splitmix64 over FNV-1a of the label). If these change, every recorded experiment
  // seed changes with them.
  EXPECT_EQ(deriveSeed(42, "start-1"), 13484109690175614315ull);
  EXPECT_EQ(deriveSeed(42, ""), 16429173747930903682ull);
  EXPECT_EQ(deriveSeed(0, "demonstrations"), 7625982341576797643ull);
  EXPECT_EQ(deriveSeed(42, std::uint64_t{0}), 5043374705829640723ull);
  EXPECT_EQ(deriveSeed(42, std::uint64_t{7}), 2707671793207452428ull);
  EXPECT_EQ(deriveSeed(2024, std::uint64_t{1}), 11243344673121314723ull);
}

}  // namespace
}  // namespace imitate
