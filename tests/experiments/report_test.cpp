// Tests of the experiment report (imitate/experiments/report.hpp) on a hand-written results
// file: tests/experiments/fixtures/results_small.jsonl. Its cells (cap: budget.trials = 100):
//
//   ds-only   (1 run)  start 1 fail, start 2 fail, start 3 success (first success at trial 1)
//   nac       start 1: runs succeed at trials 40, 60; run 3 fails (100 trials)
//             start 2: 10, 20, 30          start 3: 1, 1, 1
//   nac-no-ds start 1: all three fail      start 2: 50, 70, fail     start 3: 1, 1, 1
//
// First-success rollouts are 10x the trials (1 for the 1-trial cells). After the 11th cell the
// file holds a second header (a resumed run, host "resumed-host") and a line that is not JSON;
// its last line is a torn (truncated) copy of the record nac|{}|1|2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "imitate/core/error.hpp"
#include "imitate/experiments/plot_style.hpp"
#include "imitate/experiments/report.hpp"

namespace fs = std::filesystem;
using imitate::GroupStats;
using imitate::ReportOutcome;

namespace {

const std::string kFixtures = IMITATE_SOURCE_DIR "/tests/experiments/fixtures/";

// A fresh directory holding the fixture as results.jsonl; with `extras` also scene.json,
// demos.csv and profile.csv (the inputs of Figs. 3 and 5).
fs::path makeDir(const std::string& name, bool extras = false) {
  const fs::path d = fs::path(::testing::TempDir()) / ("imitate_report_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  fs::copy_file(kFixtures + "results_small.jsonl", d / "results.jsonl");
  if (extras) {
    fs::copy_file(kFixtures + "scene_small.json", d / "scene.json");
    fs::copy_file(kFixtures + "demos_small.csv", d / "demos.csv");
    fs::copy_file(kFixtures + "profile_small.csv", d / "profile.csv");
  }
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool gnuplotInstalled() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Runs the report with IMITATE_NO_GNUPLOT set (tables only, fast), unless `figures`.
ReportOutcome report(const fs::path& d, bool figures = false) {
  if (!figures) ::setenv("IMITATE_NO_GNUPLOT", "1", 1);
  ReportOutcome r = imitate::writeReport(d.string());
  ::unsetenv("IMITATE_NO_GNUPLOT");
  return r;
}

const GroupStats& method(const ReportOutcome& r, const std::string& name) {
  for (const auto& g : r.methods)
    if (g.method == name) return g;
  ADD_FAILURE() << "no method " << name;
  return r.methods.front();
}

const GroupStats& atStart(const ReportOutcome& r, const std::string& name, int start) {
  for (const auto& g : r.per_start)
    if (g.method == name && g.start == start) return g;
  ADD_FAILURE() << "no group " << name << " at start " << start;
  return r.per_start.front();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string f;
  while (std::getline(s, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

constexpr double kTol = 1e-9;

}  // namespace

// ------------------------------------------------------------------------------------------
// describe()

TEST(ReportDescribe, Empty) {
  double m = 1, mean = 1, s = 1, p = 1;
  imitate::describe({}, m, mean, s, p);
  EXPECT_EQ(m, 0.0);
  EXPECT_EQ(mean, 0.0);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(p, 0.0);
}

TEST(ReportDescribe, One) {
  double m = 0, mean = 0, s = 0, p = 0;
  imitate::describe({7.0}, m, mean, s, p);
  EXPECT_EQ(m, 7.0);
  EXPECT_EQ(mean, 7.0);
  EXPECT_EQ(s, 0.0);  // n < 2
  EXPECT_EQ(p, 7.0);
}

TEST(ReportDescribe, Two) {
  double m = 0, mean = 0, s = 0, p = 0;
  imitate::describe({3.0, 1.0}, m, mean, s, p);
  EXPECT_NEAR(m, 2.0, kTol);  // (1 + 3) / 2
  EXPECT_NEAR(mean, 2.0, kTol);
  EXPECT_NEAR(s, std::sqrt(2.0), kTol);  // ((1-2)^2 + (3-2)^2) / (2-1) = 2
  EXPECT_NEAR(p, 2.8, kTol);             // rank 0.9 * 1 = 0.9: 1 + 0.9 * (3 - 1)
}

TEST(ReportDescribe, Five) {
  double m = 0, mean = 0, s = 0, p = 0;
  imitate::describe({10.0, 1.0, 4.0, 2.0, 3.0}, m, mean, s, p);
  EXPECT_NEAR(m, 3.0, kTol);
  EXPECT_NEAR(mean, 4.0, kTol);           // 20 / 5
  EXPECT_NEAR(s, std::sqrt(12.5), kTol);  // (9 + 4 + 1 + 0 + 36) / 4 = 12.5
  EXPECT_NEAR(p, 7.6, kTol);              // rank 0.9 * 4 = 3.6: 4 + 0.6 * (10 - 4)
}

// ------------------------------------------------------------------------------------------
// Statistics of the fixture

TEST(Report, MethodsInSpecOrderWithCounts) {
  const fs::path d = makeDir("order");
  const ReportOutcome r = report(d);
  ASSERT_EQ(r.methods.size(), 3u);
  EXPECT_EQ(r.methods[0].method, "ds-only");
  EXPECT_EQ(r.methods[1].method, "nac");
  EXPECT_EQ(r.methods[2].method, "nac-no-ds");
  for (const auto& g : r.methods) EXPECT_EQ(g.start, 0);
  // 3 methods x 3 starts
  EXPECT_EQ(r.per_start.size(), 9u);
  EXPECT_EQ(method(r, "ds-only").cells, 3);
  EXPECT_EQ(method(r, "nac").cells, 9);  // the torn copy of nac|{}|1|2 is not counted
  EXPECT_EQ(method(r, "nac-no-ds").cells, 9);
  EXPECT_FALSE(r.figures);
  EXPECT_EQ(r.report_path, (d / "report.md").string());
}

TEST(Report, SuccessRates) {
  const ReportOutcome r = report(makeDir("rates"));
  EXPECT_EQ(method(r, "ds-only").successes, 1);
  EXPECT_NEAR(method(r, "ds-only").success_rate, 1.0 / 3.0, kTol);
  EXPECT_EQ(method(r, "nac").successes, 8);
  EXPECT_NEAR(method(r, "nac").success_rate, 8.0 / 9.0, kTol);
  EXPECT_EQ(method(r, "nac-no-ds").successes, 5);
  EXPECT_NEAR(method(r, "nac-no-ds").success_rate, 5.0 / 9.0, kTol);
  EXPECT_NEAR(atStart(r, "nac", 1).success_rate, 2.0 / 3.0, kTol);
  EXPECT_NEAR(atStart(r, "nac-no-ds", 1).success_rate, 0.0, kTol);
  EXPECT_NEAR(atStart(r, "nac", 3).success_rate, 1.0, kTol);
}

TEST(Report, NacTrialsOverAllStarts) {
  const GroupStats g = method(report(makeDir("nac_all")), "nac");
  // Successful trials sorted: 1 1 1 10 20 30 40 60 (n = 8)
  EXPECT_NEAR(g.trials_median, 15.0, kTol);  // (10 + 20) / 2
  EXPECT_NEAR(g.trials_mean, 20.375, kTol);  // 163 / 8
  // Squared deviations from 20.375: 3 x 375.390625 + 107.640625 + 0.140625 + 92.640625
  //   + 385.140625 + 1570.140625 = 3281.875; / 7 = 468.8392857...
  EXPECT_NEAR(g.trials_std, std::sqrt(3281.875 / 7.0), 1e-9);
  EXPECT_NEAR(g.trials_p90, 46.0, kTol);  // rank 0.9 * 7 = 6.3: 40 + 0.3 * (60 - 40)
  // Rollouts sorted: 1 1 1 100 200 300 400 600
  EXPECT_NEAR(g.rollouts_median, 150.0, kTol);  // (100 + 200) / 2
  EXPECT_NEAR(g.rollouts_mean, 200.375, kTol);  // 1603 / 8
  // Wall times of all 9 cells sorted: .02 .03 .04 .3 .5 .7 1 1.5 2.5
  EXPECT_NEAR(g.wall_median_s, 0.5, kTol);
  EXPECT_NEAR(g.wall_mean_s, 6.59 / 9.0, 1e-12);
  // Rewards of the successes sorted: -.9 -.8 -.7 -.65 -.6 -.5 -.5 -.5
  EXPECT_NEAR(g.reward_median, -0.625, kTol);  // (-.65 - .6) / 2
  // Clearances of the successes sorted: .004 .006 .007 .008 .009 .01 .01 .01
  EXPECT_NEAR(g.clearance_median, 0.0085, kTol);  // (.008 + .009) / 2
}

TEST(Report, NacTrialsAtOneStart) {
  const ReportOutcome r = report(makeDir("nac_start"));
  const GroupStats& g = atStart(r, "nac", 1);
  EXPECT_EQ(g.cells, 3);
  EXPECT_EQ(g.successes, 2);
  // 40 and 60
  EXPECT_NEAR(g.trials_median, 50.0, kTol);
  EXPECT_NEAR(g.trials_mean, 50.0, kTol);
  EXPECT_NEAR(g.trials_std, std::sqrt(200.0), kTol);  // (100 + 100) / 1
  EXPECT_NEAR(g.trials_p90, 58.0, kTol);              // 40 + 0.9 * 20
  EXPECT_NEAR(g.rollouts_median, 500.0, kTol);
  EXPECT_NEAR(g.wall_median_s, 1.5, kTol);     // 1.0 1.5 2.5, failures included
  const GroupStats& h = atStart(r, "nac", 2);  // 10 20 30
  EXPECT_NEAR(h.trials_mean, 20.0, kTol);
  EXPECT_NEAR(h.trials_std, 10.0, kTol);  // (100 + 0 + 100) / 2
  EXPECT_NEAR(h.trials_p90, 28.0, kTol);  // rank 1.8: 20 + 0.8 * 10
}

TEST(Report, NoDsTrialsAndNoSuccessIsNaN) {
  const ReportOutcome r = report(makeDir("nods"));
  const GroupStats& g = method(r, "nac-no-ds");
  // Sorted: 1 1 1 50 70
  EXPECT_NEAR(g.trials_median, 1.0, kTol);
  EXPECT_NEAR(g.trials_mean, 24.6, kTol);  // 123 / 5
  // Squared deviations from 24.6: 3 x 556.96 + 645.16 + 2061.16 = 4377.2; / 4 = 1094.3
  EXPECT_NEAR(g.trials_std, std::sqrt(1094.3), 1e-9);
  EXPECT_NEAR(g.trials_p90, 62.0, kTol);  // rank 3.6: 50 + 0.6 * 20
  const GroupStats& none = atStart(r, "nac-no-ds", 1);
  EXPECT_EQ(none.successes, 0);
  EXPECT_TRUE(std::isnan(none.trials_mean));
  EXPECT_TRUE(std::isnan(none.reward_median));
  EXPECT_NEAR(none.wall_mean_s, 2.2, kTol);  // (2.0 + 2.2 + 2.4) / 3
}

// ------------------------------------------------------------------------------------------
// Files

TEST(Report, SummaryCsv) {
  const fs::path d = makeDir("csv");
  report(d);
  std::ifstream in(d / "summary.csv");
  ASSERT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(
      line,
      "method,start,cells,successes,success_rate,trials_median,trials_mean,trials_std,trials_p90,"
      "rollouts_median,rollouts_mean,wall_median_s,wall_mean_s,reward_median,clearance_median,"
      "trials_capped_median,trials_capped_mean,trials_capped_std");
  std::map<std::string, std::vector<std::string>> rows;
  int n = 0;
  while (std::getline(in, line)) {
    const auto f = split(line);
    ASSERT_EQ(f.size(), 18u) << line;
    rows[f[0] + "@" + f[1]] = f;
    ++n;
  }
  EXPECT_EQ(n, 3 + 9);
  ASSERT_TRUE(rows.count("nac@0"));
  const auto& nac = rows["nac@0"];
  EXPECT_EQ(nac[2], "9");
  EXPECT_EQ(nac[3], "8");
  EXPECT_NEAR(std::stod(nac[5]), 15.0, 1e-9);
  EXPECT_NEAR(std::stod(nac[6]), 20.375, 1e-9);
  EXPECT_NEAR(std::stod(nac[8]), 46.0, 1e-9);
  // Failures at the cap of 100: 1 1 1 10 20 30 40 60 100 -> median 20, mean 263 / 9
  EXPECT_NEAR(std::stod(nac[15]), 20.0, 1e-9);
  EXPECT_NEAR(std::stod(nac[16]), 263.0 / 9.0, 1e-8);
  ASSERT_TRUE(rows.count("nac@1"));
  EXPECT_NEAR(std::stod(rows["nac@1"][6]), 50.0, 1e-9);
  // No success: the trial statistics are empty fields
  ASSERT_TRUE(rows.count("nac-no-ds@1"));
  EXPECT_EQ(rows["nac-no-ds@1"][5], "");
  EXPECT_EQ(rows["nac-no-ds@1"][16], "100");  // every run at the cap
}

TEST(Report, SummaryJsonUsesTheFirstHeader) {
  const fs::path d = makeDir("json");
  report(d);
  const std::string j = slurp(d / "summary.json");
  EXPECT_NE(j.find("\"host\": \"fixture-host\""), std::string::npos);
  EXPECT_EQ(j.find("resumed-host"), std::string::npos);
  EXPECT_NE(j.find("\"git_revision\": \"abc123def456\""), std::string::npos);
  EXPECT_NE(j.find("\"trial_cap\": 100"), std::string::npos);
  EXPECT_NE(j.find("\"per_start\""), std::string::npos);
  EXPECT_NE(j.find("\"spec\""), std::string::npos);
  EXPECT_NE(j.find("\"dropped_lines\": 2"),
            std::string::npos);  // the non-JSON line and the torn line
}

TEST(Report, MarkdownTablesAndReference) {
  const fs::path d = makeDir("md");
  const ReportOutcome r = report(d);
  const std::string md = slurp(d / "report.md");
  ASSERT_FALSE(md.empty());
  EXPECT_NE(md.find("fixture-host"), std::string::npos);
  EXPECT_NE(md.find("Fixture CPU"), std::string::npos);
  EXPECT_NE(md.find("abc123def456"), std::string::npos);
  // The per-method table is in the report and in the outcome.
  EXPECT_NE(md.find(r.method_table), std::string::npos);
  EXPECT_NE(r.method_table.find("| nac | 9 | 8/9 (88.9%) | 15.0 | 20.4 | 21.7 | 46.0 | 29.2 |"),
            std::string::npos)
      << r.method_table;
  // The per-start table (the paper's Fig. 6): nac at start 1: 40, 60 -> 50.0 ± 14.1; start 2:
  // 10 20 30 -> 20.0 ± 10.0; nac-no-ds at start 2: 50, 70 -> 60.0 ± 14.1.
  EXPECT_NE(md.find("| 1 | fail | 2/3 | 50.0 ± 14.1 | 0/3 | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | fail | 3/3 | 20.0 ± 10.0 | 2/3 | 60.0 ± 14.1 |"), std::string::npos);
  EXPECT_NE(md.find("| 3 | success | 3/3 | 1.0 ± 0.0 | 3/3 | 1.0 ± 0.0 |"), std::string::npos);
  // The DS alone succeeds from start 3 only.
  EXPECT_NE(md.find("succeeds from the start 3 and fails from the starts 1–2"), std::string::npos);
  // The paper's reference and our ratio 24.6 / 20.375 = 1.207...
  EXPECT_NE(md.find("Paper's reference"), std::string::npos);
  EXPECT_NE(md.find("3,495"), std::string::npos);
  EXPECT_NE(md.find("| ratio (without DS / with DS) | 2.8 (3,495 / 1,253 = 2.79) | 1.21"),
            std::string::npos);
  // The hardest start of nac: start 1 (capped mean (40 + 60 + 100) / 3 = 66.7).
  EXPECT_NE(md.find("- nac: start 1 (lower), 2/3 succeeded, capped mean 66.7"), std::string::npos);
}

TEST(Report, TornLastLineIgnored) {
  // The same results without the torn line and the junk give the same statistics.
  const fs::path d = makeDir("torn");
  const fs::path clean = makeDir("clean");
  {
    std::ifstream in(d / "results.jsonl");
    std::ofstream out(clean / "results.jsonl", std::ios::trunc);
    std::string line;
    while (std::getline(in, line))
      if (line.rfind("{", 0) == 0 && line.back() == '}') out << line << '\n';
  }
  const ReportOutcome a = report(d), b = report(clean);
  ASSERT_EQ(a.per_start.size(), b.per_start.size());
  for (size_t i = 0; i < a.per_start.size(); ++i) {
    EXPECT_EQ(a.per_start[i].cells, b.per_start[i].cells);
    EXPECT_EQ(a.per_start[i].successes, b.per_start[i].successes);
  }
  EXPECT_EQ(a.method_table, b.method_table);
}

TEST(Report, MissingOrEmptyResultsThrow) {
  const fs::path d = fs::path(::testing::TempDir()) / "imitate_report_missing";
  fs::remove_all(d);
  fs::create_directories(d);
  try {
    imitate::writeReport(d.string());
    FAIL() << "no exception";
  } catch (const imitate::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(d / "results.jsonl");
    out << "{\"type\":\"header\",\"format\":\"imitate-results/1\"}\n{\"type\":\"cell\",\"meth";
  }
  try {
    imitate::writeReport(d.string());
    FAIL() << "no exception";
  } catch (const imitate::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no cell record"), std::string::npos) << e.what();
  }
}

TEST(Report, WithoutGnuplotTablesStillWritten) {
  const fs::path d = makeDir("nognuplot", true);
  const ReportOutcome r = report(d);  // IMITATE_NO_GNUPLOT=1
  EXPECT_FALSE(r.figures);
  EXPECT_TRUE(fs::exists(d / "summary.csv"));
  EXPECT_TRUE(fs::exists(d / "summary.json"));
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("the figures were skipped"), std::string::npos);
  EXPECT_EQ(md.find("![fig"), std::string::npos);
  EXPECT_NE(md.find("| 1 | fail | 2/3 |"), std::string::npos);
  // The scripts and data are still there for a later `gnuplot`.
  EXPECT_TRUE(fs::exists(d / "figures" / "fig6_trials_per_start.gp"));
  EXPECT_TRUE(fs::exists(d / "figures" / "fig6_trials_per_start.dat"));
  EXPECT_FALSE(fs::exists(d / "figures" / "fig6_trials_per_start.png"));
}

TEST(Report, FiguresWithGnuplot) {
  if (!gnuplotInstalled()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path d = makeDir("figures", true);
  const ReportOutcome r = report(d, /*figures=*/true);
  EXPECT_TRUE(r.figures);
  const std::string md = slurp(d / "report.md");
  for (const char* name : {"fig3_profile", "fig5_paths", "fig6_trials_per_start",
                           "fig7_trajectories", "fig8_histograms", "fig_comparison"}) {
    for (const char* ext : {".png", ".svg", ".gp"}) {
      const fs::path p = d / "figures" / (std::string(name) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 0u) << p;
    }
    EXPECT_NE(md.find(std::string("](figures/") + name + ".png)"), std::string::npos) << name;
  }
  EXPECT_NE(md.find("Fig. 6"), std::string::npos);
}

TEST(Report, ProfileFigureSkippedWithoutItsInputs) {
  if (!gnuplotInstalled()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path d = makeDir("noprofile");
  const ReportOutcome r = report(d, /*figures=*/true);
  EXPECT_TRUE(r.figures);
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("`fig3_profile` skipped"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "figures" / "fig6_trials_per_start.png"));
}

TEST(Report, GroupsBySpecOrderAndOptionLabels) {
  // The spec lists nac-no-ds before nac; cells record resolved options (defaults included), and
  // two nac entries differ in one option only: the labels name that option.
  const fs::path d = fs::path(::testing::TempDir()) / "imitate_report_labels";
  fs::remove_all(d);
  fs::create_directories(d);
  {
    std::ofstream out(d / "results.jsonl");
    out << R"({"type":"header","spec":{"runs":1,"budget":{"trials":50},"methods":[)"
        << R"({"name":"nac-no-ds","options":{}},{"name":"nac","options":{"exploration":"2"}},)"
        << R"({"name":"nac","options":{"exploration":"1"}}]}})"
        << "\n";
    auto cell = [&](const std::string& m, const std::string& expl, int start, bool ok, long fst) {
      out << R"({"type":"cell","key":")" << m << expl << start << R"(","method":")" << m
          << R"(","options":{"exploration":")" << expl << R"(","forget":"0.9"},"start":)" << start
          << R"(,"run":1,"success":)" << (ok ? "true" : "false") << R"(,"status":")"
          << (ok ? "success" : "budget_exhausted") << R"(","trials":)" << (ok ? fst : 50)
          << R"(,"rollouts":1,"first_success_trial":)" << fst << R"(,"wall_time_s":0.1})"
          << "\n";
    };
    cell("nac", "1", 1, true, 10);
    cell("nac", "2", 1, true, 30);
    cell("nac-no-ds", "1", 1, false, -1);
  }
  const ReportOutcome r = report(d);
  ASSERT_EQ(r.methods.size(), 3u);
  EXPECT_EQ(r.methods[0].method, "nac-no-ds");
  EXPECT_EQ(r.methods[1].method, "nac [exploration=2]");
  EXPECT_EQ(r.methods[2].method, "nac [exploration=1]");
  EXPECT_NEAR(r.methods[1].trials_mean, 30.0, kTol);
  EXPECT_NEAR(r.methods[2].trials_mean, 10.0, kTol);
  EXPECT_EQ(r.methods[0].successes, 0);
}

TEST(Report, FigureScriptsPutTrialsOnLogAxesAndKeepOneStylePerMethod) {
  const fs::path d = makeDir("styles", true);
  report(d);  // the scripts are written without gnuplot too
  const std::string fig6 = slurp(d / "figures" / "fig6_trials_per_start.gp");
  EXPECT_NE(fig6.find("set logscale y"), std::string::npos);
  EXPECT_NE(slurp(d / "figures" / "fig8_histograms.gp").find("set logscale x"), std::string::npos);
  const std::string cmp = slurp(d / "figures" / "fig_comparison.gp");
  EXPECT_NE(cmp.find("set logscale y"), std::string::npos);
  // The comparison chart stays narrow: "size W,H" with W <= 1600.
  const size_t at = cmp.find("pngcairo size ") != std::string::npos ? cmp.find("pngcairo size ")
                                                                    : cmp.find("png size ");
  ASSERT_NE(at, std::string::npos);
  const int width = std::stoi(cmp.substr(cmp.find("size ", at) + 5));
  EXPECT_LE(width, 1600);
  // nac and nac-no-ds: their own colours and markers in Fig. 6, the same in Fig. 7.
  const auto styles = imitate::methodStyles({"ds-only", "nac", "nac-no-ds"});
  const std::string fig7 = slurp(d / "figures" / "fig7_trajectories.gp");
  for (int i = 1; i <= 2; ++i) {
    const std::string pt = "pt " + std::to_string(styles[i].point_type) + " ";
    const std::string color = "lc rgb '" + styles[i].color + "'";
    EXPECT_NE(fig6.find(pt), std::string::npos) << pt;
    EXPECT_NE(fig6.find(color), std::string::npos) << color;
    EXPECT_NE(fig7.find(color), std::string::npos) << color;
    EXPECT_NE(fig7.find(pt), std::string::npos) << pt;
  }
  EXPECT_NE(styles[1].color, styles[2].color);
}

TEST(Report, SceneIsReadThroughTheCollisionLayer) {
  const fs::path d = makeDir("scene", true);
  report(d);
  // The plate and the box of scene_small.json are drawn; the 2 m table is left out.
  const std::string data = slurp(d / "figures" / "fig5_paths_scene.dat");
  EXPECT_EQ(data.find("NaN NaN NaN NaN NaN NaN"), std::string::npos);
  EXPECT_NE(slurp(d / "report.md").find("large shapes not drawn: table"), std::string::npos);
  // A bad scene.json: the figures go on without obstacles, and the report says why.
  std::ofstream(d / "scene.json", std::ios::trunc)
      << R"({"obstacles": [{"name": "p", "type": "cone", "center": [0, 0, 0]}]})";
  report(d);
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("obstacles[0].type: unknown shape type 'cone'"), std::string::npos) << md;
}
