// The suite report (report/suite_report.cpp) on hand-made records: percentiles against a direct
// order-statistics formula, failures at the cap, the discrimination verdict and the ranking.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "imitate/experiments/report.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// numpy.percentile's default (linear): the p-th percentile of v.
double directPercentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double h = (v.size() - 1) * p / 100.0;
  const double lo = std::floor(h);
  return v[static_cast<size_t>(lo)] +
         (h - lo) *
             (v[std::min(v.size() - 1, static_cast<size_t>(lo) + 1)] - v[static_cast<size_t>(lo)]);
}

json cell(const std::string& family, const std::string& method, int instance, long trials,
          bool success, double fidelity) {
  return {{"type", "cell"},
          {"key", method + "|{}|" + family + "/hoap3/" + std::to_string(instance) + "|1"},
          {"method", method},
          {"options", json::object()},
          {"start", instance},
          {"run", 1},
          {"status", success ? "success" : "budget_exhausted"},
          {"success", success},
          {"trials", trials},
          {"rollouts", trials},
          {"first_success_trial", success ? trials : -1},
          {"wall_time_s", 0.01 * trials},
          {"family", family},
          {"arm", "hoap3"},
          {"instance", family + "/hoap3/" + std::to_string(instance)},
          {"fidelity_rms", fidelity},
          {"hand_path_length", 0.3},
          {"min_clearance", 0.004},
          {"reward_parts", {{"deviation", -fidelity}}}};
}

TEST(SuiteReport, PercentilesCapsDiscriminationAndRanking) {
  const fs::path dir =
      fs::temp_directory_path() / ("imitate_suite_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const json header = {
      {"type", "header"},
      {"spec",
       {{"name", "toy"},
        {"budget", {{"trials", 100}}},
        {"methods", {{{"name", "nac"}}, {{"name", "cmaes"}}}},
        {"suite", {{"families", {{{"name", "f1"}}, {{"name", "f2"}}}}, {"arms", {"hoap3"}}}}}}};
  std::ofstream out(dir / "results.jsonl");
  out << header.dump() << "\n";
  // f1: nac solves 10 of 10 in 1..10 trials (x3); cmaes 6 of 10 in 1..6 trials.
  // f2: nac solves 2 of 10; cmaes all 10 in 2 trials.
  std::vector<double> nac_f1, cmaes_f1_capped;
  for (int i = 1; i <= 10; ++i) {
    out << cell("f1", "nac", i, 3 * i, true, 0.1 * i).dump() << "\n";
    nac_f1.push_back(3.0 * i);
    const bool ok = i <= 6;
    out << cell("f1", "cmaes", i, ok ? i : 100, ok, 0.2).dump() << "\n";
    cmaes_f1_capped.push_back(ok ? i : 100);
    out << cell("f2", "nac", i, i <= 2 ? 50 : 100, i <= 2, 0.3).dump() << "\n";
    out << cell("f2", "cmaes", i, 2, true, 0.4).dump() << "\n";
  }
  out.close();
  ::setenv("IMITATE_NO_GNUPLOT", "1", 1);
  const ReportOutcome rep = writeReport(dir.string());
  std::ifstream in(dir / "summary.json");
  const json s = json::parse(in);
  auto row = [&](const std::string& f, const std::string& m) {
    for (const auto& r : s["rows"])
      if (r["family"] == f && r["method"] == m) return r;
    return json();
  };
  const json nac1 = row("f1", "nac");
  ASSERT_FALSE(nac1.is_null());
  EXPECT_EQ(nac1["successes"], 10);
  for (int i = 0; i < 3; ++i) {
    const double p = std::vector<double>{50, 90, 98}[i];
    EXPECT_NEAR(nac1["trials"][i].get<double>(), directPercentile(nac_f1, p), 1e-9);
  }
  EXPECT_NEAR(nac1["fidelity_rms_median"].get<double>(), 0.55, 1e-9);
  const json cm1 = row("f1", "cmaes");
  EXPECT_EQ(cm1["successes"], 6);
  for (int i = 0; i < 3; ++i) {
    const double p = std::vector<double>{50, 90, 98}[i];
    EXPECT_NEAR(cm1["capped_trials"][i].get<double>(), directPercentile(cmaes_f1_capped, p), 1e-9);
  }
  // f1: success 100% vs 60%: a 40-point gap; f2: 20% vs 100%, and medians 100 vs 2 (50x).
  ASSERT_EQ(s["discrimination"].size(), 2u);
  EXPECT_EQ(s["discrimination"][0]["best"], "nac");
  EXPECT_EQ(s["discrimination"][1]["best"], "cmaes");
  EXPECT_NEAR(s["discrimination"][1]["trial_ratio"].get<double>(), 50.0, 1e-9);
  EXPECT_EQ(s["discriminating_blocks"], 2);
  // Each method first once: equal mean rank 1.5.
  ASSERT_EQ(s["ranking"].size(), 2u);
  EXPECT_EQ(s["ranking"][0]["mean_rank"], 1.5);
  EXPECT_EQ(s["ranking"][0]["firsts"], 1);
  EXPECT_NE(rep.method_table.find("`cmaes`"), std::string::npos);
  std::ifstream csv(dir / "cells.csv");
  std::string line;
  long lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 41);  // header + 40 cells
  fs::remove_all(dir);
}

}  // namespace
}  // namespace imitate
