// Tests of the paper's reference numbers (imitate/experiments/paper_reference.hpp): the data
// file beside the spec loads, equals the built-in copy, and bad files are InputErrors naming
// the file, the line and the key.
#include "imitate/experiments/paper_reference.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "imitate/core/error.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

const std::string kFile = IMITATE_SOURCE_DIR "/experiments/specs/paper_reference.yaml";

std::string fileText() {
  std::ifstream in(kFile);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string errorOf(const std::string& yaml) {
  try {
    parsePaperReference(yaml, "ref.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PaperReference, TheDataFileLoads) {
  const PaperReference r = loadPaperReference(kFile);
  EXPECT_EQ(r.conference.starts, 23);
  EXPECT_EQ(r.conference.runs, 12);
  EXPECT_EQ(r.conference.trial_cap, 10000.0);
  EXPECT_EQ(r.conference.typical_trials_to_success, 750.0);
  EXPECT_EQ(r.conference.ds_alone_succeeds_from, 17);
  EXPECT_THAT(r.conference.hardest_starts, HasSubstr("middle"));
  EXPECT_EQ(r.journal.runs, 22);
  EXPECT_EQ(r.journal.trial_cap, 100000.0);
  EXPECT_EQ(r.journal.trials_to_first_success, 330.0);
  EXPECT_EQ(r.journal.trials_to_convergence, 1370.0);
  EXPECT_EQ(r.journal.mean_trials_ds_rl, 1253.0);
  EXPECT_EQ(r.journal.mean_trials_rl_without_ds, 3495.0);
  EXPECT_EQ(r.journal.ratio_without_to_with_ds, 2.8);
}

TEST(PaperReference, TheBuiltInCopyIsTheFile) {
  EXPECT_EQ(std::string(builtinPaperReferenceYaml()), fileText());
  EXPECT_EQ(builtinPaperReference().journal.mean_trials_rl_without_ds, 3495.0);
}

TEST(PaperReference, UnknownMissingAndMistypedKeysAreErrors) {
  std::string text = fileText();
  std::string e = errorOf(text + "extra: 1\n");
  EXPECT_THAT(e, HasSubstr("ref.yaml:"));
  EXPECT_THAT(e, HasSubstr("'extra' is unknown"));
  std::string t = text;
  t.replace(t.find("  runs: 22"), 10, "  run: 22");
  e = errorOf(t);
  EXPECT_THAT(e, HasSubstr("journal.run"));
  t = text;
  t.replace(t.find("trial_cap: 10000 "), 16, "trial_cap: many");
  e = errorOf(t);
  EXPECT_THAT(e, HasSubstr("conference.trial_cap"));
  EXPECT_THAT(e, HasSubstr("must be a number"));
  EXPECT_THAT(errorOf("conference: [1, 2\n"), HasSubstr("YAML syntax error"));
  EXPECT_THAT(errorOf("journal: {}\n"), HasSubstr("'conference' is missing"));
}

TEST(PaperReference, MissingFileIsAnInputError) {
  EXPECT_THROW(loadPaperReference("/nonexistent/paper_reference.yaml"), InputError);
}

}  // namespace
}  // namespace imitate
