// `imitate problem` and `imitate evaluate`: an outside optimiser's view of the Problem.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;
const std::string kBin = IMITATE_BINARY_DIR "/experiments/imitate";

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(::testing::TempDir()) / ("imitate_pio_" + name);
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

std::vector<nlohmann::json> lines(const fs::path& p) {
  std::vector<nlohmann::json> v;
  std::ifstream in(p);
  std::string l;
  while (std::getline(in, l)) v.push_back(nlohmann::json::parse(l));
  return v;
}

struct Fixture {
  fs::path dir;
  nlohmann::json problem;
  explicit Fixture(const std::string& name) : dir(tempDir(name)) {
    EXPECT_EQ(
        sh(kBin + " problem --start-index 5 --out " + (dir / "p.json").string() + " >/dev/null"),
        0);
    problem = nlohmann::json::parse(slurp(dir / "p.json"));
  }
  std::vector<double> initial() const {
    return problem["parameters"]["initial"].get<std::vector<double>>();
  }
};

TEST(ProblemIo, DescribesLayoutBoundsCovarianceAndHash) {
  Fixture f("describe");
  const auto& p = f.problem["parameters"];
  EXPECT_EQ(p["count"], 24);
  EXPECT_EQ(p["names"][0], "mu_0_q0");
  EXPECT_EQ(p["names"][5], "mu_1_q1");
  const auto init = f.initial(), lo = p["lower"].get<std::vector<double>>();
  for (size_t i = 0; i < init.size(); ++i) EXPECT_DOUBLE_EQ(init[i] - lo[i], 1.0);
  EXPECT_EQ(p["exploration_covariance"].size(), 6u);
  EXPECT_EQ(f.problem["hash"].get<std::string>().size(), 16u);
  // The same flags give the same hash; another start another one.
  ASSERT_EQ(
      sh(kBin + " problem --start-index 5 --out " + (f.dir / "q.json").string() + " >/dev/null"),
      0);
  ASSERT_EQ(
      sh(kBin + " problem --start-index 6 --out " + (f.dir / "r.json").string() + " >/dev/null"),
      0);
  EXPECT_EQ(nlohmann::json::parse(slurp(f.dir / "q.json"))["hash"], f.problem["hash"]);
  EXPECT_NE(nlohmann::json::parse(slurp(f.dir / "r.json"))["hash"], f.problem["hash"]);
  // An edited file is refused.
  auto edited = f.problem;
  edited["start"][0] = 0.01;
  std::ofstream(f.dir / "edited.json") << edited.dump();
  EXPECT_NE(sh("echo '[]' | " + kBin + " evaluate --problem " + (f.dir / "edited.json").string() +
               " >/dev/null 2>" + (f.dir / "err").string()),
            0);
  EXPECT_NE(slurp(f.dir / "err").find("hash"), std::string::npos);
}

TEST(ProblemIo, EvaluateOfTheInitialMeansEqualsReproduce) {
  Fixture f("equal");
  std::ofstream(f.dir / "in.jsonl") << nlohmann::json(f.initial()).dump() << "\n";
  ASSERT_EQ(sh(kBin + " evaluate --problem " + (f.dir / "p.json").string() + " <" +
               (f.dir / "in.jsonl").string() + " >" + (f.dir / "out.jsonl").string()),
            0);
  ASSERT_EQ(sh(kBin + " reproduce --start-index 5 >" + (f.dir / "rep.json").string()), 0);
  const auto e = lines(f.dir / "out.jsonl").at(0);
  const auto r = nlohmann::json::parse(slurp(f.dir / "rep.json"));
  EXPECT_EQ(e["reward"], r["reward"]);  // bit for bit
  EXPECT_EQ(e["final_distance"], r["final_distance"]);
  EXPECT_EQ(e["collided"], r["collided"]);
  EXPECT_EQ(e["success"], r["success"]);
}

TEST(ProblemIo, OrderEqualityUnderJobsAndErrorsDoNotStopTheStream) {
  Fixture f("order");
  const auto init = f.initial();
  std::ofstream in(f.dir / "in.jsonl");
  for (int i = 0; i < 40; ++i) {
    auto x = init;
    for (size_t j = 0; j < x.size(); ++j) x[j] += 0.01 * std::sin(1.3 * i + j);
    if (i == 7) in << "not json\n";
    if (i == 11) in << "[1, 2, 3]\n";
    if (i == 13) in << "{\"id\": \"x\", \"params\": [1, \"a\"]}\n";
    in << nlohmann::json({{"id", i}, {"params", x}}).dump() << "\n";
  }
  in.close();
  for (int jobs : {1, 2}) {
    ASSERT_EQ(sh(kBin + " evaluate --start-index 5 --jobs " + std::to_string(jobs) + " <" +
                 (f.dir / "in.jsonl").string() + " >" +
                 (f.dir / ("out" + std::to_string(jobs))).string()),
              0);
  }
  const auto a = lines(f.dir / "out1"), b = lines(f.dir / "out2");
  ASSERT_EQ(a.size(), 43u);
  EXPECT_EQ(a, b);
  int errors = 0, next_id = 0;
  for (const auto& l : a) {
    if (l.contains("error")) {
      ++errors;
      continue;
    }
    EXPECT_EQ(l["id"], next_id++);  // input order
  }
  EXPECT_EQ(errors, 3);
  EXPECT_EQ(next_id, 40);
  EXPECT_NE(a[12]["error"].get<std::string>().find("expected 24"), std::string::npos) << a[12];
}

TEST(ProblemIo, ALineThatIsNotUtf8GetsAnErrorAnswerAndTheStreamGoesOn) {
  // Bytes 0xff 0xfe can never occur in UTF-8. Inside a string value, inside the id, outside any
  // string and after a valid two-byte character, each line must get an error object naming it
  // (valid JSON text itself), and the line after them its answer, under one worker and several.
  Fixture f("utf8");
  const std::string bad = "\xff\xfe";
  const std::string good = nlohmann::json({{"id", "ok"}, {"params", f.initial()}}).dump();
  std::ofstream(f.dir / "in.jsonl", std::ios::binary)
      << "{\"id\": 1, \"params\": [1, 2], \"note\": \"a" << bad << "b\"}\n"
      << "{\"id\": \"x" << bad << "\", \"params\": [1, 2]}\n"
      << "[0.1, " << bad << "]\n"
      << "{\"id\": \"\u00e9" << bad << "\"}\n"  // valid UTF-8 (e acute) before the bad bytes
      << good << "\n";
  for (int jobs : {1, 3}) {
    const fs::path out = f.dir / ("out" + std::to_string(jobs));
    ASSERT_EQ(
        sh(kBin + " evaluate --start-index 5 --jobs " + std::to_string(jobs) + " <" +
           (f.dir / "in.jsonl").string() + " >" + out.string() + " 2>" + (f.dir / "err").string()),
        0)
        << "jobs " << jobs << ": " << slurp(f.dir / "err");
    const auto a = lines(out);  // parse() throws on text that is not valid UTF-8 JSON
    ASSERT_EQ(a.size(), 5u) << "jobs " << jobs;
    for (int i = 0; i < 4; ++i) {
      ASSERT_TRUE(a[i].contains("error")) << a[i];
      EXPECT_EQ(a[i]["line"], i + 1) << a[i];
      EXPECT_TRUE(a[i]["id"].is_null()) << a[i];  // the line did not parse: no id to echo
      const std::string msg = a[i]["error"].get<std::string>();
      EXPECT_NE(msg.find("malformed JSON"), std::string::npos) << msg;
      // The bad byte is quoted as text, \xff; in a string the parser says why.
      EXPECT_NE(msg.find("\\xff"), std::string::npos) << msg;
      if (i != 2) {
        EXPECT_NE(msg.find("UTF-8"), std::string::npos) << msg;
      }
      if (i == 3) {
        EXPECT_NE(msg.find("\u00e9\\xff"), std::string::npos) << msg;  // the valid char kept
      }
    }
    EXPECT_FALSE(a[4].contains("error")) << a[4];
    EXPECT_EQ(a[4]["id"], "ok");
    EXPECT_TRUE(a[4]["success"].is_boolean());
    EXPECT_TRUE(a[4]["reward"].is_number());
  }
}

TEST(ProblemIo, AskTellOverAPipeGetsEachAnswerBeforeTheNextQuestion) {
  // The answer to line 1 must arrive while stdin is still open: the writer holds the FIFO open
  // for 60 s after the first line, and we wait up to 30 s (slow under sanitizers) for the answer.
  Fixture f("asktell");
  const fs::path fifo = f.dir / "fifo";
  ASSERT_EQ(sh("mkfifo " + fifo.string()), 0);
  const std::string out = (f.dir / "out").string(), count = (f.dir / "count").string();
  const std::string cmd = "( echo '" + nlohmann::json(f.initial()).dump() +
                          "'; exec sleep 60 ) > " + fifo.string() + " & W=$!; " + kBin +
                          " evaluate --start-index 5 -j 2 < " + fifo.string() + " > " + out +
                          " & E=$!; for i in $(seq 1 300); do [ -s " + out +
                          " ] && break; sleep 0.1; done; kill -0 $W && wc -l < " + out + " > " +
                          count + "; kill $W $E 2>/dev/null; wait";
  sh(cmd);
  ASSERT_TRUE(fs::exists(count)) << "the writer had closed stdin before the answer came";
  EXPECT_EQ(std::stoi(slurp(count)), 1);
}

}  // namespace
