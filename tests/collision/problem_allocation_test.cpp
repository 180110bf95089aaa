// Problem::evaluate on the default problem (the paper's scene, block contact, the default model)
// allocates nothing of its own once a workspace is warm: both overloads, from several starts,
// rollouts that hit the plate included. The counter sees malloc as well as operator new
// (support/alloc_counter.hpp), so Eigen temporaries would show. FCL's own narrow phase does
// allocate (its libccd GJK builds two shape objects per capsule-box distance query, and its
// result keeps contacts in a std::vector): that count is printed, not asserted.
#include <gtest/gtest.h>

#include <iostream>
#include <vector>

#include "imitate/core/problem.hpp"
#include "imitate/core/random.hpp"
#include "support/alloc_counter.hpp"
#include "support/default_problem.hpp"

namespace imitate {
namespace {

struct Inputs {
  std::vector<Eigen::VectorXd> params;
  std::vector<Eigen::MatrixXd> exploration;
};

// Perturbed means and exploration noise, made before counting starts.
Inputs inputsFor(const Problem& p, int count, std::uint64_t seed) {
  Rng rng(seed);
  Inputs in;
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd x = p.initialParameters();
    for (int j = 0; j < x.size(); ++j) x[j] += 0.05 * rng.normal();
    in.params.push_back(x);
    Eigen::MatrixXd e(p.dim(), p.steps());
    for (int k = 0; k < e.size(); ++k) e.data()[k] = 0.1 * rng.normal();
    in.exploration.push_back(e);
  }
  return in;
}

void expectNoAllocation(const std::string& contact) {
  long contact_steps = 0, rollouts = 0, foreign_total = 0;
  for (int start : {1, 5, 9, 12, 15, 17}) {
    test::DefaultProblemSetup setup;
    setup.start_index = start;
    setup.contact = contact;
    const auto problem = test::defaultProblem(setup).problem;
    const Problem& p = *problem;
    const Inputs in = inputsFor(p, 8, static_cast<std::uint64_t>(start));
    auto ws = p.makeWorkspace();
    p.evaluate(p.initialParameters(), *ws);  // warm-up: both overloads once
    p.evaluate(in.params[0], in.exploration[0], *ws);
    const long before = test::allocationCount();
    const long foreign_before = test::foreignAllocationCount();
    for (int round = 0; round < 3; ++round) {
      for (size_t i = 0; i < in.params.size(); ++i) {
        contact_steps += p.evaluate(in.params[i], *ws).contact_steps;
        contact_steps += p.evaluate(in.params[i], in.exploration[i], *ws).contact_steps;
        rollouts += 2;
      }
      contact_steps += p.evaluate(p.initialParameters(), *ws).contact_steps;
      ++rollouts;
    }
    const long foreign = test::foreignAllocationCount() - foreign_before;
    EXPECT_EQ(test::allocationCount() - before - foreign, 0)
        << "contact " << contact << ", start " << start
        << " (counting malloc: " << test::countsMalloc() << ")";
    foreign_total += foreign;
  }
  std::cout << "[ alloc    ] " << rollouts << " rollouts with " << contact << " contact, "
            << contact_steps << " contact steps: 0 own allocations, " << foreign_total
            << " inside FCL\n";
  EXPECT_GT(contact_steps, 0) << "the rollouts must exercise the contact path";
}

TEST(ProblemAllocation, EvaluateAllocatesNothingAfterWarmUpWithBlockContact) {
  expectNoAllocation("block");
}

TEST(ProblemAllocation, EvaluateAllocatesNothingAfterWarmUpWithPenaltyContact) {
  expectNoAllocation("penalty");
}

}  // namespace
}  // namespace imitate
