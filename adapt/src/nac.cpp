#include "imitate/adapt/nac.hpp"

#include <cmath>

#include "imitate/adapt/enac_critic.hpp"
#include "imitate/core/error.hpp"

namespace imitate {

const OptionTable<NacOptions>& nacOptionTable() {
  static const OptionTable<NacOptions> table = [] {
    using R = OptionRange;
    OptionTable<NacOptions> t("nac");
    t.real("exploration", &NacOptions::exploration, R::atLeast(0.0), "",
           "Policy std as a multiple of the GMR std (eq. 7)");
    t.real("alpha_learn", &NacOptions::alpha_learn, R::leftOpen(0.0, 1.0), "",
           "Learning rate of eq. 21");
    t.real("forget", &NacOptions::forget, R::closed(0.0, 1.0), "", "beta of eq. 22-23");
    t.integer("window", &NacOptions::window, R::closed(1, 1e6), "trials",
              "h: trials over which w must be stable");
    t.real("angle_epsilon", &NacOptions::angle_epsilon, R::leftOpen(0.0, M_PI), "rad",
           "epsilon of the convergence test");
    t.real("discount", &NacOptions::discount, R::leftOpen(0.0, 1.0), "",
           "The discount of eq. 15-16");
    t.real("ridge", &NacOptions::ridge, R::atLeast(0.0), "",
           "Relative ridge of the critic's solve");
    t.flag("shared_critic", &NacOptions::shared_critic,
           "One critic over all means instead of one per Gaussian");
    t.real("max_step", &NacOptions::max_step, R::atLeast(0.0), "",
           "Largest mean change per update, relative to the mean velocities' norm (0: no cap)");
    t.flag("explore_until_duration", &NacOptions::explore_until_duration,
           "Explore only until the demonstrated duration T (StepwisePolicyOptions)");
    return t;
  }();
  return table;
}

bool NacOptions::isValid(std::string* error) const {
  return nacOptionTable().validate(*this, error);
}

void NacOptions::set(const std::string& key, const std::string& value) {
  nacOptionTable().set(*this, key, value);
}

std::map<std::string, std::string> NacOptions::toMap() const {
  return nacOptionTable().toMap(*this);
}

NacMethod::NacMethod(NacOptions options, std::string name, DsMode ds_mode)
    : options_(options), name_(std::move(name)), ds_mode_(ds_mode) {
  std::string why;
  if (!options_.isValid(&why)) throw InputError(why);
}

ProblemRequirements NacMethod::requirements() const {
  ProblemRequirements r;
  if (ds_mode_ != DsMode::kModulated) r.ds_mode = ds_mode_;
  return r;
}

Summary NacMethod::solve(const Problem& problem, const Budget& budget, Rng& rng) const {
  requirements().check(problem, name_);
  return solveFrom(problem, problem.initialParameters(), budget, rng);
}

Summary NacMethod::solveFrom(const Problem& problem, const Eigen::VectorXd& initial,
                             const Budget& budget, Rng& rng) const {
  checkSize("NacMethod initial parameters", problem.parameterCount(), initial.size());
  Summary s;
  s.method = name_;
  TrialBook book(budget, s);
  const int n = problem.dim(), K = problem.components(), N = problem.steps();
  StepwisePolicyOptions po;
  po.scale = options_.exploration;
  po.explore_until_duration = options_.explore_until_duration;
  const StepwisePolicy policy(problem, po);
  auto ws = problem.makeWorkspace();

  Eigen::VectorXd params = initial;
  Eigen::MatrixXd eps(n, N), score(K, n);
  const int groups = options_.shared_critic ? 1 : K;
  const int gdim = options_.shared_critic ? K * n : n;
  std::vector<EnacCritic> critics(groups, EnacCritic(gdim, options_.ridge));
  std::vector<GradientConvergence> tests(
      groups, GradientConvergence(options_.window, options_.angle_epsilon));
  Eigen::VectorXd psi(gdim), w(gdim), step(gdim);
  // The step cap is relative to the size of the model's velocity means.
  double mean_scale = 0.0;
  for (int k = 0; k < K; ++k) mean_scale += initial.segment(k * n, n).norm() / K;
  long updates = 0;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor score_rows(K, n);  // the shared critic's score, row-major, reused every trial

  while (book.canTrial()) {
    policy.sample(rng, eps);
    const Rollout& r = problem.evaluate(params, eps, *ws);
    if (book.recordTrial(params, r)) break;
    policy.score(eps, options_.discount, score);
    for (int g = 0; g < groups; ++g) {
      if (options_.shared_critic) {
        score_rows = score;
        psi = Eigen::Map<const Eigen::VectorXd>(score_rows.data(), K * n);
      } else {
        psi = score.row(g).transpose();
      }
      critics[g].add(psi, r.reward.total);
      critics[g].solve(w);
      if (!tests[g].push(w)) continue;
      step = options_.alpha_learn * w;
      if (options_.max_step > 0.0) {
        const double cap = options_.max_step * std::max(mean_scale, 1e-12);
        const double norm = step.norm() / (options_.shared_critic ? std::sqrt(double(K)) : 1.0);
        if (norm > cap) step *= cap / norm;
      }
      if (options_.shared_critic) {
        params += step;
      } else {
        params.segment(g * n, n) += step;
      }
      critics[g].forget(options_.forget);
      tests[g].reset();
      ++updates;
    }
  }
  s.final_params = params;
  s.properties["updates"] = static_cast<double>(updates);
  book.finish(Status::kBudgetExhausted, "trial budget exhausted without success");
  return s;
}

}  // namespace imitate
