#include "imitate/core/synthetic_demonstrator.hpp"

#include <cmath>

#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"

namespace imitate {

bool DemonstratorOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (count < 1) return fail("DemonstratorOptions.count must be >= 1");
  if (!(duration > 0.0)) return fail("DemonstratorOptions.duration must be > 0 s");
  if (!(duration_spread >= 0.0 && duration_spread < duration))
    return fail("DemonstratorOptions.duration_spread must be in [0, duration) s");
  if (!(sample_rate >= 2.0 / duration)) return fail("DemonstratorOptions.sample_rate too low");
  if (!(target_spread.minCoeff() >= 0.0 && start_spread.minCoeff() >= 0.0))
    return fail("DemonstratorOptions spreads must be >= 0 m");
  if (!(lift >= 0.0 && approach > 0.0))
    return fail("DemonstratorOptions.lift/approach must be >= 0 m");
  if (!(deviation >= 0.0 && sensor_noise >= 0.0))
    return fail("DemonstratorOptions noise amplitudes must be >= 0");
  return true;
}

namespace {
Eigen::Vector3d bezier(const Eigen::Vector3d* p, double u) {
  const double a = 1 - u;
  return a * a * a * p[0] + 3 * a * a * u * p[1] + 3 * a * u * u * p[2] + u * u * u * p[3];
}
double minimumJerk(double s) { return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s); }
}  // namespace

Eigen::Matrix3Xd demonstrationHandPath(const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                                       const DemonstratorOptions& options, int samples) {
  checkArgument(samples >= 2, "demonstrationHandPath: samples must be >= 2");
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d ctrl[4] = {start, start + options.lift * up, target + options.approach * up,
                                   target};
  // Arc-length table of the curve, so that the minimum-jerk timing is along the path.
  constexpr int kTable = 2000;
  Eigen::VectorXd arc(kTable + 1);
  arc[0] = 0.0;
  Eigen::Vector3d prev = start;
  for (int i = 1; i <= kTable; ++i) {
    const Eigen::Vector3d p = bezier(ctrl, static_cast<double>(i) / kTable);
    arc[i] = arc[i - 1] + (p - prev).norm();
    prev = p;
  }
  Eigen::Matrix3Xd out(3, samples);
  int seg = 0;
  for (int j = 0; j < samples; ++j) {
    const double want = minimumJerk(static_cast<double>(j) / (samples - 1)) * arc[kTable];
    while (seg < kTable - 1 && arc[seg + 1] < want) ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double w = len > 0 ? std::min(1.0, std::max(0.0, (want - arc[seg]) / len)) : 0.0;
    out.col(j) = bezier(ctrl, (seg + w) / kTable);
  }
  return out;
}

DemoSet synthesizeDemonstrations(const ArmModel& arm, const ReachingTask& task,
                                 const DemonstratorOptions& options, std::uint64_t seed) {
  std::string why;
  checkArgument(options.isValid(&why), why);
  Rng rng(seed);
  const int n = arm.dof();
  DemoSet set;
  set.names = arm.jointNames();
  const auto line = task.startPoints(arm);
  const Eigen::Vector3d start_mid = 0.5 * (line.front() + line.back());
  for (int d = 0; d < options.count; ++d) {
    Eigen::Vector3d start, target;
    // Starts are redrawn until reachable (the start box may poke out of the arm's shell).
    for (int attempt = 0;; ++attempt) {
      for (int i = 0; i < 3; ++i)
        start[i] = start_mid[i] + rng.uniform(-1, 1) * options.start_spread[i];
      const double dist = (start - arm.base().translation()).norm();
      if (dist < 0.97 * arm.reach() || attempt >= 100) break;
    }
    for (int i = 0; i < 3; ++i)
      target[i] = task.target[i] + rng.uniform(-1, 1) * options.target_spread[i];
    const double duration = options.duration + rng.uniform(-1, 1) * options.duration_spread;
    const int m = static_cast<int>(std::lround(duration * options.sample_rate)) + 1;
    const Eigen::Matrix3Xd path = demonstrationHandPath(start, target, options, m);

    Demonstration demo;
    demo.id = d;
    demo.t = Eigen::VectorXd::LinSpaced(m, 0.0, duration);
    demo.x.resize(n, m);
    Eigen::VectorXd q;
    try {
      q = arm.inverseKinematics(path.col(0), task.rest);
    } catch (const InputError& e) {
      throw InputError("synthetic demo " + std::to_string(d) + " start: " + e.what());
    }
    for (int j = 0; j < m; ++j) {
      Eigen::VectorXd next;
      const double res = arm.solveIkFrom(path.col(j), q, q, IkOptions{}, next);
      if (res > 1e-4)
        throw InputError("synthetic demo " + std::to_string(d) +
                         ": hand path leaves the arm's reach at sample " + std::to_string(j));
      q = next;
      demo.x.col(j) = q;
    }
    // Smooth deviation: two random sine modes per joint under a sin envelope (zero at both ends).
    for (int i = 0; i < n; ++i) {
      const double a1 = rng.normal() * options.deviation,
                   a2 = rng.normal() * 0.5 * options.deviation;
      const double ph = rng.uniform(0, 2 * M_PI);
      for (int j = 0; j < m; ++j) {
        const double s = static_cast<double>(j) / (m - 1);
        const double env = std::sin(M_PI * s);
        demo.x(i, j) += env * (a1 * std::sin(M_PI * s + ph) + a2 * std::sin(3 * M_PI * s + ph));
        demo.x(i, j) += options.sensor_noise * rng.normal();
      }
    }
    demo.x = demo.x.cwiseMax(arm.limits().lower.replicate(1, m))
                 .cwiseMin(arm.limits().upper.replicate(1, m));
    set.demos.push_back(std::move(demo));
  }
  return set;
}

}  // namespace imitate
