#include "imitate/adapt/enac_critic.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

EnacCritic::EnacCritic(int dim, double ridge) : dim_(dim), ridge_(ridge) {
  checkArgument(dim >= 1, "EnacCritic: dim must be >= 1");
  checkArgument(ridge >= 0.0, "EnacCritic: ridge must be >= 0");
  reset();
  // A factorised LDLT has every member set; a fresh one leaves its status unset, which copying
  // the critic (std::vector's fill constructor does) would read. solve() refactorises first.
  ldlt_.compute(Eigen::MatrixXd::Identity(dim + 1, dim + 1));
  M_.resize(dim + 1, dim + 1);
  phi_.resize(dim + 1);
  x_.resize(dim + 1);
}

void EnacCritic::reset() {
  A_ = Eigen::MatrixXd::Zero(dim_ + 1, dim_ + 1);
  b_ = Eigen::VectorXd::Zero(dim_ + 1);
  episodes_ = 0;
}

void EnacCritic::add(const Eigen::Ref<const Eigen::VectorXd>& psi, double reward) {
  checkSize("EnacCritic::add psi", dim_, psi.size());
  phi_[0] = 1.0;
  phi_.tail(dim_) = psi;
  A_.noalias() += phi_ * phi_.transpose();
  b_.noalias() += phi_ * reward;
  ++episodes_;
}

bool EnacCritic::solve(Eigen::Ref<Eigen::VectorXd> w, double* v) {
  checkSize("EnacCritic::solve w", dim_, w.size());
  if (episodes_ == 0 || !A_.allFinite() || !b_.allFinite()) {
    w.setZero();
    if (v) *v = 0.0;
    return false;
  }
  const double lambda = ridge_ * (A_.trace() / (dim_ + 1)) + 1e-300;
  M_ = A_;
  M_.diagonal().array() += lambda;
  ldlt_.compute(M_);
  x_ = ldlt_.solve(b_);
  if (ldlt_.info() != Eigen::Success || !x_.allFinite()) {
    // Fall back to the pseudo-inverse by complete orthogonal decomposition.
    x_ = M_.completeOrthogonalDecomposition().solve(b_);
    if (!x_.allFinite()) x_.setZero();
  }
  w = x_.tail(dim_);
  if (v) *v = x_[0];
  return true;
}

void EnacCritic::forget(double beta) {
  A_ *= beta;
  b_ *= beta;
}

GradientConvergence::GradientConvergence(int window, double epsilon)
    : window_(window), epsilon_(epsilon) {
  checkArgument(window >= 1, "GradientConvergence: window must be >= 1");
  checkArgument(epsilon > 0.0, "GradientConvergence: epsilon must be > 0");
}

double GradientConvergence::angle(const Eigen::Ref<const Eigen::VectorXd>& a,
                                  const Eigen::Ref<const Eigen::VectorXd>& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 1e-300) || !(nb > 1e-300)) return M_PI / 2;
  const double c = std::max(-1.0, std::min(1.0, a.dot(b) / (na * nb)));
  return std::acos(c);
}

bool GradientConvergence::push(const Eigen::Ref<const Eigen::VectorXd>& w) {
  const int slots = window_ + 1;
  if (static_cast<int>(ring_.size()) != slots) ring_.resize(slots);
  const int newest = next_;
  ring_[newest] = w;  // allocates only while a slot is new
  next_ = (next_ + 1) % slots;
  count_ = std::min(count_ + 1, slots);
  if (count_ < slots) return false;
  streak_ = angle(ring_[newest], ring_[next_]) <= epsilon_ ? streak_ + 1 : 0;
  return streak_ >= window_;
}

void GradientConvergence::reset() {
  count_ = 0;
  next_ = 0;
  streak_ = 0;
}

}  // namespace imitate
