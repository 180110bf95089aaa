// Tests of the synthetic box-task demonstrator: reproducibility, the demonstrated constraint (the
// hand comes down onto the box from above) and the bell-shaped speed.
#include "imitate/core/synthetic_demonstrator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {
namespace {

// Hand positions (3 x m) of a demo by FK.
Eigen::Matrix3Xd handPath(const ArmModel& arm, const Demonstration& d) {
  ArmData data(arm);
  Eigen::Matrix3Xd p(3, d.samples());
  for (int j = 0; j < d.samples(); ++j) {
    arm.forwardKinematics(d.x.col(j), data);
    p.col(j) = data.points.col(arm.dof());
  }
  return p;
}

// Velocity at sample j by a difference over +-w samples (clamped at the ends): with w > 1 the
// sensor noise on the angles is averaged down.
Eigen::Vector3d handVelocity(const Eigen::Matrix3Xd& p, const Eigen::VectorXd& t, int j, int w) {
  const int a = std::max(0, j - w), b = std::min(static_cast<int>(t.size()) - 1, j + w);
  return (p.col(b) - p.col(a)) / (t[b] - t[a]);
}

class SyntheticDemonstrator : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    arm_ = new ArmModel(ArmModel::hoap3());
    set_ = new DemoSet(synthesizeDemonstrations(*arm_, task_, DemonstratorOptions{}, 7));
  }
  static void TearDownTestSuite() {
    delete set_;
    delete arm_;
  }
  static ArmModel* arm_;
  static DemoSet* set_;
  static const ReachingTask task_;
};
ArmModel* SyntheticDemonstrator::arm_ = nullptr;
DemoSet* SyntheticDemonstrator::set_ = nullptr;
const ReachingTask SyntheticDemonstrator::task_ = ReachingTask::paperDefault();

TEST_F(SyntheticDemonstrator, DefaultOptionsAreValid) {
  std::string why;
  EXPECT_TRUE(DemonstratorOptions{}.isValid(&why)) << why;
  DemonstratorOptions bad;
  bad.duration_spread = bad.duration;
  EXPECT_FALSE(bad.isValid(&why));
  EXPECT_THAT(why, ::testing::HasSubstr("duration_spread"));
  EXPECT_THROW(synthesizeDemonstrations(*arm_, task_, bad, 1), std::invalid_argument);
}

TEST_F(SyntheticDemonstrator, RequestedCountNamesAndValidity) {
  const DemoSet& set = *set_;
  EXPECT_EQ(static_cast<int>(set.demos.size()), DemonstratorOptions{}.count);
  EXPECT_EQ(set.names, arm_->jointNames());
  EXPECT_NO_THROW(set.validate("synthetic"));
  const DemonstratorOptions opt;
  for (const auto& d : set.demos) {
    EXPECT_NEAR(d.duration(), opt.duration, opt.duration_spread + 1e-9);
    // duration / (samples - 1) with a rounded sample count: within 1% of 1 / rate.
    EXPECT_NEAR(d.t[1] - d.t[0], 1.0 / opt.sample_rate, 1e-2 / opt.sample_rate);
    EXPECT_EQ(d.t[0], 0.0);
    for (int j = 0; j < d.samples(); ++j)
      ASSERT_TRUE(arm_->limits().contains(d.x.col(j))) << "demo " << d.id << " sample " << j;
  }
  DemonstratorOptions three;
  three.count = 3;
  EXPECT_EQ(synthesizeDemonstrations(*arm_, task_, three, 7).demos.size(), 3u);
}

TEST_F(SyntheticDemonstrator, DeterministicForASeed) {
  DemonstratorOptions opt;
  opt.count = 4;
  const DemoSet a = synthesizeDemonstrations(*arm_, task_, opt, 123);
  const DemoSet b = synthesizeDemonstrations(*arm_, task_, opt, 123);
  const DemoSet c = synthesizeDemonstrations(*arm_, task_, opt, 124);
  ASSERT_EQ(a.demos.size(), b.demos.size());
  for (size_t i = 0; i < a.demos.size(); ++i) {
    EXPECT_EQ(a.demos[i].t, b.demos[i].t);
    EXPECT_EQ(a.demos[i].x, b.demos[i].x);  // bit-identical
  }
  // Another seed: other durations or other paths.
  bool differs = false;
  for (size_t i = 0; i < a.demos.size(); ++i)
    differs = differs || a.demos[i].t.size() != c.demos[i].t.size() ||
              (a.demos[i].x - c.demos[i].x).cwiseAbs().maxCoeff() > 1e-3;
  EXPECT_TRUE(differs);
}

TEST_F(SyntheticDemonstrator, EndsOnTopOfItsBoxComingDownFromAbove) {
  const DemonstratorOptions opt;
  const double box_top = task_.box_center.z() + 0.5 * task_.box_size.z();
  for (const auto& d : set_->demos) {
    const Eigen::Matrix3Xd p = handPath(*arm_, d);
    const int m = d.samples();
    const Eigen::Vector3d end = p.col(m - 1);
    // The final hand point: above the box top, over the box (the box moves within the target
    // spread around the task's target), 1 mm of tolerance for the deviation and noise.
    EXPECT_GT(end.z(), box_top) << "demo " << d.id;
    EXPECT_NEAR(end.z(), task_.target.z(), 1e-3) << "demo " << d.id;
    EXPECT_LE(std::abs(end.x() - task_.target.x()), opt.target_spread.x() + 1e-3);
    EXPECT_LE(std::abs(end.y() - task_.target.y()), opt.target_spread.y() + 1e-3);
    // The last 10% of the samples descend: z velocity <= 0.01 m/s, measured over +-2 samples
    // (sensor noise 2e-4 rad on ~0.28 m gives ~2e-3 m/s of velocity noise at that width; the
    // smooth joint-space deviation has a slope of ~3e-3 m/s at the end, where the descent speed
    // itself goes to 0), and the hand is above the end point there.
    int descending = 0;
    const int from = static_cast<int>(std::floor(0.9 * (m - 1)));
    for (int j = from; j < m; ++j) {
      const double vz = handVelocity(p, d.t, j, 2).z();
      EXPECT_LE(vz, 0.01) << "demo " << d.id << " sample " << j;
      descending += vz < 0 ? 1 : 0;
      EXPECT_GE(p(2, j), end.z() - 1e-3) << "demo " << d.id << " sample " << j;
    }
    // Most of that window moves down clearly.
    EXPECT_GT(descending, (m - from) / 2) << "demo " << d.id;
    // The hand comes from above: 20% before the end it is clearly higher than the end point (the
    // last 10% covers under 1% of the path, a few mm, which the 1 mm deviation can mask).
    EXPECT_GT(p(2, static_cast<int>(0.8 * (m - 1))), end.z() + 5e-3) << "demo " << d.id;
  }
}

TEST_F(SyntheticDemonstrator, NoiseFreeDescentIsStrictlyVertical) {
  // Without deviation and noise the last 10% is the Bezier's final approach, straight down.
  DemonstratorOptions opt;
  opt.count = 5;
  opt.deviation = 0.0;
  opt.sensor_noise = 0.0;
  const DemoSet set = synthesizeDemonstrations(*arm_, task_, opt, 3);
  for (const auto& d : set.demos) {
    const Eigen::Matrix3Xd p = handPath(*arm_, d);
    const int m = d.samples();
    for (int j = static_cast<int>(std::floor(0.9 * (m - 1))); j < m - 1; ++j) {
      const Eigen::Vector3d step = p.col(j + 1) - p.col(j);
      EXPECT_LE(step.z(), 1e-7) << "demo " << d.id << " sample " << j;
      EXPECT_LE(step.head<2>().norm(), 0.05 * std::abs(step.z()) + 1e-7);
    }
    EXPECT_NEAR(p(2, m - 1), task_.target.z(), 1e-4);
  }
}

TEST_F(SyntheticDemonstrator, SpeedIsBellShaped) {
  for (const auto& d : set_->demos) {
    const Eigen::Matrix3Xd p = handPath(*arm_, d);
    const int m = d.samples();
    Eigen::VectorXd speed(m);
    for (int j = 0; j < m; ++j) speed[j] = handVelocity(p, d.t, j, 2).norm();
    Eigen::Index peak = 0;
    const double vmax = speed.maxCoeff(&peak);
    EXPECT_GT(vmax, 0.05) << "demo " << d.id;  // ~0.25 m in 3 s, peak 1.875x the mean speed
    // Near zero at both ends: under 10% of the peak (noise ~3e-3 m/s at this width).
    EXPECT_LT(speed[0], 0.1 * vmax) << "demo " << d.id;
    EXPECT_LT(speed[m - 1], 0.1 * vmax) << "demo " << d.id;
    // The maximum lies in the middle 60% of the movement.
    EXPECT_GE(peak, 0.2 * (m - 1)) << "demo " << d.id;
    EXPECT_LE(peak, 0.8 * (m - 1)) << "demo " << d.id;
    // Rising before and falling after, in 10%-long windows (averages, so noise does not matter).
    auto window = [&](double s0) {
      const int a = static_cast<int>(s0 * (m - 1)), b = static_cast<int>((s0 + 0.1) * (m - 1));
      return speed.segment(a, b - a).mean();
    };
    EXPECT_LT(window(0.0), window(0.1));
    EXPECT_LT(window(0.1), window(0.3));
    EXPECT_GT(window(0.6), window(0.8));
    EXPECT_GT(window(0.8), window(0.9));
  }
}

TEST(DemonstrationHandPath, MinimumJerkTimingAlongTheCurve) {
  const Eigen::Vector3d start(0.13, -0.15, -0.09), target(0.2, -0.05, -0.12);
  const DemonstratorOptions opt;
  const int m = 301;
  const Eigen::Matrix3Xd p = demonstrationHandPath(start, target, opt, m);
  EXPECT_NEAR((p.col(0) - start).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.col(m - 1) - target).norm(), 0.0, 1e-9);
  // Step lengths follow the minimum-jerk profile 10 s^3 - 15 s^4 + 6 s^5 of the path length.
  double length = 0.0;
  for (int j = 1; j < m; ++j) length += (p.col(j) - p.col(j - 1)).norm();
  auto mj = [](double s) { return s * s * s * (10 - 15 * s + 6 * s * s); };
  for (int j = 1; j < m; ++j) {
    const double expected = length * (mj(j / (m - 1.0)) - mj((j - 1) / (m - 1.0)));
    EXPECT_NEAR((p.col(j) - p.col(j - 1)).norm(), expected, 2e-3 * length / (m - 1)) << j;
  }
  // The curve rises above the target before it comes down.
  EXPECT_GT(p.row(2).maxCoeff(), target.z() + 0.5 * opt.approach);
}

// Every seed must give a usable set with the default options: experiments derive their seeds
// (deriveSeed per cell), so a seed that throws breaks a cell.
//
// EXPECTED TO FAIL with core as of this writing: seed 4 throws "synthetic demo 22 start: hand
// target (0.1477, -0.1688, -0.1791) is out of reach". The default start box (the middle of the
// start line, (0.13, -0.15, -0.09), +- DemonstratorOptions::start_spread = (0.02, 0.02, 0.09))
// pokes out of the 0.282 m reach sphere at its low outer corner (0.15, -0.17, -0.18): 0.290 m.
TEST_F(SyntheticDemonstrator, DefaultOptionsWorkForEverySeed) {
  DemonstratorOptions opt;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    EXPECT_NO_THROW(synthesizeDemonstrations(*arm_, task_, opt, seed)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace imitate
