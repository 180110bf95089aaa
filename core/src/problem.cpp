#include "imitate/core/problem.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "imitate/core/error.hpp"
#include "imitate/core/problem_option_table.hpp"

namespace imitate {

bool ProblemOptions::isValid(std::string* error) const {
  return problemOptionTable().validate(*this, error);
}

namespace {
JointLimits limitsFor(const ArmModel* arm, int n) {
  if (!arm) return JointLimits::unbounded(n);
  checkSize("Problem: model output dimension vs arm dof", arm->dof(), n);
  return arm->limits();
}
const ProblemOptions& validated(const ProblemOptions& o) {
  std::string why;
  checkArgument(o.isValid(&why), why);
  return o;
}
std::string vec(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) {
    char b[32];
    std::snprintf(b, sizeof b, "%s%.4f", i ? ", " : "", v[i]);
    s += b;
  }
  return s + "]";
}
}  // namespace

ProblemWorkspace::ProblemWorkspace(const Problem& p)
    : profile(p.dim(), p.steps()), ds(p.dim(), p.steps()) {
  rollout.traj.resize(p.dim(), p.steps());
  if (p.contact()) contact = p.contact()->makeWorkspace();
  if (p.velocityFilter()) filter = p.velocityFilter()->makeWorkspace();
  if (p.arm()) {
    arm = std::make_unique<ArmData>(*p.arm());
    if (p.options().record_hand_path) rollout.hand.resize(3, p.steps() + 1);
  }
}

Problem::Problem(std::shared_ptr<const ArmModel> arm, VelocityModel model, ProblemOptions options,
                 Eigen::VectorXd start, Eigen::VectorXd goal,
                 std::shared_ptr<const ContactModel> contact,
                 std::shared_ptr<const VelocityFilter> filter)
    : arm_(std::move(arm)),
      model_(std::move(model)),
      options_(validated(options)),
      gmr_(model_.gmm),
      ds_(options_.ds, limitsFor(arm_.get(), model_.outputDim()), model_.duration),
      start_(std::move(start)),
      goal_(std::move(goal)),
      contact_(std::move(contact)),
      filter_(std::move(filter)) {
  const int n = dim();
  checkSize("Problem start", n, start_.size());
  checkSize("Problem goal", n, goal_.size());
  if (!start_.allFinite()) throw InputError("start posture is not finite");
  if (!goal_.allFinite()) throw InputError("goal posture is not finite");
  checkArgument(!options_.record_hand_path || arm_, "Problem: record_hand_path needs an arm");
  if (!ds_.limits().contains(start_, 1e-9))
    throw InputError("start posture " + vec(start_) + " is outside the joint limits");
  if (!ds_.limits().contains(goal_, 1e-9))
    throw InputError("goal posture " + vec(goal_) + " is outside the joint limits");
  if (contact_) {
    auto ws = contact_->makeWorkspace();
    const double cs = contact_->clearance(*ws, start_);
    if (cs < 0.0) {
      char b[96];
      std::snprintf(b, sizeof b, " is inside an obstacle (penetration %.4f m)", -cs);
      throw InputError("start posture " + vec(start_) + b);
    }
    const double cg = contact_->clearance(*ws, goal_);
    if (cg < 0.0) {
      char b[96];
      std::snprintf(b, sizeof b, " is inside an obstacle (penetration %.4f m)", -cg);
      throw InputError("goal posture " + vec(goal_) + b);
    }
  }
  table_ = gmr_.table(ds_.controlTimes(), options_.variance);
  const Eigen::MatrixXd& mu = gmr_.velocityMeans();
  initial_.resize(mu.size());
  for (int k = 0; k < mu.rows(); ++k) initial_.segment(k * n, n) = mu.row(k).transpose();
  first_profile_.resize(n, steps());
  table_.profile(mu, first_profile_);
}

Problem Problem::withVelocityFilter(std::shared_ptr<const VelocityFilter> filter) const {
  Problem p = *this;
  p.filter_ = std::move(filter);
  return p;
}

Problem Problem::withInitialParameters(const Eigen::Ref<const Eigen::VectorXd>& params) const {
  if (params.size() != parameterCount())
    throw InputError("initial parameters: expected " + std::to_string(parameterCount()) +
                     " values (K x n velocity means), got " + std::to_string(params.size()));
  if (!params.allFinite()) throw InputError("initial parameters: not finite");
  Problem p = *this;
  p.initial_ = params;
  return p;
}

std::vector<std::string> Problem::parameterNames() const {
  std::vector<std::string> names;
  for (int k = 0; k < components(); ++k)
    for (int j = 0; j < dim(); ++j)
      names.push_back("mu_" + std::to_string(k) + "_q" + std::to_string(j));
  return names;
}

void Problem::parameterBounds(double radius, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  checkArgument(radius > 0.0 && std::isfinite(radius),
                "Problem::parameterBounds: radius must be > 0");
  lower = initial_.array() - radius;
  upper = initial_.array() + radius;
}

std::unique_ptr<ProblemWorkspace> Problem::makeWorkspace() const {
  return std::make_unique<ProblemWorkspace>(*this);
}

void Problem::profile(const Eigen::Ref<const Eigen::VectorXd>& params,
                      Eigen::Ref<Eigen::MatrixXd> out) const {
  checkSize("Problem parameters (K x n)", parameterCount(), params.size());
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> means(params.data(), components(), dim());
  checkSize("Problem::profile out rows", dim(), out.rows());
  checkSize("Problem::profile out cols", steps(), out.cols());
  out = table_.offset;
  out.noalias() += means.transpose() * table_.h;
}

const Rollout& Problem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& params,
                                 ProblemWorkspace& ws) const {
  profile(params, ws.profile);
  const DsRunStats stats = ds_.run(ws.profile, start_, goal_, ws.ds, contact_.get(),
                                   ws.contact.get(), filter_.get(), ws.filter.get());
  finish(stats, ws);
  return ws.rollout;
}

const Rollout& Problem::evaluate(const Eigen::Ref<const Eigen::VectorXd>& params,
                                 const Eigen::Ref<const Eigen::MatrixXd>& exploration,
                                 ProblemWorkspace& ws) const {
  checkSize("Problem exploration rows", dim(), exploration.rows());
  checkSize("Problem exploration cols", steps(), exploration.cols());
  profile(params, ws.profile);
  ws.profile += exploration;
  const DsRunStats stats = ds_.run(ws.profile, start_, goal_, ws.ds, contact_.get(),
                                   ws.contact.get(), filter_.get(), ws.filter.get());
  finish(stats, ws);
  return ws.rollout;
}

const Rollout& Problem::evaluateProfile(const Eigen::Ref<const Eigen::MatrixXd>& prof,
                                        ProblemWorkspace& ws) const {
  const DsRunStats stats = ds_.run(prof, start_, goal_, ws.ds, contact_.get(), ws.contact.get(),
                                   filter_.get(), ws.filter.get());
  finish(stats, ws);
  return ws.rollout;
}

const Rollout& Problem::evaluatePath(const Eigen::Ref<const Eigen::MatrixXd>& path,
                                     ProblemWorkspace& ws) const {
  checkSize("Problem::evaluatePath path rows", dim(), path.rows());
  checkSize("Problem::evaluatePath path cols (steps + 1)", steps() + 1L, path.cols());
  if (!path.allFinite()) throw InputError("the joint path to score is not finite");
  if ((path.col(0) - start_).cwiseAbs().maxCoeff() > 1e-9)
    throw std::invalid_argument("Problem::evaluatePath: the path does not begin at the start");
  const DsRunStats stats = ds_.replay(path, ws.ds, contact_.get(), ws.contact.get(), &goal_);
  finish(stats, ws);
  return ws.rollout;
}

void Problem::finish(const DsRunStats& stats, ProblemWorkspace& ws) const {
  Rollout& r = ws.rollout;
  r.traj.t = ws.ds.traj.t;
  r.traj.q = ws.ds.traj.q;
  r.traj.dq = ws.ds.traj.dq;
  r.steps = stats.steps;
  r.final_distance = (ws.ds.traj.q.col(r.steps) - goal_).norm();
  r.min_clearance = stats.min_clearance;
  r.contact_steps = stats.contact_steps;
  r.collided = stats.contact || stats.min_clearance < 0.0;
  const bool penalty = contact_ && !contact_->blocks();
  // The deviation sums over the used steps only (all N under the fixed horizon).
  r.reward = computeReward(options_.reward, ws.ds.traj.dq.leftCols(r.steps + 1),
                           first_profile_.leftCols(r.steps), r.final_distance,
                           penalty ? stats.penetration_sum : 0.0);
  r.success = r.final_distance < options_.success_epsilon && !r.collided;
  if (options_.record_hand_path && arm_) {
    for (int k = 0; k <= r.steps; ++k) {
      arm_->forwardKinematics(r.traj.q.col(k), *ws.arm);
      r.hand.col(k) = ws.arm->points.col(arm_->dof());
    }
    for (int k = r.steps + 1; k <= steps(); ++k) r.hand.col(k) = r.hand.col(r.steps);
  }
}

double Problem::exactMinClearance(const Trajectory& traj) const {
  double best = std::numeric_limits<double>::infinity();
  if (!contact_) return best;
  checkSize("Problem::exactMinClearance postures", dim(), traj.q.rows());
  auto ws = contact_->makeWorkspace();
  Eigen::VectorXd c(contact_->linkCount());
  for (int k = 0; k < traj.q.cols(); ++k) {
    // Exact below the running minimum, which is all the minimum needs.
    contact_->linkClearances(*ws, traj.q.col(k), best, true, c);
    if (c.size()) best = std::min(best, c.minCoeff());
  }
  return best;
}

Eigen::Matrix3Xd Problem::handPath(const Trajectory& traj) const {
  checkArgument(arm_ != nullptr, "Problem::handPath needs an arm");
  ArmData data(*arm_);
  Eigen::Matrix3Xd out(3, traj.q.cols());
  for (int k = 0; k < traj.q.cols(); ++k) {
    arm_->forwardKinematics(traj.q.col(k), data);
    out.col(k) = data.points.col(arm_->dof());
  }
  return out;
}

}  // namespace imitate
