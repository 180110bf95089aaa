// Every problem option is settable under its one name through the CLI flags, the experiment
// spec and the problem file (a round trip), iterating the table: adding a row to the table is
// all a new option needs.
#include "imitate/experiments/problem_options.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imitate/core/error.hpp"
#include "imitate/experiments/experiment_spec.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
const std::string kBin = IMITATE_BINARY_DIR "/experiments/imitate";

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("imitate_popt_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int sh(const std::string& cmd) {
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

// A valid value other than the default, as text.
std::string otherValue(const OptionSpec<ProblemSetup>& s) {
  const ProblemSetup d;
  const std::string def = s.get(d);
  switch (s.kind) {
    case OptionKind::kFlag:
      return def == "true" ? "false" : "true";
    case OptionKind::kChoice:
      // penalty for contact (a start with contact works either way), else the other name
      for (const auto& c : s.choices)
        if (c != def) return c;
      break;
    case OptionKind::kReal:
    case OptionKind::kInteger: {
      const double v = std::stod(def) * 0.9;
      if (s.range.contains(v) && v != 0.0) return option_text::formatReal(v);
      return option_text::formatReal(s.range.lo + 0.5);
    }
  }
  ADD_FAILURE() << "no other value for " << s.name;
  return def;
}

TEST(ProblemOptions, OneNameEach) {
  const auto& t = problemSetupOptionTable();
  EXPECT_EQ(t.keys().front(), "contact");
  for (const char* k : {"dt", "alpha", "beta", "horizon", "settle_time", "max_settle_time",
                        "settle_tolerance", "settle_speed", "ds_mode", "stop_at_contact", "c1",
                        "c2", "c3", "scale_final_by_steps", "success_epsilon", "variance"})
    EXPECT_TRUE(t.has(k)) << k;
  EXPECT_EQ(optionFlag("settle_time"), "--settle-time");
  EXPECT_EQ(optionFlag("max_settle_time"), "--max-settle-time");
  for (const auto& s : t.specs()) {
    EXPECT_FALSE(s.help.empty()) << s.name;
    // The defaults parse back to themselves.
    ProblemSetup p;
    s.set(p, s.get(ProblemSetup{}));
    EXPECT_EQ(s.get(p), s.get(ProblemSetup{})) << s.name;
  }
}

TEST(ProblemOptions, EverySettableThroughTheSpec) {
  for (const auto& s : problemSetupOptionTable().specs()) {
    const std::string v = otherValue(s);
    const ExperimentSpec spec = parseExperimentSpec(
        "problem: {" + s.name + ": " + v + "}\nmethods: [ds-only]\n", "spec.yaml");
    EXPECT_EQ(s.get(spec.setup), v) << s.name;
    // And the header's spec JSON carries it under the same name.
    const auto j = nlohmann::json::parse(spec.toJson());
    ASSERT_TRUE(j["problem"].contains(s.name)) << s.name;
  }
  try {
    parseExperimentSpec("methods: [ds-only]\nproblem: {settle: 1}\n", "spec.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("spec.yaml:2: field 'problem.settle' is unknown; valid: "));
    EXPECT_THAT(e.what(), HasSubstr("settle_time"));
  }
  try {
    parseExperimentSpec("methods: [ds-only]\nproblem: {dt: fast}\n", "spec.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("spec.yaml:2: field 'problem.dt': dt: expected a number in "
                                    "(0, 1] (s), got 'fast'"));
  }
  try {
    parseExperimentSpec("methods: [ds-only]\nproblem: {dt: 0.5}\n", "spec.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("alpha dt must be <= 1"));
  }
}

TEST(ProblemOptions, EverySettableThroughTheCliAndTheProblemFileRoundTrip) {
  const fs::path d = tempDir("cli");
  for (const auto& s : problemSetupOptionTable().specs()) {
    const std::string v = otherValue(s);
    const fs::path f = d / (s.name + ".json");
    ASSERT_EQ(sh(kBin + " problem --start-index 20 " + optionFlag(s.name) + " " + v + " --out " +
                 f.string() + " >/dev/null"),
              0)
        << s.name;
    // The file stores it under the same name ...
    const auto j = nlohmann::json::parse(slurp(f));
    ASSERT_TRUE(j["options"].contains(s.name)) << s.name;
    // ... and reads it back (the hash check passes, so the content is the same).
    const ProblemSetup back = setupFromDescription(f.string());
    EXPECT_EQ(s.get(back), v) << s.name;
  }
  // A bad value names the flag.
  EXPECT_NE(sh(kBin + " problem --start-index 20 --settle-time -1 --out " +
               (d / "x.json").string() + " >/dev/null 2>" + (d / "err").string()),
            0);
  EXPECT_THAT(slurp(d / "err"),
              HasSubstr("--settle-time: expected a number in [0, inf) (s), got '-1'"));
}

}  // namespace
}  // namespace imitate
