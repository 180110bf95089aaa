// The OMPL planner catalogue (names and factories), the "ompl:<Planner>[:scoring]" name parser and
// OmplOptions' option table: everything of the OMPL baseline that is not planning or scoring.
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <algorithm>
#include <functional>

#include "imitate/baselines/ompl_method.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/option_schema.hpp"
#include "ompl_planners.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace imitate {

// ---- planner names ---------------------------------------------------------------------------

namespace {

using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
PlannerFactory factory() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::vector<std::pair<std::string, PlannerFactory>>& plannerTable() {
  static const std::vector<std::pair<std::string, PlannerFactory>> t = {
      {"RRTConnect", factory<og::RRTConnect>()},
      {"RRTstar", factory<og::RRTstar>()},
      {"InformedRRTstar", factory<og::InformedRRTstar>()},
      {"PRMstar", factory<og::PRMstar>()},
      {"LazyPRMstar", factory<og::LazyPRMstar>()},
      {"BITstar", factory<og::BITstar>()},
      {"KPIECE1", factory<og::KPIECE1>()},
      {"RRT", factory<og::RRT>()},
      {"BiTRRT", factory<og::BiTRRT>()},
      {"PRM", factory<og::PRM>()},
      {"LazyPRM", factory<og::LazyPRM>()},
      {"FMT", factory<og::FMT>()},
      {"ABITstar", factory<og::ABITstar>()},
      {"BKPIECE1", factory<og::BKPIECE1>()},
      {"LBKPIECE1", factory<og::LBKPIECE1>()},
      {"EST", factory<og::EST>()},
      {"BiEST", factory<og::BiEST>()},
      {"SBL", factory<og::SBL>()},
      {"STRIDE", factory<og::STRIDE>()},
  };
  return t;
}

std::string joinedNames(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

const std::vector<std::string>& omplPlannerNames() {
  static const std::vector<std::string> v = [] {
    std::vector<std::string> names;
    for (const auto& e : plannerTable()) names.push_back(e.first);
    return names;
  }();
  return v;
}

const std::vector<std::string>& omplListedPlanners() {
  static const std::vector<std::string> v = {"RRTConnect",  "RRTstar", "InformedRRTstar", "PRMstar",
                                             "LazyPRMstar", "BITstar", "KPIECE1"};
  return v;
}

bool isOmplPlanner(const std::string& name) {
  const auto& v = omplPlannerNames();
  return std::find(v.begin(), v.end(), name) != v.end();
}

bool parseOmplMethodName(const std::string& name, OmplOptions& options) {
  static const std::string kPrefix = "ompl:";
  if (name.compare(0, kPrefix.size(), kPrefix) != 0) return false;
  std::string rest = name.substr(kPrefix.size());
  std::string mode;
  const auto colon = rest.find(':');
  if (colon != std::string::npos) {
    mode = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
  }
  if (!isOmplPlanner(rest))
    throw InputError("unknown OMPL planner '" + rest + "' in method '" + name +
                     "'; valid: " + joinedNames(omplPlannerNames()));
  options.planner = rest;
  if (mode.empty() || mode == "projected") {
    options.scoring = OmplScoring::kProjected;
  } else if (mode == "direct") {
    options.scoring = OmplScoring::kDirect;
  } else {
    throw InputError("unknown OMPL scoring '" + mode + "' in method '" + name +
                     "'; valid: direct, projected");
  }
  return true;
}

// ---- options ---------------------------------------------------------------------------------

const OptionTable<OmplOptions>& omplOptionTable() {
  static const OptionTable<OmplOptions> table = [] {
    using R = OptionRange;
    using O = OmplOptions;
    OptionTable<O> t("ompl");
    t.choice("objective", &O::objective,
             std::vector<std::pair<std::string, OmplObjective>>{
                 {"length", OmplObjective::kLength}, {"nominal", OmplObjective::kNominal}},
             "The planners' optimisation objective");
    t.real("planning_time", &O::planning_time, R::above(0.0), "s", "Per attempt");
    t.integer("max_validity_checks", &O::max_validity_checks, R::closed(0, 1e12), "",
              "Per attempt; 0: no cap");
    t.real("resolution", &O::resolution, R::above(0.0), "m",
           "Largest arm-point motion between checked postures");
    t.real("clearance", &O::clearance, R::atLeast(0.0), "m",
           "Extra clearance planned postures keep");
    t.flag("simplify", &O::simplify, "OMPL's PathSimplifier after planning");
    t.real("simplify_time", &O::simplify_time, R::atLeast(0.0), "s", "Its time cap");
    t.real("nominal_weight", &O::nominal_weight, R::atLeast(0.0), "1/rad",
           "w of the nominal objective");
    t.real("range", &O::range, R::atLeast(0.0), "",
           "The planner's range parameter where it has one; 0: OMPL's");
    t.integer("attempts", &O::attempts, R::closed(1, 1e6), "",
              "Plan-and-score attempts while the budget allows");
    t.flag("verbose", &O::verbose, "OMPL's own console output");
    return t;
  }();
  return table;
}

bool OmplOptions::isValid(std::string* error) const {
  if (!isOmplPlanner(planner)) {
    if (error)
      *error = "unknown OMPL planner '" + planner + "'; valid: " + joinedNames(omplPlannerNames());
    return false;
  }
  return omplOptionTable().validate(*this, error);
}

void OmplOptions::set(const std::string& key, const std::string& value) {
  omplOptionTable().set(*this, key, value);
}

std::map<std::string, std::string> OmplOptions::toMap() const {
  return omplOptionTable().toMap(*this);
}

ob::PlannerPtr makeOmplPlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  for (const auto& [n, make] : plannerTable())
    if (n == name) return make(si);
  throw InputError("unknown OMPL planner '" + name +
                   "'; valid: " + joinedNames(omplPlannerNames()));
}

}  // namespace imitate
