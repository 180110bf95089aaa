// Benchmark suites (suite.hpp): template placeholders and macros against hand-computed values,
// certified instances checked independently (the scene is valid, the DS alone fails, the stored
// certificate path is free when sampled densely), determinism for any number of threads, the
// files round trip, and errors naming the file, line and field.
#include "imitate/experiments/suite.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/collision/scene_contact.hpp"
#include "imitate/core/default_model.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/problem.hpp"
#include "imitate/experiments/experiment_spec.hpp"
#include "imitate/experiments/problem_setup.hpp"

namespace imitate {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  fs::path d =
      fs::path(::testing::TempDir()) / ("imitate_suite_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const char* kFamily = R"(family: toy
description: a test family
arms:
  hoap3:
    vars:
      dz: {uniform: [-0.01, 0.01]}
    scene:
      box: {center: [0.20, -0.05, -0.15], size: [0.05, 0.05, 0.05], obstacle: true}
      target: [0.20, -0.05, -0.12]
      obstacles:
        - {name: plate, type: box, center: [0.17, -0.10, {add: [-0.161, $dz]}],
           size: [0.01, {uniform: [0.09, 0.11]}, 0.06], rpy: [0.0, 0.0, {choice: [0.9, 1.0]}]}
      starts: {points: [[0.13, -0.15, {uniform: [-0.18, -0.08]}]]}
)";

YAML::Node resolved(const SuiteFamily& f, int draw) {
  return YAML::Load(resolveFamilyScene(f, "hoap3", 7, draw));
}

TEST(SuiteTemplate, PlaceholdersDrawWithinTheirRangesAndRepeatPerDraw) {
  const SuiteFamily f = parseSuiteFamily(kFamily, "toy.yaml");
  EXPECT_EQ(f.name, "toy");
  ASSERT_EQ(f.arms, std::vector<std::string>{"hoap3"});
  std::set<std::string> texts;
  for (int d = 0; d < 40; ++d) {
    const YAML::Node s = resolved(f, d);
    const YAML::Node p = s["obstacles"][0];
    const double z = p["center"][2].as<double>();
    EXPECT_GE(z, -0.171 - 1e-6);
    EXPECT_LE(z, -0.151 + 1e-6);
    const double w = p["size"][1].as<double>();
    EXPECT_GE(w, 0.09 - 1e-6);
    EXPECT_LE(w, 0.11 + 1e-6);
    const double yaw = p["rpy"][2].as<double>();
    EXPECT_TRUE(yaw == 0.9 || yaw == 1.0) << yaw;
    const double sz = s["starts"]["points"][0][2].as<double>();
    EXPECT_GE(sz, -0.18 - 1e-6);
    EXPECT_LE(sz, -0.08 + 1e-6);
    EXPECT_EQ(resolveFamilyScene(f, "hoap3", 7, d), resolveFamilyScene(f, "hoap3", 7, d));
    texts.insert(resolveFamilyScene(f, "hoap3", 7, d));
  }
  EXPECT_EQ(texts.size(), 40u);  // every draw differs
  EXPECT_NE(resolveFamilyScene(f, "hoap3", 7, 0), resolveFamilyScene(f, "hoap3", 8, 0));
  // The resolved text is a scene the loader accepts as it is.
  EXPECT_NO_THROW(parseScene(resolveFamilyScene(f, "hoap3", 7, 0), "draw 0"));
}

TEST(SuiteTemplate, WindowWallIsFourBoxesAroundTheWindow) {
  // Wall 1 cm thick, 0.4 m wide (y), 0.3 m tall (z) at (1, 0, 0.5), no rotation; window 0.1 x
  // 0.08 offset by (+0.05, -0.02): y in [0, 0.1], z in [0.44, 0.52] in world coordinates.
  const SuiteFamily f = parseSuiteFamily(R"(family: w
arms:
  hoap3:
    scene:
      obstacles:
        - {name: wall, type: window_wall, center: [1.0, 0.0, 0.5], size: [0.01, 0.4, 0.3],
           window: {offset: [0.05, -0.02], size: [0.1, 0.08]}}
      starts: {points: [[0.13, -0.15, -0.1]]}
)",
                                         "w.yaml");
  const YAML::Node o = resolved(f, 0)["obstacles"];
  ASSERT_EQ(o.size(), 4u);
  auto box = [&](int i, double cy, double cz, double sy, double sz) {
    SCOPED_TRACE(o[i]["name"].as<std::string>());
    EXPECT_NEAR(o[i]["center"][0].as<double>(), 1.0, 1e-6);
    EXPECT_NEAR(o[i]["center"][1].as<double>(), cy, 1e-6);
    EXPECT_NEAR(o[i]["center"][2].as<double>(), cz, 1e-6);
    EXPECT_NEAR(o[i]["size"][0].as<double>(), 0.01, 1e-6);
    EXPECT_NEAR(o[i]["size"][1].as<double>(), sy, 1e-6);
    EXPECT_NEAR(o[i]["size"][2].as<double>(), sz, 1e-6);
  };
  EXPECT_EQ(o[0]["name"].as<std::string>(), "wall_left");
  box(0, (-0.2 + 0.0) / 2, 0.5, 0.2, 0.3);     // y in [-0.2, 0]
  box(1, (0.1 + 0.2) / 2, 0.5, 0.1, 0.3);      // y in [0.1, 0.2]
  box(2, 0.05, (0.35 + 0.44) / 2, 0.1, 0.09);  // z in [0.35, 0.44]
  box(3, 0.05, (0.52 + 0.65) / 2, 0.1, 0.13);  // z in [0.52, 0.65]
}

TEST(SuiteTemplate, RandomMacroPlacesCountShapesInTheRegion) {
  const SuiteFamily f = parseSuiteFamily(R"(family: r
arms:
  hoap3:
    scene:
      obstacles:
        - {name: c, type: random, count: {integer: [4, 16]}, types: [box, sphere],
           region: {min: [1.0, 1.0, 1.0], max: [1.2, 1.1, 1.3]}, size: [0.01, 0.02]}
      starts: {points: [[0.13, -0.15, -0.1]]}
)",
                                         "r.yaml");
  std::set<size_t> counts;
  for (int d = 0; d < 60; ++d) {
    const YAML::Node o = resolved(f, d)["obstacles"];
    ASSERT_GE(o.size(), 4u);
    ASSERT_LE(o.size(), 16u);
    counts.insert(o.size());
    for (size_t i = 0; i < o.size(); ++i) {
      const double lo[3] = {1.0, 1.0, 1.0}, hi[3] = {1.2, 1.1, 1.3};
      for (int a = 0; a < 3; ++a) {
        const double c = o[i]["center"][a].as<double>();
        EXPECT_GE(c, lo[a] - 1e-6);
        EXPECT_LE(c, hi[a] + 1e-6);
      }
      if (o[i]["type"].as<std::string>() == "sphere") {
        const double r = o[i]["radius"].as<double>();
        EXPECT_GE(r, 0.005 - 1e-7);
        EXPECT_LE(r, 0.01 + 1e-7);
      }
    }
  }
  EXPECT_GT(counts.size(), 5u);  // the count varies
}

TEST(SuiteTemplate, ErrorsNameTheFileLineAndField) {
  auto message = [](const std::string& yaml) {
    try {
      parseSuiteFamily(yaml, "bad.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("family: x\narms:\n  hoap3:\n    scene: {target: $nope}\n")
                .find("bad.yaml:4: field 'scene.target': unknown var '$nope'"),
            std::string::npos)
      << message("family: x\narms:\n  hoap3:\n    scene: {target: $nope}\n");
  EXPECT_NE(message("family: x\nfoo: 1\narms: {}\n").find("bad.yaml:2: field 'foo' is unknown"),
            std::string::npos);
  EXPECT_NE(message("family: x\narms:\n  kuka: {scene: {}}\n").find("unknown suite arm 'kuka'"),
            std::string::npos);
  EXPECT_NE(message("family: x\narms:\n  hoap3:\n    scene: {a: {uniform: [2, 1]}}\n")
                .find("uniform needs lo <= hi"),
            std::string::npos);
  EXPECT_NE(message("family: [x\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(message("family: x\narms:\n  hoap3: {vars: {}}\n").find("missing field 'scene'"),
            std::string::npos);
}

ExperimentSpec smallSuite(const fs::path& dir, int instances) {
  std::ofstream(dir / "toy.yaml") << kFamily;
  std::ofstream(dir / "spec.yaml") << "name: toy\n"
                                      "problem: {dt: 0.02, alpha: 8.0, beta: 2.0, horizon: fixed, "
                                      "settle_time: 1.0, variance: paper}\n"
                                      "methods: [ds-only, cmaes]\n"
                                      "runs: 1\nbudget: {trials: 50}\n"
                                      "suite: {families: [toy.yaml], arms: [hoap3], instances: "
                                   << instances << ", max_draws: 200}\n";
  return loadExperimentSpec((dir / "spec.yaml").string());
}

TEST(SuiteGenerate, KeptInstancesAreValidNeedAdaptationAndHaveAFreePath) {
  const fs::path dir = tempDir("certify");
  const ExperimentSpec spec = smallSuite(dir, 4);
  const GeneratedSuite g = generateSuite(spec, 2);
  ASSERT_EQ(g.instances.size(), 4u);
  ASSERT_EQ(g.stats.size(), 1u);
  EXPECT_EQ(g.stats[0].kept, 4);
  EXPECT_EQ(g.stats[0].draws,
            g.stats[0].kept + g.stats[0].invalid + g.stats[0].ds_succeeds + g.stats[0].no_path);
  const Scene base = Scene::paperDefault();
  const VelocityModel model = learnDefaultModel(base.arm, base.task, spec.setup.default_model);
  for (const SuiteInstance& inst : g.instances) {
    SCOPED_TRACE(inst.id);
    EXPECT_EQ(inst.id.substr(0, 10), "toy/hoap3/");
    const Scene scene = parseScene(inst.scene_yaml, inst.id);  // valid: start and goal free
    ASSERT_EQ(scene.task.startCount(), 1);
    // The DS alone fails, recomputed here from the scene and the model.
    const CollisionWorld world(scene);
    CollisionWorkspace cws = world.makeWorkspace();
    const auto contact = std::make_shared<const SceneContactModel>(
        std::make_shared<const CollisionWorld>(scene), ContactOptions{});
    const Problem p(std::make_shared<const ArmModel>(scene.arm), model, spec.setup.options,
                    scene.task.startPostures(scene.arm)[0], scene.task.goalPosture(scene.arm),
                    contact);
    auto ws = p.makeWorkspace();
    EXPECT_FALSE(p.evaluate(p.initialParameters(), *ws).success);
    // The certificate runs from the start to the goal, and dense sampling of each straight
    // segment (1,000 postures, no bound involved) finds every posture free.
    ASSERT_GE(inst.certificate.size(), 2u);
    const Eigen::Map<const Eigen::VectorXd> first(inst.certificate.front().data(), 4);
    const Eigen::Map<const Eigen::VectorXd> last(inst.certificate.back().data(), 4);
    EXPECT_LT((first - p.start()).norm(), 1e-9);
    EXPECT_LT((last - p.goal()).norm(), 1e-9);
    for (size_t k = 0; k + 1 < inst.certificate.size(); ++k) {
      const Eigen::Map<const Eigen::VectorXd> a(inst.certificate[k].data(), 4);
      const Eigen::Map<const Eigen::VectorXd> b(inst.certificate[k + 1].data(), 4);
      for (int i = 0; i <= 1000; ++i) {
        const Eigen::VectorXd q = a + (b - a) * (i / 1000.0);
        ASSERT_FALSE(world.collides(q, cws)) << "segment " << k << " sample " << i;
      }
    }
  }
}

TEST(SuiteGenerate, TheSameForAnyNumberOfThreadsAndRoundTripsThroughItsFiles) {
  const fs::path dir = tempDir("determinism");
  const ExperimentSpec spec = smallSuite(dir, 3);
  const GeneratedSuite a = generateSuite(spec, 1);
  const GeneratedSuite b = generateSuite(spec, 2);
  ASSERT_EQ(a.instances.size(), 3u);
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.stats[0].draws, b.stats[0].draws);
  for (size_t i = 0; i < a.instances.size(); ++i) {
    EXPECT_EQ(a.instances[i].draw, b.instances[i].draw);
    EXPECT_EQ(a.instances[i].certificate, b.instances[i].certificate);
  }
  writeSuite(a, (dir / "out").string());
  const GeneratedSuite c = loadSuite((dir / "out").string());
  EXPECT_EQ(c.hash(), a.hash());
  ASSERT_EQ(c.instances.size(), a.instances.size());
  EXPECT_EQ(c.instances[1].certificate, a.instances[1].certificate);
  EXPECT_EQ(c.stats.size(), 1u);
  EXPECT_EQ(c.stats[0].kept, 3);
  // Each instance file is a self-contained scene: loading it gives the generated scene.
  const Scene from_file = loadScene((dir / "out" / "toy" / "hoap3" / "002.yaml").string());
  const Scene generated = parseScene(a.instances[1].scene_yaml, "generated");
  ASSERT_EQ(from_file.obstacles.size(), generated.obstacles.size());
  EXPECT_EQ(from_file.obstacles[0].center, generated.obstacles[0].center);
  EXPECT_EQ(sceneToJson(from_file), sceneToJson(generated));
}

TEST(SuiteGenerate, MethodOptionsMergePerArm) {
  const fs::path dir = tempDir("options");
  std::ofstream(dir / "toy.yaml") << kFamily;
  std::ofstream(dir / "spec.yaml") << "methods: [{name: nac, options: {alpha_learn: 0.2}}, cmaes]\n"
                                      "suite: {families: [toy.yaml], arms: [hoap3],\n"
                                      "        method_options: {hoap3: {nac: {exploration: 3}}}}\n";
  const ExperimentSpec spec = loadExperimentSpec((dir / "spec.yaml").string());
  const MethodSpec nac = suiteMethod(spec, 0, "hoap3");
  EXPECT_EQ(nac.options.at("alpha_learn"), "0.2");
  EXPECT_EQ(nac.options.at("exploration"), "3");
  EXPECT_TRUE(suiteMethod(spec, 1, "hoap3").options.empty());
  EXPECT_EQ(suiteMethod(spec, 0, "panda").options.count("exploration"), 0u);
}

TEST(SuiteSpec, ErrorsNameTheField) {
  const fs::path dir = tempDir("spec_errors");
  std::ofstream(dir / "toy.yaml") << kFamily;
  auto message = [&](const std::string& yaml) {
    std::ofstream(dir / "spec.yaml") << yaml;
    try {
      loadExperimentSpec((dir / "spec.yaml").string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("methods: [nac]\nsuite: {families: [missing]}\n").find("cannot open family"),
            std::string::npos);
  EXPECT_NE(message("methods: [nac]\nsuite: {families: [toy.yaml], arms: [panda]}\n")
                .find("has no template for arm 'panda'"),
            std::string::npos);
  EXPECT_NE(message("methods: [nac]\nscene: panda\nsuite: {families: [toy.yaml], arms: [hoap3]}\n")
                .find("field 'scene' is not for a suite"),
            std::string::npos);
  EXPECT_NE(message("methods: [nac]\nsuite: {families: [toy.yaml], arms: [hoap3], "
                    "method_options: {hoap3: {nac: {bogus: 1}}}}\n")
                .find("suite.method_options.hoap3.nac"),
            std::string::npos);
  EXPECT_NE(message("methods: [nac]\nsuite: {families: [toy.yaml], arms: [hoap3]}\n"
                    "quick: {suite: {families: [plate]}}\n")
                .find("'plate' is not one of the suite's families"),
            std::string::npos);
}

}  // namespace
}  // namespace imitate
