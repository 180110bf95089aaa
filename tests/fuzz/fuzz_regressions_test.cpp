// Replays fuzz/corpus/<target>/ and fuzz/regressions/<target>/ through the same entry points as
// the libFuzzer harnesses: each input must be accepted or rejected with InputError (whose
// message is not empty), never another exception; a crash or a sanitizer report fails the test
// binary, a hang its ctest timeout. Each input is also timed.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "entry_points.hpp"
#include "imitate/core/error.hpp"

namespace imitate::fuzz {
// gtest names the parameter in test listings by this (not by its bytes, which hold addresses).
void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }
}  // namespace imitate::fuzz

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs(const std::string& kind, const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(IMITATE_SOURCE_DIR) / "fuzz" / kind / target;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class FuzzInputs : public ::testing::TestWithParam<imitate::fuzz::Target> {};

TEST_P(FuzzInputs, AcceptedOrRejectedWithInputError) {
  const auto& target = GetParam();
  const auto corpus = inputs("corpus", target.name);
  ASSERT_FALSE(corpus.empty()) << "no seed corpus in fuzz/corpus/" << target.name;
  auto files = corpus;
  const auto regressions = inputs("regressions", target.name);
  files.insert(files.end(), regressions.begin(), regressions.end());
  int accepted = 0;
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const std::string text = readAll(f);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      target.run(text);
      ++accepted;
    } catch (const imitate::InputError& e) {
      EXPECT_STRNE(e.what(), "");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << typeid(e).name() << ": " << e.what();
    } catch (...) {
      ADD_FAILURE() << "a non-std exception";
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(s, 20.0) << "took " << s << " s";
  }
  // The seeds are real inputs: at least one of them must parse.
  EXPECT_GT(accepted, 0);
}

INSTANTIATE_TEST_SUITE_P(Parsers, FuzzInputs, ::testing::ValuesIn(imitate::fuzz::targets()),
                         [](const ::testing::TestParamInfo<imitate::fuzz::Target>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
