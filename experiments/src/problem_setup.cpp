#include "imitate/experiments/problem_setup.hpp"

#include <fstream>

#include "imitate/collision/scene.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

namespace {
std::shared_ptr<const Scene> sceneFor(const ProblemSetup& s) {
  if (!s.scene_yaml.empty())
    return std::make_shared<const Scene>(parseScene(s.scene_yaml, "embedded scene", s.scene_dir));
  return resolveScene(s.scene_path);
}
ContactMode contactMode(ContactChoice c) {
  switch (c) {
    case ContactChoice::kPenalty:
      return ContactMode::kPenalty;
    case ContactChoice::kGhost:
      return ContactMode::kGhost;
    default:
      return ContactMode::kBlock;
  }
}
VelocityModel modelFor(const ProblemSetup& s, const Scene* scene) {
  if (!s.model_json.empty()) return velocityModelFromJson(s.model_json, "embedded model");
  if (!s.model_path.empty()) return loadVelocityModel(s.model_path);
  if (!s.demos_csv.empty()) {
    const DemoSet demos = readDemoCsv(s.demos_csv);
    try {
      return learnVelocityModel(demos, s.default_model.fit, s.default_model.align);
    } catch (const InputError& e) {
      throw InputError(s.demos_csv + ": " + e.what());
    }
  }
  if (!scene) throw InputError("the pure DS (no arm) needs --model");
  return learnDefaultModel(scene->arm, scene->task, s.default_model);
}
// The Problem's contact model, holding the one collision world of the scene (null for "none").
std::shared_ptr<const ContactModel> contactFor(const Scene& scene, ContactChoice contact) {
  if (contact == ContactChoice::kNone) return nullptr;
  ContactOptions co;
  co.mode = contactMode(contact);
  return std::make_shared<const SceneContactModel>(std::make_shared<const CollisionWorld>(scene),
                                                   co);
}
}  // namespace

std::shared_ptr<const Scene> resolveScene(const std::string& path) {
  if (path.empty()) return std::make_shared<const Scene>(Scene::paperDefault());
  // A built-in name, unless a file of that name is there.
  for (const auto& name : Scene::builtinNames())
    if (path == name && !std::ifstream(path))
      return std::make_shared<const Scene>(Scene::builtin(name));
  return std::make_shared<const Scene>(loadScene(path));
}

VelocityModel resolveModel(const std::string& path, const Scene& scene,
                           const DefaultModelOptions& options) {
  if (!path.empty()) return loadVelocityModel(path);
  return learnDefaultModel(scene.arm, scene.task, options);
}

ResolvedProblem resolveProblem(const ProblemSetup& s) {
  ResolvedProblem out;
  out.model_source = s.model_path.empty() ? "default" : s.model_path;
  out.scene_source = s.scene_path.empty() ? "default" : s.scene_path;
  if (!s.use_arm) {
    if (!s.start || !s.goal) throw InputError("the pure DS (no arm) needs --start and --goal");
    VelocityModel model = modelFor(s, nullptr);
    const int n = model.outputDim();
    if (s.start->size() != n)
      throw InputError("--start: expected " + std::to_string(n) +
                       " values (the model's output "
                       "dimension), got " +
                       std::to_string(s.start->size()));
    if (s.goal->size() != n)
      throw InputError("--goal: expected " + std::to_string(n) + " values, got " +
                       std::to_string(s.goal->size()));
    out.problem = std::make_shared<const Problem>(nullptr, std::move(model), s.options, *s.start,
                                                  *s.goal, nullptr);
    return out;
  }
  out.scene = sceneFor(s);
  const Scene& scene = *out.scene;
  VelocityModel model = modelFor(s, &scene);
  const int n = scene.arm.dof();
  if (model.outputDim() != n)
    throw InputError(out.model_source + ": the model has " + std::to_string(model.outputDim()) +
                     " outputs but the arm has " + std::to_string(n) +
                     " joints (for the pure DS pass --start and --goal with --no-arm)");
  Eigen::VectorXd start, goal;
  if (s.start) {
    if (s.start_index > 0) throw InputError("give either --start-index or --start, not both");
    if (s.start->size() != n)
      throw InputError("--start: expected " + std::to_string(n) + " joint values, got " +
                       std::to_string(s.start->size()));
    start = *s.start;
  } else {
    if (s.start_index <= 0) throw InputError("give --start-index i (1-based) or --start q0,q1,...");
    const int count = scene.task.startCount();
    if (s.start_index > count)
      throw InputError("--start-index " + std::to_string(s.start_index) +
                       " is out of range: the "
                       "scene has " +
                       std::to_string(count) + " starts (1.." + std::to_string(count) + ")");
    start = scene.task.startPostures(scene.arm)[s.start_index - 1];
  }
  if (s.goal) {
    if (s.goal->size() != n)
      throw InputError("--goal: expected " + std::to_string(n) + " joint values, got " +
                       std::to_string(s.goal->size()));
    goal = *s.goal;
  } else {
    goal = scene.task.goalPosture(scene.arm);
  }
  std::shared_ptr<const ContactModel> contact = contactFor(scene, s.contact);
  auto arm = std::make_shared<const ArmModel>(scene.arm);
  out.problem =
      std::make_shared<const Problem>(arm, std::move(model), s.options, start, goal, contact);
  return out;
}

ProblemFactory::ProblemFactory(const ProblemSetup& setup, const std::optional<ReachingTask>& starts)
    : setup_(setup) {
  if (!setup.use_arm) throw InputError("the experiment harness needs an arm and a scene");
  scene_ = sceneFor(setup);
  model_ = modelFor(setup, scene_.get());
  if (model_.outputDim() != scene_->arm.dof())
    throw InputError("the model has " + std::to_string(model_.outputDim()) +
                     " outputs but the arm " + std::to_string(scene_->arm.dof()) + " joints");
  arm_ = std::make_shared<const ArmModel>(scene_->arm);
  contact_ = contactFor(*scene_, setup.contact);
  ReachingTask task = starts ? *starts : scene_->task;
  if (starts) {
    // Custom starts keep the scene's target and rest posture.
    task.target = scene_->task.target;
    task.rest = scene_->task.rest;
    task.box_center = scene_->task.box_center;
    task.box_size = scene_->task.box_size;
  }
  starts_ = task.startPostures(scene_->arm);
  goal_ = setup.goal ? *setup.goal : scene_->task.goalPosture(scene_->arm);
}

std::shared_ptr<const Problem> ProblemFactory::make(int index1,
                                                    const ProblemOptions& options) const {
  if (index1 < 1 || index1 > startCount())
    throw InputError("start " + std::to_string(index1) + " is out of range (1.." +
                     std::to_string(startCount()) + ")");
  try {
    return std::make_shared<const Problem>(arm_, model_, options, starts_[index1 - 1], goal_,
                                           contact_);
  } catch (const InputError& e) {
    throw InputError("start " + std::to_string(index1) + ": " + e.what());
  }
}

}  // namespace imitate
