// Problem: a given joint path is scored exactly as a rollout is. The DS's own trajectory, scored
// as a path, gives back the rollout's reward, final distance and success bit for bit; a path
// through a blocking obstacle is stopped there and fails; bad paths are refused.
#include "imitate/core/problem.hpp"

#include <gtest/gtest.h>

#include "imitate/core/default_model.hpp"
#include "imitate/core/error.hpp"

namespace imitate {
namespace {

// A joint-space slab obstacle lo <= q_j <= hi, blocking: a step that would enter or cross it stops
// at its lower face (paths here cross it upwards).
class JointSlab : public ContactModel {
 public:
  JointSlab(int joint, double lo, double hi) : j_(joint), lo_(lo), hi_(hi) {}
  std::unique_ptr<ContactWorkspace> makeWorkspace() const override {
    return std::make_unique<ContactWorkspace>();
  }
  double step(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& from,
              const Eigen::Ref<const Eigen::VectorXd>& to, StepContact& info) const override {
    info = StepContact{};
    double s = 1.0;
    if (from[j_] < lo_ && to[j_] >= lo_) {
      info.contact = true;
      s = (lo_ - from[j_]) / (to[j_] - from[j_]);
    }
    const Eigen::VectorXd end = from + s * (to - from);
    info.clearance = clearance(ws, end);
    return s;
  }
  double clearance(ContactWorkspace&, const Eigen::Ref<const Eigen::VectorXd>& q) const override {
    const double x = q[j_];
    if (x < lo_) return lo_ - x;
    if (x > hi_) return x - hi_;
    return -std::min(x - lo_, hi_ - x);
  }
  bool blocks() const override { return true; }
  int linkCount() const override { return 1; }
  void linkClearances(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q, double,
                      bool, Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = clearance(ws, q);
  }
  bool collides(ContactWorkspace& ws, const Eigen::Ref<const Eigen::VectorXd>& q) const override {
    return clearance(ws, q) <= 0.0;
  }
  double displacementBound(const Eigen::Ref<const Eigen::VectorXd>& from,
                           const Eigen::Ref<const Eigen::VectorXd>& to) const override {
    return (to - from).norm();
  }

 private:
  int j_;
  double lo_, hi_;
};

struct Fixture {
  std::shared_ptr<const ArmModel> arm = std::make_shared<const ArmModel>(ArmModel::hoap3());
  ReachingTask task = ReachingTask::paperDefault();
  VelocityModel model;
  Fixture() {
    DefaultModelOptions o;
    o.demos.count = 8;
    model = learnDefaultModel(*arm, task, o);
  }
  Problem make(std::shared_ptr<const ContactModel> contact = nullptr, int start = 20) const {
    return Problem(arm, model, ProblemOptions{}, task.startPostures(*arm)[start - 1],
                   task.goalPosture(*arm), std::move(contact));
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

TEST(Problem, TheDsTrajectoryScoredAsAPathIsTheRolloutBitForBit) {
  const Problem p = fixture().make();
  auto ws = p.makeWorkspace();
  for (double shift : {0.0, 0.3, -0.2}) {
    Eigen::VectorXd mu = p.initialParameters();
    mu.array() += shift;
    const Rollout r = p.evaluate(mu, *ws);
    const Rollout& s = p.evaluatePath(r.traj.q, *ws);
    EXPECT_EQ(s.traj.q, r.traj.q);
    EXPECT_EQ(s.steps, r.steps);
    EXPECT_LT(r.steps, p.steps());  // the converge horizon (the default) ended it early
    EXPECT_EQ(s.final_distance, r.final_distance);
    EXPECT_EQ(s.success, r.success);
    EXPECT_EQ(s.collided, r.collided);
    EXPECT_NEAR(s.reward.total, r.reward.total, 1e-9 * std::abs(r.reward.total));
    EXPECT_NEAR(s.reward.deviation, r.reward.deviation, 1e-9 * std::abs(r.reward.deviation));
  }
}

TEST(Problem, APathThroughABlockingObstacleStopsThereAndFails) {
  const Fixture& f = fixture();
  const Problem free = f.make();
  auto fws = free.makeWorkspace();
  const Rollout r = free.evaluate(free.initialParameters(), *fws);
  ASSERT_TRUE(r.success);
  // A slab across joint 0's travel, half-way; mirror joint 0 when the path decreases it, so the
  // path crosses the slab upwards.
  const double q0 = r.traj.q(0, 0), q1 = r.traj.q(0, r.traj.steps());
  ASSERT_GT(std::abs(q1 - q0), 0.05);
  Eigen::MatrixXd path = r.traj.q;
  if (q1 < q0) path.row(0) = -path.row(0);
  const double wall = 0.5 * (path(0, 0) + path(0, path.cols() - 1));
  const Problem walled(nullptr, f.model, ProblemOptions{}, path.col(0), path.col(path.cols() - 1),
                       std::make_shared<const JointSlab>(0, wall, wall + 0.01));
  auto ws = walled.makeWorkspace();
  const Rollout& s = walled.evaluatePath(path, *ws);
  EXPECT_TRUE(s.collided);
  EXPECT_FALSE(s.success);
  EXPECT_GT(s.contact_steps, 0);
  EXPECT_NEAR(s.traj.q(0, s.traj.steps()), wall, 1e-12);
  EXPECT_GT(s.final_distance, 0.01);
  for (int k = 0; k <= s.traj.steps(); ++k) ASSERT_LE(s.traj.q(0, k), wall + 1e-12) << k;
}

// The converge horizon (the default): the rollout ends once settled at the goal after T; the
// reward's deviation sums over the used steps only and the final distance is taken there.
// The fixed horizon uses every step.
TEST(Problem, TheConvergeHorizonScoresTheUsedStepsOnly) {
  const Fixture& f = fixture();
  const Problem p = f.make();
  auto ws = p.makeWorkspace();
  const Rollout r = p.evaluate(p.initialParameters(), *ws);
  ASSERT_TRUE(r.success);
  const int used = r.steps;
  ASSERT_GT(used * p.ds().dt(), p.model().duration - 1e-12);
  ASSERT_LT(used, p.steps());
  double dev = 0.0;
  for (int k = 0; k < used; ++k) dev += (r.traj.dq.col(k + 1) - p.firstProfile().col(k)).norm();
  const RewardOptions& ro = p.options().reward;
  EXPECT_NEAR(r.reward.deviation, -ro.c1 * dev, 1e-12 * dev);
  EXPECT_EQ(r.final_distance, (r.traj.q.col(used) - p.goal()).norm());
  EXPECT_EQ(r.reward.goal_term, -ro.c2 * r.final_distance);
  EXPECT_EQ(r.usedTrajectory().steps(), used);
  EXPECT_EQ(r.usedTrajectory().q, r.traj.q.leftCols(used + 1));
  // The same problem with a fixed horizon as long as the cap: the same motion up to `used`,
  // every step scored.
  ProblemOptions fo;
  fo.ds.horizon = DsHorizon::kFixed;
  fo.ds.settle_time = fo.ds.max_settle_time;
  const Problem fixed(f.arm, f.model, fo, p.start(), p.goal());
  ASSERT_EQ(fixed.steps(), p.steps());
  auto fws = fixed.makeWorkspace();
  const Rollout& s = fixed.evaluate(fixed.initialParameters(), *fws);
  EXPECT_EQ(s.steps, fixed.steps());
  EXPECT_EQ(s.traj.q.leftCols(used + 1), r.traj.q.leftCols(used + 1));
  double all = 0.0;
  for (int k = 0; k < s.steps; ++k)
    all += (s.traj.dq.col(k + 1) - fixed.firstProfile().col(k)).norm();
  EXPECT_NEAR(s.reward.deviation, -ro.c1 * all, 1e-12 * all);
}

TEST(Problem, EvaluatePathRefusesBadPaths) {
  const Problem p = fixture().make();
  auto ws = p.makeWorkspace();
  const Rollout r = p.evaluate(p.initialParameters(), *ws);
  Eigen::MatrixXd path = r.traj.q;
  EXPECT_THROW(p.evaluatePath(path.leftCols(path.cols() - 1), *ws), std::invalid_argument);
  EXPECT_THROW(p.evaluatePath(path.topRows(3), *ws), std::invalid_argument);
  Eigen::MatrixXd moved = path;
  moved(0, 0) += 0.1;
  EXPECT_THROW(p.evaluatePath(moved, *ws), std::invalid_argument);
  Eigen::MatrixXd nan = path;
  nan(2, 50) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(p.evaluatePath(nan, *ws), InputError);
}

}  // namespace
}  // namespace imitate
