// The one place where the dynamical system meets the world: a small interface the rollout calls
// at every step. core defines it; imitate::collision implements it with FCL, so core never sees
// a collision library.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>

namespace imitate {

/// What one step met.
struct StepContact {
  bool contact = false;     ///< the step's sweep touched or entered an obstacle
  double penetration = 0.0; ///< depth of penetration at the step's end [m] (penalty model)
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
  /// the arm ends at. Must be thread-safe given distinct workspaces, and allocation-free.
  virtual double step(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& from,
                      const Eigen::Ref<const Eigen::VectorXd>& to, StepContact& info) const = 0;
  /// Signed clearance of posture q [m] (negative: penetration depth).
  virtual double clearance(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) const = 0;
  /// Whether contact blocks the motion (the reward then needs no penetration term).
  virtual bool blocks() const = 0;
};

}  // namespace imitate
