// The modulated spring-damper dynamical system of the paper (eq. 8-11), with the joint-limit
// factor L of footnote 1.
//
// Per control step of length dt, at time t_k = k dt:
//   acc   = alpha (-vel + beta (goal - pos))            (eq. 8, gains in 1/s)
//   v_ds  = vel + dt acc                                (eq. 9, vel = the robot's velocity)
//   cmd   = (1 - gamma(t)) v_ds + gamma(t) profile(t)   (eq. 10)
//   pos  += dt L(pos, cmd) cmd, clamped to the limits
// gamma(t) = max((T - t) / T, 0)^2: the intent of eq. 11 (Fig. 4), 1 at t = 0 and 0 from T on.
// The paper's per-step gains in [0, 1] are alpha dt and beta dt here.
//
// The horizon: under DsHorizon::kConverge (the default) a run ends once, at or after T, it has
// settled at the goal (DsOptions::settle_tolerance, settle_speed), at most max_settle_time
// beyond T; steps() is that cap, and the columns after the settling step hold the posture at
// rest. DsHorizon::kFixed runs exactly settle_time beyond T (the paper's protocol).
#pragma once

#include <Eigen/Core>
#include <string>

#include "imitate/core/arm_model.hpp"
#include "imitate/core/contact_model.hpp"
#include "imitate/core/velocity_filter.hpp"

namespace imitate {

/// How long a run lasts beyond the demonstrated duration T.
enum class DsHorizon {
  kConverge,  ///< until settled at the goal (after T), at most max_settle_time beyond T
  kFixed,     ///< exactly settle_time beyond T (the paper's protocol)
};

enum class DsMode {
  kModulated,    ///< the paper's system: DS + modulation by the profile
  kProfileOnly,  ///< ablation "RL without the DS": the profile is commanded directly (0 from T on)
};

struct DsOptions {
  double dt = 0.005;    ///< control step [s]
  double alpha = 12.0;  ///< damping gain [1/s] (alpha dt <= 1)
  double beta = 3.0;    ///< stiffness gain [1/s]; beta = alpha / 4 is critical damping
  DsHorizon horizon = DsHorizon::kConverge;
  double settle_time = 1.0;      ///< fixed horizon: steps = round((T + settle_time) / dt) [s]
  double max_settle_time = 5.0;  ///< converge horizon's cap: steps = round((T + max) / dt) [s]
  /// Converge horizon: settled once, at or after T, every joint is within settle_tolerance of
  /// the goal [rad] and moves slower than settle_speed [rad/s].
  double settle_tolerance = 1e-3;
  double settle_speed = 1e-2;
  DsMode mode = DsMode::kModulated;
  /// With a blocking contact model, the arm stays where the first contact stopped it for the
  /// rest of the rollout: the obstacle stops the arm, and the reward's final-distance term is
  /// what punishes the collision (DESIGN.md). false: later steps that are free are taken again,
  /// so the arm can slide off the obstacle.
  bool stop_at_contact = true;
  bool isValid(std::string* error) const;
  /// The paper protocol's calibration (experiments/specs/paper.yaml): dt 0.02 s, alpha 8 /s,
  /// beta 2 /s and a fixed horizon of 1 s beyond T; the other fields are the defaults.
  static DsOptions paper();
};

/// A sampled trajectory: N + 1 samples for N steps.
struct Trajectory {
  Eigen::VectorXd t;   ///< N + 1 times [s]
  Eigen::MatrixXd q;   ///< n x (N + 1) postures [rad]
  Eigen::MatrixXd dq;  ///< n x (N + 1) robot velocities [rad/s]; column k+1 is step k's velocity
  void resize(int n, int steps);
  int steps() const { return static_cast<int>(t.size()) - 1; }
  /// A copy of the first `steps` steps (steps + 1 samples): the used part of a run.
  Trajectory leading(int steps) const;
};

/// What contact did during a run.
struct DsRunStats {
  /// Steps the run used: ModulatedDs::steps() (the capacity), or fewer when the converge horizon
  /// settled; the trajectory holds the settled posture (velocity 0) in the columns beyond.
  int steps = 0;
  bool contact = false;          ///< any step touched an obstacle
  int contact_steps = 0;         ///< steps that touched
  int first_contact_step = -1;   ///< index of the first touching step, -1 if none
  double penetration_sum = 0.0;  ///< sum over steps of the penetration depth [m]
  double min_clearance = std::numeric_limits<double>::infinity();  ///< [m]
};

/// Scratch for a run: one per thread.
struct DsWorkspace {
  DsWorkspace(int n, int steps);
  Trajectory traj;
  Eigen::VectorXd vel, cmd, next;
};

class ModulatedDs {
 public:
  /// \param duration  T, the demonstrated duration [s] (gamma reaches 0 at T)
  ModulatedDs(const DsOptions& options, JointLimits limits, double duration);

  int dim() const { return limits_.dim(); }
  /// The capacity N: the profile and the workspace have N steps; a run may use fewer
  /// (DsRunStats::steps) under the converge horizon.
  int steps() const { return steps_; }
  double dt() const { return options_.dt; }
  double duration() const { return duration_; }
  const DsOptions& options() const { return options_; }
  const JointLimits& limits() const { return limits_; }
  /// The control times t_k = k dt, k = 0..N-1, where the profile is sampled.
  Eigen::VectorXd controlTimes() const;
  /// gamma(t) = max((T - t)/T, 0)^2.
  double gamma(double t) const;

  /// Runs from `start` to `goal` (dim n) under the modulation `profile` (n x N, column k at
  /// t_k) into ws.traj. `contact` (with its workspace) may veto or report each step. `filter`
  /// (with its workspace), when given, reshapes each step's command after the DS formed it and
  /// before L and the contact step. Under the converge horizon (modulated mode only) the run
  /// stops once settled after T and holds the posture in the remaining columns.
  /// Allocation-free when the filter is.
  DsRunStats run(const Eigen::Ref<const Eigen::MatrixXd>& profile,
                 const Eigen::Ref<const Eigen::VectorXd>& start,
                 const Eigen::Ref<const Eigen::VectorXd>& goal, DsWorkspace& ws,
                 const ContactModel* contact = nullptr, ContactWorkspace* contact_ws = nullptr,
                 const VelocityFilter* filter = nullptr,
                 VelocityFilterWorkspace* filter_ws = nullptr) const;

  /// Replays a given joint path (n x (N + 1) postures [rad], column k at t_k, column 0 the start)
  /// into ws.traj with the same contact handling as run(): each step's motion goes through
  /// `contact`, a blocking model cuts it (and with stop_at_contact holds the arm there), and the
  /// velocities are the postures' differences over dt. Joint limits are the path's business.
  /// With a `goal` and the converge horizon (modulated mode), the replay ends by run()'s rule
  /// (settled at the goal after T) and holds the posture beyond, so a DS trajectory replayed
  /// ends where its run ended. Throws InputError for a non-finite path. Allocation-free.
  DsRunStats replay(const Eigen::Ref<const Eigen::MatrixXd>& path, DsWorkspace& ws,
                    const ContactModel* contact = nullptr, ContactWorkspace* contact_ws = nullptr,
                    const Eigen::VectorXd* goal = nullptr) const;

 private:
  DsOptions options_;
  JointLimits limits_;
  double duration_;
  int steps_;
  /// Whether the modulated run settled at `goal` at time t (the converge horizon's rule).
  bool settled(double t, const Eigen::Ref<const Eigen::VectorXd>& pos,
               const Eigen::Ref<const Eigen::VectorXd>& goal, const Eigen::VectorXd& vel) const;
};

}  // namespace imitate
