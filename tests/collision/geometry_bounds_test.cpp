// Tests of the closed-form distances the collision world culls with and, with closed forms on,
// decides pairs by: segment-point, segment-segment and segment-box distances against dense
// sampling of the segments.
#include "../../collision/src/geometry_bounds.hpp"

#include <gtest/gtest.h>

#include "imitate/core/random.hpp"

namespace imitate {
namespace {

Eigen::Vector3d randomVector(Rng& rng, double scale) {
  return Eigen::Vector3d(rng.uniform(-scale, scale), rng.uniform(-scale, scale),
                         rng.uniform(-scale, scale));
}

// Distance from p to the box [-half, half].
double pointBox(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  return (p.cwiseAbs() - half).cwiseMax(0.0).norm();
}

constexpr int kSamples = 4000;

TEST(GeometryBoundsTest, SegmentPointMatchesSampling) {
  Rng rng(1);
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d a = randomVector(rng, 1), b = randomVector(rng, 1),
                          p = randomVector(rng, 1);
    double best = 1e9;
    for (int k = 0; k <= kSamples; ++k)
      best = std::min(best, (a + (b - a) * k / kSamples - p).norm());
    const double d = detail::segmentPointDistance(a, b, p);
    EXPECT_LE(d, best + 1e-12);
    EXPECT_GE(d, best - 2.0 * (b - a).norm() / kSamples);
  }
  EXPECT_DOUBLE_EQ(detail::segmentPointDistance(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                                Eigen::Vector3d(3, 4, 0)),
                   5.0);
}

TEST(GeometryBoundsTest, SegmentSegmentMatchesSampling) {
  Rng rng(2);
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d a = randomVector(rng, 1), b = randomVector(rng, 1);
    const Eigen::Vector3d c = randomVector(rng, 1);
    // Some parallel and some degenerate second segments.
    const Eigen::Vector3d d =
        t % 10 == 0 ? c : (t % 10 == 1 ? Eigen::Vector3d(c + (b - a)) : randomVector(rng, 1));
    double best = 1e9;
    for (int k = 0; k <= kSamples; ++k)
      best = std::min(best, detail::segmentPointDistance(c, d, a + (b - a) * k / kSamples));
    const double dist = detail::segmentSegmentDistance(a, b, c, d);
    EXPECT_LE(dist, best + 1e-12) << t;
    EXPECT_GE(dist, best - 2.0 * (b - a).norm() / kSamples) << t;
  }
}

TEST(GeometryBoundsTest, SegmentBoxMatchesSampling) {
  Rng rng(3);
  int meeting = 0;
  for (int t = 0; t < 400; ++t) {
    const Eigen::Vector3d half(rng.uniform(0.01, 0.3), rng.uniform(0.01, 0.3),
                               rng.uniform(0.01, 0.3));
    const Eigen::Vector3d a = randomVector(rng, 0.6);
    const Eigen::Vector3d b = t % 7 == 0 ? a : Eigen::Vector3d(randomVector(rng, 0.6));
    double best = 1e9;
    for (int k = 0; k <= kSamples; ++k)
      best = std::min(best, pointBox(a + (b - a) * k / kSamples, half));
    const double d = detail::segmentBoxDistance(a, b, half);
    meeting += d == 0.0;
    EXPECT_LE(d, best + 1e-12) << t;
    EXPECT_GE(d, best - 2.0 * (b - a).norm() / kSamples) << t;
  }
  EXPECT_GT(meeting, 20);  // both outcomes are covered
  // Axis-parallel segments above a face, along an edge, and through the box.
  const Eigen::Vector3d h(0.1, 0.2, 0.3);
  EXPECT_NEAR(
      detail::segmentBoxDistance(Eigen::Vector3d(-1, 0, 0.35), Eigen::Vector3d(1, 0, 0.35), h),
      0.05, 1e-15);
  EXPECT_NEAR(detail::segmentBoxDistance(Eigen::Vector3d(0.13, 0.24, -1),
                                         Eigen::Vector3d(0.13, 0.24, 1), h),
              0.05, 1e-15);
  EXPECT_EQ(detail::segmentBoxDistance(Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0), h),
            0.0);
}

TEST(GeometryBoundsTest, AabbGapIsTheBoxBoxDistance) {
  const Eigen::Vector3d half(1, 1, 1);
  EXPECT_EQ(
      detail::aabbBoxGap(Eigen::Vector3d(-0.5, -0.5, -0.5), Eigen::Vector3d(0.5, 0.5, 0.5), half),
      0.0);
  EXPECT_DOUBLE_EQ(detail::aabbBoxGap(Eigen::Vector3d(4, 5, -1), Eigen::Vector3d(6, 7, 1), half),
                   5.0);
}

}  // namespace
}  // namespace imitate
