// `imitate adapt`: adapt the GMM's velocity means with a method from the registry.
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/trajectory_io.hpp"
#include "imitate/experiments/method_registry.hpp"
#include "imitate/experiments/warm_start.hpp"

namespace imitate::cli {

namespace {
struct AdaptArgs {
  ProblemFlags problem;
  std::string method = "nac", log, out, warm_start;
  std::uint64_t seed = 1;
  long budget = Budget{}.max_trials;
  long rollouts = 0;
  double max_time = 0.0;
  bool keep_going = false;
  std::vector<std::string> set;
};

void writeLog(const Summary& s, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot open for writing");
  out << "trial,reward,final_distance,collided,success\n";
  out.precision(12);
  for (const auto& t : s.history)
    out << t.trial << ',' << t.reward << ',' << t.final_distance << ',' << (t.collided ? 1 : 0)
        << ',' << (t.success ? 1 : 0) << '\n';
  if (!out) throw InputError(path + ": write failed");
}
}  // namespace

nlohmann::json summaryJson(const Summary& s, std::uint64_t seed,
                           const std::map<std::string, std::string>& options) {
  nlohmann::json j;
  j["method"] = s.method;
  j["status"] = toString(s.status);
  j["success"] = s.success();
  j["message"] = s.message;
  j["trials"] = s.trials;
  j["rollouts"] = s.rollouts;
  j["first_success_trial"] = s.first_success_trial;
  j["wall_time_s"] = s.wall_time_s;
  if (s.final_rollout) {
    const Rollout& r = *s.final_rollout;
    j["final_distance"] = r.final_distance;
    j["min_clearance"] =
        std::isfinite(r.min_clearance) ? nlohmann::json(r.min_clearance) : nlohmann::json(nullptr);
    j["reward"] = r.reward.total;
    j["reward_parts"] = r.reward.labelled();
    j["collided"] = r.collided;
  } else {
    j["final_distance"] = nullptr;
    j["min_clearance"] = nullptr;
    j["reward"] = nullptr;
  }
  j["seed"] = seed;
  j["options"] = options;
  for (const auto& [k, v] : s.properties) j["properties"][k] = v;
  return j;
}

void registerAdaptCommand(CLI::App& app) {
  auto a = std::make_shared<AdaptArgs>();
  std::string names;
  for (const auto& n : methodNames()) names += (names.empty() ? "" : ", ") + n;
  auto* sub = app.add_subcommand(
      "adapt",
      "Learn a new movement when an obstacle blocks the reproduced one: adapt the GMM's velocity "
      "means with a method, and print a JSON summary.");
  sub->add_option("--method", a->method, "Method: " + names)->capture_default_str();
  a->problem.add(sub, false);
  sub->add_option("--seed", a->seed, "Seed of the run (recorded in the summary)")->required();
  sub->add_option("--budget", a->budget, "Trial cap (the paper's 10,000)")
      ->capture_default_str()
      ->transform(inRange<long>(OptionRange::atLeast(1)));
  sub->add_option("--rollouts", a->rollouts, "Rollout cap, counting every rollout (0: = budget)")
      ->capture_default_str()
      ->transform(inRange<long>(OptionRange::atLeast(0)));
  sub->add_option("--max-time", a->max_time, "Wall-time cap [s] (0: none)")
      ->capture_default_str()
      ->transform(inRange<double>(OptionRange::atLeast(0), "s"));
  sub->add_flag("--continue", a->keep_going,
                "Continue to the budget after the first success instead of stopping there");
  sub->add_option("--set", a->set, "Method option key=value (repeatable)");
  sub->add_option("--warm-start", a->warm_start,
                  "Start from these velocity means: a JSON file with \"means\" (K x n, row-major; "
                  "e.g. a line of a solution library). The first trial is their rollout");
  sub->add_option("--log", a->log, "Per-trial CSV: trial,reward,final_distance,collided,success");
  sub->add_option("--out", a->out, "Trajectory CSV of the final rollout (the reproduce format)");
  addCommand(app, sub, [a]() {
    MethodSpec spec{a->method, {}};
    for (const auto& kv : a->set) {
      auto [k, v] = parseKeyValue(kv);
      spec.options[k] = v;
    }
    // The method first: it validates the name and the options before any work, and says what
    // it needs of the Problem, which is then built once (one scene, one collision world).
    std::shared_ptr<const Method> method = makeMethod(spec);
    if (!a->warm_start.empty())
      method = std::make_shared<WarmStartMethod>(method, loadWarmStartMeans(a->warm_start));
    const ProblemRequirements req = method->requirements();
    ProblemSetup setup = a->problem.toSetup();
    req.apply(setup.options);
    const ResolvedProblem rp = resolveProblem(setup);
    req.check(*rp.problem, method->name());
    Budget budget;
    budget.max_trials = a->budget;
    budget.max_rollouts = a->rollouts;
    budget.max_wall_time_s = a->max_time;
    budget.stop_at_success = !a->keep_going;
    Rng rng(a->seed);
    const Summary s = method->solve(*rp.problem, budget, rng);
    if (!a->log.empty()) writeLog(s, a->log);
    if (!a->out.empty() && s.final_rollout)
      writeTrajectoryCsv(s.final_rollout->traj, rp.problem->arm(), a->out);
    nlohmann::json j = summaryJson(s, a->seed, method->options());
    // The adapted means (the best trial's), e.g. for a solution library or --warm-start.
    if (s.best_params.size() > 0)
      j["means"] =
          std::vector<double>(s.best_params.data(), s.best_params.data() + s.best_params.size());
    j["model"] = rp.model_source;
    j["scene"] = rp.scene_source;
    j["contact"] = a->problem.option("contact");
    printJson(j);
  });
}

}  // namespace imitate::cli
