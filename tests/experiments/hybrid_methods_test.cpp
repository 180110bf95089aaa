// ompl+nac: the planning phase and NAC share one budget and one Summary.
#include "imitate/experiments/hybrid_methods.hpp"

#include <gtest/gtest.h>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"
#include "imitate/experiments/problem_setup.hpp"

namespace imitate {
namespace {

struct Case {
  ResolvedProblem rp;
  std::shared_ptr<const CollisionWorld> world;
};

const Case& scene(int start) {
  static std::map<int, Case> cases;
  auto it = cases.find(start);
  if (it == cases.end()) {
    ProblemSetup setup;
    setup.start_index = start;
    Case c;
    c.rp = resolveProblem(setup);
    c.world = std::make_shared<const CollisionWorld>(*c.rp.scene);
    it = cases.emplace(start, std::move(c)).first;
  }
  return it->second;
}

TEST(OmplHybrid, NamesAndOptions) {
  EXPECT_EQ(hybridMethodNames(), std::vector<std::string>{"ompl+nac"});
  EXPECT_EQ(makeHybridMethod("nac", {}), nullptr);
  auto m = makeHybridMethod("ompl+nac", {{"planner", "PRMstar"},
                                         {"planning_time", "0.2"},
                                         {"nac.exploration", "2"},
                                         {"ompl.clearance", "0.01"}});
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->name(), "ompl+nac");
  const auto o = m->options();
  EXPECT_EQ(o.at("planner"), "PRMstar");
  EXPECT_EQ(o.at("planning_time"), "0.2");
  EXPECT_EQ(o.at("nac.exploration"), "2");
  EXPECT_EQ(o.at("ompl.clearance"), "0.01");
  EXPECT_THROW(makeHybridMethod("ompl+nac", {{"planner", "Nope"}}), InputError);
  EXPECT_THROW(makeHybridMethod("ompl+nac", {{"bogus", "1"}}), InputError);
  EXPECT_THROW(makeHybridMethod("ompl+nac", {{"nac.bogus", "1"}}), InputError);
  auto bare = makeHybridMethod("ompl+nac", {});  // solving needs the Problem's contact model
  ASSERT_NE(bare, nullptr);
  EXPECT_TRUE(bare->requirements().contact_model);
  ProblemSetup setup;
  setup.start_index = 9;
  setup.contact = ContactChoice::kNone;
  Rng rng(1);
  EXPECT_THROW(bare->solve(*resolveProblem(setup).problem, Budget{}, rng), InputError);
}

TEST(OmplHybrid, OneBudgetOneSummary) {
  const Case& c = scene(9);
  // A path nobody can score well: a validity-check cap of 1 finds no path, so NAC starts from
  // the model's means and spends the rest of the budget.
  auto m = makeHybridMethod("ompl+nac", {{"ompl.max_validity_checks", "1"}});
  Budget b;
  b.max_trials = 40;
  Rng rng(4);
  const Summary s = m->solve(*c.rp.problem, b, rng);
  EXPECT_EQ(s.method, "ompl+nac");
  EXPECT_LE(s.trials, 40);
  EXPECT_LE(s.rollouts, 40);
  EXPECT_EQ(static_cast<long>(s.history.size()), s.trials);
  for (std::size_t i = 0; i < s.history.size(); ++i)
    EXPECT_EQ(s.history[i].trial, static_cast<long>(i) + 1);
  EXPECT_EQ(s.properties.at("hybrid_seeded_from_plan"), 0.0);
  EXPECT_EQ(s.properties.at("ompl.path_found"), 0.0);

  // With a plan: the planning trial comes first, NAC's trials follow.
  Rng rng2(5);
  Budget b2;
  b2.max_trials = 30;
  b2.stop_at_success = false;
  auto m2 = makeHybridMethod("ompl+nac", {{"ompl.attempts", "1"}});
  const Summary t = m2->solve(*c.rp.problem, b2, rng2);
  EXPECT_EQ(t.trials, 30);
  EXPECT_EQ(t.rollouts, 30);
  EXPECT_EQ(t.history.size(), 30u);
  EXPECT_EQ(t.properties.at("hybrid_seeded_from_plan"), 1.0);
  EXPECT_EQ(t.properties.at("hybrid_planning_trials"), 1.0);
  if (t.history.front().success) {
    EXPECT_EQ(t.status, Status::kSuccess);
    EXPECT_EQ(t.first_success_trial, 1);
  }
}

}  // namespace
}  // namespace imitate
