// A smooth test problem with a known optimum, through the same Problem interface the solvers use.
//
// No arm (unbounded limits, L = 1), no contact, and the DS in profile-only mode: each step moves
// by dt * profile(t_k) until T and not at all after. The profile is offset + sum_j h_j(t) mu_j
// with responsibilities summing to 1, so with d = mu - mu0 (K = 2 Gaussians, n = 2 outputs):
//   q_N(mu) = q_N(mu0) + dt sum_{t_k < T} A_k d,   A_k d = sum_j h_j(t_k) d_j   (linear in mu)
//   reward  = -c1 (C + sum_{t_k < T} |A_k d|) - c2 |q_N(mu) - goal|
// where C = sum_{t_k >= T} |m1(t_k)| is a constant. With u = q_N(mu) - q_N(mu0) and
// g = goal - q_N(mu0), sum |A_k d| >= |u| / dt (triangle inequality), so
//   -reward >= c1 C + c1 |u| / dt + c2 |u - g| >= c1 C + c1 |g| / dt     (as c2 > c1 / dt),
// with equality at the uniform shift d_j = delta = g / (dt n_T) for every Gaussian (then
// A_k d = delta for all k). The objective is the norm of an affine function of the means (the
// square root of a quadratic), convex, minimised at a known point with a known value.
//
// The constrained version Ipopt solves (min -deviation s.t. |q_N - goal| <= r) has, the same
// way, the optimum value c1 (C + (|g| - r) / dt), at the uniform shift g (1 - r / |g|) / (dt n_T).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "imitate/core/problem.hpp"

namespace imitate {
namespace test {

struct QuadraticCase {
  std::shared_ptr<const Problem> problem;
  Eigen::Vector2d g;        ///< goal - q_N(mu0) [rad]
  int n_before_t = 0;       ///< control steps with t_k < T
  double constant = 0.0;    ///< C = sum over t_k >= T of |m1(t_k)| [rad/s]
  Eigen::VectorXd optimum;  ///< mu* (the uniform shift), dim 4
  double best_reward = 0.0;

  /// The parameters of the uniform shift that leaves |q_N - goal| = r [rad].
  Eigen::VectorXd shiftTo(double r) const {
    const Eigen::Vector2d delta = g * (1.0 - r / g.norm()) / (problem->ds().dt() * n_before_t);
    Eigen::VectorXd mu = problem->initialParameters();
    for (int k = 0; k < problem->components(); ++k) mu.segment<2>(2 * k) += delta;
    return mu;
  }
  /// The known optimum of the constrained problem: c1 (C + (|g| - r) / dt).
  double constrainedDeviation(double r) const {
    const double c1 = problem->options().reward.c1;
    return c1 * (constant + (g.norm() - r) / problem->ds().dt());
  }
};

inline QuadraticCase makeQuadraticCase() {
  auto component = [](double t, double v0, double v1) {
    Gmm::Component c;
    c.prior = 0.5;
    c.mean = Eigen::Vector3d(t, v0, v1);
    c.covariance = Eigen::Vector3d(0.02, 0.01, 0.01).asDiagonal();
    return c;
  };
  VelocityModel model;
  model.duration = 1.0;
  model.names = {"a", "b"};
  model.gmm = Gmm({component(0.25, 0.2, -0.1), component(0.75, 0.4, 0.3)});
  ProblemOptions options = ProblemOptions::paper();  // dt 0.02 s, a fixed horizon
  options.ds.mode = DsMode::kProfileOnly;
  options.ds.settle_time = 0.2;
  const Eigen::VectorXd start = Eigen::Vector2d(0.0, 0.0);

  // q_N of the model's own means, then a goal g away from it.
  const Problem probe(nullptr, model, options, start, start, nullptr);
  auto ws = probe.makeWorkspace();
  const Eigen::VectorXd qn0 =
      probe.evaluate(probe.initialParameters(), *ws).traj.q.col(probe.steps());

  QuadraticCase c;
  c.g = Eigen::Vector2d(0.3, -0.2);
  c.problem = std::make_shared<const Problem>(nullptr, model, options, start, qn0 + c.g, nullptr);
  const Eigen::VectorXd times = c.problem->ds().controlTimes();
  for (int k = 0; k < times.size(); ++k) {
    if (times[k] < model.duration) {
      ++c.n_before_t;
    } else {
      c.constant += c.problem->firstProfile().col(k).norm();
    }
  }
  c.optimum = c.shiftTo(0.0);
  auto ws2 = c.problem->makeWorkspace();
  c.best_reward = c.problem->evaluate(c.optimum, *ws2).reward.total;
  return c;
}

}  // namespace test
}  // namespace imitate
