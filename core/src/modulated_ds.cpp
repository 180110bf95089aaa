#include "imitate/core/modulated_ds.hpp"

#include <algorithm>
#include <cmath>

#include "imitate/core/error.hpp"
#include "imitate/core/problem_option_table.hpp"

namespace imitate {

bool DsOptions::isValid(std::string* error) const { return dsOptionTable().validate(*this, error); }

DsOptions DsOptions::paper() {
  DsOptions o;
  o.dt = 0.02;
  o.alpha = 8.0;
  o.beta = 2.0;
  o.horizon = DsHorizon::kFixed;
  o.settle_time = 1.0;
  return o;
}

void Trajectory::resize(int n, int steps) {
  t.resize(steps + 1);
  q.resize(n, steps + 1);
  dq.resize(n, steps + 1);
}

Trajectory Trajectory::leading(int steps) const {
  checkArgument(steps >= 0 && steps <= this->steps(), "Trajectory::leading: steps out of range");
  Trajectory out;
  out.t = t.head(steps + 1);
  out.q = q.leftCols(steps + 1);
  out.dq = dq.leftCols(steps + 1);
  return out;
}

DsWorkspace::DsWorkspace(int n, int steps) : vel(n), cmd(n), next(n) { traj.resize(n, steps); }

ModulatedDs::ModulatedDs(const DsOptions& options, JointLimits limits, double duration)
    : options_(options), limits_(std::move(limits)), duration_(duration) {
  std::string why;
  checkArgument(options_.isValid(&why), why);
  checkArgument(duration_ > 0.0 && std::isfinite(duration_), "ModulatedDs: duration must be > 0");
  checkArgument(limits_.dim() >= 1, "ModulatedDs: limits must have dimension >= 1");
  const double beyond =
      options_.horizon == DsHorizon::kFixed ? options_.settle_time : options_.max_settle_time;
  steps_ = std::max(1, static_cast<int>(std::lround((duration_ + beyond) / options_.dt)));
}

Eigen::VectorXd ModulatedDs::controlTimes() const {
  return Eigen::VectorXd::LinSpaced(steps_, 0.0, (steps_ - 1) * options_.dt);
}

double ModulatedDs::gamma(double t) const {
  const double s = std::max((duration_ - t) / duration_, 0.0);
  return s * s;
}

bool ModulatedDs::settled(double t, const Eigen::Ref<const Eigen::VectorXd>& pos,
                          const Eigen::Ref<const Eigen::VectorXd>& goal,
                          const Eigen::VectorXd& vel) const {
  if (t < duration_) return false;
  for (int i = 0; i < pos.size(); ++i)
    if (std::abs(goal[i] - pos[i]) > options_.settle_tolerance ||
        std::abs(vel[i]) > options_.settle_speed)
      return false;
  return true;
}

namespace {
// The proposed step pos -> next goes through the contact model: `next` becomes where the arm
// ends (a blocking model may cut the step), and `stats` records what the step met. Returns
// whether the step touched. The DS and the path replay share it, so both score alike.
bool contactStep(const ContactModel& contact, ContactWorkspace& cws,
                 const Eigen::Ref<const Eigen::VectorXd>& pos, Eigen::VectorXd& next, int k,
                 DsRunStats& stats) {
  StepContact info;
  const double s = contact.step(cws, pos, next, info);
  if (s < 1.0) next = pos + s * (next - pos);
  if (info.contact) {
    if (!stats.contact) stats.first_contact_step = k;
    stats.contact = true;
    ++stats.contact_steps;
    stats.penetration_sum += info.penetration;
  }
  stats.min_clearance = std::min(stats.min_clearance, info.clearance);
  return info.contact;
}
}  // namespace

DsRunStats ModulatedDs::run(const Eigen::Ref<const Eigen::MatrixXd>& profile,
                            const Eigen::Ref<const Eigen::VectorXd>& start,
                            const Eigen::Ref<const Eigen::VectorXd>& goal, DsWorkspace& ws,
                            const ContactModel* contact, ContactWorkspace* contact_ws,
                            const VelocityFilter* filter,
                            VelocityFilterWorkspace* filter_ws) const {
  const int n = dim();
  checkSize("ModulatedDs::run profile rows", n, profile.rows());
  checkSize("ModulatedDs::run profile cols (steps)", steps_, profile.cols());
  checkSize("ModulatedDs::run start", n, start.size());
  checkSize("ModulatedDs::run goal", n, goal.size());
  checkSize("ModulatedDs::run workspace steps", steps_, ws.traj.steps());
  checkSize("ModulatedDs::run workspace dim", n, ws.vel.size());
  checkArgument(contact == nullptr || contact_ws != nullptr,
                "ModulatedDs::run: a contact model needs its workspace");
  checkArgument(filter == nullptr || filter_ws != nullptr,
                "ModulatedDs::run: a velocity filter needs its workspace");

  const double dt = options_.dt, alpha = options_.alpha, beta = options_.beta;
  Trajectory& tr = ws.traj;
  DsRunStats stats;
  tr.t[0] = 0.0;
  tr.q.col(0) = start;
  tr.dq.col(0).setZero();
  ws.vel.setZero();
  if (contact) stats.min_clearance = contact->clearance(*contact_ws, start);

  const bool stick = contact && contact->blocks() && options_.stop_at_contact;
  const bool converge =
      options_.horizon == DsHorizon::kConverge && options_.mode == DsMode::kModulated;
  bool stuck = false;
  stats.steps = steps_;
  for (int k = 0; k < steps_; ++k) {
    const double t = k * dt;
    auto pos = tr.q.col(k);
    if (stuck) {
      // Held at the contact posture: no motion, nothing new to check.
      tr.t[k + 1] = (k + 1) * dt;
      tr.q.col(k + 1) = pos;
      tr.dq.col(k + 1).setZero();
      continue;
    }
    if (options_.mode == DsMode::kModulated) {
      const double g = gamma(t);
      // cmd = (1 - g) (vel + dt alpha (-vel + beta (goal - pos))) + g profile
      ws.cmd =
          (1.0 - g) * (ws.vel + (dt * alpha) * (beta * (goal - pos) - ws.vel)) + g * profile.col(k);
    } else if (t < duration_) {
      ws.cmd = profile.col(k);
    } else {
      // Beyond T the GMR only extrapolates: the profile-only ablation stops there.
      ws.cmd.setZero();
    }
    if (filter) filter->filter(*filter_ws, t, pos, ws.cmd);
    for (int i = 0; i < n; ++i) {
      double qi = pos[i] + dt * limits_.factor(i, pos[i], ws.cmd[i], goal[i]) * ws.cmd[i];
      ws.next[i] = std::min(limits_.upper[i], std::max(limits_.lower[i], qi));
    }
    if (contact && contactStep(*contact, *contact_ws, pos, ws.next, k, stats) && stick)
      stuck = true;
    tr.t[k + 1] = (k + 1) * dt;
    tr.q.col(k + 1) = ws.next;
    ws.vel = (ws.next - pos) / dt;
    tr.dq.col(k + 1) = ws.vel;
    if (converge && settled((k + 1) * dt, ws.next, goal, ws.vel)) {
      // Settled: the run ends here; the remaining columns hold the posture at rest.
      stats.steps = k + 1;
      for (int j = k + 2; j <= steps_; ++j) {
        tr.t[j] = j * dt;
        tr.q.col(j) = tr.q.col(k + 1);
        tr.dq.col(j).setZero();
      }
      break;
    }
  }
  return stats;
}

DsRunStats ModulatedDs::replay(const Eigen::Ref<const Eigen::MatrixXd>& path, DsWorkspace& ws,
                               const ContactModel* contact, ContactWorkspace* contact_ws,
                               const Eigen::VectorXd* goal) const {
  const int n = dim();
  checkSize("ModulatedDs::replay path rows", n, path.rows());
  checkSize("ModulatedDs::replay path cols (steps + 1)", steps_ + 1L, path.cols());
  checkSize("ModulatedDs::replay workspace steps", steps_, ws.traj.steps());
  checkSize("ModulatedDs::replay workspace dim", n, ws.vel.size());
  if (contact != nullptr && contact_ws == nullptr)
    throw std::invalid_argument("ModulatedDs::replay: a contact model needs its workspace");
  if (!path.allFinite()) throw InputError("the joint path to score is not finite");

  const double dt = options_.dt;
  Trajectory& tr = ws.traj;
  DsRunStats stats;
  tr.t[0] = 0.0;
  tr.q.col(0) = path.col(0);
  tr.dq.col(0).setZero();
  if (contact) stats.min_clearance = contact->clearance(*contact_ws, path.col(0));
  const bool stick = contact && contact->blocks() && options_.stop_at_contact;
  if (goal) checkSize("ModulatedDs::replay goal", n, goal->size());
  const bool converge =
      goal && options_.horizon == DsHorizon::kConverge && options_.mode == DsMode::kModulated;
  bool stuck = false;
  stats.steps = steps_;
  for (int k = 0; k < steps_; ++k) {
    auto pos = tr.q.col(k);
    tr.t[k + 1] = (k + 1) * dt;
    if (stuck) {
      tr.q.col(k + 1) = pos;
      tr.dq.col(k + 1).setZero();
      continue;
    }
    ws.next = path.col(k + 1);
    if (contact && contactStep(*contact, *contact_ws, pos, ws.next, k, stats) && stick)
      stuck = true;
    tr.q.col(k + 1) = ws.next;
    ws.vel = (ws.next - pos) / dt;
    tr.dq.col(k + 1) = ws.vel;
    if (converge && settled((k + 1) * dt, ws.next, *goal, ws.vel)) {
      // The same rule as run(): a DS trajectory replayed ends where its run ended.
      stats.steps = k + 1;
      for (int j = k + 2; j <= steps_; ++j) {
        tr.t[j] = j * dt;
        tr.q.col(j) = tr.q.col(k + 1);
        tr.dq.col(j).setZero();
      }
      break;
    }
  }
  return stats;
}

}  // namespace imitate
