// The standard suite end to end: its spec holds what the issue asks (five families, both arms,
// 20 instances, the default protocol plus nac-shared); its --quick slice runs in process in
// under a minute with every instance certified (the DS alone fails from each), writes its
// instances and report, gives the same records for 1 and 2 threads and under MPI, and resumes
// from the instances it wrote.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/record.hpp"
#include "imitate/experiments/report.hpp"
#include "imitate/experiments/runner.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const std::string kSpec = IMITATE_SOURCE_DIR "/experiments/suites/standard.yaml";
const std::string kBin = IMITATE_BINARY_DIR "/experiments/imitate";

fs::path tempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() /
               ("imitate_suite_protocol_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Cell records by key, without the timing fields (and the planners' own timing properties).
std::map<std::string, json> records(const fs::path& dir) {
  std::map<std::string, json> out;
  std::ifstream in(dir / "results.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line);
    if (j.value("type", "") != "cell") continue;
    for (auto it = j.begin(); it != j.end();) {
      if (isTimingField(it.key()))
        it = j.erase(it);
      else
        ++it;
    }
    if (j.contains("properties"))
      for (auto it = j["properties"].begin(); it != j["properties"].end();) {
        const std::string& k = it.key();
        if (k.size() >= 6 && k.compare(k.size() - 6, 6, "time_s") == 0)
          it = j["properties"].erase(it);
        else
          ++it;
      }
    out[j["key"].get<std::string>()] = j;
  }
  return out;
}

RunOutcome run(const ExperimentSpec& spec, const fs::path& dir, int jobs, bool resume = false) {
  RunnerOptions o;
  o.out_dir = dir.string();
  o.jobs = jobs;
  o.progress = false;
  o.resume = resume;
  return runExperiment(spec, o);
}

TEST(StandardSuite, SpecHasEveryFamilyBothArmsAndTheDefaultMethodsPlusNacShared) {
  const ExperimentSpec spec = loadExperimentSpec(kSpec);
  ASSERT_TRUE(spec.suite.has_value());
  std::vector<std::string> families;
  for (const auto& f : spec.suite->families) families.push_back(f.name);
  EXPECT_EQ(families, (std::vector<std::string>{"plate", "shelf", "slot", "bar", "clutter"}));
  EXPECT_EQ(spec.suite->arms, (std::vector<std::string>{"hoap3", "panda"}));
  EXPECT_EQ(spec.suite->instances, 20);
  std::set<std::string> names;
  for (const auto& m : spec.methods) names.insert(m.name);
  for (const auto& m : defaultExperimentSpec().methods) EXPECT_TRUE(names.count(m.name)) << m.name;
  EXPECT_TRUE(names.count("nac-shared"));
  EXPECT_EQ(names.size(), defaultExperimentSpec().methods.size() + 1);
}

TEST(StandardSuite, QuickRunsInUnderAMinuteAndIsTheSameForAnyJobsAndResumes) {
  ExperimentSpec spec = loadExperimentSpec(kSpec);
  spec.makeQuick();
  const fs::path a = tempDir("jobs2"), b = tempDir("jobs1");
  const auto t0 = std::chrono::steady_clock::now();
  const RunOutcome out = run(spec, a, 2);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
#ifndef IMITATE_SANITIZED  // the promise is for the release build; ASan runs it 3-5x slower
  EXPECT_LT(seconds, 60.0) << "the quick suite must run in under a minute";
#else
  (void)seconds;
#endif
  ASSERT_FALSE(out.interrupted);
  const auto ra = records(a);
  // Every family and arm, one instance each, every quick method.
  EXPECT_EQ(static_cast<long>(ra.size()), out.cells_total);
  EXPECT_EQ(ra.size(), 5u * 2u * spec.methods.size());
  std::set<std::string> instances;
  for (const auto& [key, r] : ra) {
    instances.insert(r.at("instance").get<std::string>());
    EXPECT_TRUE(r.contains("fidelity_rms") || r["final_distance"].is_null()) << key;
    // Certified: the DS alone fails from every instance.
    if (r["method"] == "ds-only") {
      EXPECT_FALSE(r["success"].get<bool>()) << key;
    }
  }
  EXPECT_EQ(instances.size(), 10u);
  EXPECT_TRUE(fs::exists(a / "instances" / "index.jsonl"));
  EXPECT_TRUE(fs::exists(a / "instances" / "plate" / "panda" / "001.yaml"));

  // One thread: the same instances and records.
  run(spec, b, 1);
  EXPECT_EQ(records(b), ra);
  std::ifstream ia(a / "instances" / "index.jsonl"), ib(b / "instances" / "index.jsonl");
  std::stringstream sa, sb;
  sa << ia.rdbuf();
  sb << ib.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());

  // Resume: nothing left to run; the instances are read back, not regenerated.
  const RunOutcome again = run(spec, a, 2, /*resume=*/true);
  EXPECT_EQ(again.cells_run, 0);
  EXPECT_EQ(again.cells_skipped, out.cells_total);

  // The report: the suite tables and the per-cell CSV.
  ::setenv("IMITATE_NO_GNUPLOT", "1", 1);
  const ReportOutcome rep = writeReport(a.string());
  std::ifstream md(rep.report_path);
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("# Benchmark suite report"), std::string::npos);
  EXPECT_NE(text.str().find("### clutter, panda"), std::string::npos);
  EXPECT_TRUE(fs::exists(a / "cells.csv"));
  EXPECT_TRUE(fs::exists(a / "figures" / "suite_slot_trials.gp"));

  // MPI, two ranks: the same records.
  if (std::system("command -v mpirun >/dev/null 2>&1") == 0) {
    const fs::path m = tempDir("mpi");
    const std::string cmd =
        "ASAN_OPTIONS=detect_leaks=0 OMPI_ALLOW_RUN_AS_ROOT=1 "
        "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 " +
        kBin + " experiment --mpi --quick --config " + kSpec + " --out " + m.string() +
        " --no-report >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_EQ(records(m), ra);
    fs::remove_all(m);
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

}  // namespace
}  // namespace imitate
