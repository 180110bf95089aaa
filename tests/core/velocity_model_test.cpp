// Tests of the velocity model: learning from demonstrations, and the JSON file's round trip and
// error messages.
#include "imitate/core/velocity_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "imitate/core/error.hpp"
#include "imitate/core/gmr.hpp"
#include "imitate/core/synthetic_demonstrator.hpp"

namespace imitate {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

std::string tempPath(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info->name();  // parameterised names hold a '/'
  for (char& c : test)
    if (c == '/') c = '_';
  return ::testing::TempDir() + "imitate_model_" + test + "_" + name;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = tempPath(name);
  std::ofstream out(path);
  out << text;
  return path;
}

// A small hand-made model over [t; v0; v1] with awkward numbers.
VelocityModel handModel() {
  std::vector<Gmm::Component> c(2);
  c[0].prior = 1.0 / 3.0;
  c[0].mean = Eigen::Vector3d(0.1, -0.7, 1.0 / 7.0);
  c[0].covariance = Eigen::Matrix3d{{0.2, 0.01, -0.03}, {0.01, 0.5, 0.1}, {-0.03, 0.1, 0.3}};
  c[1].prior = 2.0 / 3.0;
  c[1].mean = Eigen::Vector3d(2.9, 0.3e-5, -1e3);
  c[1].covariance = Eigen::Matrix3d{{0.4, 0.0, 0.0}, {0.0, 1e-8, 0.0}, {0.0, 0.0, 7.0}};
  VelocityModel m;
  m.duration = 3.0 + 1.0 / 3.0;
  m.names = {"shoulder_pitch", "elbow"};
  m.gmm = Gmm(c);
  return m;
}

// `tol` = 0: bit-exact covariances.
void expectSameModel(const VelocityModel& a, const VelocityModel& b, double tol = 0.0) {
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.names, b.names);
  ASSERT_EQ(a.gmm.size(), b.gmm.size());
  ASSERT_EQ(a.gmm.dim(), b.gmm.dim());
  for (int k = 0; k < a.gmm.size(); ++k) {
    // The constructor renormalises the priors, which may move them by an ulp.
    EXPECT_DOUBLE_EQ(a.gmm.component(k).prior, b.gmm.component(k).prior);
    EXPECT_EQ(a.gmm.component(k).mean, b.gmm.component(k).mean) << "component " << k;
    const Eigen::MatrixXd& ca = a.gmm.component(k).covariance;
    const Eigen::MatrixXd& cb = b.gmm.component(k).covariance;
    for (int i = 0; i < ca.size(); ++i)
      EXPECT_LE(std::abs(ca(i) - cb(i)), tol * std::abs(ca(i)))
          << "component " << k << " covariance entry " << i << " differs by " << ca(i) - cb(i);
  }
}

TEST(VelocityModelJson, SaveLoadRoundTrip) {
  const VelocityModel m = handModel();
  const std::string path = tempPath("model.json");
  saveVelocityModel(m, path);
  const VelocityModel back = loadVelocityModel(path);
  expectSameModel(m, back);
  EXPECT_EQ(back.outputDim(), 2);
  // The file is the documented format.
  std::ifstream in(path);
  const json j = json::parse(in);
  EXPECT_EQ(j.at("input_dim"), 1);
  EXPECT_EQ(j.at("output_dim"), 2);
  EXPECT_EQ(j.at("components").size(), 2u);
  EXPECT_EQ(j.at("components")[0].at("mean").size(), 3u);
  EXPECT_EQ(j.at("components")[0].at("covariance").size(), 3u);
}

TEST(VelocityModelJson, LearnedModelRoundTrip) {
  DemonstratorOptions opt;
  opt.count = 5;
  const DemoSet demos =
      synthesizeDemonstrations(ArmModel::hoap3(), ReachingTask::paperDefault(), opt, 3);
  GmmFitOptions fit;
  fit.components = 4;
  const VelocityModel m = learnVelocityModel(demos, fit);
  const VelocityModel back = velocityModelFromJson(velocityModelToJson(m), "string");
  // Not bit-exact: EM leaves ulp-level asymmetries in the covariances, and Gmm's constructor
  // (core/src/gmm.cpp:57) symmetrises them in place with an aliased expression that does not
  // give a symmetric result, so every reload moves them by an ulp again. See
  // Gmm.ConstructorSymmetrisesCovariances.
  expectSameModel(m, back, 1e-15);
}

TEST(VelocityModelJson, NamesAreOptional) {
  json j = json::parse(velocityModelToJson(handModel()));
  j.erase("names");
  const VelocityModel m = velocityModelFromJson(j.dump(), "no-names");
  EXPECT_THAT(m.names, ::testing::ElementsAre("q0", "q1"));
}

TEST(VelocityModelJson, MissingFileNamesIt) {
  const std::string path = tempPath("nope.json");
  try {
    loadVelocityModel(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
}

// A corrupted copy of the good model file must throw InputError naming the file and the field.
struct Corruption {
  const char* label;
  std::function<void(json&)> edit;
  const char* field;  // what the message must name
};

void PrintTo(const Corruption& c, std::ostream* os) { *os << c.label; }

class BadModelFile : public ::testing::TestWithParam<Corruption> {};

TEST_P(BadModelFile, ThrowsInputErrorNamingFileAndField) {
  const Corruption& c = GetParam();
  json j = json::parse(velocityModelToJson(handModel()));
  c.edit(j);
  const std::string path = writeFile(std::string(c.label) + ".json", j.dump(1));
  try {
    loadVelocityModel(path);
    FAIL() << "expected InputError for " << c.label;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path)) << c.label;
    EXPECT_THAT(e.what(), HasSubstr(c.field)) << c.label;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadModelFile,
    ::testing::Values(
        Corruption{"missing_components", [](json& j) { j.erase("components"); }, "'components'"},
        Corruption{"empty_components", [](json& j) { j["components"] = json::array(); },
                   "'components'"},
        Corruption{"missing_duration", [](json& j) { j.erase("duration"); }, "'duration'"},
        Corruption{"negative_duration", [](json& j) { j["duration"] = -1.0; }, "'duration'"},
        Corruption{"string_duration", [](json& j) { j["duration"] = "3"; }, "'duration'"},
        Corruption{"input_dim", [](json& j) { j["input_dim"] = 2; }, "'input_dim'"},
        Corruption{"output_dim", [](json& j) { j["output_dim"] = 1.5; }, "'output_dim'"},
        Corruption{"short_mean", [](json& j) { j["components"][1]["mean"].erase(2); },
                   "components[1].mean"},
        Corruption{"long_mean", [](json& j) { j["components"][0]["mean"].push_back(1.0); },
                   "components[0].mean"},
        Corruption{"string_in_mean", [](json& j) { j["components"][0]["mean"][1] = "x"; },
                   "components[0].mean[1]"},
        Corruption{"missing_prior", [](json& j) { j["components"][1].erase("prior"); }, "'prior'"},
        Corruption{"zero_prior", [](json& j) { j["components"][1]["prior"] = 0.0; },
                   "components[1].prior"},
        Corruption{"priors_not_summing_to_1", [](json& j) { j["components"][1]["prior"] = 0.5; },
                   "priors sum to"},
        Corruption{"ragged_covariance",
                   [](json& j) { j["components"][0]["covariance"][2].erase(0); },
                   "components[0].covariance[2]"},
        Corruption{"covariance_rows", [](json& j) { j["components"][1]["covariance"].erase(0); },
                   "components[1].covariance"},
        Corruption{"non_positive_definite",
                   [](json& j) {
                     j["components"][1]["covariance"] = {
                         {1.0, 2.0, 0.0}, {2.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
                   },
                   "covariance is not positive definite"},
        Corruption{"asymmetric_covariance",
                   [](json& j) { j["components"][0]["covariance"][0][1] = 0.5; },
                   "covariance is not symmetric"},
        Corruption{"names_length", [](json& j) { j["names"] = {"a"}; }, "'names'"},
        Corruption{"not_an_object",
                   [](json& j) {
                     j = json::array({1, 2});
                   },
                   "object"}),
    [](const ::testing::TestParamInfo<Corruption>& info) { return std::string(info.param.label); });

TEST(VelocityModelJson, NonPositiveDefiniteNamesTheComponent) {
  json j = json::parse(velocityModelToJson(handModel()));
  j["components"][1]["covariance"][1][1] = -1.0;
  try {
    velocityModelFromJson(j.dump(), "model.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("model.json"));
    EXPECT_THAT(e.what(), HasSubstr("component 1"));
  }
}

TEST(VelocityModelJson, MalformedJsonNamesTheFile) {
  for (const char* text : {"{\"duration\": 3.0, ", "", "not json", "{\"duration\": nan}"}) {
    const std::string path = writeFile("malformed.json", text);
    try {
      loadVelocityModel(path);
      FAIL() << "expected InputError for '" << text << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path));
      EXPECT_THAT(e.what(), HasSubstr("malformed JSON"));
    }
  }
}

TEST(LearnVelocityModel, FitsTheAlignedVelocities) {
  DemonstratorOptions opt;
  opt.count = 8;
  const DemoSet demos =
      synthesizeDemonstrations(ArmModel::hoap3(), ReachingTask::paperDefault(), opt, 5);
  GmmFitOptions fit;
  fit.components = 5;
  GmmFitReport rep;
  const VelocityModel m = learnVelocityModel(demos, fit, {}, &rep);
  EXPECT_EQ(m.outputDim(), 4);
  EXPECT_EQ(m.names, demos.names);
  EXPECT_EQ(m.gmm.size(), 5);
  EXPECT_FALSE(rep.log_likelihood.empty());
  double mean_duration = 0;
  for (const auto& d : demos.demos) mean_duration += d.duration();
  EXPECT_DOUBLE_EQ(m.duration, mean_duration / demos.demos.size());
  // The GMR profile integrates to about the mean demonstrated displacement: the model carries
  // the demos' motion, not just their shape.
  const Gmr gmr(m.gmm);
  const int N = 300;
  const Eigen::VectorXd times = Eigen::VectorXd::LinSpaced(N, 0.0, m.duration);
  const GmrTable tab = gmr.table(times);
  Eigen::VectorXd integral = Eigen::VectorXd::Zero(4);
  for (int i = 1; i < N; ++i)
    integral += 0.5 * (tab.mean.col(i) + tab.mean.col(i - 1)) * (times[i] - times[i - 1]);
  Eigen::VectorXd displacement = Eigen::VectorXd::Zero(4);
  for (const auto& d : demos.demos) displacement += d.x.col(d.samples() - 1) - d.x.col(0);
  displacement /= demos.demos.size();
  EXPECT_LT((integral - displacement).norm(), 0.1 * displacement.norm())
      << integral.transpose() << " vs " << displacement.transpose();
}

}  // namespace
}  // namespace imitate
