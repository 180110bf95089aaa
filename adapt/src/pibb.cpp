#include "imitate/adapt/pibb.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "imitate/core/error.hpp"

namespace imitate {

const OptionTable<PibbOptions>& pibbOptionTable() {
  static const OptionTable<PibbOptions> table = [] {
    using R = OptionRange;
    OptionTable<PibbOptions> t("pibb");
    t.include(&PibbOptions::explore, explorationOptionTable());
    t.integer("population", &PibbOptions::population, R::closed(2, 1e9), "rollouts",
              "Rollouts per update");
    t.real("eliteness", &PibbOptions::eliteness, R::above(0.0), "", "h of the cost weighting");
    t.flag("adapt_covariance", &PibbOptions::adapt_covariance,
           "Weighted-covariance update (PI^BB-CMA); false: decay only");
    t.real("covariance_floor", &PibbOptions::covariance_floor, R::closed(0.0, 1.0), "",
           "Sigma >= floor Sigma_0");
    t.real("decay", &PibbOptions::decay, R::leftOpen(0.0, 1.0), "", "Factor on Sigma per update");
    t.check([](const PibbOptions& o) {
      return o.adapt_covariance && o.covariance_floor <= 0.0
                 ? std::string("covariance_floor must be > 0 with adapt_covariance")
                 : std::string();
    });
    return t;
  }();
  return table;
}

bool PibbOptions::isValid(std::string* error) const {
  return pibbOptionTable().validate(*this, error);
}

void PibbOptions::set(const std::string& key, const std::string& value) {
  pibbOptionTable().set(*this, key, value);
}

std::map<std::string, std::string> PibbOptions::toMap() const {
  return pibbOptionTable().toMap(*this);
}

PibbMethod::PibbMethod(PibbOptions options, std::string name)
    : options_(options), name_(std::move(name)) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

Summary PibbMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  Summary s;
  s.method = name_;
  TrialBook book(budget, s);
  const int P = problem.parameterCount(), M = options_.population;
  const Eigen::MatrixXd cov0 = parameterCovariance(problem, options_.explore);
  // Whitening of Sigma_0 for the floor: Sigma_0 = L0 L0'.
  const GaussianSampler sampler0(cov0);
  const Eigen::MatrixXd L0 = sampler0.factor();
  Eigen::MatrixXd cov = cov0;
  GaussianSampler sampler(cov);
  auto ws = problem.makeWorkspace();

  Eigen::VectorXd mean = problem.initialParameters();
  Eigen::MatrixXd eps(P, M);
  Eigen::VectorXd theta(P), cost(M), w(M), z(P);
  long updates = 0;
  bool stop = false;
  while (!stop && book.canTrial()) {
    for (int i = 0; i < M; ++i) {
      if (!book.canTrial()) {
        stop = true;
        break;
      }
      sampler.sample(rng, eps.col(i), z);
      theta = mean + eps.col(i);
      const Rollout& r = problem.evaluate(theta, *ws);
      cost[i] = -r.reward.total;
      if (book.recordTrial(theta, r)) {
        stop = true;
        break;
      }
    }
    if (stop) break;
    // Weights of the population.
    const double cmin = cost.minCoeff(), cmax = cost.maxCoeff();
    if (cmax - cmin > 0.0 && std::isfinite(cmax - cmin)) {
      w = (-options_.eliteness * (cost.array() - cmin) / (cmax - cmin)).exp();
    } else {
      w.setOnes();
    }
    w /= w.sum();
    mean += eps * w;
    ++updates;
    // Covariance.
    if (options_.adapt_covariance) {
      Eigen::MatrixXd c = options_.decay * (eps * w.asDiagonal() * eps.transpose());
      // Floor: whiten, clamp the eigenvalues at `floor`, colour back.
      const Eigen::MatrixXd W = L0.triangularView<Eigen::Lower>().solve(
          L0.triangularView<Eigen::Lower>().solve(c).transpose());
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (W + W.transpose()));
      const Eigen::MatrixXd Wf = es.eigenvectors() *
                                 es.eigenvalues().cwiseMax(options_.covariance_floor).asDiagonal() *
                                 es.eigenvectors().transpose();
      cov = L0 * Wf * L0.transpose();
      cov = 0.5 * (cov + cov.transpose());
      sampler = GaussianSampler(cov);
    } else if (options_.decay < 1.0) {
      const double f =
          std::max(std::pow(options_.decay, double(updates)), options_.covariance_floor);
      cov = f * cov0;
      sampler = GaussianSampler(cov);
    }
  }
  s.final_params = mean;
  s.properties["updates"] = static_cast<double>(updates);
  s.properties["final_exploration_trace_ratio"] = cov.trace() / cov0.trace();
  book.finish(Status::kBudgetExhausted, "trial budget exhausted without success");
  return s;
}

}  // namespace imitate
