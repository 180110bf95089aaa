// The default Problem for tests below experiments: the paper's scene (Scene::paperDefault), the
// default model learned from the synthetic demonstrations, the scene's contact model. Assembled
// from core and collision the way experiments' resolveProblem does for `--start-index i`, so the
// tests of core, collision, adapt and baselines need not link experiments.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "imitate/core/problem.hpp"

namespace imitate {
struct Scene;
class CollisionWorld;
}  // namespace imitate

namespace imitate::test {

struct DefaultProblemSetup {
  int start_index = 0;                   ///< 1-based index into the scene's starts; 0: `start`
  std::optional<Eigen::VectorXd> start;  ///< explicit start posture [rad] (with start_index 0)
  std::optional<Eigen::VectorXd> goal;   ///< explicit goal [rad]; default: IK of the target
  std::string contact = "block";         ///< block | penalty | ghost | none
  /// The paper protocol's options: the scene's starts (the DS alone fails from 1-16) are calibrated
  /// for them; the library defaults (dt 0.005 s, converge horizon) are a separate case.
  ProblemOptions options = ProblemOptions::paper();
};

struct DefaultProblem {
  std::shared_ptr<const Scene> scene;
  std::shared_ptr<const CollisionWorld> world;  ///< the contact model's; null for "none"
  std::shared_ptr<const Problem> problem;
};

/// The default scene, built once.
std::shared_ptr<const Scene> defaultScene();
/// The default model of the default scene, learned once (deterministic).
const VelocityModel& defaultModel();
/// Throws std::invalid_argument for a bad start index or a posture of the wrong size.
DefaultProblem defaultProblem(const DefaultProblemSetup& setup);
/// The default problem from the scene's start `start_index` (1-based), block contact.
DefaultProblem defaultProblem(int start_index);

}  // namespace imitate::test
