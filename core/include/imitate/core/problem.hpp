// The Problem every method optimises: immutable, built from an arm (optional), a learned
// velocity model, DS and reward options, a start and a goal, and a contact model (optional).
// The parameters are the K x n velocity means of the GMM, flattened row-major
// (index k * n + j is mu_k,v[j], named "mu_<k>_q<j>").
//
// evaluate() is deterministic and thread-safe given one ProblemWorkspace per thread: the
// problem holds no mutable state.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "imitate/core/arm_model.hpp"
#include "imitate/core/contact_model.hpp"
#include "imitate/core/gmr.hpp"
#include "imitate/core/modulated_ds.hpp"
#include "imitate/core/reward.hpp"
#include "imitate/core/velocity_filter.hpp"
#include "imitate/core/velocity_model.hpp"

namespace imitate {

struct ProblemOptions {
  DsOptions ds;                                ///< the dynamical system
  RewardOptions reward;                        ///< eq. 13 weights
  double success_epsilon = 0.01;               ///< |q_N - goal| below this is success [rad]
  GmrVariance variance = GmrVariance::kPaper;  ///< the covariance S(t) exploration uses
  bool record_hand_path = false;               ///< fill Rollout::hand (needs an arm)
  bool isValid(std::string* error) const;
  /// The paper protocol's options (experiments/specs/paper.yaml): DsOptions::paper() and the
  /// defaults, which are the paper's, for the rest.
  static ProblemOptions paper() {
    ProblemOptions o;
    o.ds = DsOptions::paper();
    return o;
  }
};

/// One scored rollout.
struct Rollout {
  /// Postures and velocities, n x (N + 1) for the capacity N = Problem::steps(); beyond the
  /// used steps they hold the final posture at rest (see usedTrajectory()).
  Trajectory traj;
  Eigen::Matrix3Xd hand;        ///< hand path [m], 3 x (N + 1), when recorded
  int steps = 0;                ///< steps used: N, or fewer when the converge horizon settled
  RewardParts reward;           ///< eq. 13 parts
  double final_distance = 0.0;  ///< |q_N - goal| [rad]
  double min_clearance = std::numeric_limits<double>::infinity();  ///< [m], +inf without contact
  bool collided = false;  ///< touched or entered an obstacle (clearance < 0 for ghost)
  int contact_steps = 0;  ///< steps that touched
  bool success = false;   ///< final_distance < epsilon and no contact
  /// The used part of traj: steps + 1 samples (allocates; for output).
  Trajectory usedTrajectory() const { return traj.leading(steps); }
  /// The used part of hand: 3 x (steps + 1) (empty when not recorded).
  Eigen::Matrix3Xd usedHand() const {
    return hand.cols() ? Eigen::Matrix3Xd(hand.leftCols(steps + 1)) : Eigen::Matrix3Xd();
  }
};

class Problem;

/// Per-thread scratch of a Problem: build one per thread with Problem::makeWorkspace().
class ProblemWorkspace {
 public:
  explicit ProblemWorkspace(const Problem& problem);
  Rollout rollout;
  Eigen::MatrixXd profile;  ///< n x N scratch
  DsWorkspace ds;
  std::unique_ptr<ContactWorkspace> contact;
  std::unique_ptr<ArmData> arm;
  std::unique_ptr<VelocityFilterWorkspace> filter;  ///< null without a velocity filter
};

class Problem {
 public:
  /// Throws InputError when the start or goal lies outside the joint limits or inside an
  /// obstacle, and std::invalid_argument for size mismatches or invalid options. `filter`, when
  /// given, reshapes every rollout's DS command (velocity_filter.hpp); scoring is unchanged.
  Problem(std::shared_ptr<const ArmModel> arm, VelocityModel model, ProblemOptions options,
          Eigen::VectorXd start, Eigen::VectorXd goal,
          std::shared_ptr<const ContactModel> contact = nullptr,
          std::shared_ptr<const VelocityFilter> filter = nullptr);

  /// The same Problem (arm, model, options, start, goal, contact model) whose rollouts run
  /// through `filter` (null: none).
  Problem withVelocityFilter(std::shared_ptr<const VelocityFilter> filter) const;
  /// The same Problem whose initial parameters (the first trial every method proposes) are
  /// `params` (dim parameterCount(), row-major K x n [rad/s]): a warm start. The reward's
  /// reference, firstProfile(), stays the demonstrated profile. Throws InputError for a wrong
  /// size or a non-finite value.
  Problem withInitialParameters(const Eigen::Ref<const Eigen::VectorXd>& params) const;

  int dim() const { return model_.outputDim(); }
  int components() const { return model_.gmm.size(); }
  int parameterCount() const { return components() * dim(); }
  std::vector<std::string> parameterNames() const;
  /// The model's own velocity means, row-major K x n: the first trial's parameters.
  const Eigen::VectorXd& initialParameters() const { return initial_; }
  /// The capacity N: profiles, explorations and paths have N steps; a rollout may use fewer
  /// (Rollout::steps) under the converge horizon.
  int steps() const { return ds_.steps(); }

  const ArmModel* arm() const { return arm_.get(); }
  const VelocityModel& model() const { return model_; }
  const Gmr& gmr() const { return gmr_; }
  const GmrTable& table() const { return table_; }
  const ModulatedDs& ds() const { return ds_; }
  const ProblemOptions& options() const { return options_; }
  const Eigen::VectorXd& start() const { return start_; }
  const Eigen::VectorXd& goal() const { return goal_; }
  const ContactModel* contact() const { return contact_.get(); }
  /// The rollouts' velocity filter, null if none.
  const VelocityFilter* velocityFilter() const { return filter_.get(); }
  /// The first trial's profile m1 (n x N), the reference of the reward's deviation term.
  const Eigen::MatrixXd& firstProfile() const { return first_profile_; }

  std::unique_ptr<ProblemWorkspace> makeWorkspace() const;

  /// The suggested search box: initial parameters +- radius [rad/s], the same box the solver
  /// baselines use.
  void parameterBounds(double radius, Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  /// The default exploration covariance of Gaussian k's velocity mean: the GMM's conditional
  /// velocity covariance of component k, S_k,vv - S_k,vt S_k,t^-1 S_k,tv [(rad/s)^2], n x n.
  const Eigen::MatrixXd& explorationCovariance(int k) const {
    return gmr_.conditionalCovariance(k);
  }

  /// The profile (n x N) of parameters `params` (dim K n). Allocation-free.
  void profile(const Eigen::Ref<const Eigen::VectorXd>& params,
               Eigen::Ref<Eigen::MatrixXd> out) const;
  /// Deterministic rollout of `params`; the result lives in ws.rollout (valid until the next
  /// call with ws). Allocation-free.
  const Rollout& evaluate(const Eigen::Ref<const Eigen::VectorXd>& params,
                          ProblemWorkspace& ws) const;
  /// Rollout whose modulation is profile(params) + exploration (n x N): the stochastic policy.
  const Rollout& evaluate(const Eigen::Ref<const Eigen::VectorXd>& params,
                          const Eigen::Ref<const Eigen::MatrixXd>& exploration,
                          ProblemWorkspace& ws) const;
  /// Rollout of a given modulation profile (n x N).
  const Rollout& evaluateProfile(const Eigen::Ref<const Eigen::MatrixXd>& profile,
                                 ProblemWorkspace& ws) const;

  /// Scores a given joint path (n x (N + 1) postures [rad], column k at t_k; column 0 must be
  /// the start) exactly as a rollout is scored: the same sweep checks and contact model (a
  /// blocking model stops the arm where the path first touches), the same reward against the
  /// first profile, the same success rule, the same horizon (under converge the path ends once
  /// settled at the goal after T). Planners that propose paths use this, so no method
  /// scores on its own. The result lives in ws.rollout. Allocation-free.
  const Rollout& evaluatePath(const Eigen::Ref<const Eigen::MatrixXd>& path,
                              ProblemWorkspace& ws) const;

  /// Hand path of a trajectory (needs an arm).
  Eigen::Matrix3Xd handPath(const Trajectory& traj) const;
  /// The exact smallest signed clearance over a trajectory's postures [m] (+inf without a
  /// contact model). Rollout::min_clearance is exact only below the contact model's exact band
  /// and elsewhere a lower bound that depends on how the model cached clearances; this one
  /// depends on the postures alone (records use it). Allocates a workspace.
  double exactMinClearance(const Trajectory& traj) const;

 private:
  void finish(const DsRunStats& stats, ProblemWorkspace& ws) const;

  std::shared_ptr<const ArmModel> arm_;
  VelocityModel model_;
  ProblemOptions options_;
  Gmr gmr_;
  ModulatedDs ds_;
  GmrTable table_;
  Eigen::VectorXd start_, goal_, initial_;
  Eigen::MatrixXd first_profile_;
  std::shared_ptr<const ContactModel> contact_;
  std::shared_ptr<const VelocityFilter> filter_;
};

}  // namespace imitate
