// Turns the flags shared by `reproduce`, `adapt`, `problem`, `evaluate` and the experiment
// harness (scene, model, start, goal, contact, options) into a ready Problem.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "imitate/core/default_model.hpp"
#include "imitate/core/problem.hpp"

namespace imitate {

struct Scene;

/// The contact model of a Problem on a scene (an option: problem_options.hpp).
enum class ContactChoice { kBlock, kPenalty, kGhost, kNone };

/// Every option lives in problemSetupOptionTable() (problem_options.hpp): contact and `options`.
struct ProblemSetup {
  std::string scene_path;  ///< YAML scene; empty: the built-in default (the paper's setting)
  std::string model_path;  ///< JSON model; empty: learned from the default demonstrations
  std::string scene_yaml;  ///< scene text, used instead of scene_path when not empty
  std::string scene_dir;   ///< where relative paths in scene_yaml (URDF, SRDF) resolve; "": cwd
  std::string model_json;  ///< model text, used instead of model_path when not empty
  DefaultModelOptions default_model;  ///< how the default model is learned
  /// Demonstrations CSV to learn the model from (with default_model.fit and .align) instead of
  /// the synthetic demonstrator; ignored when a model file or text is given.
  std::string demos_csv;
  int start_index = 0;  ///< 1-based index into the scene's starts (1 = lowest); 0: none
  std::optional<Eigen::VectorXd> start;  ///< explicit start posture [rad]
  std::optional<Eigen::VectorXd> goal;   ///< explicit goal posture [rad]; default: IK of target
  ContactChoice contact = ContactChoice::kBlock;  ///< ignored without an arm
  bool use_arm = true;  ///< false: the pure DS in the model's own space, no scene
  ProblemOptions options;
};

struct ResolvedProblem {
  std::shared_ptr<const Scene> scene;  ///< null for the pure DS
  std::shared_ptr<const Problem> problem;
  std::string model_source;  ///< the file, or "default"
  std::string scene_source;  ///< the file, or "default"
};

/// Throws InputError naming the flag or file at fault.
ResolvedProblem resolveProblem(const ProblemSetup& setup);

class ContactModel;

/// Builds many Problems on one scene and model (the harness: starts x method variants) sharing
/// the scene, the learned model, the collision world and the contact model.
class ProblemFactory {
 public:
  /// Resolves the scene and learns (or loads) the model once; `starts` overrides the scene's.
  explicit ProblemFactory(const ProblemSetup& setup,
                          const std::optional<ReachingTask>& starts = std::nullopt);
  const Scene& scene() const { return *scene_; }
  std::shared_ptr<const Scene> scenePtr() const { return scene_; }
  const VelocityModel& model() const { return model_; }
  int startCount() const { return static_cast<int>(starts_.size()); }
  const Eigen::VectorXd& startPosture(int index1) const { return starts_.at(index1 - 1); }
  const Eigen::VectorXd& goal() const { return goal_; }
  /// The Problem for 1-based start `index1` with `options` (e.g. adjusted for a method).
  std::shared_ptr<const Problem> make(int index1, const ProblemOptions& options) const;

 private:
  ProblemSetup setup_;
  std::shared_ptr<const Scene> scene_;
  VelocityModel model_;
  std::shared_ptr<const ArmModel> arm_;
  std::shared_ptr<const ContactModel> contact_;  ///< the one collision world, inside
  std::vector<Eigen::VectorXd> starts_;
  Eigen::VectorXd goal_;
};

/// Self-contained description of a problem for outside optimisers (`imitate problem`): the
/// parameter layout and initial means, suggested bounds, the exploration covariance, the
/// reward and success settings, the embedded scene and model texts, and a content hash.
std::string describeProblem(const ProblemSetup& setup, const ResolvedProblem& resolved,
                            double bound_radius);
/// Rebuilds the setup from a description file (`imitate evaluate --problem`); checks the hash.
ProblemSetup setupFromDescription(const std::string& path);
/// As setupFromDescription, from the file's text; `source` names it in messages.
ProblemSetup setupFromDescriptionText(const std::string& text, const std::string& source);
/// The content hash of a problem: FNV-1a 64 over its canonical description, as 16 hex digits.
std::string problemHash(const ProblemSetup& setup, const ResolvedProblem& resolved);

/// The scene from a file, or the built-in default when `path` is empty.
std::shared_ptr<const Scene> resolveScene(const std::string& path);
/// The model from a file, or the default one learned for `scene` (deterministic).
VelocityModel resolveModel(const std::string& path, const Scene& scene,
                           const DefaultModelOptions& options);

}  // namespace imitate
