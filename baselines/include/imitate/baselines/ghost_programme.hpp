// The smooth constrained programme IpoptMethod solves, on a *ghost* rollout of a Problem: the same
// arm, model, options, start and goal with no contact model, so the arm passes through obstacles
// and every quantity below is a continuous function of the K x n velocity means mu:
//
//   f(mu)   = -deviation = c1 sum_k |dq_k - m1(t_k)|         objective (>= 0)
//   g_0(mu) = |q_N - goal|                                   [rad], bounded above by finalBound()
//   g_i(mu) = clearance of segment i, i = 1..M               [m], bounded below by a margin
//
// The M segments split steps 1..N into consecutive runs (segment i ends at step
// round_down(i N / M)); g_i is the smallest signed clearance (negative: penetration depth) of the
// ghost postures of segment i, so a thin obstacle cannot slip between samples, or with
// `segment_min` false the clearance of the segment's last posture only. Clearances come from the
// problem's own contact model (ContactModel::linkClearances); without one there are none (M = 0).
//
// Immutable and thread-safe given one Workspace per thread.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "imitate/core/problem.hpp"

namespace imitate {

struct GhostProgrammeOptions {
  int constraint_points = 20;  ///< M, clearance constraints (at most N)
  bool segment_min = true;     ///< g_i: min over the segment (true) or its last posture
  /// Clearances above this need not be exact [m] (ContactModel::linkClearances' horizon: a far
  /// posture costs bounding volumes only); inf: always exact.
  double clearance_horizon = 0.1;
  /// finalBound() = (1 - final_margin) * success_epsilon, in [0, 1).
  double final_margin = 0.2;
  bool isValid(std::string* error) const;
};

class GhostProgramme {
 public:
  /// Per-thread scratch: a workspace of the ghost problem and of the contact model.
  struct Workspace {
    std::unique_ptr<ProblemWorkspace> problem;
    std::unique_ptr<ContactWorkspace> contact;
    Eigen::VectorXd links;  ///< per-link clearances [m]
  };

  /// `problem` (its contact model) must outlive the programme. Throws std::invalid_argument for
  /// invalid options.
  explicit GhostProgramme(const Problem& problem, const GhostProgrammeOptions& options = {});

  int parameterCount() const { return ghost_.parameterCount(); }
  /// 1 + M.
  int constraints() const { return 1 + segments_; }
  int segments() const { return segments_; }
  /// Upper bound of g_0 [rad].
  double finalBound() const { return final_bound_; }
  /// The first and last step (1-based, inclusive) whose postures segment i (0-based) constrains.
  std::pair<int, int> segment(int i) const;
  /// The contact-free copy of the problem.
  const Problem& ghost() const { return ghost_; }
  bool hasClearance() const { return segments_ > 0; }

  Workspace makeWorkspace() const;
  /// f and g (dim constraints()) at mu (dim K n). The rollout stays in ws.problem->rollout.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& mu, Workspace& ws, double& f,
                Eigen::Ref<Eigen::VectorXd> g) const;
  /// Signed clearance of posture q (dim n, rad) [m] from the contact model (+inf without one):
  /// exact below clearance_horizon, a lower bound above it.
  double clearance(const Eigen::Ref<const Eigen::VectorXd>& q, Workspace& ws) const;

 private:
  Problem ghost_;
  const ContactModel* contact_;
  GhostProgrammeOptions options_;
  int segments_ = 0;
  double final_bound_ = 0.0;
};

}  // namespace imitate
