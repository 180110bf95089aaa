// A scene: the arm, its collision geometry, the reaching task and the obstacles around it, read
// from YAML or built in code. Scene::paperDefault() is the paper's box task with one thin plate
// in the way; collision/scenes/paper.yaml is the same scene as a file.
//
// YAML schema (every key is optional; an omitted key takes the paper's value, except
// `obstacles` and `table`, which default to none; unknown keys are errors):
//
//   arm: hoap3                     # or panda, or a map:
//   arm:
//     builtin: hoap3               # hoap3 (default) or panda
//     base: {position: [x, y, z], rpy: [roll, pitch, yaw]}   # pose of the arm's root [m, rad]
//     radii: {upper_arm: 0.025, forearm: 0.02, hand: 0.025}   # round shape radius by name [m]
//   arm:                           # any serial arm from URDF (urdf_arm.hpp)
//     urdf: robots/my_arm.urdf     # relative paths resolve against the scene file's folder
//     srdf: robots/my_arm.srdf     # optional: disable_collisions, the `default` posture, tip
//     base_link: base              # optional (default: the URDF's root)
//     tip_link: tool               # optional (default: the SRDF end effector's parent link)
//     self_collision: true         # optional (default true for URDF arms and the Panda)
//     base: {position: [x, y, z], rpy: [roll, pitch, yaw]}
//   rest: [q0, q1, ...]            # IK seed and null-space rest posture [rad]; default: the
//                                  # SRDF's `default` posture, or HOAP-3's (0.8, -0.3, 0, -1)
//   table: {height: -0.25}         # z of a table top [m]: a 2 m x 2 m x 2 cm slab below it
//                                  # (the paper's lowest start puts the hand at z = -0.205)
//   box:                           # the box the object goes into
//     center: [x, y, z]            # [m]
//     size: [sx, sy, sz]           # edge lengths [m]
//     obstacle: true               # the box is also an obstacle named "box" (see below)
//   target: [x, y, z]              # hand target [m]; default 5 mm above the box's top centre
//   obstacles:                     # any number of named shapes, centre in world coordinates
//     - {name: plate, type: box, center: [x, y, z], size: [sx, sy, sz], rpy: [r, p, y]}
//     - {name: ball, type: sphere, center: [x, y, z], radius: r}
//     - {name: rod, type: capsule, center: [x, y, z], radius: r, length: l, rpy: [r, p, y]}
//   starts:                        # exactly one of:
//     line: {from: [x, y, z], to: [x, y, z], count: 23}   # hand positions, start 1 = `from`
//     points: [[x, y, z], ...]                             # hand positions [m]
//     postures: [[q0, q1, q2, q3], ...]                    # joint values [rad, m]
//
// The box as an obstacle: the object is put *into* the box, so the hand must reach the target
// just above the box's top. The "box" obstacle is the task box with its top lowered, when
// needed, to 2 mm below the hand sphere at the target (target z - hand radius - 2 mm), so the
// goal posture is free while the arm still cannot pass through the box.
//
// Units: metres and radians throughout; world axes x forward, y left, z up (ArmModel::hoap3).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "imitate/collision/arm_geometry.hpp"
#include "imitate/collision/obstacle.hpp"
#include "imitate/core/arm_model.hpp"
#include "imitate/core/reaching_task.hpp"

namespace imitate {

struct Scene {
  /// "hoap3", "panda" or "urdf:<path>": where the arm came from.
  std::string arm_name = "hoap3";
  ArmModel arm = ArmModel::hoap3();
  ArmGeometry geometry = ArmGeometry::hoap3();
  ReachingTask task = ReachingTask::paperDefault();
  /// The scene's own obstacles; allObstacles() appends the box and the table.
  std::vector<Obstacle> obstacles;
  /// z of a table top [m], modelled as a large thin box (tableObstacle()); none when unset.
  std::optional<double> table_height;
  bool box_is_obstacle = true;  ///< the task box is an obstacle too (boxObstacle())

  /// The paper's task (ReachingTask::paperDefault()) with one thin plate between the starts and
  /// the box, and no table. Every number is in scene.cpp.
  static Scene paperDefault();
  /// A built-in scene by name: "paper" (paperDefault()) or "panda" (collision/scenes/panda.yaml,
  /// built into the library: the Panda putting an object into a box on a table, a plate in the
  /// way). Throws InputError listing the names for an unknown one.
  static Scene builtin(const std::string& name);
  /// The names builtin() knows.
  static std::vector<std::string> builtinNames();
  /// A built-in scene's YAML text (collision/scenes/<name>.yaml; parsing it gives builtin(name)).
  static std::string builtinYaml(const std::string& name);

  /// The task box as an obstacle named "box", its top lowered to clear the hand at the target.
  /// Throws InputError when the target is too low above the box's bottom for that.
  Obstacle boxObstacle() const;
  /// The table as an obstacle named "table" (table_height must be set).
  Obstacle tableObstacle() const;
  /// `obstacles`, then "box" (if box_is_obstacle), then "table" (if table_height): the order of
  /// obstacle indices in a CollisionWorld built from this scene.
  std::vector<Obstacle> allObstacles() const;
};

/// Throws InputError (prefixed by `source`) unless the scene is consistent: valid geometry and
/// obstacles with unique names ("box" and "table" are reserved), a reachable target whose goal
/// posture is collision-free, and starts that are reachable and not inside an obstacle.
void validateScene(const Scene& scene, const std::string& source = "scene");

/// Reads and validates a scene file. Throws InputError naming the file, the line and the field
/// for a YAML syntax error, an unknown key or shape type, a vector of the wrong length, a size
/// that is not positive, a start inside an obstacle or a target out of reach.
Scene loadScene(const std::string& path);
/// As loadScene, from YAML text; `source` names it in error messages.
Scene parseScene(const std::string& yaml_text, const std::string& source = "<string>");
/// As above; relative file paths in the scene (URDF, SRDF) resolve against `scene_dir`.
Scene parseScene(const std::string& yaml_text, const std::string& source,
                 const std::string& scene_dir);

/// The resolved scene as JSON: every obstacle (with the box and the table), the box and target,
/// the starts as joint vectors (and hand points), the goal posture and the arm's links.
std::string sceneToJson(const Scene& scene);

/// The arm at posture q (dim n) in the scene, as JSON: collision (obstacles or self), the
/// smallest signed distance over both ("distance") and to the obstacles alone, the nearest link
/// and obstacle, every collision shape in world coordinates (round shapes as a, b, radius; boxes
/// and cylinders as center, rpy and size or radius and length) named after its URDF link, with
/// its obstacle distance, the hand point, and each self-collision pair with its distance.
/// Throws InputError for a posture of the wrong size or with non-finite values.
std::string postureReportJson(const Scene& scene, const Eigen::Ref<const Eigen::VectorXd>& q);

/// The shapes of a resolved scene read back from sceneToJson's JSON (for drawing it): the
/// obstacles as a CollisionWorld holds them (the box and the table included), the task box as
/// the task defines it, and the target. The arm and the starts are not read.
struct SceneShapes {
  std::vector<Obstacle> obstacles;        ///< key "obstacles"; empty when absent
  std::optional<Obstacle> task_box;       ///< key "box" {center, size}, named "box"
  std::optional<Eigen::Vector3d> target;  ///< key "target" [m]
};
/// Parses sceneToJson's output. Throws InputError naming `source` and the field (e.g.
/// "scene.json: obstacles[1].size: expected 3 numbers") for invalid JSON, a shape of unknown
/// type, a vector of the wrong length or a size that is not positive.
SceneShapes parseSceneJson(const std::string& json_text, const std::string& source = "<string>");
/// As parseSceneJson, from a file (a scene.json the experiment runner wrote).
SceneShapes loadSceneJson(const std::string& path);

}  // namespace imitate
