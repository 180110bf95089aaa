// An arm and its collision geometry from URDF (and, optionally, SRDF): any serial chain of
// revolute, continuous and prismatic joints, with fixed joints anywhere along it, becomes an
// ArmModel; the primitive collision shapes of its links (and of the links hanging off it, such
// as a gripper's fingers) become an ArmGeometry; the SRDF adds named postures and the link
// pairs never checked for self-collision. pandaArm() is the Franka Emika Panda shipped with the
// library (collision/robots/panda/).
//
// The chain is the path of joints from `base_link` down to `tip_link`:
//  - revolute, continuous (revolute with infinite limits) and prismatic joints become the
//    ArmModel's joints, in order (name, origin xyz -> offset, origin rpy -> rotation, axis,
//    limits from <limit>); a zero rpy gives exactly the identity rotation, and an origin with
//    no fixed joint before it is copied as written (no arithmetic);
//  - fixed joints fold into the origin of the next movable joint, those after the last movable
//    joint into the tool frame (ArmModel::tip(); the tool point is tip_link's origin);
//  - a mimic, floating or planar joint on the chain is an error.
// Links below the chain's links but off the chain hang rigidly from the chain body above them,
// their joints frozen at the SRDF "default" group_state (a mimic joint at multiplier * master +
// offset), else at 0 clamped into their limits (a floating or planar joint at its origin).
// Links above base_link are ignored.
//
// Collision shapes come from each link's <collision> elements: sphere, box and cylinder. A
// cylinder with a sphere of its radius centred on each end cap, on the same link (the way
// capsules are written in URDF), becomes one capsule between the two sphere centres. Meshes
// are not supported (InputError). Shapes are named after their link ("<link>" when the link
// has one shape, else "<link>#0", "<link>#1", ... in document order), sit on body i = the last
// movable chain joint at or above their link (-1: the base), and are listed by body, then by
// link in document order.
//
// Every problem in the files is an InputError naming the file and the element.
//
// Units: metres and radians throughout (as in URDF).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "imitate/collision/arm_geometry.hpp"
#include "imitate/core/arm_model.hpp"

namespace imitate {

struct UrdfArmOptions {
  /// Root of the chain (its frame is the arm's base frame); empty: the URDF's root link.
  std::string base_link;
  /// End of the chain; the tool point is its origin. Empty: the SRDF's end_effector
  /// parent_link, else the one leaf link below base_link reached through the most movable
  /// (revolute, continuous, prismatic), non-mimic joints (an error listing the candidates on a
  /// tie). Without an SRDF, note that a gripper finger may win that count (the Panda's
  /// panda_leftfinger, 8 joints): name the tip then.
  std::string tip_link;
  /// World pose of base_link (ArmModel::base()).
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  /// Fill ArmGeometry::self_pairs: every pair of shapes on different links whose bodies are
  /// neither the same nor adjacent (body indices differing by 1, the base -1 being adjacent
  /// to 0), and whose links are not a disable_collisions pair of the SRDF. false: none.
  bool self_collision = true;
  /// [m] How close a sphere's centre must be to a cylinder's end-cap centre, and its radius to
  /// the cylinder's, for the three to make one capsule (absorbs URDFs writing 1.57 for pi/2).
  double capsule_tolerance = 1e-3;
};

struct UrdfArm {
  /// Named after the URDF's robot; its joints are the chain's movable joints, base to tip.
  ArmModel arm;
  ArmGeometry geometry;
  /// SRDF group_states by name, as chain postures (dim arm.dof(), [rad or m]); a chain joint
  /// the state does not mention is at 0 clamped into its limits. Joints of the state that are
  /// not on the chain are ignored.
  std::map<std::string, Eigen::VectorXd> postures;
  /// SRDF disable_collisions, as link names in the file's order (link1, link2).
  std::vector<std::pair<std::string, std::string>> disabled_pairs;
  /// Where the URDF and SRDF came from: file paths, or "<builtin panda>" (srdf_source: as
  /// given, empty from loadUrdfArm without an SRDF).
  std::string urdf_source;
  std::string srdf_source;
};

/// Reads the URDF at `urdf_path` and, unless `srdf_path` is empty, the SRDF at `srdf_path`.
/// Throws InputError naming the file when a file cannot be read or its content is rejected
/// (see parseUrdfArm).
UrdfArm loadUrdfArm(const std::string& urdf_path, const std::string& srdf_path,
                    const UrdfArmOptions& options = {});

/// As loadUrdfArm, from the files' text; `urdf_source` and `srdf_source` name them in error
/// messages. An empty `srdf_text` means no SRDF. Throws InputError, naming the source and the
/// element, for: a URDF or SRDF that does not parse (with urdfdom's or tinyxml2's reason; an
/// element urdfdom skips with a logged error, such as a <collision> with a non-number, too), an
/// unknown base or tip link, a tip that is not below the base, a chain without a movable joint
/// or with a mimic, floating or planar joint, a revolute or prismatic chain joint without
/// <limit> or with lower >= upper, a mesh or a non-positive size, a non-finite number, and an
/// SRDF group_state or disable_collisions naming an unknown joint or link (a group_state value
/// outside its chain joint's limits too).
UrdfArm parseUrdfArm(const std::string& urdf_text, const std::string& urdf_source,
                     const std::string& srdf_text, const std::string& srdf_source,
                     const UrdfArmOptions& options = {});

/// The built-in Franka Emika Panda (collision/robots/panda/: panda.urdf and panda.srdf,
/// embedded in the library at build time): chain panda_link0 -> panda_hand_tcp (7 revolute
/// joints panda_joint1..7; the tool frame's z points out of the gripper), 13 capsules
/// including the hand and both fingers (frozen at the SRDF default opening, 1 mm), and the
/// SRDF's "default" posture. `options` apply; empty base_link and tip_link mean panda_link0
/// and panda_hand_tcp.
UrdfArm pandaArm(const UrdfArmOptions& options = {});

}  // namespace imitate
