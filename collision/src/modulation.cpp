#include "imitate/collision/modulation.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

const OptionTable<ModulationOptions>& modulationOptionTable() {
  static const OptionTable<ModulationOptions> table = [] {
    using R = OptionRange;
    OptionTable<ModulationOptions> t("modulation");
    t.real("rho", &ModulationOptions::rho, R::above(0.0), "",
           "Reactivity: D's eigenvalues are 1 -+ 1/Gamma^(1/rho)");
    t.real("margin", &ModulationOptions::margin, R::atLeast(0.0), "m",
           "Safety margin added to every obstacle");
    t.real("distance_scale", &ModulationOptions::distance_scale, R::above(0.0), "m",
           "l: Gamma = 1 + d / l near an obstacle");
    t.real("influence", &ModulationOptions::influence, R::above(0.0), "m",
           "Distance beyond which an obstacle does not modulate");
    t.integer("points_per_link", &ModulationOptions::points_per_link, R::closed(1, 100), "",
              "Control points along each link capsule (ends included)");
    t.real("hand_weight", &ModulationOptions::hand_weight, R::above(0.0), "",
           "Least-squares weight of the hand point");
    t.real("link_weight", &ModulationOptions::link_weight, R::atLeast(0.0), "",
           "Least-squares weight of the link points");
    t.real("damping", &ModulationOptions::damping, R::above(0.0), "m",
           "lambda of the damped least squares back to joint velocities");
    t.real("tangent_gain", &ModulationOptions::tangent_gain, R::closed(0.0, 1.0), "",
           "Factor on D's tangential stretch 1 + 1/Gamma^(1/rho) (1: the paper's D)");
    t.real("goal_radius", &ModulationOptions::goal_radius, R::above(0.0), "m",
           "Fade-out radius about a point's goal position for obstacles next to it");
    return t;
  }();
  return table;
}

bool ModulationOptions::isValid(std::string* error) const {
  return modulationOptionTable().validate(*this, error);
}

double obstacleDistance(const Obstacle& o, const Eigen::Vector3d& x, Eigen::Vector3d* normal) {
  const Eigen::Isometry3d pose = o.pose();
  const Eigen::Vector3d y = pose.linear().transpose() * (x - pose.translation());
  Eigen::Vector3d n_local;
  double d = 0.0;
  switch (o.type) {
    case ShapeType::kSphere: {
      const double r = y.norm();
      d = r - o.radius;
      n_local = r > 1e-12 ? Eigen::Vector3d(y / r) : Eigen::Vector3d::UnitZ();
      break;
    }
    case ShapeType::kCapsule: {
      const double half = 0.5 * o.length;
      const Eigen::Vector3d diff(y.x(), y.y(), y.z() - std::clamp(y.z(), -half, half));
      const double r = diff.norm();
      d = r - o.radius;
      n_local = r > 1e-12 ? Eigen::Vector3d(diff / r) : Eigen::Vector3d::UnitX();
      break;
    }
    case ShapeType::kBox: {
      const Eigen::Vector3d h = 0.5 * o.size;
      const Eigen::Vector3d q = y.cwiseAbs() - h;
      const Eigen::Vector3d u = q.cwiseMax(0.0);
      const double out = u.norm();
      if (out > 0.0) {
        d = out;
        for (int k = 0; k < 3; ++k) n_local[k] = (y[k] < 0.0 ? -u[k] : u[k]) / out;
      } else {
        int k = 0;
        d = q.maxCoeff(&k);
        n_local.setZero();
        n_local[k] = y[k] < 0.0 ? -1.0 : 1.0;
      }
      break;
    }
  }
  if (normal) *normal = pose.linear() * n_local;
  return d;
}

double modulationGamma(double d, const ModulationOptions& o) {
  if (d <= 0.0) return 1.0;
  if (d >= o.influence) return std::numeric_limits<double>::infinity();
  return 1.0 + d / (o.distance_scale * (1.0 - d / o.influence));
}

ObstacleSample sampleObstacle(const Obstacle& obstacle, const Eigen::Vector3d& x, double inflate,
                              const ModulationOptions& options) {
  ObstacleSample s;
  const double d = obstacleDistance(obstacle, x, &s.normal) - inflate;
  s.gamma = modulationGamma(d, options);
  const Eigen::Vector3d r = x - obstacle.center;
  const double rn = r.norm();
  s.reference = rn > 1e-12 ? Eigen::Vector3d(r / rn) : s.normal;
  // Guard a reference direction (nearly) tangent to the surface: only a point at the centre of
  // a degenerate shape gets here; fall back to the normal.
  if (s.reference.dot(s.normal) < 1e-6) s.reference = s.normal;
  return s;
}

namespace {
// Orthonormal e1, e2 spanning the plane orthogonal to the unit vector n.
void tangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& e1, Eigen::Vector3d& e2) {
  const Eigen::Vector3d a =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = n.cross(a).normalized();
  e2 = n.cross(e1);
}
}  // namespace

Eigen::Vector3d modulateVelocity(const ObstacleSample* samples, int count, const Eigen::Vector3d& v,
                                 double rho, double tangent_gain) {
  Eigen::Vector3d out = v;
  double max_s = 0.0;
  for (int i = 0; i < count; ++i) {
    const ObstacleSample& si = samples[i];
    if (!std::isfinite(si.gamma) || si.fade <= 0.0) continue;
    // Khansari-Zadeh and Billard 2012: w_i = prod_j (G_j - 1) / ((G_i - 1) + (G_j - 1)).
    double w = 1.0;
    for (int j = 0; j < count && w > 0.0; ++j) {
      if (j == i || !std::isfinite(samples[j].gamma) || samples[j].fade <= 0.0) continue;
      const double gi = si.gamma - 1.0, gj = samples[j].gamma - 1.0;
      w *= gi + gj > 0.0 ? gj / (gi + gj) : 0.5;
    }
    if (w <= 0.0) continue;
    const double s = si.fade * w / std::pow(si.gamma, 1.0 / rho);
    max_s = std::max(max_s, tangent_gain * s);
    Eigen::Matrix3d E;
    Eigen::Vector3d e1, e2;
    tangentBasis(si.normal, e1, e2);
    E.col(0) = si.reference;
    E.col(1) = e1;
    E.col(2) = e2;
    Eigen::Vector3d c = E.partialPivLu().solve(out);
    if (c[0] < 0.0) c[0] *= 1.0 - s;  // toward the obstacle: the radial part shrinks
    c[1] *= 1.0 + tangent_gain * s;
    c[2] *= 1.0 + tangent_gain * s;
    out = E * c;
  }
  const double cap = (1.0 + max_s) * v.norm(), speed = out.norm();
  if (speed > cap && speed > 0.0) out *= cap / speed;
  return out;
}

Eigen::Vector3d modulatePoint(const std::vector<Obstacle>& obstacles, const Eigen::Vector3d& x,
                              const Eigen::Vector3d& v, const ModulationOptions& options,
                              double radius) {
  std::vector<ObstacleSample> samples;
  samples.reserve(obstacles.size());
  for (const Obstacle& o : obstacles)
    samples.push_back(sampleObstacle(o, x, radius + options.margin, options));
  return modulateVelocity(samples.data(), static_cast<int>(samples.size()), v, options.rho,
                          options.tangent_gain);
}

std::vector<ControlPoint> armControlPoints(const ArmModel& arm, const ArmGeometry& geometry,
                                           const ModulationOptions& options) {
  std::vector<ControlPoint> pts;
  ControlPoint hand;
  hand.body = arm.dof() - 1;
  hand.local = arm.handOffset();
  hand.radius = geometry.handRadius(arm);
  hand.hand = true;
  pts.push_back(hand);
  auto add = [&](int body, const Eigen::Vector3d& local, double radius) {
    for (ControlPoint& p : pts) {
      if (p.body == body && (p.local - local).norm() < 1e-6) {
        p.radius = std::max(p.radius, radius);
        return;
      }
    }
    ControlPoint c;
    c.body = body;
    c.local = local;
    c.radius = radius;
    pts.push_back(c);
  };
  for (const LinkShape& s : geometry.links) {
    if (s.body < 0) continue;  // the base does not move
    Eigen::Vector3d a, b;
    double r = 0.0;
    s.boundingCapsule(a, b, r);
    const int m = options.points_per_link;
    if ((b - a).norm() < 1e-9 || m == 1) {
      add(s.body, 0.5 * (a + b), r);
      continue;
    }
    for (int k = 0; k < m; ++k) add(s.body, a + (b - a) * (static_cast<double>(k) / (m - 1)), r);
  }
  return pts;
}

namespace {
struct ModulationWorkspace : VelocityFilterWorkspace {
  ModulationWorkspace(const ArmModel& arm, int obstacles)
      : data(arm),
        J(3, arm.dof()),
        A(arm.dof(), arm.dof()),
        b(arm.dof()),
        delta(arm.dof()),
        llt(arm.dof()),
        samples(obstacles) {}
  ArmData data;
  Eigen::MatrixXd J, A;
  Eigen::VectorXd b, delta;
  Eigen::LLT<Eigen::MatrixXd> llt;
  std::vector<ObstacleSample> samples;
};

double smoothstep(double s) {
  if (s >= 1.0) return 1.0;
  if (s <= 0.0) return 0.0;
  return s * s * (3.0 - 2.0 * s);
}
}  // namespace

ModulationFilter::ModulationFilter(const ArmModel& arm, const ArmGeometry& geometry,
                                   std::vector<Obstacle> obstacles, const Eigen::VectorXd& goal,
                                   const ModulationOptions& options)
    : arm_(arm), obstacles_(std::move(obstacles)), options_(options) {
  std::string why;
  checkArgument(options_.isValid(&why), why);
  checkSize("ModulationFilter goal", arm_.dof(), goal.size());
  points_ = armControlPoints(arm_, geometry, options_);
  const int no = static_cast<int>(obstacles_.size());
  inflate_.assign(points_.size() * no, 0.0);
  fades_.assign(points_.size() * no, 0);
  ArmData data(arm_);
  arm_.forwardKinematics(goal, data);
  for (size_t j = 0; j < points_.size(); ++j) {
    const ControlPoint& p = points_[j];
    goal_points_.push_back(data.frames[p.body] * p.local);
    for (int i = 0; i < no; ++i) {
      const double dg = obstacleDistance(obstacles_[i], goal_points_.back()) - p.radius;
      double margin = options_.margin;
      if (dg - margin < options_.influence) {
        margin = std::min(margin, 0.5 * std::max(dg, 0.0));
        fades_[j * no + i] = 1;
      }
      inflate_[j * no + i] = p.radius + margin;
    }
  }
}

std::unique_ptr<VelocityFilterWorkspace> ModulationFilter::makeWorkspace() const {
  return std::make_unique<ModulationWorkspace>(arm_, static_cast<int>(obstacles_.size()));
}

Eigen::Vector3d ModulationFilter::pointPosition(int j,
                                                const Eigen::Ref<const Eigen::VectorXd>& q) const {
  ArmData data(arm_);
  arm_.forwardKinematics(q, data);
  return data.frames[points_.at(j).body] * points_.at(j).local;
}

void ModulationFilter::jacobianAt(const ArmData& data, int body, const Eigen::Vector3d& x,
                                  Eigen::Ref<Eigen::MatrixXd> J) const {
  // Joints 0..body move the point.
  for (int i = 0; i < arm_.dof(); ++i) {
    if (i > body) {
      J.col(i).setZero();
      continue;
    }
    const Eigen::Vector3d z = data.frames[i].linear() * arm_.joints()[i].axis;
    if (arm_.joints()[i].type == JointType::kPrismatic)
      J.col(i) = z;
    else
      J.col(i) = z.cross(x - data.frames[i].translation());
  }
}

void ModulationFilter::pointJacobian(int j, const Eigen::Ref<const Eigen::VectorXd>& q,
                                     Eigen::Ref<Eigen::MatrixXd> J) const {
  checkSize("ModulationFilter::pointJacobian rows", 3, J.rows());
  checkSize("ModulationFilter::pointJacobian cols", arm_.dof(), J.cols());
  ArmData data(arm_);
  arm_.forwardKinematics(q, data);
  const ControlPoint& p = points_.at(j);
  jacobianAt(data, p.body, data.frames[p.body] * p.local, J);
}

int ModulationFilter::nearestObstacle(const Eigen::Ref<const Eigen::VectorXd>& q,
                                      double* distance) const {
  ArmData data(arm_);
  arm_.forwardKinematics(q, data);
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (const ControlPoint& p : points_) {
    const Eigen::Vector3d x = data.frames[p.body] * p.local;
    for (size_t i = 0; i < obstacles_.size(); ++i) {
      const double d = obstacleDistance(obstacles_[i], x) - p.radius;
      if (d < bd) {
        bd = d;
        best = static_cast<int>(i);
      }
    }
  }
  if (distance) *distance = bd;
  return best;
}

void ModulationFilter::filter(VelocityFilterWorkspace& base, double t,
                              const Eigen::Ref<const Eigen::VectorXd>& pos,
                              Eigen::Ref<Eigen::VectorXd> cmd) const {
  (void)t;
  auto& ws = static_cast<ModulationWorkspace&>(base);
  const int n = arm_.dof(), no = static_cast<int>(obstacles_.size());
  arm_.forwardKinematics(pos, ws.data);
  bool any = false;
  for (size_t j = 0; j < points_.size(); ++j) {
    const ControlPoint& p = points_[j];
    const Eigen::Vector3d x = ws.data.frames[p.body] * p.local;
    bool active = false;
    for (int i = 0; i < no; ++i) {
      ObstacleSample& s = ws.samples[i];
      s = sampleObstacle(obstacles_[i], x, inflate_[j * no + i], options_);
      if (fades_[j * no + i])
        s.fade = smoothstep((x - goal_points_[j]).norm() / options_.goal_radius);
      active = active || (std::isfinite(s.gamma) && s.fade > 0.0);
    }
    if (!active) continue;
    jacobianAt(ws.data, p.body, x, ws.J);
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) v += ws.J.col(i) * cmd[i];
    const Eigen::Vector3d e =
        modulateVelocity(ws.samples.data(), no, v, options_.rho, options_.tangent_gain) - v;
    if (e.squaredNorm() == 0.0) continue;
    if (!any) {
      ws.A.setZero();
      ws.b.setZero();
      any = true;
    }
    const double w = p.hand ? options_.hand_weight : options_.link_weight;
    const double w2 = w * w;
    for (int r = 0; r < n; ++r) {
      ws.b[r] += w2 * ws.J.col(r).dot(e);
      for (int c = 0; c <= r; ++c) ws.A(r, c) += w2 * ws.J.col(r).dot(ws.J.col(c));
    }
  }
  if (!any) return;
  for (int r = 0; r < n; ++r) {
    ws.A(r, r) += options_.damping * options_.damping;
    for (int c = 0; c < r; ++c) ws.A(c, r) = ws.A(r, c);
  }
  ws.llt.compute(ws.A);
  ws.delta = ws.llt.solve(ws.b);
  cmd += ws.delta;
}

}  // namespace imitate
