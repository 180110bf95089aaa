#include "imitate/experiments/modulation_methods.hpp"

#include <algorithm>
#include <cstdio>

#include "imitate/adapt/adapt_registry.hpp"
#include "imitate/collision/modulation.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/error.hpp"
#include "imitate/experiments/method_registry.hpp"

namespace imitate {

namespace {

constexpr const char* kPrefix = "modulation+";

// The arm's default: no tangential stretch (it compounds in the second-order DS, see
// ModulationOptions::tangent_gain).
ModulationOptions armDefaults() {
  ModulationOptions o;
  o.tangent_gain = 0.0;
  return o;
}

struct ModulationMethodOptions {
  ModulationOptions modulation = armDefaults();
  double stall_speed = 0.05;  ///< [rad/s]
};

const OptionTable<ModulationMethodOptions>& methodTable() {
  static const OptionTable<ModulationMethodOptions> table = [] {
    OptionTable<ModulationMethodOptions> t("modulation");
    t.include(&ModulationMethodOptions::modulation, modulationOptionTable());
    t.real("stall_speed", &ModulationMethodOptions::stall_speed, OptionRange::above(0.0), "rad/s",
           "Final joint speed below which a failed rollout without contact has stalled");
    return t;
  }();
  return table;
}

std::vector<std::string> learningMethodNames() {
  std::vector<std::string> names{"nac", "nac-shared", "nac-no-ds"};
  for (const auto& n : adaptPolicyMethodNames()) names.push_back(n);
  return names;
}

bool stalled(const Rollout& r, double stall_speed) {
  const int last = static_cast<int>(r.traj.dq.cols()) - 1;
  return !r.success && !r.collided && last >= 0 && r.traj.dq.col(last).norm() < stall_speed;
}

// Where a stalled rollout stopped, as properties.
void stallProperties(const Problem& filtered, const Rollout& r, Summary& s) {
  const auto* filter = static_cast<const ModulationFilter*>(filtered.velocityFilter());
  const Eigen::VectorXd q = r.traj.q.col(r.traj.q.cols() - 1);
  const Eigen::Vector3d hand = filter->pointPosition(0, q);
  double d = 0.0;
  const int obstacle = filter->nearestObstacle(q, &d);
  s.properties["stall_hand_x"] = hand.x();
  s.properties["stall_hand_y"] = hand.y();
  s.properties["stall_hand_z"] = hand.z();
  s.properties["stall_clearance"] = d;
  s.properties["stall_obstacle"] = obstacle;
  s.properties["stall_final_distance"] = r.final_distance;
  char b[256];
  std::snprintf(b, sizeof b,
                "stalled %.4f rad from the goal, hand at (%.3f, %.3f, %.3f) m, %.4f m from '%s'",
                r.final_distance, hand.x(), hand.y(), hand.z(), d,
                obstacle >= 0 ? filter->obstacles()[obstacle].name.c_str() : "?");
  s.message = b;
}

class ModulationMethod : public Method {
 public:
  ModulationMethod(const ModulationMethodOptions& options, std::string inner_name,
                   std::unique_ptr<Method> inner)
      : options_(options), inner_name_(std::move(inner_name)), inner_(std::move(inner)) {}

  std::string name() const override {
    return inner_ ? std::string(kPrefix) + inner_name_ : "modulation";
  }
  std::map<std::string, std::string> options() const override {
    auto m = methodTable().toMap(options_);
    if (inner_)
      for (const auto& [k, v] : inner_->options()) m[k] = v;
    return m;
  }
  ProblemRequirements requirements() const override {
    ProblemRequirements r = inner_ ? inner_->requirements() : ProblemRequirements{};
    r.contact_model = true;
    return r;
  }

  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override {
    const auto filtered = modulatedProblem(problem, options_.modulation);
    const auto* filter = static_cast<const ModulationFilter*>(filtered->velocityFilter());
    Summary s;
    if (inner_) {
      s = inner_->solve(*filtered, budget, rng);
      s.method = name();
      s.properties["stalled"] =
          s.final_rollout && stalled(*s.final_rollout, options_.stall_speed) ? 1.0 : 0.0;
    } else {
      (void)rng;
      s.method = name();
      TrialBook book(budget, s);
      auto ws = filtered->makeWorkspace();
      if (book.canTrial())
        book.recordTrial(problem.initialParameters(),
                         filtered->evaluate(problem.initialParameters(), *ws));
      s.final_params = problem.initialParameters();
      const bool stall = s.final_rollout && stalled(*s.final_rollout, options_.stall_speed);
      book.finish(Status::kNoSolution, s.final_rollout && s.final_rollout->collided
                                           ? "the modulated DS touched an obstacle"
                                           : "the modulated DS did not reach the goal");
      s.properties["stalled"] = stall ? 1.0 : 0.0;
      if (stall && !s.success()) {
        s.status = Status::kStalled;
        stallProperties(*filtered, *s.final_rollout, s);
      }
    }
    s.properties["modulation_control_points"] = static_cast<double>(filter->controlPoints().size());
    return s;
  }

 private:
  ModulationMethodOptions options_;
  std::string inner_name_;
  std::unique_ptr<Method> inner_;
};

}  // namespace

std::vector<std::string> modulationMethodNames() {
  std::vector<std::string> names{"modulation"};
  for (const auto& n : learningMethodNames()) names.push_back(kPrefix + n);
  return names;
}

std::shared_ptr<const Problem> modulatedProblem(const Problem& problem,
                                                const ModulationOptions& options) {
  const auto* contact = dynamic_cast<const SceneContactModel*>(problem.contact());
  if (!problem.arm() || !contact)
    throw InputError(
        "DS modulation needs an arm and a scene contact model (contact block, "
        "penalty or ghost)");
  const CollisionWorld& world = contact->world();
  auto filter = std::make_shared<const ModulationFilter>(
      world.arm(), world.geometry(), world.obstacles(), problem.goal(), options);
  return std::make_shared<const Problem>(problem.withVelocityFilter(filter));
}

std::unique_ptr<Method> makeModulationMethod(const std::string& name,
                                             const std::map<std::string, std::string>& options) {
  const bool hybrid = name.rfind(kPrefix, 0) == 0;
  if (name != "modulation" && !hybrid) return nullptr;
  ModulationMethodOptions o;
  std::map<std::string, std::string> own, rest;
  for (const auto& [k, v] : options) (methodTable().has(k) ? own : rest)[k] = v;
  if (!hybrid && !rest.empty()) {
    methodTable().setAll(o, options);  // throws, listing the valid keys
  }
  methodTable().setAll(o, own);
  std::string why;
  if (!methodTable().validate(o, &why)) throw InputError(why);
  if (!hybrid) return std::make_unique<ModulationMethod>(o, "", nullptr);
  const std::string inner = name.substr(std::string(kPrefix).size());
  const auto learners = learningMethodNames();
  if (std::find(learners.begin(), learners.end(), inner) == learners.end()) {
    std::string list;
    for (const auto& n : learners) list += (list.empty() ? "" : ", ") + n;
    throw InputError("modulation+<method>: '" + inner +
                     "' is not a learning method; valid: " + list);
  }
  std::unique_ptr<Method> m;
  try {
    m = makeMethod({inner, rest});
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + "; modulation options: " + methodTable().keyList());
  }
  return std::make_unique<ModulationMethod>(o, inner, std::move(m));
}

}  // namespace imitate
