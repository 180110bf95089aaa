// The modulation methods (experiments/modulation_methods.hpp) on the paper's scene: the
// registry names, options and refusals; the zero-trial outcome of "modulation" on every start
// of the default scene reported beside the DS alone ("ds-only"), with the stall status and its
// whereabouts; and modulation+cmaes beside cmaes on the same seeds.
#include "imitate/experiments/modulation_methods.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "imitate/collision/modulation.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"
#include "imitate/experiments/method_registry.hpp"
#include "imitate/experiments/problem_setup.hpp"

namespace imitate {
namespace {

std::shared_ptr<const Problem> problemAt(int start, const std::string& scene = "") {
  ProblemSetup setup;
  setup.scene_path = scene;
  setup.start_index = start;
  setup.options = ProblemOptions::paper();  // the paper protocol's DS, whose pattern is known
  return resolveProblem(setup).problem;
}

TEST(ModulationMethods, NamesOptionsAndRefusals) {
  const auto names = modulationMethodNames();
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(names.front(), "modulation");
  for (const auto& n : names) {
    auto m = makeMethod({n, {}});
    ASSERT_NE(m, nullptr) << n;
    EXPECT_EQ(m->name(), n);
    EXPECT_TRUE(m->requirements().contact_model) << n;
  }
  auto m = makeMethod({"modulation+cmaes", {{"rho", "2"}, {"margin", "0.02"}}});
  EXPECT_EQ(m->options().at("rho"), "2");
  EXPECT_EQ(m->options().at("margin"), "0.02");
  EXPECT_THROW(makeMethod({"modulation+ds-only", {}}), InputError);
  EXPECT_THROW(makeMethod({"modulation+modulation", {}}), InputError);
  EXPECT_THROW(makeMethod({"modulation", {{"population", "5"}}}), InputError);
  EXPECT_THROW(makeMethod({"modulation", {{"rho", "0"}}}), InputError);
  // Without a scene contact model there is nothing to modulate around.
  ProblemSetup setup;
  setup.start_index = 9;
  setup.contact = ContactChoice::kNone;
  Rng rng(1);
  EXPECT_THROW(makeMethod({"modulation", {}})->solve(*resolveProblem(setup).problem, Budget{}, rng),
               InputError);
}

// Zero trials of learning: one rollout each of the DS alone and the modulated DS from every
// start of the paper's scene, scored by the same Problem.
TEST(ModulationMethods, ZeroTrialSuccessOnTheDefaultSceneAgainstTheDsAlone) {
  const auto ds = makeMethod({"ds-only", {}});
  const auto mod = makeMethod({"modulation", {}});
  const int starts = Scene::paperDefault().task.startCount();
  ASSERT_EQ(starts, 23);
  std::string ds_pattern, mod_pattern;
  int ds_ok = 0, mod_ok = 0, stalls = 0;
  for (int i = 1; i <= starts; ++i) {
    const auto p = problemAt(i);
    Rng r1(1), r2(1);
    const Summary a = ds->solve(*p, Budget{}, r1);
    const Summary b = mod->solve(*p, Budget{}, r2);
    EXPECT_EQ(a.trials, 1);
    EXPECT_EQ(b.trials, 1);
    ds_ok += a.success();
    mod_ok += b.success();
    ds_pattern += a.success() ? 'S' : '.';
    mod_pattern += b.success() ? 'S' : b.status == Status::kStalled ? 'x' : '.';
    ASSERT_TRUE(b.final_rollout);
    if (b.status == Status::kStalled) {
      ++stalls;
      EXPECT_FALSE(b.final_rollout->collided);
      EXPECT_GE(b.final_rollout->final_distance, p->options().success_epsilon);
      for (const char* k : {"stall_hand_x", "stall_hand_y", "stall_hand_z", "stall_clearance",
                            "stall_obstacle", "stall_final_distance"})
        EXPECT_TRUE(b.properties.count(k)) << k;
      EXPECT_NE(b.message.find("stalled"), std::string::npos);
    } else if (!b.success()) {
      EXPECT_EQ(b.status, Status::kNoSolution);
    }
    std::cout << "[ start " << i << " ] ds-only " << toString(a.status) << ", modulation "
              << toString(b.status) << " (final distance " << b.final_rollout->final_distance
              << " rad, min clearance " << b.final_rollout->min_clearance << " m) " << b.message
              << "\n";
  }
  std::cout << "[ pattern  ] starts 1..23, S success, x stalled\n"
            << "[ ds-only  ] " << ds_pattern << "  " << ds_ok << "/23\n"
            << "[ modulat. ] " << mod_pattern << "  " << mod_ok << "/23, " << stalls
            << " stalled\n";
  // The DS alone succeeds from 17-23 (the scene's calibration); the modulated DS with the
  // default options from every start, without a trial of learning.
  EXPECT_EQ(ds_pattern, "................SSSSSSS");
  EXPECT_EQ(mod_pattern, "SSSSSSSSSSSSSSSSSSSSSSS");
}

// The hybrid never does worse than the pure learner on the same seeds by more than noise (one
// CMA-ES generation of 13 trials): the modulation runs in every rollout of the learner.
TEST(ModulationMethods, ModulationPlusCmaesIsNoWorseThanCmaesOnTheSameSeeds) {
  const auto pure = makeMethod({"cmaes", {}});
  const auto hybrid = makeMethod({"modulation+cmaes", {}});
  Budget budget;
  budget.max_trials = 2000;
  for (int start : {1, 9, 16}) {
    const auto p = problemAt(start);
    for (std::uint64_t seed : {1, 2}) {
      Rng r1(seed), r2(seed);
      const Summary a = pure->solve(*p, budget, r1);
      const Summary b = hybrid->solve(*p, budget, r2);
      ASSERT_TRUE(b.success()) << "start " << start << " seed " << seed;
      const long ta = a.success() ? a.first_success_trial : budget.max_trials;
      EXPECT_LE(b.first_success_trial, ta + 13) << "start " << start << " seed " << seed;
      // The success is the Problem's: no contact, at the goal.
      ASSERT_TRUE(b.final_rollout);
      EXPECT_FALSE(b.final_rollout->collided);
      EXPECT_LT(b.final_rollout->final_distance, p->options().success_epsilon);
      std::cout << "[ start " << start << " seed " << seed << " ] cmaes " << ta
                << " trials, modulation+cmaes " << b.first_success_trial << "\n";
    }
  }
}

// A stall is reported as its own status with where the arm stopped: without the goal fade
// (goal_radius 1 mm) the box's modulation holds the arm above the target, at rest short of the
// goal without contact.
TEST(ModulationMethods, AStallIsItsOwnStatusWithWhereItStopped) {
  const auto m = makeMethod({"modulation", {{"goal_radius", "0.001"}}});
  int stalls = 0;
  for (int start : {17, 20, 23}) {
    Rng rng(1);
    const Summary s = m->solve(*problemAt(start), Budget{}, rng);
    EXPECT_EQ(s.status, Status::kStalled) << "start " << start << ": " << s.message;
    if (s.status != Status::kStalled) continue;
    ++stalls;
    EXPECT_FALSE(s.final_rollout->collided);
    EXPECT_EQ(std::string(toString(s.status)), "stalled");
    EXPECT_EQ(s.properties.at("stalled"), 1.0);
    EXPECT_GT(s.properties.at("stall_final_distance"), 0.01);
    EXPECT_GE(s.properties.at("stall_obstacle"), 0.0);
    EXPECT_NE(s.message.find("from '"), std::string::npos) << s.message;
  }
  EXPECT_GT(stalls, 0);
}

}  // namespace
}  // namespace imitate
