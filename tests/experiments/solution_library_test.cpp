// The solution library (solution_library.hpp): the file round trip, proposals exact on stored
// instances (nearest exactly, the interpolating regression to 1e-6), a constant function
// regressed as that constant, and errors naming the file and line.
#include "imitate/experiments/solution_library.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"

namespace imitate {
namespace {

StoredSolution entry(const std::string& family, int i, Rng& rng, int features = 5, int means = 24) {
  StoredSolution s;
  s.family = family;
  s.arm = "hoap3";
  s.instance = family + "/hoap3/" + std::to_string(i);
  s.method = "cmaes";
  for (int a = 0; a < features; ++a) s.features.push_back(rng.uniform(-0.02, 0.02) + 0.1 * a);
  s.start = {0.1, 0.2, 0.3, 0.4};
  for (int a = 0; a < means; ++a) s.means.push_back(rng.uniform(-1, 1));
  s.trials = 3 + i;
  s.verified = i % 2 == 0;
  return s;
}

TEST(SolutionLibrary, RoundTripsThroughItsFile) {
  Rng rng(1);
  SolutionLibrary lib;
  for (int i = 1; i <= 6; ++i) lib.add(entry(i < 4 ? "plate" : "shelf", i, rng));
  const std::string path = ::testing::TempDir() + "lib_" + std::to_string(::getpid()) + ".jsonl";
  lib.save(path);
  const SolutionLibrary back = SolutionLibrary::load(path);
  ASSERT_EQ(back.entries().size(), 6u);
  EXPECT_EQ(back.toJsonLines(), lib.toJsonLines());
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(back.entries()[i].means, lib.entries()[i].means);  // bit for bit
    EXPECT_EQ(back.entries()[i].features, lib.entries()[i].features);
    EXPECT_EQ(back.entries()[i].verified, lib.entries()[i].verified);
  }
  EXPECT_EQ(back.count("plate", "hoap3"), 3);
  EXPECT_EQ(back.count("shelf", "hoap3"), 3);
  EXPECT_EQ(back.count("plate", "panda"), 0);
  std::filesystem::remove(path);
}

TEST(SolutionLibrary, ProposalsAreExactOnStoredInstances) {
  Rng rng(2);
  SolutionLibrary lib;
  for (int i = 1; i <= 12; ++i) lib.add(entry("plate", i, rng));
  for (size_t i = 0; i < lib.entries().size(); ++i) {
    const StoredSolution& e = lib.entries()[i];
    const Eigen::Map<const Eigen::VectorXd> truth(e.means.data(), 24);
    int nearest = -1;
    const Eigen::VectorXd n =
        lib.propose("plate", "hoap3", e.features, ProposalKind::kNearest, &nearest);
    EXPECT_EQ(nearest, static_cast<int>(i));
    EXPECT_EQ(n, truth);
    const Eigen::VectorXd r = lib.propose("plate", "hoap3", e.features, ProposalKind::kRegression);
    EXPECT_LT((r - truth).cwiseAbs().maxCoeff(), 1e-6) << "entry " << i;
  }
  // Between the stored instances the nearest proposal is the nearest entry's (direct search).
  std::vector<double> x = lib.entries()[3].features;
  x[0] += 1e-4;
  int nearest = -1;
  lib.propose("plate", "hoap3", x, ProposalKind::kNearest, &nearest);
  EXPECT_EQ(nearest, 3);
}

TEST(SolutionLibrary, RegressionOfAConstantIsThatConstant) {
  Rng rng(3);
  SolutionLibrary lib;
  for (int i = 1; i <= 8; ++i) {
    StoredSolution s = entry("plate", i, rng, 3, 4);
    s.means = {1.0, -2.0, 0.5, 3.0};
    lib.add(s);
  }
  const Eigen::VectorXd r =
      lib.propose("plate", "hoap3", {0.005, 0.1, 0.2}, ProposalKind::kRegression);
  EXPECT_LT((r - Eigen::Vector4d(1.0, -2.0, 0.5, 3.0)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SolutionLibrary, ErrorsNameTheProblem) {
  Rng rng(4);
  SolutionLibrary lib;
  lib.add(entry("plate", 1, rng));
  EXPECT_THROW(lib.add(entry("plate", 2, rng, 6)), InputError);  // another feature layout
  EXPECT_THROW(lib.add(entry("plate", 2, rng, 5, 12)), InputError);
  EXPECT_THROW(lib.propose("slot", "hoap3", {0, 0, 0, 0, 0}, ProposalKind::kNearest), InputError);
  EXPECT_THROW(lib.propose("plate", "hoap3", {0, 0}, ProposalKind::kNearest), InputError);
  EXPECT_THROW(parseProposalKind("mean"), InputError);
  try {
    SolutionLibrary::parse(lib.toJsonLines() + "{\"format\": \"imitate-solution/1\"}\n", "l.jsonl");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("l.jsonl:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SolutionLibrary::parse("not json\n", "l.jsonl"), InputError);
  EXPECT_THROW(SolutionLibrary::load("/nonexistent/lib.jsonl"), InputError);
}

}  // namespace
}  // namespace imitate
