#include "imitate/baselines/ghost_programme.hpp"

#include <algorithm>
#include <cmath>

#include "imitate/core/error.hpp"

namespace imitate {

bool GhostProgrammeOptions::isValid(std::string* error) const {
  auto fail = [&](const char* m) {
    if (error) *error = m;
    return false;
  };
  if (constraint_points < 1) return fail("ghost programme: constraint_points must be >= 1");
  if (!(clearance_horizon > 0.0)) return fail("ghost programme: clearance_horizon must be > 0 m");
  if (!(final_margin >= 0.0 && final_margin < 1.0))
    return fail("ghost programme: final_margin must be in [0, 1)");
  return true;
}

namespace {
const GhostProgrammeOptions& validated(const GhostProgrammeOptions& o) {
  std::string why;
  checkArgument(o.isValid(&why), why);
  return o;
}
ProblemOptions ghostOptions(ProblemOptions o) {
  o.record_hand_path = false;  // not needed, and it costs forward kinematics per step
  return o;
}
}  // namespace

GhostProgramme::GhostProgramme(const Problem& problem, const GhostProgrammeOptions& options)
    : ghost_(problem.arm() ? std::make_shared<const ArmModel>(*problem.arm()) : nullptr,
             problem.model(), ghostOptions(problem.options()), problem.start(), problem.goal(),
             nullptr),
      contact_(problem.contact()),
      options_(validated(options)) {
  segments_ = contact_ ? std::min(options_.constraint_points, ghost_.steps()) : 0;
  final_bound_ = (1.0 - options_.final_margin) * problem.options().success_epsilon;
}

std::pair<int, int> GhostProgramme::segment(int i) const {
  checkArgument(i >= 0 && i < segments_, "GhostProgramme::segment: index out of range");
  const long N = ghost_.steps();
  const int last = static_cast<int>((i + 1L) * N / segments_);
  const int first = options_.segment_min ? static_cast<int>(i * N / segments_) + 1 : last;
  return {first, last};
}

GhostProgramme::Workspace GhostProgramme::makeWorkspace() const {
  Workspace w;
  w.problem = ghost_.makeWorkspace();
  if (contact_) {
    w.contact = contact_->makeWorkspace();
    w.links.resize(contact_->linkCount());
  }
  return w;
}

double GhostProgramme::clearance(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const {
  if (!contact_ || ws.links.size() == 0) return std::numeric_limits<double>::infinity();
  contact_->linkClearances(*ws.contact, q, options_.clearance_horizon, true, ws.links);
  return ws.links.minCoeff();
}

void GhostProgramme::evaluate(const Eigen::Ref<const Eigen::VectorXd>& mu, Workspace& ws, double& f,
                              Eigen::Ref<Eigen::VectorXd> g) const {
  checkSize("GhostProgramme::evaluate g", constraints(), g.size());
  const Rollout& r = ghost_.evaluate(mu, *ws.problem);
  f = -r.reward.deviation;
  g[0] = r.final_distance;
  for (int i = 0; i < segments_; ++i) {
    const auto [first, last] = segment(i);
    double c = std::numeric_limits<double>::infinity();
    for (int k = first; k <= last; ++k) c = std::min(c, clearance(r.traj.q.col(k), ws));
    g[1 + i] = c;
  }
}

}  // namespace imitate
