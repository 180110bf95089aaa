// The lever-arm bound on arm-point motion, in one place: a joint-space straight move between x and
// y moves every point of link i by at most sum_j L(i, j) |x_j - y_j|, with L the world's lever-arm
// matrix (CollisionWorld::leverArms). The contact model's clearance certificates, its sweep
// subdivision and the planners' motion checks (through ContactModel::displacementBound) all use it.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace imitate::detail {

/// Largest point displacement of link i for the joint move between x and y [m].
inline double linkDisplacement(const Eigen::MatrixXd& lever, int i,
                               const Eigen::Ref<const Eigen::VectorXd>& x,
                               const Eigen::Ref<const Eigen::VectorXd>& y) {
  double sum = 0.0;
  for (int j = 0; j < lever.cols(); ++j) sum += lever(i, j) * std::abs(x[j] - y[j]);
  return sum;
}

/// Largest point displacement of any link for the joint move between x and y [m] (0 without
/// links).
inline double displacementBound(const Eigen::MatrixXd& lever,
                                const Eigen::Ref<const Eigen::VectorXd>& x,
                                const Eigen::Ref<const Eigen::VectorXd>& y) {
  double bound = 0.0;
  for (int i = 0; i < lever.rows(); ++i) bound = std::max(bound, linkDisplacement(lever, i, x, y));
  return bound;
}

}  // namespace imitate::detail
