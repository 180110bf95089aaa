// The `imitate` command line as scripts use it: the pipeline commands, the JSON summaries, and
// clear errors with a non-zero exit for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = 0;
  std::string out, err;
};

const std::string kBin = IMITATE_BINARY_DIR "/experiments/imitate";

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("imitate_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Runs `imitate <args>` with stdin from `input` (a file path, or empty).
Result run(const std::string& args, const std::string& input = "") {
  static int counter = 0;
  const fs::path dir =
      tempDir(std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
              "_run" + std::to_string(counter++));
  const std::string out = (dir / "out").string(), err = (dir / "err").string();
  std::string cmd = kBin + " " + args + " >" + out + " 2>" + err;
  if (!input.empty()) cmd += " <" + input;
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(Cli, PipelineDemosLearnGmrReproduce) {
  const fs::path d = tempDir("pipeline");
  const std::string demos = (d / "demos.csv").string(), model = (d / "model.json").string();
  Result r = run("demos --count 6 --seed 3 --out " + demos);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["demos"], 6);
  r = run("learn --demos " + demos + " --components 4 --out " + model);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["components"], 4);
  r = run("gmr --model " + model + " --times 0:3:31 --variance exact --out " +
          (d / "p.csv").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream prof(d / "p.csv");
  std::string header;
  std::getline(prof, header);
  EXPECT_EQ(header.rfind("t,mean_0,mean_1,mean_2,mean_3,cov_0_0,cov_0_1", 0), 0u) << header;
  r = run("reproduce --model " + model + " --start-index 23 --out " + (d / "traj.csv").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key :
       {"final_distance", "success", "steps", "collided", "min_clearance", "reward"})
    EXPECT_TRUE(j.contains(key)) << key;
  std::ifstream traj(d / "traj.csv");
  std::getline(traj, header);
  EXPECT_EQ(header, "t,q_0,q_1,q_2,q_3,dq_0,dq_1,dq_2,dq_3,x,y,z");
}

TEST(Cli, ReproduceWithoutModelUsesTheDefaultAndIsDeterministic) {
  const Result a = run("reproduce --start-index 3"), b = run("reproduce --start-index 3");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(nlohmann::json::parse(a.out)["model"], "default");
}

TEST(Cli, PureDsWithoutArmInAnyDimension) {
  const fs::path d = tempDir("pure");
  // A 2-D model written by hand: one component, velocity (-1, 0.5) over T = 1 s.
  write(d / "m.json", R"({"duration": 1.0, "input_dim": 1, "output_dim": 2,
    "components": [{"prior": 1.0, "mean": [0.5, -1.0, 0.5],
                    "covariance": [[0.1, 0, 0], [0, 0.01, 0], [0, 0, 0.01]]}]})");
  const Result r = run("reproduce --no-arm --model " + (d / "m.json").string() +
                       " --start=1,1 --goal=0,1.5 --out " + (d / "t.csv").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["success"].get<bool>());
  EXPECT_LT(j["final_distance"].get<double>(), 0.01);
  std::ifstream traj(d / "t.csv");
  std::string header;
  std::getline(traj, header);
  EXPECT_EQ(header, "t,q_0,q_1,dq_0,dq_1");
}

TEST(Cli, BadInputGivesAClearErrorAndNonZeroExit) {
  const fs::path d = tempDir("bad");
  write(d / "ragged.csv", "demo,t,q0,q1\n0,0.0,1,2\n0,0.1,1\n");
  write(d / "nan.csv", "demo,t,q0\n0,0.0,1\n0,0.1,nan\n");
  write(d / "one.csv", "demo,t,q0\n0,0.0,1\n1,0.0,1\n1,0.1,2\n");
  write(d / "bad.json", "{\"duration\": 1, \"input_dim\": 1");
  struct Case {
    std::string args, expect;
  };
  const std::string out = " --out " + (d / "x").string();
  const Case cases[] = {
      {"learn --demos " + (d / "ragged.csv").string() + out, "ragged.csv:3"},
      {"learn --demos " + (d / "nan.csv").string() + out, "nan.csv:3"},
      {"learn --demos " + (d / "one.csv").string() + out, "only one sample"},
      {"learn --demos " + (d / "missing.csv").string() + out, "cannot open"},
      {"learn --demos " + (d / "ragged.csv").string() + " --components 0" + out, "components"},
      {"gmr --model " + (d / "bad.json").string() + " --times 0:1:3" + out, "malformed JSON"},
      {"gmr --model " + (d / "nofile.json").string() + " --times 0:1:3" + out, "nofile.json"},
      {"gmr --model " + (d / "bad.json").string() + " --times 0:1" + out, "a:b:n"},
      {"reproduce --start-index 99", "out of range"},
      {"reproduce --start=0.1,0.2", "expected 4 joint values"},
      {"reproduce --start=0.1,0.2,nan,0", "not finite"},
      {"reproduce --start=3,0,0,0", "outside the joint limits"},
      {"adapt --method nope --start-index 3 --seed 1",
       "unknown method 'nope'; valid: ds-only, nac"},
      {"adapt --method nac --set alpha=1 --start-index 3 --seed 1", "valid: alpha_learn"},
      {"adapt --method nac --set alpha_learn --start-index 3 --seed 1", "key=value"},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << " printed numbers: " << r.out;
  }
}

TEST(Cli, NumberFlagsOutOfRangeSayTheIntervalBriefly) {
  // Each range error names the flag, the interval as every other option writes it ("[1, inf)")
  // and the text given; never the 300-digit limits of a numeric type.
  struct Case {
    std::string args, expect;
  };
  const std::string tmp = tempDir("ranges").string();
  const Case cases[] = {
      {"adapt --method ds-only --start-index 3 --seed 1 --budget 0",
       "--budget: expected an integer in [1, inf), got '0'"},
      {"adapt --method ds-only --start-index 3 --seed 1 --budget 1.5",
       "--budget: expected an integer in [1, inf), got '1.5'"},
      {"adapt --method ds-only --start-index 3 --seed 1 --rollouts -1",
       "--rollouts: expected an integer in [0, inf), got '-1'"},
      {"adapt --method ds-only --start-index 3 --seed 1 --max-time -1",
       "--max-time: expected a number in [0, inf) (s), got '-1'"},
      {"adapt --method ds-only --start-index 3 --seed 1 --max-time nan",
       "--max-time: expected a number in [0, inf) (s), got 'nan'"},
      {"evaluate --start-index 3 --jobs 0", "--jobs: expected an integer in [1, 256], got '0'"},
      {"evaluate --start-index 3 --jobs 1e10",
       "--jobs: expected an integer in [1, 256], got '1e10'"},
      {"problem --bound-radius -1 --out " + tmp + "/p.json",
       "--bound-radius: expected a number in (0, inf) (rad/s), got '-1'"},
      {"problem --bound-radius 0 --out " + tmp + "/p.json",
       "--bound-radius: expected a number in (0, inf) (rad/s), got '0'"},
      {"demos --count 0 --out " + tmp + "/d.csv",
       "--count: expected an integer in [1, 100000], got '0'"},
      {"learn --demos x.csv --out m.json --components 1001",
       "--components: expected an integer in [1, 1000], got '1001'"},
      {"learn --demos x.csv --out m.json --regularization -0.1",
       "--regularization: expected a number in [0, inf), got '-0.1'"},
      {"learn --demos x.csv --out m.json --duration abc",
       "--duration: expected a number in [0, inf) (s), got 'abc'"},
      // In the interval but too large for the flag's int.
      {"learn --demos x.csv --out m.json --samples 1e10",
       "--samples: expected an integer in [0, inf) that fits the flag, got '1e10'"},
      {"experiment --out " + tmp + "/e --jobs 2000",
       "--jobs: expected an integer in [0, 1024], got '2000'"},
  };
  // The longest run of digits in a text (no std::regex: GCC 12's <regex> trips
  // -Wmaybe-uninitialized under the asan preset's -Werror).
  auto longestDigitRun = [](const std::string& text) {
    size_t longest = 0, run = 0;
    for (const char ch : text) {
      run = (ch >= '0' && ch <= '9') ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    return longest;
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_LT(longestDigitRun(r.err), 7u) << c.args << "\nstderr: " << r.err;
    EXPECT_LT(r.err.size(), 200u) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args << " printed: " << r.out;
  }
  // A whole number written with an exponent is an integer: taken, as the option tables take it.
  const Result ok = run("adapt --method ds-only --start-index 3 --seed 1 --budget 2e3");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(nlohmann::json::parse(ok.out)["method"], "ds-only");
}

TEST(Cli, AdaptPrintsTheSummaryAndWritesLogAndTrajectory) {
  const fs::path d = tempDir("adapt");
  const Result r = run("adapt --method nac --start-index 15 --seed 2 --log " +
                       (d / "log.csv").string() + " --out " + (d / "traj.csv").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"method", "status", "success", "trials", "rollouts", "wall_time_s",
                          "final_distance", "min_clearance", "reward", "seed", "options"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["method"], "nac");
  EXPECT_EQ(j["seed"], 2);
  EXPECT_TRUE(j["success"].get<bool>());
  std::ifstream log(d / "log.csv");
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "trial,reward,final_distance,collided,success");
  long rows = 0;
  while (std::getline(log, line)) ++rows;
  EXPECT_EQ(rows, j["trials"].get<long>());
  EXPECT_TRUE(fs::exists(d / "traj.csv"));
  // Same seed, same numbers.
  const Result again = run("adapt --method nac --start-index 15 --seed 2");
  const auto k = nlohmann::json::parse(again.out);
  EXPECT_EQ(k["trials"], j["trials"]);
  EXPECT_EQ(k["reward"], j["reward"]);
}

TEST(Cli, AdaptWarmStartedFromItsOwnMeansSucceedsInOneTrial) {
  const fs::path d = tempDir("warm");
  const Result cold = run("adapt --method cmaes --start-index 4 --seed 3 --budget 500");
  ASSERT_EQ(cold.code, 0) << cold.err;
  const auto c = nlohmann::json::parse(cold.out);
  ASSERT_TRUE(c["success"].get<bool>());
  ASSERT_GT(c["trials"].get<long>(), 1);
  ASSERT_EQ(c["means"].size(), 24u);  // 6 Gaussians x 4 joints
  write(d / "means.json", cold.out);
  const Result warm =
      run("adapt --method cmaes --start-index 4 --seed 3 --budget 500 "
          "--warm-start " +
          (d / "means.json").string());
  ASSERT_EQ(warm.code, 0) << warm.err;
  const auto w = nlohmann::json::parse(warm.out);
  EXPECT_TRUE(w["success"].get<bool>());
  EXPECT_EQ(w["trials"], 1);
  EXPECT_EQ(w["properties"]["warm_start_proposal_success"], 1.0);
  // A file without means, or means of the wrong size: a clear error.
  write(d / "bad.json", "{\"means\": [1, 2]}");
  const Result bad = run("adapt --method cmaes --start-index 4 --seed 3 --warm-start " +
                         (d / "bad.json").string());
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("expected 24 values"), std::string::npos) << bad.err;
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* c : {"demos", "learn", "gmr", "reproduce", "check", "scene", "adapt", "problem",
                        "evaluate", "experiment", "report", "suite generate", "suite transfer"}) {
    const Result r = run(std::string(c) + " --help");
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
}

}  // namespace
