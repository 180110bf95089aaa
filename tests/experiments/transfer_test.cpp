// The transfer experiment (transfer.hpp) on the transfer spec's quick slice: warm runs use the
// library of the earlier instances only (every method's solutions of them), the proposal is trial
// 1, the library file holds every cold success, and the rows are the same for 1 and 2 threads.
#include "imitate/experiments/transfer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "imitate/experiments/runner.hpp"
#include "imitate/experiments/solution_library.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;

TransferOutcome run(const std::string& name, int jobs) {
  ExperimentSpec spec = loadExperimentSpec(IMITATE_SOURCE_DIR "/experiments/suites/transfer.yaml");
  spec.makeQuick();
  TransferOptions o;
  o.out_dir =
      (fs::temp_directory_path() / ("imitate_transfer_" + name + "_" + std::to_string(::getpid())))
          .string();
  fs::remove_all(o.out_dir);
  o.jobs = jobs;
  o.min_library = 2;
  o.progress = false;
  return runTransfer(spec, o);
}

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Transfer, WarmRunsUseEarlierInstancesAndAreTheSameForAnyJobs) {
  const TransferOutcome a = run("a", 2);
  const TransferOutcome b = run("b", 1);
  const fs::path da =
      fs::temp_directory_path() / ("imitate_transfer_a_" + std::to_string(::getpid()));
  const fs::path db =
      fs::temp_directory_path() / ("imitate_transfer_b_" + std::to_string(::getpid()));
  EXPECT_EQ(text(da / "transfer.jsonl"), text(db / "transfer.jsonl"));
  EXPECT_EQ(text(da / "library.jsonl"), text(db / "library.jsonl"));
  const SolutionLibrary lib = SolutionLibrary::load((da / "library.jsonl").string());
  // 4 instances x 2 methods cold; warm rows only where an earlier instance was solved, with a
  // library of every method's earlier cold successes.
  int cold = 0;
  std::map<std::pair<std::string, int>, bool> solved;
  for (const auto& r : a.rows)
    if (r.mode == "cold") {
      ++cold;
      solved[{r.method, r.index}] = r.success;
      EXPECT_EQ(r.library_size, 0);
    }
  EXPECT_EQ(cold, 8);
  long stored = 0;
  for (const auto& [k, ok] : solved) stored += ok;
  EXPECT_EQ(static_cast<long>(lib.entries().size()), stored);
  for (const auto& r : a.rows) {
    if (r.mode == "cold") continue;
    std::set<int> earlier;
    for (const auto& [k, ok] : solved)
      if (ok && k.second < r.index) earlier.insert(k.second);
    EXPECT_EQ(r.library_size, static_cast<int>(earlier.size())) << r.instance << " " << r.method;
    EXPECT_GE(r.trials, 1);
    if (r.proposal_success) {
      EXPECT_EQ(r.trials, 1);
    }
  }
  EXPECT_TRUE(fs::exists(da / "transfer.md"));

  // The spec's warm_start: the same instances warm-started from this library: an instance whose
  // own verified solution is stored is solved by the proposal, in one trial.
  const fs::path dc =
      fs::temp_directory_path() / ("imitate_transfer_c_" + std::to_string(::getpid()));
  fs::remove_all(dc);
  fs::create_directories(dc);
  std::string yaml = text(IMITATE_SOURCE_DIR "/experiments/suites/transfer.yaml");
  const std::string fam = "families: [plate, shelf]";
  yaml.replace(yaml.find(fam), fam.size(),
               "families: [" IMITATE_SOURCE_DIR
               "/experiments/suites/families/plate.yaml, " IMITATE_SOURCE_DIR
               "/experiments/suites/families/shelf.yaml]");
  yaml += "warm_start: {library: " + (da / "library.jsonl").string() + ", proposal: nearest}\n";
  std::ofstream(dc / "spec.yaml") << yaml;
  ExperimentSpec warm = loadExperimentSpec((dc / "spec.yaml").string());
  warm.makeQuick();
  RunnerOptions ro;
  ro.out_dir = (dc / "out").string();
  ro.jobs = 2;
  ro.progress = false;
  runExperiment(warm, ro);
  std::map<std::string, bool> verified;  // instance -> a verified entry is stored
  for (const auto& e : lib.entries()) verified[e.instance] = verified[e.instance] || e.verified;
  std::ifstream in(dc / "out" / "results.jsonl");
  std::string line;
  int checked = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j.value("type", "") != "cell") continue;
    EXPECT_EQ(j["properties"]["warm_start"], 1.0);
    if (verified[j["instance"].get<std::string>()]) {
      EXPECT_EQ(j["trials"], 1) << j["key"];
      EXPECT_TRUE(j["success"].get<bool>()) << j["key"];
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  fs::remove_all(dc);
  fs::remove_all(da);
  fs::remove_all(db);
}

}  // namespace
}  // namespace imitate
