// PagmoMethod (CMA-ES and xNES from pagmo2) and the adapt registry: options and names, the smooth
// test problem with a known optimum, the default scene from starts where the DS alone fails, the
// exact budget (stopped from inside a generation), determinism for a seed. Measurements go
// through `imitate adapt` (scripts/measure_methods.py), not through a test.
#include "imitate/adapt/pagmo_methods.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <link.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <thread>

#include "imitate/adapt/adapt_registry.hpp"
#include "imitate/adapt/nac.hpp"
#include "imitate/core/error.hpp"
#include "support/default_problem.hpp"
#include "support/quadratic_problem.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const Problem> quadraticProblem(double epsilon = 1e-3) {
  const auto c = test::makeQuadraticCase();
  ProblemOptions o = c.problem->options();
  o.reward.c1 = 0.0;
  o.success_epsilon = epsilon;
  return std::make_shared<const Problem>(nullptr, c.problem->model(), o, c.problem->start(),
                                         c.problem->goal(), nullptr);
}

std::shared_ptr<const Problem> sceneProblem(int start) {
  test::DefaultProblemSetup s;
  s.start_index = start;
  return test::defaultProblem(s).problem;
}

PagmoMethod method(const std::string& algorithm, std::map<std::string, std::string> options = {}) {
  PagmoOptions o;
  o.algorithm = algorithm;
  for (const auto& [k, v] : options) o.set(k, v);
  return PagmoMethod(o);
}

// Whether a shared object whose path contains `name` is loaded in this process.
bool loaded(const char* name) {
  struct Search {
    const char* name;
    bool found;
  } search{name, false};
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        auto* s = static_cast<Search*>(data);
        if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, s->name) != nullptr)
          s->found = true;
        return 0;
      },
      &search);
  return search.found;
}

// pagmo is loaded by the first solve, not with the library (adapt/src/pagmo_engine.hpp): a
// process that never runs CMA-ES or xNES does not pay its ~50 ms of start-up. (ctest runs each
// test in a process of its own, where nothing has solved before; run together with the others,
// an earlier test may have loaded the engine, and then only the second half is checked.)
#if !defined(IMITATE_STATIC_BUILD)
TEST(PagmoMethod, LoadsPagmoOnTheFirstSolveOnly) {
  const bool before = loaded("libimitate_adapt_pagmo");
  EXPECT_EQ(loaded("libpagmo"), before);
  // Naming, options and validation need no engine.
  const PagmoMethod m = method("cmaes");
  EXPECT_EQ(m.name(), "cmaes");
  EXPECT_EQ(loaded("libpagmo"), before);
  Rng rng(1);
  const Summary s = m.solve(*quadraticProblem(), Budget{3}, rng);
  EXPECT_GE(s.trials, 1);
  EXPECT_LE(s.trials, 3);
  EXPECT_TRUE(loaded("libimitate_adapt_pagmo"));
  EXPECT_TRUE(loaded("libpagmo"));
}
#endif

TEST(PagmoOptions, DefaultsAreValidAndSetValidates) {
  PagmoOptions o;
  std::string why;
  EXPECT_TRUE(o.isValid(&why)) << why;
  PagmoOptions p;
  for (const auto& [k, v] : o.toMap()) p.set(k, v);
  EXPECT_EQ(p.toMap(), o.toMap());
  p.set("population", "12");
  p.set("bound_radius", "0.5");
  EXPECT_EQ(p.population, 12);
  EXPECT_EQ(p.bound_radius, 0.5);
  try {
    p.set("sigma0", "0.1");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown option 'sigma0' for cmaes"));
    EXPECT_THAT(e.what(), HasSubstr("bound_radius"));
  }
  p.population = 3;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_THAT(why, HasSubstr("population"));
  PagmoOptions q;
  q.algorithm = "sade";
  EXPECT_THROW(PagmoMethod{q}, InputError);
  EXPECT_EQ(method("xnes").name(), "xnes");
}

TEST(AdaptRegistry, NamesAndOptions) {
  EXPECT_EQ(adaptPolicyMethodNames(), (std::vector<std::string>{"pibb", "power", "cmaes", "xnes"}));
  for (const auto& name : adaptPolicyMethodNames()) {
    const auto m = makeAdaptPolicyMethod(name, {{"exploration", "2"}});
    ASSERT_NE(m, nullptr) << name;
    EXPECT_EQ(m->name(), name);
    EXPECT_EQ(m->options().at("exploration"), "2");
  }
  EXPECT_EQ(makeAdaptPolicyMethod("nac", {}), nullptr);
  EXPECT_EQ(makeAdaptPolicyMethod("nlopt:LN_COBYLA", {}), nullptr);
  EXPECT_THROW(makeAdaptPolicyMethod("pibb", {{"nope", "1"}}), InputError);
  EXPECT_THROW(makeAdaptPolicyMethod("xnes", {{"population", "-1"}}), InputError);
}

TEST(PagmoMethod, SolvesTheQuadraticToTolerance) {
  const auto p = quadraticProblem();
  for (const std::string algo : {"cmaes", "xnes"}) {
    const PagmoMethod m = method(algo, {{"exploration", "1"}});
    Budget budget;
    budget.max_trials = 3000;
    for (std::uint64_t seed : {1, 2}) {
      Rng rng(seed);
      const Summary s = m.solve(*p, budget, rng);
      ASSERT_EQ(s.status, Status::kSuccess) << algo << ": " << s.briefReport();
      EXPECT_GT(s.trials, 10) << algo;  // not a lucky first draw
      ASSERT_TRUE(s.final_rollout.has_value());
      EXPECT_LT(s.final_rollout->final_distance, 1e-3);
      EXPECT_EQ(s.rollouts, s.trials);
    }
  }
}

TEST(PagmoMethod, SucceedsOnTheDefaultSceneWhereTheDsAloneFails) {
  for (const std::string algo : {"cmaes", "xnes"}) {
    const PagmoMethod m = method(algo);
    for (int start : {9, 5}) {
      const auto p = sceneProblem(start);
      for (std::uint64_t seed : {1, 2, 3}) {
        Rng rng(seed);
        Budget budget;
        budget.max_trials = 2000;
        const Summary s = m.solve(*p, budget, rng);
        EXPECT_EQ(s.status, Status::kSuccess)
            << algo << " start " << start << ": " << s.briefReport();
        EXPECT_EQ(s.first_success_trial, s.trials);
        ASSERT_TRUE(s.final_rollout.has_value());
        EXPECT_TRUE(s.final_rollout->success);
      }
    }
  }
}

TEST(PagmoMethod, BudgetIsExactInsideAGeneration) {
  const auto p = quadraticProblem(1e-15);  // success is out of reach: the budget decides
  for (const std::string algo : {"cmaes", "xnes"}) {
    Budget budget;
    budget.max_trials = 50;
    Rng rng(4);
    const Summary s = method(algo, {{"population", "12"}}).solve(*p, budget, rng);
    EXPECT_EQ(s.trials, 50) << algo;  // 1 + 12 + 12 + 12 + 12 + 1: stopped inside a generation
    EXPECT_EQ(s.status, Status::kBudgetExhausted) << algo;
    EXPECT_EQ(s.rollouts, 50);
    EXPECT_EQ(s.rollouts, s.trials);
    EXPECT_EQ(static_cast<long>(s.history.size()), s.trials);
  }
}

TEST(PagmoMethod, RestartsWhenPagmoStopsOnItsOwnAndKeepsTheBudget) {
  const auto p = quadraticProblem(1e-15);
  for (const std::string algo : {"cmaes", "xnes"}) {
    Budget budget;
    budget.max_trials = 1500;
    Rng rng(2);
    // xNES shrinks its step more slowly than CMA-ES: a coarser xtol makes it stop within budget
    // (5e-2 since its default initial step is a quarter of the box, 3.3x the former GMM-based
    // one here; with 1e-2, seeds 2 and 3 reach no restart in 1,500 trials).
    const Summary s =
        method(algo, {{"xtol", algo == "cmaes" ? "1e-4" : "5e-2"}}).solve(*p, budget, rng);
    EXPECT_EQ(s.trials, 1500) << algo;
    EXPECT_EQ(s.status, Status::kBudgetExhausted) << algo;
    EXPECT_GT(s.properties.at("restarts"), 0.0) << algo;
    EXPECT_LT(p->evaluate(s.best_params, *p->makeWorkspace()).final_distance, 1e-2) << algo;
  }
}

TEST(PagmoMethod, SameSeedSameResultBitForBit) {
  const auto p = sceneProblem(3);
  for (const std::string algo : {"cmaes", "xnes"}) {
    Budget budget;
    budget.max_trials = 60;
    Rng a(11), b(11), c(12);
    const PagmoMethod m = method(algo);
    const Summary s1 = m.solve(*p, budget, a), s2 = m.solve(*p, budget, b),
                  s3 = m.solve(*p, budget, c);
    ASSERT_EQ(s1.history.size(), s2.history.size());
    for (size_t i = 0; i < s1.history.size(); ++i)
      ASSERT_EQ(s1.history[i].reward, s2.history[i].reward) << algo << " " << i;
    EXPECT_EQ(s1.best_params, s2.best_params);
    EXPECT_NE(s1.history.back().reward, s3.history.back().reward);
  }
}

// The harness runs methods on threads: concurrent solves (pagmo included) give the sequential
// results bit for bit.
TEST(AdaptRegistry, ConcurrentSolvesMatchSequentialOnes) {
  const auto p = sceneProblem(5);
  Budget budget;
  budget.max_trials = 200;
  for (const auto& name : adaptPolicyMethodNames()) {
    const auto m = makeAdaptPolicyMethod(name, {});
    Summary seq[2], par[2];
    for (int i = 0; i < 2; ++i) {
      Rng rng(static_cast<std::uint64_t>(20 + i));
      seq[i] = m->solve(*p, budget, rng);
    }
    std::thread t0([&] {
      Rng rng(20);
      par[0] = m->solve(*p, budget, rng);
    });
    std::thread t1([&] {
      Rng rng(21);
      par[1] = m->solve(*p, budget, rng);
    });
    t0.join();
    t1.join();
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(par[i].trials, seq[i].trials) << name;
      EXPECT_EQ(par[i].best_params, seq[i].best_params) << name;
      EXPECT_EQ(par[i].best_reward, seq[i].best_reward) << name;
    }
  }
}

}  // namespace
}  // namespace imitate
