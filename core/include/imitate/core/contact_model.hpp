// The one place where the dynamical system meets the world. core defines it; imitate::collision
// implements it with FCL, so core never sees a collision library.
//
// Two audiences use it, through the same geometry: the rollout calls step() at every control
// step, and methods that need the geometry itself (planners' validity checks, clearance
// constraints) use the posture and motion queries below. Everything comes from the Problem's
// own contact model, so every method sees one world.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>

namespace imitate {

/// What one step met.
struct StepContact {
  bool contact = false;      ///< the step's sweep touched or entered an obstacle
  double penetration = 0.0;  ///< depth of penetration at the step's end [m] (penalty model)
  /// Signed distance of the arm to the nearest obstacle at the step's end [m], +inf if unknown.
  double clearance = std::numeric_limits<double>::infinity();
};

/// Per-thread mutable state of a contact model (moving FCL objects and the like).
class ContactWorkspace {
 public:
  virtual ~ContactWorkspace() = default;
};

class ContactModel {
 public:
  virtual ~ContactModel() = default;
  virtual std::unique_ptr<ContactWorkspace> makeWorkspace() const = 0;
  /// The motion from posture `from` to `to` (dim n, rad) is proposed. Returns the fraction in
  /// [0, 1] of it the arm may take (1: free; 0: stay at `from`) and fills `info` for the posture
  /// the arm ends at. Must be thread-safe given distinct workspaces, and allocate nothing of
  /// its own (a narrow-phase library's internal allocations are counted apart, see the README).
  virtual double step(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& from,
                      const Eigen::Ref<const Eigen::VectorXd>& to, StepContact& info) const = 0;
  /// Signed clearance of posture q [m] (negative: penetration depth).
  virtual double clearance(ContactWorkspace& ws,
                           const Eigen::Ref<const Eigen::VectorXd>& q) const = 0;
  /// Whether contact blocks the motion (the reward then needs no penetration term).
  virtual bool blocks() const = 0;

  // ---- Posture and motion queries for planners and constraint methods -----------------------
  // Thread-safe given distinct workspaces; they leave the workspace fit for step().

  /// Bodies (arm links) with a clearance of their own: the size linkClearances() fills.
  virtual int linkCount() const = 0;
  /// Per-link signed clearance of posture q (dim n, rad) into `out` (dim linkCount(), m): exact
  /// where below `horizon`, elsewhere a lower bound that is itself >= horizon. With
  /// `penetration_depth` false an overlapping link may report -infinity instead of its depth.
  virtual void linkClearances(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q,
                              double horizon, bool penetration_depth,
                              Eigen::Ref<Eigen::VectorXd> out) const = 0;
  /// Whether posture q (dim n, rad) touches or enters an obstacle.
  virtual bool collides(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) const = 0;
  /// An upper bound on how far any point of the arm moves along the straight joint-space motion
  /// from `from` to `to` (dim n, rad) [m]. Motion checks subdivide by it.
  virtual double displacementBound(const Eigen::Ref<const Eigen::VectorXd>& from,
                                   const Eigen::Ref<const Eigen::VectorXd>& to) const = 0;

  /// Whether the straight motion from `from` to `to` (dim n, rad) is free: postures at most
  /// `resolution` (m) of arm-point motion apart are checked, `from` excluded, `to` included.
  bool motionFree(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& from,
                  const Eigen::Ref<const Eigen::VectorXd>& to, double resolution,
                  Eigen::Ref<Eigen::VectorXd> scratch) const;
};

}  // namespace imitate
