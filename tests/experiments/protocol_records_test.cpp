// The default protocol's --quick records do not change through a refactor. The committed fixture
// (tests/experiments/fixtures/quick_protocol_records.jsonl) holds the records `imitate experiment
// --quick` wrote; this test reruns the same protocol in process, on two threads, and compares
// every record field by field, numbers bit for bit. Only what depends on the host, the clock or
// the build is ignored: the header's host, cpu, start time, git revision, versions and worker
// count, and each cell's wall time and planning times. A deliberate change of the records
// (a renamed field, a fixed bug) regenerates the fixture in its own commit, which says why.
//
// History: the fixture was first written before the consolidation of issue 12 and equalled the
// consolidated code's records except for the renamed reward_parts.final_distance (now goal_term),
// the renamed and completed spec.problem keys, the spec hash (now FNV-1a), and NLopt's
// final_objective after a forced stop (NLopt's minf, unreliable there, is now the best trial's
// objective); it was then regenerated. Issue 17's DS options (horizon, max_settle_time,
// settle_tolerance, settle_speed) added keys to the header's spec.problem, and so changed the
// spec hash: only those two header fields were regenerated; every cell record stayed equal.
// Other regenerations, each in its own commit: the 40 cells of cmaes, xnes and NLopt for their
// new defaults (issue 17); every cell once for the contact model's fixed sweep grid and the exact
// min_clearance, after which the records no longer depend on the clearance cache (the
// posture-lever certificates that followed left them bit-identical); 16 new cells for modulation
// and modulation+cmaes (the 104 others equal).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include <unistd.h>  // getpid: a scratch directory per process

#include "imitate/core/stable_hash.hpp"
#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/runner.hpp"

namespace imitate {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kFixture =
    IMITATE_SOURCE_DIR "/tests/experiments/fixtures/quick_protocol_records.jsonl";

// Old path (JSON pointer) -> new path, for fields renamed after the fixture was written (none
// since it was last regenerated).
const std::vector<std::pair<std::string, std::string>> kRenamed = {};

std::vector<json> readLines(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<json> out;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(json::parse(line));
  return out;
}

void erasePointer(json& j, const std::string& pointer) {
  const json::json_pointer p(pointer);
  if (!j.contains(p)) return;
  j[p.parent_pointer()].erase(p.back());
}

// The record without what may differ between two honest runs of the same code.
json comparable(json r) {
  if (r.value("type", "") == "header") {
    for (const char* k :
         {"host", "cpu", "started", "git_revision", "versions", "workers", "mpi_ranks"})
      r.erase(k);
    return r;
  }
  r.erase("wall_time_s");
  if (r.contains("properties")) {
    json& p = r["properties"];
    for (auto it = p.begin(); it != p.end();) {
      if (it.key().find("time") != std::string::npos)
        it = p.erase(it);
      else
        ++it;
    }
  }
  return r;
}

json renamed(json r) {
  for (const auto& [from, to] : kRenamed) {
    const json::json_pointer p(from);
    if (!r.contains(p)) continue;
    r[json::json_pointer(to)] = r[p];
    erasePointer(r, from);
  }
  return r;
}

TEST(ProtocolRecords, TheQuickDefaultProtocolGivesTheFixturesRecords) {
  const std::vector<json> before = readLines(kFixture);
  ASSERT_GT(before.size(), 100u);

  ExperimentSpec spec = defaultExperimentSpec();
  spec.makeQuick();
  const fs::path dir =
      fs::temp_directory_path() / ("imitate_protocol_records_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunnerOptions o;
  o.out_dir = dir.string();
  o.jobs = 2;
  o.progress = false;
  const RunOutcome out = runExperiment(spec, o);
  ASSERT_FALSE(out.interrupted);
  const std::vector<json> after = readLines((dir / "results.jsonl").string());
  ASSERT_EQ(after.size(), before.size());

  // The header first; cells by key (completion order depends on scheduling).
  ASSERT_EQ(before.front().value("type", ""), "header");
  ASSERT_EQ(after.front().value("type", ""), "header");
  EXPECT_EQ(comparable(renamed(before.front())), comparable(after.front()));
  // The spec hash is the stable FNV-1a of the spec's canonical JSON, on every toolchain.
  EXPECT_EQ(after.front().at("spec_hash").get<std::string>(), fnv1a64Hex(spec.toJson()));
  std::map<std::string, json> old_cells, new_cells;
  for (size_t i = 1; i < before.size(); ++i)
    old_cells[before[i].at("key").get<std::string>()] = comparable(renamed(before[i]));
  for (size_t i = 1; i < after.size(); ++i)
    new_cells[after[i].at("key").get<std::string>()] = comparable(after[i]);
  ASSERT_EQ(old_cells.size(), new_cells.size());
  int compared = 0;
  for (const auto& [key, rec] : old_cells) {
    ASSERT_TRUE(new_cells.count(key)) << "missing cell " << key;
    const json diff = json::diff(rec, new_cells.at(key));
    EXPECT_TRUE(diff.empty()) << key << ": " << diff.dump().substr(0, 2000);
    ++compared;
  }
  EXPECT_EQ(compared, 120);  // 15 methods x 4 starts x 2 runs
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imitate
