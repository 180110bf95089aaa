// Kinematic model of a serial arm of revolute and prismatic joints: forward kinematics of every
// joint frame and of the hand (tool) point, the geometric Jacobian, joint limits with the paper's
// limit factor L, and damped-least-squares inverse kinematics for the hand position. The
// built-in HOAP-3 arm is written out in hoap3.cpp; any serial arm comes from URDF through
// imitate::collision's loadUrdfArm (urdf_arm.hpp).
//
// The model is immutable; the functions that need scratch take an ArmData built from it
// (Pinocchio's Model/Data split), so several threads can share one model.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace imitate {

enum class JointType { kRevolute, kPrismatic };

/// One joint. Its frame is the previous frame (the base for the first joint), translated by
/// `offset`, rotated by `rotation` (both expressed in the previous frame: URDF's joint origin xyz
/// and rpy), and then moved by the joint value along or about `axis` (a unit vector in the new
/// frame, which is the same before and after the motion). A revolute joint's value is an angle
/// [rad], a prismatic joint's a displacement [m]. A continuous joint is revolute with infinite
/// limits.
struct JointSpec {
  std::string name;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< [m], in the parent frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit axis
  double lower = -M_PI;                              ///< lower joint limit [rad or m]
  double upper = M_PI;                               ///< upper joint limit [rad or m]
  JointType type = JointType::kRevolute;
  /// Fixed rotation after the offset (identity: HOAP-3 and any arm whose joint frames are all
  /// parallel at q = 0).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// Joint-space box with the smooth slow-down band of the paper's footnote 1.
struct JointLimits {
  Eigen::VectorXd lower;  ///< [rad], dim n
  Eigen::VectorXd upper;  ///< [rad], dim n
  /// Width of the band inside each limit where L falls from 1 to 0 [rad]; 0 disables L.
  double margin = 10.0 * M_PI / 180.0;

  /// Unbounded limits of dimension n (L is 1 everywhere): the pure DS with no arm.
  static JointLimits unbounded(int n);

  int dim() const { return static_cast<int>(lower.size()); }
  bool contains(const Eigen::Ref<const Eigen::VectorXd>& q, double tol = 0.0) const;

  /// The limit factor L for joint i moving from q in direction `direction` (the sign of its
  /// velocity): 1 outside the band, a smoothstep down to 0 at the limit being approached, and 1
  /// when moving away from it, so a joint at its limit can always come back.
  double factor(int i, double q, double direction) const;
  /// As above, for a motion with a goal: when the goal lies inside the band of the limit being
  /// approached, the band toward that limit starts at the goal instead (L = 1 up to the goal,
  /// then the smoothstep down to 0 at the limit), so a goal near a limit is reached at the DS's
  /// own speed instead of at a crawl. A goal outside the band changes nothing.
  double factor(int i, double q, double direction, double goal) const;
};

/// Options of the damped-least-squares IK. Units: metres and radians.
struct IkOptions {
  int max_iterations = 300;     ///< per seed
  double tolerance = 1e-6;      ///< hand position error at which IK has converged [m]
  double damping = 0.02;        ///< DLS damping lambda [m]
  double max_step = 0.2;        ///< largest joint change per iteration [rad]
  double nullspace_gain = 0.1;  ///< pull toward `rest` in the Jacobian's null space [1/iteration]
  bool isValid(std::string* error) const;
};

class ArmModel;

/// Scratch for kinematics: one per thread.
struct ArmData {
  explicit ArmData(const ArmModel& model);
  std::vector<Eigen::Isometry3d> frames;  ///< world pose of each joint frame (after its motion)
  Eigen::Matrix3Xd points;                ///< joint origins 0..n-1 and the hand point (column n)
  Eigen::MatrixXd jacobian;               ///< 6 x n geometric Jacobian of the hand point
};

class ArmModel {
 public:
  /// \param joints  the chain from the base outward (at least one joint)
  /// \param hand_offset  hand point in the last joint's frame [m]
  /// \param base  pose of the chain's root in the world
  ArmModel(std::string name, std::vector<JointSpec> joints, Eigen::Vector3d hand_offset,
           Eigen::Isometry3d base = Eigen::Isometry3d::Identity());
  /// As above, with a whole tool frame in the last joint's frame (its translation is the hand
  /// point; a URDF tip link's fixed joints fold into it).
  ArmModel(std::string name, std::vector<JointSpec> joints, const Eigen::Isometry3d& tip,
           Eigen::Isometry3d base);

  /// The right arm of a HOAP-3-like humanoid: shoulder pitch, roll, yaw and elbow, upper arm
  /// 0.111 m, elbow to hand 0.171 m, software limits 1 degree inside the manual's right-arm
  /// limits. The shoulder sits at `base`; world axes: x forward, y left, z up; at q = 0 the arm
  /// hangs straight down. Every number is in hoap3.cpp.
  static ArmModel hoap3(const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

  const std::string& name() const { return name_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<JointSpec>& joints() const { return joints_; }
  std::vector<std::string> jointNames() const;
  const Eigen::Vector3d& handOffset() const { return hand_offset_; }
  /// The tool frame in the last joint's frame (translation: handOffset()).
  const Eigen::Isometry3d& tip() const { return tip_; }
  const Eigen::Isometry3d& base() const { return base_; }
  /// The same arm with its base at `base` (world pose of the chain's root).
  ArmModel withBase(const Eigen::Isometry3d& base) const;
  const JointLimits& limits() const { return limits_; }
  /// Largest distance from the first joint's origin the hand can reach [m] (sum of link lengths,
  /// prismatic travel included).
  double reach() const { return reach_; }

  /// Fills data.frames and data.points for posture q (dim n, rad). Allocation-free.
  void forwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q, ArmData& data) const;
  /// forwardKinematics plus data.jacobian (rows 0-2 linear, 3-5 angular). Allocation-free.
  void computeJacobian(const Eigen::Ref<const Eigen::VectorXd>& q, ArmData& data) const;
  /// Hand position for posture q [m]. Allocates its scratch; use forwardKinematics in loops.
  Eigen::Vector3d handPosition(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// World pose of the tool frame after forwardKinematics filled `data`.
  Eigen::Isometry3d toolPose(const ArmData& data) const { return data.frames.back() * tip_; }

  /// A posture within the limits whose hand is at `target` (world, m). Starts from `seed`, then
  /// from a fixed set of further seeds, keeping the null-space motion near `rest`.
  /// Throws InputError naming the target when it is out of reach or no posture within the
  /// limits reaches it to `options.tolerance`.
  Eigen::VectorXd inverseKinematics(const Eigen::Vector3d& target,
                                    const Eigen::Ref<const Eigen::VectorXd>& seed,
                                    const IkOptions& options = {}) const;
  /// One DLS solve from `seed` only; returns the residual [m] and writes the posture to q.
  double solveIkFrom(const Eigen::Vector3d& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
                     const Eigen::Ref<const Eigen::VectorXd>& rest, const IkOptions& options,
                     Eigen::VectorXd& q) const;

 private:
  std::string name_;
  std::vector<JointSpec> joints_;
  Eigen::Vector3d hand_offset_;
  Eigen::Isometry3d tip_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d base_;
  JointLimits limits_;
  // Per joint: bit 0, a non-identity origin rotation; bits 1-2, k + 1 when the joint is revolute
  // about +-e_k (0: another axis, or prismatic); bit 3, the axis is -e_k.
  std::vector<char> rotated_;
  double reach_ = 0.0;
};

}  // namespace imitate
