// The experiment runner: records independent of --jobs, resume after SIGKILL and after a torn
// last line, clean SIGINT, and MPI equal to the single-process run.
#include "imitate/experiments/runner.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "imitate/core/error.hpp"
#include "imitate/experiments/record.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
const std::string kBin = IMITATE_BINARY_DIR "/experiments/imitate";

const char* kSpec = R"(name: runner-test
starts: {indices: [9, 15, 21]}
runs: 2
budget: {trials: 300}
seed: 3
methods: [ds-only, nac]
)";

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("imitate_runner_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Cell records by key, with the timing fields removed.
std::map<std::string, json> records(const fs::path& dir) {
  std::map<std::string, json> out;
  for (const auto& line : readResults((dir / "results.jsonl").string()).records) {
    json j = json::parse(line.text);
    for (auto it = j.begin(); it != j.end();) {
      if (isTimingField(it.key()))
        it = j.erase(it);
      else
        ++it;
    }
    out[j["key"].get<std::string>()] = j;
  }
  return out;
}

long lineCount(const fs::path& p) {
  std::ifstream in(p);
  std::string l;
  long n = 0;
  while (std::getline(in, l)) ++n;
  return n;
}

int sh(const std::string& cmd) {
  const int s = std::system(cmd.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

TEST(Runner, RecordsDoNotDependOnJobs) {
  const ExperimentSpec spec = parseExperimentSpec(kSpec, "runner-test");
  const fs::path a = tempDir("jobs1"), b = tempDir("jobs2");
  RunnerOptions o;
  o.progress = false;
  o.out_dir = a.string();
  o.jobs = 1;
  const RunOutcome ra = runExperiment(spec, o);
  o.out_dir = b.string();
  o.jobs = 2;
  const RunOutcome rb = runExperiment(spec, o);
  EXPECT_EQ(ra.cells_total, 12);
  EXPECT_EQ(ra.cells_run, 12);
  EXPECT_EQ(rb.cells_run, 12);
  const auto ja = records(a), jb = records(b);
  ASSERT_EQ(ja.size(), 12u);
  EXPECT_EQ(ja, jb);
  // Methods meet the same seeds at the same (start, run).
  std::set<std::uint64_t> seeds;
  for (const auto& [k, j] : ja) seeds.insert(j["seed"].get<std::uint64_t>());
  EXPECT_EQ(seeds.size(), 6u);
  // A second run into the same directory without --resume refuses to touch the results.
  EXPECT_THROW(runExperiment(spec, o), InputError);
}

TEST(Runner, ResumeAfterSigkillAndATornLineGivesTheSameRecords) {
  const fs::path ref = tempDir("ref"), dir = tempDir("killed");
  std::ofstream(dir / "spec.yaml") << kSpec;
  const std::string spec = (dir / "spec.yaml").string();
  ASSERT_EQ(sh(kBin + " experiment --config " + spec + " --out " + ref.string() +
               " --jobs 1 --no-report 2>/dev/null"),
            0);
  // Start, wait until some cells are written, SIGKILL.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(kBin.c_str(), kBin.c_str(), "experiment", "--config", spec.c_str(), "--out",
          dir.string().c_str(), "--jobs", "1", "--no-report", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lineCount(dir / "results.jsonl") < 4 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const long written = lineCount(dir / "results.jsonl");
  ASSERT_GE(written, 4);
  ASSERT_LT(written, 13) << "the run finished before it could be killed";
  // A killed write: half a record with no newline.
  {
    std::ofstream out(dir / "results.jsonl", std::ios::app);
    out << R"({"type":"cell","key":"nac|{}|21|2","method":"nac","tri)";
  }
  ASSERT_EQ(sh(kBin + " experiment --config " + spec + " --out " + dir.string() +
               " --resume --jobs 2 --no-report 2>" + (dir / "err").string()),
            0);
  std::ifstream err(dir / "err");
  std::stringstream es;
  es << err.rdbuf();
  EXPECT_NE(es.str().find("dropped 1 torn"), std::string::npos) << es.str();
  EXPECT_EQ(records(dir), records(ref));
  EXPECT_EQ(lineCount(dir / "results.jsonl"), 13);  // header + 12 cells, nothing twice
}

TEST(Runner, ResumeRefusesALineThatIsNotJsonNamingIt) {
  // Only a torn last line is a killed write; a bad line before it is reported, not repaired.
  const fs::path dir = tempDir("badline");
  std::ofstream(dir / "spec.yaml") << kSpec;
  const std::string spec = (dir / "spec.yaml").string();
  const std::string lines = "this is not JSON\n{\"type\":\"note\"}\n";
  std::ofstream(dir / "results.jsonl") << lines;
  EXPECT_NE(sh(kBin + " experiment --config " + spec + " --out " + dir.string() +
               " --resume --jobs 1 --no-report 2>" + (dir / "err").string()),
            0);
  std::ifstream err(dir / "err");
  std::stringstream es;
  es << err.rdbuf();
  EXPECT_NE(es.str().find("results.jsonl:1: not valid JSON"), std::string::npos) << es.str();
  std::ifstream in(dir / "results.jsonl");
  std::stringstream kept;
  kept << in.rdbuf();
  EXPECT_EQ(kept.str(), lines);  // left as it was
}

TEST(Runner, SigintStopsCleanlyAndResumes) {
  const fs::path dir = tempDir("sigint"), ref = tempDir("sigint_ref");
  std::ofstream(dir / "spec.yaml") << std::string(kSpec) + "";
  const std::string spec = (dir / "spec.yaml").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(kBin.c_str(), kBin.c_str(), "experiment", "--config", spec.c_str(), "--out",
          dir.string().c_str(), "--jobs", "1", "--no-report", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lineCount(dir / "results.jsonl") < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  EXPECT_TRUE(code == 130 || code == 0) << code;  // 0 only if it had just finished
  // Every line on disk is whole.
  const StoredResults st = readResults((dir / "results.jsonl").string());
  EXPECT_EQ(st.droppedLines(), 0);
  ASSERT_EQ(sh(kBin + " experiment --config " + spec + " --out " + dir.string() +
               " --resume --no-report 2>/dev/null"),
            0);
  ASSERT_EQ(sh(kBin + " experiment --config " + spec + " --out " + ref.string() +
               " --no-report 2>/dev/null"),
            0);
  EXPECT_EQ(records(dir), records(ref));
}

TEST(Runner, MpiEqualsTheSingleProcessRun) {
  if (sh("command -v mpirun >/dev/null") != 0) GTEST_SKIP() << "mpirun not installed";
  const fs::path dir = tempDir("mpi"), ref = tempDir("mpi_ref");
  std::ofstream(dir / "spec.yaml") << kSpec;
  const std::string spec = (dir / "spec.yaml").string();
  // LeakSanitizer (in the asan preset) reports OpenMPI's own allocations from dlopen'ed
  // components that no suppression can name; leaks are checked everywhere else.
  ASSERT_EQ(sh("ASAN_OPTIONS=detect_leaks=0 mpirun --allow-run-as-root --oversubscribe -np 2 " +
               kBin + " experiment --mpi --config " + spec + " --out " + dir.string() +
               " --no-report >/dev/null 2>" + (dir / "err").string()),
            0)
      << std::ifstream(dir / "err").rdbuf();
  ASSERT_EQ(sh(kBin + " experiment --config " + spec + " --out " + ref.string() +
               " --no-report 2>/dev/null"),
            0);
  EXPECT_EQ(records(dir), records(ref));
  const json header = json::parse(readResults((dir / "results.jsonl").string()).header);
  EXPECT_EQ(header["mpi_ranks"], 2);
}

}  // namespace
}  // namespace imitate
