// Tests of the demonstration CSV format, finite differences, time alignment and the GMM training
// data built from them.
#include "imitate/core/demonstrations.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "imitate/core/error.hpp"
#include "imitate/core/random.hpp"

namespace imitate {
namespace {

using ::testing::HasSubstr;

std::string tempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info->name();  // parameterised names hold a '/'
  for (char& c : test)
    if (c == '/') c = '_';
  return ::testing::TempDir() + "imitate_demos_" + test + "_" + name;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

// A demo set of awkward doubles: tiny, huge, negative, non-terminating in decimal.
DemoSet randomSet(std::uint64_t seed) {
  Rng rng(seed);
  DemoSet set;
  set.names = {"q0", "q1", "q2"};
  const int ids[3] = {3, 0, 17};  // not sorted, not dense: ids must survive as written
  for (int id : ids) {
    Demonstration d;
    d.id = id;
    const int m = 5 + static_cast<int>(rng.uniform() * 20);
    d.t.resize(m);
    d.x.resize(3, m);
    double t = rng.uniform(-1.0, 1.0);
    for (int j = 0; j < m; ++j) {
      t += 1e-3 + rng.uniform() * 0.1 / 3.0;
      d.t[j] = t;
      d.x(0, j) = rng.normal() / 3.0;
      d.x(1, j) = std::ldexp(rng.uniform(0.5, 1.0), static_cast<int>(rng.uniform(-300, 300)));
      d.x(2, j) = -rng.uniform() * 1e7 - 0.1;
    }
    set.demos.push_back(d);
  }
  set.demos[1].x(0, 0) = 0.0;
  set.demos[1].x(0, 1) = -0.0;
  set.demos[1].x(1, 2) = 2.2250738585072014e-308;  // smallest normal double
  set.demos[1].x(1, 3) = 1.7976931348623157e308;   // largest double
  return set;
}

TEST(DemoCsv, WriteReadRoundTripIsBitExact) {
  const DemoSet set = randomSet(5);
  const std::string path = tempPath("roundtrip.csv");
  writeDemoCsv(set, path);
  const DemoSet back = readDemoCsv(path);
  ASSERT_EQ(back.names, set.names);
  ASSERT_EQ(back.demos.size(), set.demos.size());
  for (size_t i = 0; i < set.demos.size(); ++i) {
    const auto& a = set.demos[i];
    const auto& b = back.demos[i];
    EXPECT_EQ(a.id, b.id);
    ASSERT_EQ(a.samples(), b.samples());
    for (int j = 0; j < a.samples(); ++j) {
      EXPECT_EQ(a.t[j], b.t[j]) << "demo " << i << " sample " << j;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(a.x(k, j), b.x(k, j)) << i << " " << j << " " << k;
    }
  }
  // The stream overload writes the same text.
  std::ostringstream s;
  writeDemoCsv(set, s);
  std::ifstream in(path);
  std::stringstream file;
  file << in.rdbuf();
  EXPECT_EQ(s.str(), file.str());
}

// EXPECTED TO FAIL with core as of this writing: writeDemoCsv writes a subnormal value as
// 4.9406564584124654e-324 and readDemoCsv rejects its own output as "not a number", because
// parseNumber (core/src/demonstrations.cpp) treats errno == ERANGE as an error, and glibc's
// strtod sets ERANGE on underflow too. Overflow already gives inf, caught by the finiteness check.
TEST(DemoCsv, RoundTripKeepsSubnormals) {
  DemoSet set;
  set.names = {"a"};
  Demonstration d;
  d.t = Eigen::Vector3d(0.0, 1.0, 2.0);
  d.x = Eigen::RowVector3d(5e-324, -1e-310, 1.0);
  set.demos = {d};
  std::stringstream s;
  writeDemoCsv(set, s);
  DemoSet back;
  ASSERT_NO_THROW(back = parseDemoCsv(s, "subnormal")) << s.str();
  EXPECT_EQ(back.demos[0].x(0, 0), 5e-324);
  EXPECT_EQ(back.demos[0].x(0, 1), -1e-310);
}

TEST(DemoCsv, ParsesTheDocumentedFormat) {
  std::istringstream in(
      "demo,t,x0,x1\r\n"
      "\n"
      "0, 0.0 ,1,2\n"
      "0,0.5,3,4\n"
      "\n"
      "1,0.0,5,6\n"
      "1,1.0,7,8\n"
      "1,2.0,9,1e1\n");
  const DemoSet set = parseDemoCsv(in, "inline");
  ASSERT_EQ(set.dim(), 2);
  EXPECT_EQ(set.names[1], "x1");
  ASSERT_EQ(set.demos.size(), 2u);
  EXPECT_EQ(set.demos[0].samples(), 2);
  EXPECT_EQ(set.demos[1].samples(), 3);
  EXPECT_EQ(set.demos[1].x(1, 2), 10.0);
  EXPECT_EQ(set.demos[0].x(0, 1), 3.0);
  EXPECT_EQ(set.totalSamples(), 5);
  EXPECT_DOUBLE_EQ(set.demos[1].duration(), 2.0);
}

// Every bad input names the file and the line.
struct BadCase {
  const char* label;
  const char* text;
  int line;            // the line the message must name
  const char* detail;  // a word the message must contain
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.label; }

class BadDemoCsv : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadDemoCsv, ThrowsInputErrorNamingFileAndLine) {
  const BadCase& c = GetParam();
  const std::string path = writeFile(std::string(c.label) + ".csv", c.text);
  try {
    readDemoCsv(path);
    FAIL() << "expected InputError for " << c.label;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":" + std::to_string(c.line) + ":")) << c.label;
    EXPECT_THAT(e.what(), HasSubstr(c.detail)) << c.label;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadDemoCsv,
    ::testing::Values(BadCase{"ragged", "demo,t,a,b\n0,0,1,2\n0,1,1\n", 3, "fields"},
                      BadCase{"ragged_long", "demo,t,a\n0,0,1\n0,1,1,9\n", 3, "fields"},
                      BadCase{"non_numeric", "demo,t,a\n0,0,1\n0,1,abc\n", 3, "'a'"},
                      BadCase{"trailing_garbage", "demo,t,a\n0,0,1\n0,1,1.5x\n", 3, "not a number"},
                      BadCase{"empty_field", "demo,t,a\n0,0,1\n0,1,\n", 3, "empty"},
                      BadCase{"nan", "demo,t,a\n0,0,1\n0,1,nan\n0,2,1\n", 3, "not finite"},
                      BadCase{"inf", "demo,t,a\n0,0,1\n0,1,2\n0,2,-inf\n", 4, "not finite"},
                      BadCase{"inf_time", "demo,t,a\n0,0,1\n0,inf,2\n", 3, "not finite"},
                      BadCase{"overflow", "demo,t,a\n0,0,1\n0,1,1e999\n", 3, "'a'"},
                      BadCase{"one_sample", "demo,t,a\n0,0,1\n0,1,2\n1,0,3\n", 4, "one sample"},
                      BadCase{"non_increasing", "demo,t,a\n0,0,1\n0,1,2\n0,1,3\n", 4, "increase"},
                      BadCase{"decreasing", "demo,t,a\n0,0,1\n0,1,2\n0,0.5,3\n", 4, "increase"},
                      BadCase{"non_contiguous", "demo,t,a\n0,0,1\n0,1,2\n1,0,3\n1,1,4\n0,2,5\n", 6,
                              "contiguous"},
                      BadCase{"fractional_id", "demo,t,a\n0.5,0,1\n0.5,1,2\n", 2, "integer"},
                      BadCase{"missing_header", "0,0,1\n0,1,2\n", 1, "header"},
                      BadCase{"wrong_header", "id,time,a\n0,0,1\n0,1,2\n", 1, "header"},
                      BadCase{"header_without_signal", "demo,t\n0,0\n0,1\n", 1, "header"},
                      BadCase{"header_after_blank_lines", "\n\n0,0,1\n0,1,2\n", 3, "header"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.label); });

TEST(DemoCsv, EmptyFileNamesTheFile) {
  for (const char* text : {"", "\n\n  \n"}) {
    const std::string path = writeFile(text[0] ? "blank.csv" : "empty.csv", text);
    try {
      readDemoCsv(path);
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      // No line to name: the file has none with content.
      EXPECT_THAT(e.what(), HasSubstr(path));
      EXPECT_THAT(e.what(), HasSubstr("empty"));
    }
  }
}

TEST(DemoCsv, HeaderOnlyAndMissingFileThrow) {
  const std::string path = writeFile("header_only.csv", "demo,t,a\n");
  EXPECT_THROW(readDemoCsv(path), InputError);
  try {
    readDemoCsv(path);
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  const std::string missing = tempPath("does_not_exist.csv");
  try {
    readDemoCsv(missing);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing));
  }
}

TEST(DemoSet, ValidateRejectsBadSetsBuiltInMemory) {
  DemoSet set;
  set.names = {"a"};
  Demonstration d;
  d.t = Eigen::Vector3d(0, 1, 2);
  d.x = Eigen::RowVector3d(1, 2, 3);
  set.demos = {d};
  EXPECT_NO_THROW(set.validate());
  set.demos[0].x(0, 1) = std::nan("");
  EXPECT_THROW(set.validate("mem"), InputError);
  set.demos[0].x(0, 1) = 2;
  set.demos[0].t[2] = 1;
  EXPECT_THROW(set.validate("mem"), InputError);
  set.demos[0].t[2] = 2;
  set.demos[0].x.resize(2, 3);
  set.demos[0].x.setZero();
  EXPECT_THROW(set.validate("mem"), InputError);
  EXPECT_THROW(DemoSet{}.validate(), InputError);
}

// ---- finiteDifference ----

TEST(FiniteDifference, ExactForQuadraticsOnANonUniformGrid) {
  Rng rng(8);
  const int m = 40;
  Eigen::VectorXd t(m);
  t[0] = -0.3;
  for (int j = 1; j < m; ++j) t[j] = t[j - 1] + 0.01 + 0.2 * rng.uniform();
  // Three signals: x_k = a_k + b_k t + c_k t^2.
  const Eigen::Vector3d a(1.0, -2.0, 0.5), b(0.3, 4.0, -1.0), c(2.0, -0.7, 0.0);
  Eigen::MatrixXd x(3, m), v(3, m);
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < 3; ++k) {
      x(k, j) = a[k] + b[k] * t[j] + c[k] * t[j] * t[j];
      v(k, j) = b[k] + 2 * c[k] * t[j];
    }
  const Eigen::MatrixXd fd = finiteDifference(t, x);
  ASSERT_EQ(fd.rows(), 3);
  ASSERT_EQ(fd.cols(), m);
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(fd(k, j), v(k, j), 1e-9 * (1 + std::abs(v(k, j)))) << "sample " << j;
}

TEST(FiniteDifference, ThreeSamplesAndTwoSamples) {
  // Three samples: the end formulas are the quadratic's derivative too.
  const Eigen::Vector3d t(0.0, 0.1, 0.4);
  Eigen::MatrixXd x(1, 3);
  for (int j = 0; j < 3; ++j) x(0, j) = 3 * t[j] * t[j] - t[j];
  const Eigen::MatrixXd fd = finiteDifference(t, x);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(fd(0, j), 6 * t[j] - 1, 1e-12);
  // Two samples: both get the slope.
  const Eigen::Vector2d t2(1.0, 1.5);
  Eigen::MatrixXd x2(2, 2);
  x2 << 0.0, 1.0, 2.0, 1.0;
  const Eigen::MatrixXd fd2 = finiteDifference(t2, x2);
  EXPECT_NEAR(fd2(0, 0), 2.0, 1e-12);
  EXPECT_NEAR(fd2(0, 1), 2.0, 1e-12);
  EXPECT_NEAR(fd2(1, 0), -2.0, 1e-12);
  EXPECT_NEAR(fd2(1, 1), -2.0, 1e-12);
}

TEST(FiniteDifference, RejectsMisuse) {
  EXPECT_THROW(finiteDifference(Eigen::VectorXd::Zero(1), Eigen::MatrixXd::Zero(1, 1)),
               std::invalid_argument);
  EXPECT_THROW(finiteDifference(Eigen::VectorXd::LinSpaced(3, 0, 1), Eigen::MatrixXd::Zero(1, 4)),
               std::invalid_argument);
}

// ---- alignToDuration ----

TEST(AlignToDuration, EndpointsDurationAndLinearInterpolation) {
  Rng rng(9);
  Demonstration d;
  d.id = 4;
  const int m = 30;
  d.t.resize(m);
  d.x.resize(2, m);
  d.t[0] = 2.0;
  for (int j = 1; j < m; ++j) d.t[j] = d.t[j - 1] + 0.02 + 0.1 * rng.uniform();
  // A signal linear in time is reproduced exactly by linear interpolation.
  for (int j = 0; j < m; ++j) {
    d.x(0, j) = 1.5 - 0.25 * d.t[j];
    d.x(1, j) = rng.normal();
  }
  const double T = 3.7;
  const int samples = 57;
  const Demonstration a = alignToDuration(d, T, samples);
  EXPECT_EQ(a.id, 4);
  ASSERT_EQ(a.samples(), samples);
  EXPECT_EQ(a.t[0], 0.0);
  EXPECT_DOUBLE_EQ(a.t[samples - 1], T);
  EXPECT_DOUBLE_EQ(a.duration(), T);
  for (int j = 1; j < samples; ++j) EXPECT_NEAR(a.t[j] - a.t[j - 1], T / (samples - 1), 1e-12);
  EXPECT_NEAR((a.x.col(0) - d.x.col(0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((a.x.col(samples - 1) - d.x.col(m - 1)).norm(), 0.0, 1e-12);
  for (int j = 0; j < samples; ++j) {
    const double s = a.t[j] / T;
    const double t_orig = d.t[0] + s * d.duration();
    EXPECT_NEAR(a.x(0, j), 1.5 - 0.25 * t_orig, 1e-12) << j;
  }
  // The noise row stays within the range of the original (interpolation, not extrapolation).
  EXPECT_LE(a.x.row(1).maxCoeff(), d.x.row(1).maxCoeff() + 1e-12);
  EXPECT_GE(a.x.row(1).minCoeff(), d.x.row(1).minCoeff() - 1e-12);
}

TEST(AlignToDuration, IdentityWhenGridMatches) {
  Demonstration d;
  d.t = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
  d.x = Eigen::MatrixXd::Random(3, 11);
  const Demonstration a = alignToDuration(d, 1.0, 11);
  EXPECT_NEAR((a.x - d.x).norm(), 0.0, 1e-12);
}

// ---- velocityTrainingData ----

TEST(VelocityTrainingData, StacksTimeAndVelocityOfAlignedDemos) {
  DemoSet set;
  set.names = {"a", "b"};
  // Two demos of x = (v0 t, v1 t) with different durations: aligned to the mean duration, the
  // velocity scales by the original duration over the common one.
  const double durs[2] = {2.0, 4.0};
  for (int i = 0; i < 2; ++i) {
    Demonstration d;
    d.id = i;
    d.t = Eigen::VectorXd::LinSpaced(21, 0.0, durs[i]);
    d.x.resize(2, 21);
    for (int j = 0; j < 21; ++j) {
      d.x(0, j) = 1.0 * d.t[j];
      d.x(1, j) = -2.0 * d.t[j] + 5.0;
    }
    set.demos.push_back(d);
  }
  double T = 0.0;
  const Eigen::MatrixXd data = velocityTrainingData(set, AlignmentOptions{}, &T);
  EXPECT_DOUBLE_EQ(T, 3.0);
  ASSERT_EQ(data.rows(), 3);
  ASSERT_EQ(data.cols(), 42);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 21; ++j) {
      const int c = 21 * i + j;
      EXPECT_NEAR(data(0, c), 3.0 * j / 20.0, 1e-12);
      EXPECT_NEAR(data(1, c), 1.0 * durs[i] / 3.0, 1e-9);
      EXPECT_NEAR(data(2, c), -2.0 * durs[i] / 3.0, 1e-9);
    }
  AlignmentOptions opt;
  opt.duration = 1.0;
  opt.samples = 5;
  const Eigen::MatrixXd d2 = velocityTrainingData(set, opt, &T);
  EXPECT_DOUBLE_EQ(T, 1.0);
  EXPECT_EQ(d2.cols(), 10);
  EXPECT_NEAR(d2(1, 0), 2.0, 1e-9);
}

}  // namespace
}  // namespace imitate
