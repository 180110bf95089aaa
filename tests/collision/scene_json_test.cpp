// Tests of reading a scene's shapes back from sceneToJson's JSON (scene.hpp): the round trip
// of every shape type and the error messages (source, field).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::string& text) {
  try {
    parseSceneJson(text, "scene.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneJson, RoundTripOfThePaperScene) {
  const Scene s = Scene::paperDefault();
  const SceneShapes back = parseSceneJson(sceneToJson(s));
  EXPECT_EQ(back.obstacles, s.allObstacles());  // the plate, then the (lowered) box
  ASSERT_TRUE(back.task_box.has_value());
  EXPECT_EQ(back.task_box->center, s.task.box_center);
  EXPECT_EQ(back.task_box->size, s.task.box_size);
  ASSERT_TRUE(back.target.has_value());
  EXPECT_EQ(*back.target, s.task.target);
}

TEST(SceneJson, RoundTripOfEveryShapeAndTheTable) {
  Scene s = Scene::paperDefault();
  s.obstacles.push_back(Obstacle::sphere("ball", Eigen::Vector3d(0.3, 0.2, 0.1), 0.02));
  s.obstacles.push_back(Obstacle::capsule("rod", Eigen::Vector3d(0.25, -0.2, 0.0), 0.01, 0.1,
                                          Eigen::Vector3d(0.1, 0.2, 0.3)));
  s.table_height = -0.25;
  const SceneShapes back = parseSceneJson(sceneToJson(s));
  EXPECT_EQ(back.obstacles, s.allObstacles());
  ASSERT_EQ(back.obstacles.size(), 5u);
  EXPECT_EQ(back.obstacles.back().name, "table");
}

TEST(SceneJson, OnlyWhatIsThereIsRead) {
  const SceneShapes s = parseSceneJson("{\"target\": [0.2, -0.05, -0.12]}");
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_FALSE(s.task_box.has_value());
  ASSERT_TRUE(s.target.has_value());
  EXPECT_DOUBLE_EQ(s.target->z(), -0.12);
}

TEST(SceneJson, ErrorsNameTheSourceAndTheField) {
  EXPECT_THAT(errorOf("{"), HasSubstr("scene.json: not valid JSON"));
  EXPECT_THAT(errorOf("[]"), HasSubstr("expected a JSON object"));
  EXPECT_THAT(errorOf(R"({"target": [1, 2]})"),
              HasSubstr("scene.json: target: expected 3 numbers"));
  const std::string plate = R"({"name": "plate", "type": "box", "center": [0, 0, 0], )";
  EXPECT_THAT(errorOf(R"({"obstacles": [)" + plate + R"("size": [0.1, 0.1]}]})"),
              HasSubstr("obstacles[0].size: expected 3 numbers"));
  EXPECT_THAT(errorOf(R"({"obstacles": [)" + plate + R"("size": [0.1, 0.1, -1]}]})"),
              HasSubstr("obstacles[0]: "));
  EXPECT_THAT(errorOf(R"({"obstacles": [{"name": "c", "type": "cone", "center": [0, 0, 0]}]})"),
              HasSubstr("obstacles[0].type: unknown shape type 'cone'"));
  EXPECT_THAT(errorOf(R"({"obstacles": [{"name": "b", "type": "sphere", "center": [0, 0, 0]}]})"),
              HasSubstr("obstacles[0].radius: expected a number"));
}

TEST(SceneJson, MissingFileIsAnInputError) {
  EXPECT_THROW(loadSceneJson("/nonexistent/scene.json"), InputError);
}

}  // namespace
}  // namespace imitate
