// A scene: the arm, its collision geometry, the reaching task and the obstacles around it, read
// from YAML or built in code. Scene::paperDefault() is the paper's box task with one thin plate
// in the way; collision/scenes/paper.yaml is the same scene as a file.
//
// YAML schema (every key is optional; an omitted key takes the paper's value, except
// `obstacles` and `table`, which default to none; unknown keys are errors):
//
//   arm:
//     base: {position: [x, y, z], rpy: [roll, pitch, yaw]}   # shoulder pose [m, rad]
//     radii: {upper_arm: 0.025, forearm: 0.02, hand: 0.025}   # link radius by link name [m]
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
//     postures: [[q0, q1, q2, q3], ...]                    # joint angles [rad]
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

/// The resolved scene as JSON: every obstacle (with the box and the table), the box and target,
/// the starts as joint vectors (and hand points), the goal posture and the arm's links.
std::string sceneToJson(const Scene& scene);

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
