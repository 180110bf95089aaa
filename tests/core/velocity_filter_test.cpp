// The rollout's velocity-filter hook (core/velocity_filter.hpp, ModulatedDs::run): called once per
// step with the step's posture and the DS's command before L and the contact step; an identity
// filter leaves the rollout bit for bit as without one, a filter that zeroes the command holds
// the arm at its start, and a filter's command is what the step integrates.
#include "imitate/core/velocity_filter.hpp"

#include <gtest/gtest.h>

#include "imitate/core/modulated_ds.hpp"

namespace imitate {
namespace {

struct CountingWs : VelocityFilterWorkspace {
  int calls = 0;
  Eigen::MatrixXd seen;  // postures passed in, column per call
};

// cmd <- scale * cmd (+ a fixed offset), recording the postures it is called with.
class ScaleFilter : public VelocityFilter {
 public:
  ScaleFilter(double scale, Eigen::VectorXd offset) : scale_(scale), offset_(std::move(offset)) {}
  std::unique_ptr<VelocityFilterWorkspace> makeWorkspace() const override {
    return std::make_unique<CountingWs>();
  }
  void filter(VelocityFilterWorkspace& base, double t, const Eigen::Ref<const Eigen::VectorXd>& pos,
              Eigen::Ref<Eigen::VectorXd> cmd) const override {
    auto& ws = static_cast<CountingWs&>(base);
    (void)t;
    if (ws.seen.cols() <= ws.calls) ws.seen.conservativeResize(pos.size(), ws.calls + 1);
    ws.seen.col(ws.calls++) = pos;
    cmd = scale_ * cmd + offset_;
  }

 private:
  double scale_;
  Eigen::VectorXd offset_;
};

struct Rig {
  ModulatedDs ds{DsOptions::paper(), JointLimits::unbounded(2), 1.0};  // a fixed horizon
  Eigen::MatrixXd profile = Eigen::MatrixXd::Constant(2, ds.steps(), 0.3);
  Eigen::VectorXd start = Eigen::Vector2d(0.1, -0.2), goal = Eigen::Vector2d(0.5, 0.4);
};

TEST(VelocityFilter, TheIdentityLeavesTheRolloutBitForBit) {
  Rig s;
  DsWorkspace a(2, s.ds.steps()), b(2, s.ds.steps());
  s.ds.run(s.profile, s.start, s.goal, a);
  const ScaleFilter id(1.0, Eigen::Vector2d::Zero());
  auto fws = id.makeWorkspace();
  s.ds.run(s.profile, s.start, s.goal, b, nullptr, nullptr, &id, fws.get());
  EXPECT_EQ(a.traj.q, b.traj.q);
  EXPECT_EQ(a.traj.dq, b.traj.dq);
  // Called once per step with the posture the step starts from.
  const auto& ws = static_cast<const CountingWs&>(*fws);
  ASSERT_EQ(ws.calls, s.ds.steps());
  for (int k = 0; k < s.ds.steps(); ++k) EXPECT_EQ(ws.seen.col(k), a.traj.q.col(k));
}

TEST(VelocityFilter, AZeroCommandHoldsTheArmAndAnOffsetIsIntegrated) {
  Rig s;
  DsWorkspace w(2, s.ds.steps());
  const ScaleFilter zero(0.0, Eigen::Vector2d::Zero());
  auto fws = zero.makeWorkspace();
  s.ds.run(s.profile, s.start, s.goal, w, nullptr, nullptr, &zero, fws.get());
  for (int k = 0; k <= s.ds.steps(); ++k) EXPECT_EQ(w.traj.q.col(k), s.start);
  // A constant command c: q_N = start + N dt c (no limits).
  const ScaleFilter constant(0.0, Eigen::Vector2d(0.2, -0.1));
  auto cws = constant.makeWorkspace();
  s.ds.run(s.profile, s.start, s.goal, w, nullptr, nullptr, &constant, cws.get());
  const double T = s.ds.steps() * s.ds.dt();
  EXPECT_NEAR(w.traj.q(0, s.ds.steps()), 0.1 + 0.2 * T, 1e-12);
  EXPECT_NEAR(w.traj.q(1, s.ds.steps()), -0.2 - 0.1 * T, 1e-12);
}

TEST(VelocityFilter, AFilterNeedsItsWorkspace) {
  Rig s;
  DsWorkspace w(2, s.ds.steps());
  const ScaleFilter id(1.0, Eigen::Vector2d::Zero());
  EXPECT_THROW(s.ds.run(s.profile, s.start, s.goal, w, nullptr, nullptr, &id, nullptr),
               std::invalid_argument);
}

}  // namespace
}  // namespace imitate
