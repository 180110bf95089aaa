// Tests of scenes: the paper default (valid, equal to collision/scenes/paper.yaml), the box and
// table obstacles, the YAML loader's error messages (file, line, field) and the JSON export.
#include "imitate/collision/scene.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "imitate/collision/collision_world.hpp"
#include "imitate/core/error.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

const std::string kPaperYaml = std::string(IMITATE_SOURCE_DIR) + "/collision/scenes/paper.yaml";

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.arm.name(), b.arm.name());
  EXPECT_EQ(a.arm.base().matrix(), b.arm.base().matrix());
  ASSERT_EQ(a.geometry.links.size(), b.geometry.links.size());
  for (size_t i = 0; i < a.geometry.links.size(); ++i)
    EXPECT_EQ(a.geometry.links[i], b.geometry.links[i]) << a.geometry.links[i].name;
  EXPECT_EQ(a.task.box_center, b.task.box_center);
  EXPECT_EQ(a.task.box_size, b.task.box_size);
  EXPECT_EQ(a.task.target, b.task.target);
  EXPECT_EQ(a.task.line_from, b.task.line_from);
  EXPECT_EQ(a.task.line_to, b.task.line_to);
  EXPECT_EQ(a.task.line_count, b.task.line_count);
  EXPECT_EQ(a.task.start_points, b.task.start_points);
  EXPECT_EQ(a.task.start_postures.size(), b.task.start_postures.size());
  EXPECT_EQ(a.task.rest, b.task.rest);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (size_t i = 0; i < a.obstacles.size(); ++i)
    EXPECT_EQ(a.obstacles[i], b.obstacles[i]) << a.obstacles[i].name;
  EXPECT_EQ(a.table_height, b.table_height);
  EXPECT_EQ(a.box_is_obstacle, b.box_is_obstacle);
}

// The InputError message of parsing `yaml` (empty if it parses).
std::string errorOf(const std::string& yaml) {
  try {
    parseScene(yaml, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << yaml;
  return {};
}

TEST(SceneTest, PaperDefaultIsValidWithOnePlate) {
  const Scene s = Scene::paperDefault();
  EXPECT_NO_THROW(validateScene(s));
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].name, "plate");
  EXPECT_EQ(s.obstacles[0].type, ShapeType::kBox);
  EXPECT_FALSE(s.table_height.has_value());
  EXPECT_EQ(s.task.startCount(), 23);
  const auto all = s.allObstacles();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].name, "box");
}

TEST(SceneTest, PaperYamlEqualsTheBuiltInDefault) {
  expectSameScene(loadScene(kPaperYaml), Scene::paperDefault());
}

TEST(SceneTest, BoxObstacleTopClearsTheHandAtTheTarget) {
  const Scene s = Scene::paperDefault();
  const Obstacle box = s.boxObstacle();
  const double top = box.center.z() + 0.5 * box.size.z();
  const double bottom = box.center.z() - 0.5 * box.size.z();
  const double hand = s.geometry.handRadius(s.arm);
  EXPECT_NEAR(top, s.task.target.z() - hand - 0.006, 1e-12);
  EXPECT_NEAR(bottom, s.task.box_center.z() - 0.5 * s.task.box_size.z(), 1e-12);
  EXPECT_EQ(box.center.head<2>(), s.task.box_center.head<2>());
  EXPECT_EQ(box.size.head<2>(), s.task.box_size.head<2>());
  // The goal posture is free but close: the hand hovers 6 mm above the box obstacle.
  const CollisionWorld world(s);
  CollisionWorkspace ws(world);
  const DistanceResult d = world.distance(s.task.goalPosture(s.arm), ws);
  EXPECT_GT(d.distance, 0.0);
  EXPECT_EQ(d.obstacle_name, "box");
  EXPECT_NEAR(d.links[2].distance, 0.006, 1e-6);  // the hand sphere (IK tolerance 1e-6)
}

TEST(SceneTest, BoxHighAboveTheTargetIsNotLowered) {
  Scene s = Scene::paperDefault();
  s.task.target.z() += 0.1;
  const Obstacle box = s.boxObstacle();
  EXPECT_NEAR(box.size.z(), s.task.box_size.z(), 1e-15);
}

TEST(SceneTest, TableIsAThinSlabUnderItsHeight) {
  Scene s = Scene::paperDefault();
  // The lowest start's hand (z = -0.18, radius 0.025) needs a table below z = -0.205.
  s.table_height = -0.25;
  const Obstacle t = s.tableObstacle();
  EXPECT_EQ(t.name, "table");
  EXPECT_NEAR(t.center.z() + 0.5 * t.size.z(), -0.25, 1e-15);
  EXPECT_GE(t.size.x(), 1.0);
  EXPECT_GE(t.size.y(), 1.0);
  const auto all = s.allObstacles();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[2].name, "table");
  EXPECT_NO_THROW(validateScene(s));
  s.table_height = -0.2;
  try {
    validateScene(s, "mine");
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mine: starts.line: start 1"));
    EXPECT_THAT(e.what(), HasSubstr("inside obstacle 'table'"));
  }
}

TEST(SceneTest, ParsesEveryShapeAndStartKind) {
  const Scene s = parseScene(R"(
arm:
  base: {position: [0.0, 0.0, 0.02], rpy: [0.0, 0.0, 0.0]}
  radii: {hand: 0.03}
table: {height: -0.3}
box: {center: [0.2, -0.05, -0.15], size: [0.05, 0.05, 0.05]}
obstacles:
  - {name: ball, type: sphere, center: [0.0, 0.3, 0.0], radius: 0.02}
  - {name: rod, type: capsule, center: [0.0, 0.4, 0.0], radius: 0.01, length: 0.1, rpy: [0.1, 0, 0]}
starts:
  postures: [[0.8, -0.3, 0.0, -1.0], [0.9, -0.3, 0.0, -1.0]]
)",
                             "inline.yaml");
  EXPECT_EQ(s.arm.base().translation(), Eigen::Vector3d(0, 0, 0.02));
  EXPECT_EQ(s.geometry.links[2].radius, 0.03);
  EXPECT_EQ(s.table_height, -0.3);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[0].type, ShapeType::kSphere);
  EXPECT_EQ(s.obstacles[1].type, ShapeType::kCapsule);
  EXPECT_EQ(s.obstacles[1].length, 0.1);
  EXPECT_EQ(s.obstacles[1].rpy, Eigen::Vector3d(0.1, 0, 0));
  EXPECT_EQ(s.task.start_postures.size(), 2u);
  // The default target: 5 mm above the box's top centre.
  EXPECT_NEAR((s.task.target - Eigen::Vector3d(0.2, -0.05, -0.12)).norm(), 0.0, 1e-15);

  const Scene p = parseScene("starts:\n  points: [[0.13, -0.15, -0.1], [0.13, -0.15, -0.05]]\n");
  EXPECT_EQ(p.task.start_points.size(), 2u);
  EXPECT_TRUE(p.obstacles.empty());
}

TEST(SceneTest, YamlSyntaxErrorNamesFileAndLine) {
  const std::string e = errorOf("box:\n  center: [0.2, -0.05\n  size: [1, 2, 3]\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:"));
  EXPECT_THAT(e, HasSubstr("YAML syntax error"));
}

TEST(SceneTest, UnknownShapeTypeNamesLineAndField) {
  const std::string e = errorOf(
      "obstacles:\n"
      "  - {name: a, type: box, center: [0.3, 0.3, 0.3], size: [0.01, 0.01, 0.01]}\n"
      "  - {name: b, type: cylinder, center: [0, 0, 0], radius: 0.1}\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:3:"));
  EXPECT_THAT(e, HasSubstr("obstacles[1].type"));
  EXPECT_THAT(e, HasSubstr("unknown shape type 'cylinder'"));
}

TEST(SceneTest, NonPositiveSizeNamesLineAndField) {
  std::string e = errorOf(
      "obstacles:\n"
      "  - name: plate\n"
      "    type: box\n"
      "    center: [0.17, -0.1, -0.16]\n"
      "    size: [0.01, -0.1, 0.06]\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:5:"));
  EXPECT_THAT(e, HasSubstr("obstacles[0].size"));
  EXPECT_THAT(e, HasSubstr("must be positive"));
  e = errorOf("obstacles:\n  - {name: s, type: sphere, center: [0.5, 0.5, 0.5], radius: 0}\n");
  EXPECT_THAT(e, HasSubstr("obstacles[0].radius"));
  e = errorOf("box: {size: [0.05, 0.0, 0.05]}\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:1:"));
  EXPECT_THAT(e, HasSubstr("box.size"));
}

TEST(SceneTest, UnknownFieldAndWrongVectorLength) {
  std::string e = errorOf("box: {center: [0.2, -0.05, -0.15]}\nboxes: 1\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:2:"));
  EXPECT_THAT(e, HasSubstr("boxes: unknown field"));
  e = errorOf("obstacles:\n  - {name: s, type: sphere, center: [0.5, 0.5], radius: 0.1}\n");
  EXPECT_THAT(e, HasSubstr("obstacles[0].center"));
  EXPECT_THAT(e, HasSubstr("expected 3 numbers, got 2"));
  e = errorOf(
      "obstacles:\n  - {name: s, type: sphere, center: [0.5, 0.5, 0.5], size: [1, 1, 1]}\n");
  EXPECT_THAT(e, HasSubstr("obstacles[0].size: unknown field"));
  e = errorOf("starts:\n  postures: [[0.8, -0.3, 0.0]]\n");
  EXPECT_THAT(e, HasSubstr("starts.postures[0]"));
  EXPECT_THAT(e, HasSubstr("expected 4 numbers, got 3"));
  e = errorOf("arm: {radii: {elbow: 0.02}}\n");
  EXPECT_THAT(e, HasSubstr("arm.radii.elbow"));
  EXPECT_THAT(e, HasSubstr("unknown link"));
  e = errorOf("target: [0.2, x, 0.1]\n");
  EXPECT_THAT(e, HasSubstr("target[1]: expected a number"));
}

TEST(SceneTest, StartInsideAnObstacleNamesTheStartAndTheObstacle) {
  const std::string e = errorOf(
      "obstacles:\n"
      "  - {name: ball, type: sphere, center: [0.13, -0.15, -0.05], radius: 0.01}\n"
      "starts:\n"
      "  points:\n"
      "    - [0.13, -0.15, -0.10]\n"
      "    - [0.13, -0.15, -0.05]\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:6:"));
  EXPECT_THAT(e, HasSubstr("starts.points[1]"));
  EXPECT_THAT(e, HasSubstr("start 2"));
  EXPECT_THAT(e, HasSubstr("inside obstacle 'ball'"));
  // The default start line crosses a low box as well.
  const std::string l = errorOf(
      "obstacles:\n  - {name: wall, type: box, center: [0.13, -0.15, -0.1], size: [0.05, 0.05, "
      "0.01]}\n");
  EXPECT_THAT(l, HasSubstr("starts.line"));
  EXPECT_THAT(l, HasSubstr("inside obstacle 'wall'"));
}

TEST(SceneTest, TargetOutOfReachNamesTheTarget) {
  const std::string e = errorOf("box: {center: [0.2, -0.05, -0.15]}\ntarget: [0.5, 0.0, 0.0]\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:2:"));
  EXPECT_THAT(e, HasSubstr("target"));
  // A start out of reach.
  const std::string s = errorOf("starts:\n  points: [[0.13, -0.15, -0.1], [0.6, 0.0, 0.0]]\n");
  EXPECT_THAT(s, HasSubstr("starts.points[1]"));
  EXPECT_THAT(s, HasSubstr("out of reach"));
}

TEST(SceneTest, GoalInsideAnObstacleIsAnError) {
  const std::string e = errorOf(
      "obstacles:\n  - {name: ball, type: sphere, center: [0.2, -0.05, -0.10], radius: 0.01}\n");
  EXPECT_THAT(e, HasSubstr("target"));
  EXPECT_THAT(e, HasSubstr("inside obstacle 'ball'"));
}

TEST(SceneTest, ReservedAndDuplicateNames) {
  std::string e =
      errorOf("obstacles:\n  - {name: box, type: sphere, center: [0.5, 0.5, 0.5], radius: 0.01}\n");
  EXPECT_THAT(e, HasSubstr("obstacles[0].name"));
  EXPECT_THAT(e, HasSubstr("reserved"));
  e = errorOf(
      "obstacles:\n"
      "  - {name: a, type: sphere, center: [0.5, 0.5, 0.5], radius: 0.01}\n"
      "  - {name: a, type: sphere, center: [0.5, 0.6, 0.5], radius: 0.01}\n");
  EXPECT_THAT(e, HasSubstr("test.yaml:3:"));
  EXPECT_THAT(e, HasSubstr("duplicate name 'a'"));
}

TEST(SceneTest, MissingFileIsAnInputError) {
  EXPECT_THROW(loadScene("/nonexistent/scene.yaml"), InputError);
}

TEST(SceneTest, JsonHoldsTheResolvedScene) {
  const Scene s = Scene::paperDefault();
  const nlohmann::json j = nlohmann::json::parse(sceneToJson(s));
  ASSERT_EQ(j["obstacles"].size(), 2u);
  EXPECT_EQ(j["obstacles"][0]["name"], "plate");
  EXPECT_EQ(j["obstacles"][1]["name"], "box");
  EXPECT_EQ(j["starts"]["postures"].size(), 23u);
  EXPECT_EQ(j["starts"]["postures"][0].size(), 4u);
  EXPECT_EQ(j["goal_posture"].size(), 4u);
  EXPECT_EQ(j["arm"]["links"].size(), 3u);
  EXPECT_EQ(j["arm"]["links"][1]["name"], "forearm");
  EXPECT_DOUBLE_EQ(j["arm"]["links"][1]["radius"].get<double>(), 0.02);
  EXPECT_TRUE(j["table_height"].is_null());
  EXPECT_DOUBLE_EQ(j["target"][2].get<double>(), s.task.target.z());
  // The starts are IK solutions of the start line.
  const Eigen::Vector3d hand0(j["starts"]["hand"][0][0], j["starts"]["hand"][0][1],
                              j["starts"]["hand"][0][2]);
  EXPECT_NEAR((hand0 - s.task.line_from).norm(), 0.0, 1e-5);
}

}  // namespace
}  // namespace imitate

namespace imitate {
namespace {

TEST(SceneArmTest, TheArmComesFromItsNameOrAUrdfRelativeToTheSceneFile) {
  EXPECT_EQ(parseScene("arm: hoap3\n").arm.dof(), 4);
  try {
    parseScene("arm: robot9\n", "s.yaml");
    FAIL() << "an unknown arm must be an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("s.yaml:1:6: arm: unknown arm 'robot9'"));
  }
  // A scene file next to tests/data: its urdf path resolves against the file's folder, and the
  // URDF HOAP-3 is the built-in one, so with the default rest posture (a URDF without an SRDF
  // has none: its rest is the middle of the limits) the goal equals the default scene's.
  const std::string dir = std::string(IMITATE_SOURCE_DIR) + "/tests/data";
  const Scene s =
      parseScene("arm: {urdf: hoap3.urdf}\nrest: [0.8, -0.3, 0.0, -1.0]\n", "x.yaml", dir);
  EXPECT_EQ(s.arm.dof(), 4);
  EXPECT_EQ(s.arm_name, "urdf:" + dir + "/hoap3.urdf");
  const Scene d = Scene::paperDefault();
  EXPECT_EQ(s.task.goalPosture(s.arm), parseScene("", "y.yaml").task.goalPosture(d.arm));
  try {
    parseScene("arm: {urdf: missing.urdf}\n", "z.yaml", dir);
    FAIL() << "a missing URDF must be an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("z.yaml:1:"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("missing.urdf"));
  }
}

TEST(SceneArmTest, AStartInSelfCollisionIsAnInputErrorNamingTheLinks) {
  // The Panda folded onto itself: elbow fully bent, wrist turned back toward the shoulder.
  const std::string yaml =
      "arm: panda\nrest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]\n"
      "box: {center: [0.5, 0.1, -0.01], size: [0.1, 0.1, 0.18]}\ntarget: [0.5, 0.1, 0.1]\n"
      "starts: {postures: [[0.0, 1.2, 0.0, -3.0, 0.0, 3.7, 0.0]]}\n";
  try {
    parseScene(yaml, "fold.yaml");
    FAIL() << "a start in self-collision must be an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("fold.yaml:5:"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("self-collision"));
  }
}

}  // namespace
}  // namespace imitate
