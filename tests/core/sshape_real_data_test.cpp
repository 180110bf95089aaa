// The imitation pipeline on real human data nobody on this project wrote: four 2-D S-shape
// demonstrations from PbDlib (see external-data/pbdlib-sshape/README.md). Learn the GMM over
// [t; velocity], take the GMR profile, run the modulated DS with unbounded limits from the mean
// start to the common goal (the origin), and compare with the mean demonstration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "imitate/core/demonstrations.hpp"
#include "imitate/core/gmr.hpp"
#include "imitate/core/modulated_ds.hpp"
#include "imitate/core/velocity_model.hpp"

namespace imitate {
namespace {

const char* const kCsv = IMITATE_SHARED_DIR "/external-data/pbdlib-sshape/sshape_demos.csv";

struct Reference {
  DemoSet demos;
  double duration = 0.0;  // mean demo duration T [s]
  Eigen::MatrixXd mean;   // 2 x S mean demonstration on [0, T]
  double size = 0.0;      // diagonal of the demos' bounding box
  double side = 0.0;      // largest side of the demos' bounding box (issue 17's measure)
};

constexpr int kSamples = 100;

Reference loadReference() {
  Reference r;
  r.demos = readDemoCsv(kCsv);
  for (const auto& d : r.demos.demos) r.duration += d.duration();
  r.duration /= r.demos.demos.size();
  r.mean = Eigen::MatrixXd::Zero(2, kSamples);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const auto& d : r.demos.demos) {
    r.mean += alignToDuration(d, r.duration, kSamples).x / r.demos.demos.size();
    lo = lo.cwiseMin(d.x.rowwise().minCoeff());
    hi = hi.cwiseMax(d.x.rowwise().maxCoeff());
  }
  r.size = (hi - lo).norm();
  r.side = (hi - lo).maxCoeff();
  return r;
}

struct Reproduction {
  double rmse = 0.0;        // over [0, T] at the mean demo's normalised times, / size
  double rmse_side = 0.0;   // the same RMS distance / the largest side
  double end_side = 0.0;    // final distance to the goal / the largest side
  double end_error = 0.0;   // final distance to the goal, / size
  double error_at_T = 0.0;  // distance to the goal at t = T, / size
};

Reproduction reproduce(const Reference& ref, int components, const DsOptions& o) {
  GmmFitOptions fit;
  if (components > 0) fit.components = components;  // else the library's default K
  const VelocityModel model = learnVelocityModel(ref.demos, fit);
  EXPECT_NEAR(model.duration, ref.duration, 1e-12);
  const ModulatedDs ds(o, JointLimits::unbounded(2), model.duration);
  const GmrTable tab = Gmr(model.gmm).table(ds.controlTimes());
  DsWorkspace ws(2, ds.steps());
  const Eigen::Vector2d goal(0.0, 0.0);
  ds.run(tab.mean, ref.mean.col(0), goal, ws);
  const Trajectory& tr = ws.traj;
  // Resample the reproduction at the mean demo's times s T, s = j / (S - 1), linearly.
  double se = 0.0;
  for (int j = 0; j < kSamples; ++j) {
    const double t = model.duration * j / (kSamples - 1);
    const double f = t / o.dt;
    const int k = std::min(static_cast<int>(f), tr.steps() - 1);
    const double w = f - k;
    const Eigen::Vector2d p = (1 - w) * tr.q.col(k) + w * tr.q.col(k + 1);
    se += (p - ref.mean.col(j)).squaredNorm();
  }
  Reproduction r;
  r.rmse = std::sqrt(se / kSamples) / ref.size;
  r.end_error = (tr.q.col(tr.steps()) - goal).norm() / ref.size;
  r.rmse_side = r.rmse * ref.size / ref.side;
  r.end_side = r.end_error * ref.size / ref.side;
  const int kT = static_cast<int>(std::lround(model.duration / o.dt));
  r.error_at_T = (tr.q.col(kT) - goal).norm() / ref.size;
  return r;
}

TEST(SShapeRealData, FileIsWhatTheReadmeSays) {
  const Reference ref = loadReference();
  ASSERT_EQ(ref.demos.dim(), 2);
  ASSERT_EQ(ref.demos.demos.size(), 4u);
  for (const auto& d : ref.demos.demos) {
    EXPECT_EQ(d.samples(), 100);
    EXPECT_NEAR(d.duration(), 0.99, 1e-9);
    EXPECT_NEAR(d.x.col(d.samples() - 1).norm(), 0.0, 1e-6) << "demo " << d.id;
  }
  EXPECT_NEAR(ref.duration, 0.99, 1e-9);
  EXPECT_GT(ref.size, 10.0);  // tens of length units (measured 67.5)
}

// The DS with dt = 0.01 s (the data's step), alpha = 8 /s and beta = 4 /s (damping ratio 0.71,
// per-step gains 0.08 and 0.04), one settle second.
//
// Measured (K = 6, 7, 8): RMSE / size = 0.081, 0.080, 0.077; end error / size = 0.0012 for all;
// 6% of the size from the goal at t = T. The threshold on the RMSE (0.10) leaves ~25% headroom.
TEST(SShapeRealData, ModulatedDsReproducesTheS) {
  const Reference ref = loadReference();
  DsOptions o;
  o.dt = 0.01;
  o.alpha = 8.0;
  o.beta = 4.0;
  o.horizon = DsHorizon::kFixed;
  o.settle_time = 1.0;
  for (int K : {6, 7, 8}) {
    const Reproduction r = reproduce(ref, K, o);
    EXPECT_LT(r.end_error, 0.01) << "K " << K;
    EXPECT_LT(r.rmse, 0.10) << "K " << K;
    std::printf("S-shape, K = %d: RMSE / size = %.4f, end error / size = %.5f, at T %.4f\n", K,
                r.rmse, r.end_error, r.error_at_T);
    RecordProperty("rmse_over_size_K" + std::to_string(K), std::to_string(r.rmse));
    RecordProperty("end_error_over_size_K" + std::to_string(K), std::to_string(r.end_error));
  }
}

// The GMR profile alone (the profile-only mode) on [0, T]: how well GMM/GMR captured the
// demonstrated velocities, independent of the DS. Measured: RMSE / size 0.013-0.014 and 0.3-0.5%
// of the size from the goal at T.
TEST(SShapeRealData, GmrProfileAloneFollowsTheMeanDemo) {
  const Reference ref = loadReference();
  DsOptions o;
  o.dt = 0.01;
  o.mode = DsMode::kProfileOnly;
  for (int K : {6, 7, 8}) {
    const Reproduction r = reproduce(ref, K, o);
    EXPECT_LT(r.rmse, 0.03) << "K " << K;
    EXPECT_LT(r.error_at_T, 0.015) << "K " << K;
  }
}

// With the paper's gains (alpha = 8 /s, beta = 2 /s: critical damping) the DS pulls the path off
// the S: the path keeps the S's shape but lags in time and cuts the last bulge short; at t = T
// it is still 18% of the size from the goal, reached only during the settle time. Measured:
// RMSE / size 0.094 (against 0.080 with beta = 4 and 0.013 for the profile alone), end error /
// size 0.0043. Larger gains make it worse (alpha 16, beta 8: 0.18), since gamma = (1 - t/T)^2
// hands most of the command to the DS early (gamma(T/2) = 1/4).
TEST(SShapeRealData, PaperGainsLagBehindTheS) {
  const Reference ref = loadReference();
  DsOptions o = DsOptions::paper();  // alpha 8 /s, beta 2 /s, fixed settle second
  o.dt = 0.01;
  const Reproduction r = reproduce(ref, 7, o);
  EXPECT_LT(r.end_error, 0.01);
  EXPECT_LT(r.rmse, 0.12);
  EXPECT_GT(r.error_at_T, 0.1);  // the lag, as measured; a change here is worth a look
  DsOptions stiff = o;
  stiff.alpha = 16.0;
  stiff.beta = 8.0;
  EXPECT_GT(reproduce(ref, 7, stiff).rmse, r.rmse);
}

// Issue 17 section 3: a user who imitates a shape expects it back with the library defaults
// (DsOptions{}, the default K). Issue 17's measure: the RMS distance, time-aligned on [0, T], from
// the mean demonstration over the largest side of the demos' bounding box, and the final distance
// to the goal over the same side. Required: at most 10% and at most 0.5%.
//
// The paper protocol's options (dt 0.02 s, alpha 8 /s, beta 2 /s, 1 s fixed settle), the former
// defaults, give the figures: RMS 0.175, end 0.0097. The defaults
// (dt 0.005 s, alpha 12 /s, beta 3 /s, converge horizon): RMS 0.088, end 0.00002.
TEST(SShapeRealData, LibraryDefaultsReproduceTheShape) {
  const Reference ref = loadReference();
  const Reproduction paper = reproduce(ref, 0, DsOptions::paper());
  const Reproduction r = reproduce(ref, 0, DsOptions{});
  std::printf("S-shape, paper options: RMS / largest side = %.4f, end / largest side = %.5f\n",
              paper.rmse_side, paper.end_side);
  std::printf("S-shape, library defaults: RMS / largest side = %.4f, end / largest side = %.5f\n",
              r.rmse_side, r.end_side);
  RecordProperty("rmse_over_side", std::to_string(r.rmse_side));
  RecordProperty("end_over_side", std::to_string(r.end_side));
  EXPECT_LE(r.rmse_side, 0.10);
  EXPECT_LE(r.end_side, 0.005);
  // The figures for the former defaults, so the measure here is the issue's.
  EXPECT_NEAR(paper.rmse_side, 0.175, 0.005);
  EXPECT_NEAR(paper.end_side, 0.0097, 0.0005);
}

}  // namespace
}  // namespace imitate
