// Ipopt (3.11, MUMPS, limited-memory Hessian) as a baseline behind the shared Method interface:
// the task as a constrained nonlinear programme over the K x n velocity means mu,
//
//   minimise    -deviation(mu) = c1 sum_k |dq_k - m1(t_k)|          (the reward's first term)
//   subject to  |q_N - goal| <= (1 - final_margin) success_epsilon  [rad]
//               c_i(mu) >= clearance_margin, i = 1..M                [m]
//               mu in initial means +- bound_radius                   [rad/s]
//
// evaluated on a *ghost* rollout (no contact: the arm passes through obstacles, so every
// quantity is a continuous function of mu): the GhostProgramme of ghost_programme.hpp, whose M
// clearance constraints are segment minima of the signed clearance, measured with the problem's
// own contact model (omitted without one).
//
// Gradients: forward finite differences of the ghost rollout (K n rollouts per gradient, one set
// shared by the objective gradient and the constraint Jacobian), optionally spread over
// `threads` threads with one workspace each. Hessian: Ipopt's limited-memory quasi-Newton.
//
// Budget and success, the same as for NAC: every ghost rollout counts as a rollout
// (TrialBook::countRollout); each Ipopt iterate (at its intermediate callback) is checked with
// the problem's own rollout (its contact model, e.g. block), which is a trial, and success is
// that rollout's `success`. The run stops at the first successful trial (the callback returns
// false), before any rollout the budget cannot pay for (an evaluation Ipopt asks for then
// fails, and the next callback stops), at the wall-time cap, or at Ipopt's own convergence.
//
// Seeds: Ipopt is deterministic; the run's Rng perturbs the start point by
// N(0, init_perturbation^2) per coordinate, clipped to the box.
//
// Threads: MUMPS (the linear solver of this Ipopt build) is not thread-safe, so whole Ipopt
// solves are serialised by a static mutex; parallel runs of other methods are unaffected.
//
// Ipopt headers stay in the implementation.
#pragma once

#include <limits>
#include <map>
#include <memory>
#include <string>

#include "imitate/baselines/forced_stop.hpp"
#include "imitate/core/method.hpp"
#include "imitate/core/option_schema.hpp"

namespace imitate {

struct GhostProgrammeOptions;

struct IpoptOptions {
  double bound_radius = 1.0;        ///< half-width of the box around the initial means [rad/s]
  double init_perturbation = 0.02;  ///< std of the seeded start perturbation [rad/s]; 0: none
  int constraint_points = 20;       ///< M, clearance constraints (segments of the N steps)
  bool segment_min = true;          ///< c_i: min over the segment (true) or its last posture
  double clearance_margin = 0.002;  ///< required clearance of every constrained posture [m]
  /// The final-distance bound is (1 - final_margin) times the problem's success epsilon.
  double final_margin = 0.2;
  /// Clearances above this need not be exact [m] (CollisionWorld::linkClearances' horizon: a
  /// far posture costs bounding volumes only); inf: always exact.
  double clearance_horizon = 0.1;
  double fd_step = 1e-4;                 ///< forward-difference step [rad/s]
  int threads = 1;                       ///< threads for the finite-difference rollouts
  double tol = 1e-6;                     ///< Ipopt's `tol`
  double acceptable_tol = 1e-4;          ///< Ipopt's `acceptable_tol`
  int max_iter = 3000;                   ///< Ipopt's `max_iter`
  int lbfgs_memory = 6;                  ///< Ipopt's `limited_memory_max_history`
  std::string mu_strategy = "adaptive";  ///< Ipopt's `mu_strategy`: monotone or adaptive

  bool isValid(std::string* error) const;
  /// Sets a field from text by its name (the keys of toMap()); throws InputError listing the
  /// valid keys for an unknown one, or naming the key for a bad value.
  void set(const std::string& key, const std::string& value);
  std::map<std::string, std::string> toMap() const;
  /// The fields that define the programme (ghost_programme.hpp).
  GhostProgrammeOptions ghostOptions() const;
};

/// The one description of IpoptOptions' fields (set, toMap and isValid are views of it).
const OptionTable<IpoptOptions>& ipoptOptionTable();

class IpoptMethod : public Method {
 public:
  /// Throws InputError for invalid options.
  explicit IpoptMethod(IpoptOptions options = {});
  std::string name() const override { return "ipopt"; }
  std::map<std::string, std::string> options() const override { return options_.toMap(); }
  /// Summary::properties: "ipopt_status" (ApplicationReturnStatus), "forced_stop",
  /// "iterations", "ghost_rollouts", "gradients", "final_objective" (the ghost -deviation at
  /// the final point), "final_ghost_distance" [rad], "final_ghost_clearance" [m] (smallest
  /// constrained clearance), "constraints" (1 + M, or 1 without clearance).
  Summary solve(const Problem& problem, const Budget& budget, Rng& rng) const override;
  const IpoptOptions& ipoptOptions() const { return options_; }

 private:
  IpoptOptions options_;
};

/// Maps Ipopt's ApplicationReturnStatus (as int) and the reason a callback stopped it onto the
/// shared Status:
///   forced kSuccess -> kSuccess, kBudget -> kBudgetExhausted, kTimeLimit -> kTimeLimit (the
///   callback's reason wins over whatever Ipopt reports after a refused evaluation);
///   Solve_Succeeded, Solved_To_Acceptable_Level, Feasible_Point_Found,
///   Search_Direction_Becomes_Too_Small -> kConverged; Infeasible_Problem_Detected ->
///   kNoSolution; Maximum_Iterations_Exceeded -> kBudgetExhausted; Maximum_CpuTime_Exceeded ->
///   kTimeLimit; User_Requested_Stop without a reason, Diverging_Iterates, Restoration_Failed,
///   Error_In_Step_Computation, Invalid_Number_Detected and the other negative codes -> kFailure.
Status ipoptStatus(int application_return_status, ForcedStop forced);
/// The enumerator's name ("Solve_Succeeded", ...).
std::string ipoptStatusName(int application_return_status);

}  // namespace imitate
