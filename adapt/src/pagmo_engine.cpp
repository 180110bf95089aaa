// The pagmo side of PagmoMethod::solve (pagmo_methods.hpp documents the method). It lives in
// its own library, libimitate_adapt_pagmo, which pagmo_methods.cpp loads on the first solve
// (pagmo_engine.hpp says why); in a static build it is part of imitate_adapt.
#include <cmath>
#include <limits>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>
#include <utility>
#include <vector>

#include "imitate/adapt/pagmo_methods.hpp"
#include "imitate/core/error.hpp"
#include "pagmo_engine.hpp"

namespace imitate {

namespace {

/// Thrown from inside fitness to end evolve exactly at the budget or the first success.
struct StopRun {};

/// The state one solve shares with every copy pagmo makes of the problem.
struct RunContext {
  const Problem* problem = nullptr;
  ProblemWorkspace* ws = nullptr;
  TrialBook* book = nullptr;
  Eigen::VectorXd x;
  long evaluations = 0;
  bool stopped = false;
};

/// The user-defined problem: copies share one RunContext, which is mutated by every fitness
/// call, so the problem declares thread_safety::none (pagmo then never calls it concurrently).
struct MeansUdp {
  RunContext* ctx = nullptr;
  pagmo::vector_double lb, ub;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    RunContext& c = *ctx;
    if (c.stopped || !c.book->canTrial()) {
      c.stopped = true;
      throw StopRun{};
    }
    for (Eigen::Index i = 0; i < c.x.size(); ++i) c.x[i] = x[static_cast<size_t>(i)];
    const Rollout& r = c.problem->evaluate(c.x, *c.ws);
    ++c.evaluations;
    const double f = -r.reward.total;
    if (c.book->recordTrial(c.x, r)) {
      c.stopped = true;
      throw StopRun{};
    }
    return {std::isfinite(f) ? f : std::numeric_limits<double>::max()};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lb, ub}; }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
  std::string get_name() const { return "imitate velocity means"; }
};

unsigned seedFrom(Rng& rng) { return static_cast<unsigned>(rng.next() >> 32); }

}  // namespace

namespace {

Summary solveWithPagmo(const PagmoOptions& options, const Problem& problem, const Budget& budget,
                       Rng& rng) {
  Summary s;
  s.method = options.algorithm;
  TrialBook book(budget, s);
  const int P = problem.parameterCount();
  auto ws = problem.makeWorkspace();
  RunContext ctx;
  ctx.problem = &problem;
  ctx.ws = ws.get();
  ctx.book = &book;
  ctx.x.resize(P);

  Eigen::VectorXd lo, hi;
  problem.parameterBounds(options.bound_radius, lo, hi);
  MeansUdp udp;
  udp.ctx = &ctx;
  udp.lb.assign(lo.data(), lo.data() + P);
  udp.ub.assign(hi.data(), hi.data() + P);

  // Initial step relative to the box width (pagmo scales by ub - lb): by default isotropic,
  // sigma 0.5 / width 2 = 0.25, a quarter of the box (pagmo_methods.hpp says why).
  const Eigen::MatrixXd cov = parameterCovariance(problem, options.explore);
  const double rms_std = std::sqrt(cov.trace() / P);
  const double width = 2.0 * options.bound_radius;
  const double sigma0 = std::min(1.0, std::max(1e-6, rms_std / width));
  const int lam = options.population > 0
                      ? options.population
                      : std::max(5, 4 + static_cast<int>(std::floor(3.0 * std::log(double(P)))));
  const long cap = budget.rolloutCap();
  const unsigned gen = static_cast<unsigned>(
      std::min<long>(std::numeric_limits<unsigned>::max() - 1L, cap / lam + 2));

  long restarts = 0;
  Eigen::VectorXd best = problem.initialParameters();
  try {
    pagmo::problem prob{udp};
    // The first trial: the model's own means.
    pagmo::vector_double x0(best.data(), best.data() + P);
    const pagmo::vector_double f0 = prob.fitness(x0);
    pagmo::vector_double xb = x0, fb = f0;
    while (true) {
      pagmo::population pop{prob, 0u, seedFrom(rng)};
      for (int i = 0; i < lam; ++i) pop.push_back(xb, fb);
      const unsigned seed = seedFrom(rng);
      pagmo::algorithm algo =
          options.algorithm == "cmaes"
              ? pagmo::algorithm{pagmo::cmaes(gen, -1, -1, -1, -1, sigma0, 0.0, options.xtol, false,
                                              options.force_bounds, seed)}
              : pagmo::algorithm{pagmo::xnes(gen, -1, -1, -1, sigma0, 0.0, options.xtol, false,
                                             options.force_bounds, seed)};
      const long before = ctx.evaluations;
      pop = algo.evolve(pop);
      // pagmo stopped on its own (xtol or generations): restart from the best point found.
      if (ctx.evaluations == before) break;  // nothing left to explore
      const auto ib = pop.best_idx();
      if (pop.get_f()[ib][0] < fb[0]) {
        xb = pop.get_x()[ib];
        fb = pop.get_f()[ib];
      }
      ++restarts;
    }
    for (int i = 0; i < P; ++i) best[i] = xb[static_cast<size_t>(i)];
  } catch (const StopRun&) {
    // budget or first success: the TrialBook has the record
  }
  s.final_params = s.best_params.size() == P ? s.best_params : best;
  s.properties["restarts"] = static_cast<double>(restarts);
  s.properties["sigma0"] = sigma0;
  s.properties["population"] = lam;
  if (!ctx.stopped && book.canTrial())
    book.finish(Status::kConverged, options.algorithm + " converged without success");
  else
    book.finish(Status::kBudgetExhausted, "trial budget exhausted without success");
  return s;
}

}  // namespace

}  // namespace imitate

// The entry point pagmo_methods.cpp looks up (by this unmangled name) in the loaded library.
extern "C" IMITATE_PAGMO_ENGINE_EXPORT void imitate_pagmo_solve(
    const imitate::PagmoOptions* options, const imitate::Problem* problem,
    const imitate::Budget* budget, imitate::Rng* rng, imitate::Summary* out) {
  *out = imitate::solveWithPagmo(*options, *problem, *budget, *rng);
}
