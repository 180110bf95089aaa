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

/// out[i] = sum_j M(i, j) w[j] for rows i < first_rows (all rows when first_rows < 0). Eight rows
/// at a time, in registers: for each column j, the block's eight products (a contiguous piece of
/// the column-major matrix, in SIMD packets) are added to its eight accumulators, so every row is
/// still summed in joint order from 0.0, as linkDisplacement does, and the results are
/// bit-identical to a plain loop. Allocation-free.
inline void leverSums(const Eigen::MatrixXd& m, const double* w, Eigen::Ref<Eigen::VectorXd> out,
                      Eigen::Index first_rows = -1) {
  constexpr int kBlock = 8;
  const Eigen::Index stride = m.rows(), cols = m.cols();
  const Eigen::Index rows = first_rows >= 0 ? std::min(first_rows, stride) : stride;
  const double* data = m.data();
  double* o = out.data();
  Eigen::Index i = 0;
  using Block = Eigen::Array<double, kBlock, 1>;
  for (; i + kBlock <= rows; i += kBlock) {
    Block acc = Block::Zero();
    for (Eigen::Index j = 0; j < cols; ++j)
      acc += Eigen::Map<const Block, Eigen::Unaligned>(data + j * stride + i) * w[j];
    Eigen::Map<Block, Eigen::Unaligned>(o + i) = acc;
  }
  for (; i + 1 < rows; i += 2) {
    double a0 = 0.0, a1 = 0.0;
    for (Eigen::Index j = 0; j < cols; ++j) {
      const double* c = data + j * stride + i;
      a0 += c[0] * w[j];
      a1 += c[1] * w[j];
    }
    o[i] = a0;
    o[i + 1] = a1;
  }
  if (i < rows) {
    double a0 = 0.0;
    for (Eigen::Index j = 0; j < cols; ++j) a0 += data[j * stride + i] * w[j];
    o[i] = a0;
  }
}

/// linkDisplacement for every row at once, into `out` (dim lever.rows()): leverSums of the joint
/// moves |x - y|, so the results are bit-identical to linkDisplacement (the contact model's
/// per-step certificate). Allocation-free.
/// With `first_rows` >= 0, only rows 0..first_rows-1 are computed (and written).
inline void linkDisplacements(const Eigen::MatrixXd& lever,
                              const Eigen::Ref<const Eigen::VectorXd>& x,
                              const Eigen::Ref<const Eigen::VectorXd>& y,
                              Eigen::Ref<Eigen::VectorXd> out, Eigen::Index first_rows = -1) {
  constexpr int kMaxJoints = 32;
  const Eigen::Index stride = lever.rows(), cols = lever.cols();
  const Eigen::Index rows = first_rows >= 0 ? std::min(first_rows, stride) : stride;
  if (cols > kMaxJoints) {
    for (Eigen::Index i = 0; i < rows; ++i)
      out[i] = linkDisplacement(lever, static_cast<int>(i), x, y);
    return;
  }
  double d[kMaxJoints];
  for (Eigen::Index j = 0; j < cols; ++j) d[j] = std::abs(x[j] - y[j]);
  leverSums(lever, d, out, first_rows);
}

/// The second-order weights of the posture lever bound (CollisionWorld::postureLevers):
/// w[k] = a[k] sum_{j < k} a[j], for joint moves a (>= 0), so that sum_k L(i, k) w[k] is the
/// bound's term sum_j a_j sum_{k > j} L(i, k) a_k.
inline void secondOrderWeights(const double* a, Eigen::Index n, double* w) {
  double prefix = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    w[k] = a[k] * prefix;
    prefix += a[k];
  }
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
