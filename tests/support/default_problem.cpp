#include "support/default_problem.hpp"

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/error.hpp"

namespace imitate::test {

std::shared_ptr<const Scene> defaultScene() {
  static const auto scene = std::make_shared<const Scene>(Scene::paperDefault());
  return scene;
}

const VelocityModel& defaultModel() {
  // Learning takes a while; every test of an executable shares one model.
  static const VelocityModel model = learnDefaultModel(defaultScene()->arm, defaultScene()->task);
  return model;
}

DefaultProblem defaultProblem(const DefaultProblemSetup& s) {
  DefaultProblem out;
  out.scene = defaultScene();
  const Scene& scene = *out.scene;
  const int n = scene.arm.dof();
  Eigen::VectorXd start;
  if (s.start_index > 0) {
    const int count = scene.task.startCount();
    IMITATE_CHECK(s.start_index <= count && !s.start,
                  "defaultProblem: start_index " + std::to_string(s.start_index) + " needs 1.." +
                      std::to_string(count) + " and no explicit start");
    start = scene.task.startPostures(scene.arm)[s.start_index - 1];
  } else {
    checkArgument(s.start.has_value(), "defaultProblem: give start_index or start");
    checkSize("defaultProblem start", n, s.start->size());
    start = *s.start;
  }
  Eigen::VectorXd goal = s.goal ? *s.goal : scene.task.goalPosture(scene.arm);
  checkSize("defaultProblem goal", n, goal.size());
  std::shared_ptr<const ContactModel> contact;
  if (s.contact != "none") {
    ContactOptions co;
    co.mode = parseContactMode(s.contact);
    out.world = std::make_shared<const CollisionWorld>(scene);
    contact = std::make_shared<const SceneContactModel>(out.world, co);
  }
  out.problem = std::make_shared<const Problem>(std::make_shared<const ArmModel>(scene.arm),
                                                defaultModel(), s.options, start, goal, contact);
  return out;
}

DefaultProblem defaultProblem(int start_index) {
  DefaultProblemSetup s;
  s.start_index = start_index;
  return defaultProblem(s);
}

}  // namespace imitate::test
