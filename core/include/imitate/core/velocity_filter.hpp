// A hook in the rollout: a filter that reshapes the DS's velocity command at every control step,
// given the posture, before the joint-limit factor L and the contact step. Reactive obstacle
// avoidance by DS modulation (imitate::collision's ModulationFilter) is one; core only defines
// the interface, so it never sees the scene's geometry.
//
// A Problem carries at most one filter; without one (the default) the rollout is exactly the
// unfiltered DS. The filter is immutable and shared between threads; its per-thread scratch is
// a VelocityFilterWorkspace, as for the contact model.
#pragma once

#include <Eigen/Core>
#include <memory>

namespace imitate {

/// Per-thread mutable state of a velocity filter.
class VelocityFilterWorkspace {
 public:
  virtual ~VelocityFilterWorkspace() = default;
};

class VelocityFilter {
 public:
  virtual ~VelocityFilter() = default;
  virtual std::unique_ptr<VelocityFilterWorkspace> makeWorkspace() const = 0;
  /// Reshapes the joint velocity command `cmd` (dim n, rad/s; in and out) at posture `pos`
  /// (dim n, rad), time t [s]. Must be deterministic, thread-safe given distinct workspaces, and
  /// allocation-free.
  virtual void filter(VelocityFilterWorkspace& ws, double t,
                      const Eigen::Ref<const Eigen::VectorXd>& pos,
                      Eigen::Ref<Eigen::VectorXd> cmd) const = 0;
};

}  // namespace imitate
