// Learns the default task from synthetic demonstrations and reproduces it from one start.
#include <imitate/core/default_model.hpp>
#include <imitate/core/problem.hpp>

#include <iostream>
#include <memory>

int main() {
  using namespace imitate;
  auto arm = std::make_shared<const ArmModel>(ArmModel::hoap3());
  const ReachingTask task = ReachingTask::paperDefault();
  VelocityModel model = learnDefaultModel(*arm, task);
  const Problem problem(arm, model, ProblemOptions{}, task.startPostures(*arm).back(),
                        task.goalPosture(*arm));
  auto ws = problem.makeWorkspace();
  const Rollout& r = problem.evaluate(problem.initialParameters(), *ws);
  std::cout << "final distance " << r.final_distance << " rad, success " << r.success << "\n";
  return r.success ? 0 : 1;
}
