// Reactive obstacle avoidance by DS modulation (S. M. Khansari-Zadeh and A. Billard, "A
// dynamical system approach to realtime obstacle avoidance", Autonomous Robots 32, 2012; the
// reference-direction form of L. Huber, A. Billard and J.-J. Slotine, IEEE RA-L 2019): near
// obstacle i a point's nominal velocity v becomes M_i(x) v, M_i = E D E^-1, with
//   E = [r, e1, e2]  r the reference direction (from the obstacle's centre to x), e1, e2 an
//                    orthonormal basis of the plane tangent to the obstacle's distance surface
//                    (orthogonal to the outward normal n),
//   D = diag(1 - w/Gamma^(1/rho), 1 + w/Gamma^(1/rho), 1 + w/Gamma^(1/rho)),
// the radial eigenvalue set to 1 when v moves away from the obstacle (its r-coordinate >= 0), the
// tangential stretch scaled by tangent_gain (1: as written; the arm methods use 0).
// Gamma_i(x) >= 1 outside the obstacle inflated by the point's radius and a safety margin:
//   Gamma = 1 + d / (l (1 - d / h))  for 0 <= d < h,  Gamma = inf (M = I) for d >= h,
// d the distance to the inflated surface, l the distance scale, h the influence distance. Several
// obstacles combine as in Khansari-Zadeh 2012: M = prod_i M_i with the weights
//   w_i = prod_{j != i} (Gamma_j - 1) / ((Gamma_i - 1) + (Gamma_j - 1))
// over the obstacles in reach. The modulated speed is capped at (1 + 1/Gamma^(1/rho)) |v| (the
// non-orthogonal E can stretch a velocity near a thin plate's edge). Gamma comes from exact
// distances to boxes, spheres and capsules; every shape is convex and its centre is its
// reference point, so r . n > 0 outside it and E is invertible.
//
// For an arm (ModulationFilter, a VelocityFilter): control points on the arm (the hand point and
// points_per_link points along every link capsule, each with the capsule's radius) get their
// task-space velocity J_j qdot modulated, and the joint velocity is corrected by damped least
// squares, (sum_j w_j^2 J_j^T J_j + lambda^2 I) dq = sum_j w_j^2 J_j^T (M_j J_j qdot - J_j qdot)
// over the points in reach of an obstacle, so the nominal joint DS is kept in the points' null
// space. A point whose own goal position (forward kinematics of the goal posture) lies within
// an obstacle's influence (the hand above the task box) gets that obstacle's margin cut to half
// its clearance there and the obstacle's modulation faded out (smoothstep) within goal_radius of
// the goal position, so the goal stays reachable.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "imitate/collision/arm_geometry.hpp"
#include "imitate/collision/obstacle.hpp"
#include "imitate/core/arm_model.hpp"
#include "imitate/core/option_schema.hpp"
#include "imitate/core/velocity_filter.hpp"

namespace imitate {

struct ModulationOptions {
  double rho = 1.0;              ///< reactivity (the exponent 1/rho in D)
  double margin = 0.01;          ///< safety margin added to every obstacle [m]
  double distance_scale = 0.02;  ///< l: Gamma = 1 + d / l near the surface [m]
  double influence = 0.05;       ///< h: beyond this distance an obstacle has no effect [m]
  int points_per_link = 3;       ///< control points along each link capsule (ends included)
  double hand_weight = 1.0;      ///< least-squares weight of the hand point
  double link_weight = 1.0;      ///< least-squares weight of the link points
  double damping = 0.02;         ///< lambda of the damped least squares [m]
  double goal_radius = 0.1;      ///< fade-out radius about a point's goal position [m]
  /// Factor on the tangential stretch: D's tangential eigenvalues are 1 + tangent_gain w /
  /// Gamma^(1/rho). 1 is the paper's D. The arm's DS is second order (each step's command starts
  /// from the velocity the last step took), so a stretch compounds from step to step there; the
  /// modulation methods use 0 (tangential part kept, radial part shrunk: a non-expansive M).
  double tangent_gain = 1.0;
  bool isValid(std::string* error) const;
};
const OptionTable<ModulationOptions>& modulationOptionTable();

/// Signed distance of x (world) to the obstacle's surface [m] (negative inside) and the outward
/// unit normal of the distance field at x (the gradient; inside a box the nearest face's).
double obstacleDistance(const Obstacle& obstacle, const Eigen::Vector3d& x,
                        Eigen::Vector3d* normal = nullptr);

/// Gamma of a distance d to the inflated surface: 1 at d <= 0, +inf at d >= influence.
double modulationGamma(double d, const ModulationOptions& options);

/// One obstacle as a point sees it.
struct ObstacleSample {
  double gamma = std::numeric_limits<double>::infinity();  ///< +inf: out of reach
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();       ///< outward unit normal
  Eigen::Vector3d reference = Eigen::Vector3d::UnitZ();    ///< unit reference direction
  double fade = 1.0;  ///< factor on w/Gamma^(1/rho) in [0, 1] (goal fade-out)
};

/// The sample of `obstacle` for a point at x of radius `inflate` (its radius plus margin) [m].
ObstacleSample sampleObstacle(const Obstacle& obstacle, const Eigen::Vector3d& x, double inflate,
                              const ModulationOptions& options);

/// The modulated velocity prod_i M_i v over `count` samples (combination weights from their
/// Gammas; samples out of reach are skipped). Allocation-free.
Eigen::Vector3d modulateVelocity(const ObstacleSample* samples, int count, const Eigen::Vector3d& v,
                                 double rho);

/// Convenience for a point (radius `radius`) among `obstacles`: samples each with
/// radius + options.margin and modulates v.
Eigen::Vector3d modulatePoint(const std::vector<Obstacle>& obstacles, const Eigen::Vector3d& x,
                              const Eigen::Vector3d& v, const ModulationOptions& options,
                              double radius = 0.0);

/// A control point on the arm.
struct ControlPoint {
  int body = 0;                                     ///< joint frame it moves with (0..n-1)
  Eigen::Vector3d local = Eigen::Vector3d::Zero();  ///< position in that frame [m]
  double radius = 0.0;                              ///< [m]
  bool hand = false;
};

/// The hand point (radius geometry.handRadius) and options.points_per_link points along the
/// (bounding) capsule of every shape on a moving body (one for a sphere).
std::vector<ControlPoint> armControlPoints(const ArmModel& arm, const ArmGeometry& geometry,
                                           const ModulationOptions& options);

/// The modulation of an arm's joint velocity among a scene's obstacles, for goal posture `goal`.
class ModulationFilter : public VelocityFilter {
 public:
  ModulationFilter(const ArmModel& arm, const ArmGeometry& geometry,
                   std::vector<Obstacle> obstacles, const Eigen::VectorXd& goal,
                   const ModulationOptions& options);
  std::unique_ptr<VelocityFilterWorkspace> makeWorkspace() const override;
  void filter(VelocityFilterWorkspace& ws, double t, const Eigen::Ref<const Eigen::VectorXd>& pos,
              Eigen::Ref<Eigen::VectorXd> cmd) const override;

  const std::vector<ControlPoint>& controlPoints() const { return points_; }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const ModulationOptions& options() const { return options_; }
  /// World position of control point j at posture q.
  Eigen::Vector3d pointPosition(int j, const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// The 3 x n Jacobian of control point j's world position at posture q (columns beyond the
  /// point's body are 0).
  void pointJacobian(int j, const Eigen::Ref<const Eigen::VectorXd>& q,
                     Eigen::Ref<Eigen::MatrixXd> J) const;
  /// The nearest obstacle to the arm's control points at q (index, -1 if none) and the distance
  /// of the nearest point's surface to it [m].
  int nearestObstacle(const Eigen::Ref<const Eigen::VectorXd>& q, double* distance) const;

 private:
  void jacobianAt(const ArmData& data, int body, const Eigen::Vector3d& x,
                  Eigen::Ref<Eigen::MatrixXd> J) const;

  ArmModel arm_;
  std::vector<Obstacle> obstacles_;
  std::vector<ControlPoint> points_;
  ModulationOptions options_;
  // Per (point j, obstacle i), index j * obstacles + i: the inflation (radius + margin) and
  // whether the goal fade applies; per point its goal position.
  std::vector<double> inflate_;
  std::vector<char> fades_;
  std::vector<Eigen::Vector3d> goal_points_;
};

}  // namespace imitate
