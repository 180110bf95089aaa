// Learns the default task from synthetic demonstrations, reproduces it from one start, and runs
// a few CMA-ES trials on it (whose pagmo engine the installed libimitate_adapt opens at its first
// solve).
#include <imitate/adapt/pagmo_methods.hpp>
#include <imitate/core/default_model.hpp>
#include <imitate/core/problem.hpp>
#include <imitate/core/random.hpp>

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
  Budget budget;
  budget.max_trials = 5;
  budget.stop_at_success = false;
  Rng rng(1);
  const Summary s = PagmoMethod().solve(problem, budget, rng);
  std::cout << "cmaes: " << s.trials << " trials, best reward " << s.best_reward << "\n";
  return r.success && s.trials == 5 ? 0 : 1;
}
