#include "imitate/core/arm_model.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

JointLimits JointLimits::unbounded(int n) {
  JointLimits l;
  l.lower = Eigen::VectorXd::Constant(n, -std::numeric_limits<double>::infinity());
  l.upper = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  l.margin = 0.0;
  return l;
}

bool JointLimits::contains(const Eigen::Ref<const Eigen::VectorXd>& q, double tol) const {
  checkSize("JointLimits::contains q", dim(), q.size());
  for (int i = 0; i < dim(); ++i) {
    if (!(q[i] >= lower[i] - tol && q[i] <= upper[i] + tol)) return false;
  }
  return true;
}

namespace {
// C1 smoothstep on [0, 1]; 0 below, 1 above.
double smoothstep(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  return x * x * (3.0 - 2.0 * x);
}
}  // namespace

double JointLimits::factor(int i, double q, double direction) const {
  if (margin <= 0.0 || direction == 0.0) return 1.0;
  const double room = direction > 0.0 ? upper[i] - q : q - lower[i];
  return smoothstep(room / margin);
}

double JointLimits::factor(int i, double q, double direction, double goal) const {
  if (margin <= 0.0 || direction == 0.0) return 1.0;
  const double limit = direction > 0.0 ? upper[i] : lower[i];
  const double room = direction > 0.0 ? limit - q : q - limit;
  // The goal's own room to that limit, when the goal is on the side being approached.
  const double goal_room = direction > 0.0 ? limit - goal : goal - limit;
  const double band = std::min(margin, std::max(goal_room, 0.0));
  if (band <= 0.0) return 1.0;  // the goal sits at the limit: the clamp alone guards it
  return smoothstep(room / band);
}

bool IkOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (max_iterations < 1) return fail("IkOptions.max_iterations must be >= 1");
  if (!(tolerance > 0.0)) return fail("IkOptions.tolerance must be > 0");
  if (!(damping >= 0.0)) return fail("IkOptions.damping must be >= 0");
  if (!(max_step > 0.0)) return fail("IkOptions.max_step must be > 0");
  if (!(nullspace_gain >= 0.0 && nullspace_gain <= 1.0))
    return fail("IkOptions.nullspace_gain must be in [0, 1]");
  return true;
}

ArmData::ArmData(const ArmModel& model)
    : frames(model.dof(), Eigen::Isometry3d::Identity()),
      points(3, model.dof() + 1),
      jacobian(6, model.dof()) {
  points.setZero();
  jacobian.setZero();
}

namespace {
// +-(k + 1) when `axis` is exactly +-e_k, else 0.
int unitAxis(const Eigen::Vector3d& axis) {
  for (int k = 0; k < 3; ++k) {
    const double v = axis[k];
    if ((v == 1.0 || v == -1.0) && axis[(k + 1) % 3] == 0.0 && axis[(k + 2) % 3] == 0.0)
      return v > 0.0 ? k + 1 : -(k + 1);
  }
  return 0;
}
}  // namespace

ArmModel::ArmModel(std::string name, std::vector<JointSpec> joints, Eigen::Vector3d hand_offset,
                   Eigen::Isometry3d base)
    : ArmModel(std::move(name), std::move(joints),
               Eigen::Isometry3d(Eigen::Translation3d(hand_offset)), base) {}

ArmModel::ArmModel(std::string name, std::vector<JointSpec> joints, const Eigen::Isometry3d& tip,
                   Eigen::Isometry3d base)
    : name_(std::move(name)),
      joints_(std::move(joints)),
      hand_offset_(tip.translation()),
      tip_(tip),
      base_(base) {
  checkArgument(!joints_.empty(), "ArmModel needs at least one joint");
  checkArgument(tip_.matrix().allFinite() && base_.matrix().allFinite(),
                "ArmModel: the tip and base poses must be finite");
  const int n = dof();
  limits_.lower.resize(n);
  limits_.upper.resize(n);
  rotated_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    JointSpec& j = joints_[i];
    IMITATE_CHECK(j.axis.norm() > 1e-12, "ArmModel: joint '" + j.name + "' has a zero axis");
    IMITATE_CHECK(j.lower < j.upper, "ArmModel: joint '" + j.name + "' needs lower < upper");
    IMITATE_CHECK(j.offset.allFinite() && j.rotation.allFinite(),
                  "ArmModel: joint '" + j.name + "' has a non-finite origin");
    IMITATE_CHECK((j.rotation.transpose() * j.rotation - Eigen::Matrix3d::Identity()).norm() < 1e-9,
                  "ArmModel: joint '" + j.name + "' has an origin rotation that is not a rotation");
    IMITATE_CHECK(
        j.type == JointType::kRevolute || (std::isfinite(j.lower) && std::isfinite(j.upper)),
        "ArmModel: prismatic joint '" + j.name + "' needs finite limits");
    j.axis.normalize();
    const int unit = j.type == JointType::kRevolute ? unitAxis(j.axis) : 0;
    rotated_[i] = static_cast<char>((j.rotation != Eigen::Matrix3d::Identity() ? 1 : 0) |
                                    (std::abs(unit) << 1) | (unit < 0 ? 8 : 0));
    limits_.lower[i] = j.lower;
    limits_.upper[i] = j.upper;
    if (i > 0) reach_ += j.offset.norm();
    if (j.type == JointType::kPrismatic) reach_ += std::max(std::abs(j.lower), std::abs(j.upper));
  }
  reach_ += hand_offset_.norm();
  // The band where L acts must fit twice into the narrowest joint range.
  double narrowest = (limits_.upper - limits_.lower).minCoeff();
  limits_.margin = std::min(limits_.margin, 0.25 * narrowest);
}

ArmModel ArmModel::withBase(const Eigen::Isometry3d& base) const {
  return ArmModel(name_, joints_, tip_, base);
}

std::vector<std::string> ArmModel::jointNames() const {
  std::vector<std::string> names;
  for (const auto& j : joints_) names.push_back(j.name);
  return names;
}

namespace {

// pose.rotate(Eigen::AngleAxisd(angle, s e_k)) with the same values, s = +-1, without the general
// rotation matrix and product: Eigen's matrix for +-e_k has (+-)0 off the plane of rotation, (1 -
// c) + c on the axis and sin(angle) times the axis' sign (an exact negation) where its sines go,
// so each column of the product is Eigen's own sum of one or two products (plus exact zeros,
// which change no sum that is not itself 0). With a, b the other two axes in cyclic order and
// s = sign sin(angle): a' = a c + b s, b' = b c - a s, k' = k one.
void rotateAboutUnitAxis(Eigen::Isometry3d& pose, int k, double sign, double angle) {
  const double s = sign * std::sin(angle), c = std::cos(angle);
  const double one = (1.0 - c) + c;
  auto m = pose.linear();
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  for (int r = 0; r < 3; ++r) {
    const double la = m(r, a), lb = m(r, b);
    m(r, a) = la * c + lb * s;
    m(r, b) = lb * c + la * -s;
    m(r, k) = m(r, k) * one;
  }
}

}  // namespace

void ArmModel::forwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q, ArmData& data) const {
  checkSize("ArmModel::forwardKinematics q", dof(), q.size());
  Eigen::Isometry3d pose = base_;
  for (int i = 0; i < dof(); ++i) {
    const JointSpec& j = joints_[i];
    pose.translate(j.offset);
    const int flags = rotated_[i];
    if (flags & 1) pose.rotate(j.rotation);
    if (j.type == JointType::kRevolute) {
      const int unit = (flags >> 1) & 3;
      if (unit != 0) {
        rotateAboutUnitAxis(pose, unit - 1, flags & 8 ? -1.0 : 1.0, q[i]);
      } else {
        pose.rotate(Eigen::AngleAxisd(q[i], j.axis));
      }
    } else {
      pose.translate(q[i] * j.axis);
    }
    data.frames[i] = pose;
    data.points.col(i) = pose.translation();
  }
  data.points.col(dof()) = pose * hand_offset_;
}

void ArmModel::computeJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, ArmData& data) const {
  forwardKinematics(q, data);
  const Eigen::Vector3d p = data.points.col(dof());
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d z = data.frames[i].linear() * joints_[i].axis;
    if (joints_[i].type == JointType::kPrismatic) {
      data.jacobian.block<3, 1>(0, i) = z;
      data.jacobian.block<3, 1>(3, i).setZero();
      continue;
    }
    data.jacobian.block<3, 1>(0, i) = z.cross(p - data.points.col(i));
    data.jacobian.block<3, 1>(3, i) = z;
  }
}

Eigen::Vector3d ArmModel::handPosition(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  ArmData data(*this);
  forwardKinematics(q, data);
  return data.points.col(dof());
}

double ArmModel::solveIkFrom(const Eigen::Vector3d& target,
                             const Eigen::Ref<const Eigen::VectorXd>& seed,
                             const Eigen::Ref<const Eigen::VectorXd>& rest,
                             const IkOptions& options, Eigen::VectorXd& q) const {
  checkSize("ArmModel::inverseKinematics seed", dof(), seed.size());
  checkSize("ArmModel::inverseKinematics rest", dof(), rest.size());
  const int n = dof();
  ArmData data(*this);
  q = seed.cwiseMax(limits_.lower).cwiseMin(limits_.upper);
  Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, n);
  Eigen::VectorXd dq(n);
  // Phase 0 follows the null-space pull toward `rest`; phase 1 polishes without it, in case
  // the pull and a joint limit together stalled phase 0 short of the target.
  for (int phase = 0; phase < 2; ++phase) {
    const double gain = phase == 0 ? options.nullspace_gain : 0.0;
    for (int it = 0; it < options.max_iterations; ++it) {
      computeJacobian(q, data);
      const Eigen::Vector3d err = target - data.points.col(n);
      const double residual = err.norm();
      if (residual < options.tolerance) return residual;
      // Damping that fades with the error: robust far away, quadratic convergence close in.
      const double lambda = options.damping * std::min(1.0, residual / 0.01) + 1e-6;
      J = data.jacobian.topRows<3>();
      std::vector<bool> locked(n, false);
      // Active set: a joint at a limit whose step would push it further out is removed from
      // the solve (its column zeroed), so the other joints take over instead of stalling.
      for (int pass = 0; pass < 2; ++pass) {
        const Eigen::Matrix3d JJt =
            J * J.transpose() + lambda * lambda * Eigen::Matrix3d::Identity();
        const Eigen::LDLT<Eigen::Matrix3d> ldlt(JJt);
        dq = J.transpose() * ldlt.solve(err);
        // The projector uses the undamped pseudo-inverse: with the damped one the secondary
        // task leaks into the primary and IK settles short of the target.
        const Eigen::Matrix3d JJt0 = J * J.transpose() + 1e-12 * Eigen::Matrix3d::Identity();
        const Eigen::MatrixXd Jpinv =
            J.transpose() * JJt0.ldlt().solve(Eigen::Matrix3d::Identity());
        Eigen::VectorXd pull = gain * (rest - q);
        for (int i = 0; i < n; ++i)
          if (locked[i]) pull[i] = 0.0;
        dq += (Eigen::MatrixXd::Identity(n, n) - Jpinv * J) * pull;
        bool changed = false;
        for (int i = 0; i < n; ++i) {
          const bool at_low = q[i] <= limits_.lower[i] + 1e-12 && dq[i] < 0.0;
          const bool at_high = q[i] >= limits_.upper[i] - 1e-12 && dq[i] > 0.0;
          if ((at_low || at_high) && !locked[i]) {
            locked[i] = true;
            J.col(i).setZero();
            changed = true;
          }
        }
        if (!changed) break;
      }
      for (int i = 0; i < n; ++i)
        if (locked[i]) dq[i] = 0.0;
      const double step = dq.cwiseAbs().maxCoeff();
      if (step > options.max_step) dq *= options.max_step / step;
      q = (q + dq).cwiseMax(limits_.lower).cwiseMin(limits_.upper);
    }
  }
  forwardKinematics(q, data);
  return (target - data.points.col(n)).norm();
}

Eigen::VectorXd ArmModel::inverseKinematics(const Eigen::Vector3d& target,
                                            const Eigen::Ref<const Eigen::VectorXd>& seed,
                                            const IkOptions& options) const {
  std::string why;
  checkArgument(options.isValid(&why), why);
  checkArgument(target.allFinite(), "inverseKinematics: target is not finite");
  const double dist = (target - base_ * joints_[0].offset).norm();
  auto fmt = [](const Eigen::Vector3d& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%.4f, %.4f, %.4f)", p.x(), p.y(), p.z());
    return std::string(buf);
  };
  if (dist > reach_) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " is out of reach: %.4f m from the shoulder, the arm reaches %.4f m", dist,
                  reach_);
    throw InputError("hand target " + fmt(target) + buf);
  }
  // Seeds: the caller's, then the middle of the box and a few deterministic spreads around it.
  std::vector<Eigen::VectorXd> seeds{seed};
  // A continuous joint's seeds spread over one turn.
  const Eigen::VectorXd lo =
      limits_.lower.unaryExpr([](double v) { return std::isfinite(v) ? v : -M_PI; });
  const Eigen::VectorXd hi =
      limits_.upper.unaryExpr([](double v) { return std::isfinite(v) ? v : M_PI; });
  const Eigen::VectorXd mid = 0.5 * (lo + hi);
  const Eigen::VectorXd half = 0.5 * (hi - lo);
  seeds.push_back(mid);
  for (int s = 0; s < 8; ++s) {
    Eigen::VectorXd v(dof());
    for (int i = 0; i < dof(); ++i)
      v[i] = mid[i] + half[i] * 0.6 * std::sin(1.7 * (s + 1) * (i + 1));
    seeds.push_back(v);
  }
  Eigen::VectorXd best, q;
  double best_res = std::numeric_limits<double>::infinity();
  for (const auto& s : seeds) {
    const double res = solveIkFrom(target, s, seed, options, q);
    if (res < best_res) {
      best_res = res;
      best = q;
    }
    if (res < options.tolerance) return q;
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, " is not reachable within the joint limits (best residual %.2e m)",
                best_res);
  throw InputError("hand target " + fmt(target) + buf);
}

}  // namespace imitate
