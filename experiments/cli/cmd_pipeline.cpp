// Subcommands of the learn-and-reproduce pipeline and the collision world:
// demos, learn, gmr, reproduce, check, scene.
#include <fstream>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "imitate/collision/collision_world.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/demonstrations.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/gmr.hpp"
#include "imitate/core/problem_option_table.hpp"
#include "imitate/core/synthetic_demonstrator.hpp"
#include "imitate/core/trajectory_io.hpp"
#include "imitate/experiments/problem_setup.hpp"

namespace imitate::cli {

namespace {

struct DemosArgs {
  std::string scene, out;
  int count = DemonstratorOptions{}.count;
  std::uint64_t seed = 1;
};

struct LearnArgs {
  std::string demos, out, init = "slices";
  int components = GmmFitOptions{}.components;
  double regularization = GmmFitOptions{}.regularization;
  double duration = 0.0;
  int samples = 0;
};

struct GmrArgs {
  std::string model, times, times_file, variance = "paper", out;
};

}  // namespace

void registerPipelineCommands(CLI::App& app) {
  // ---- demos ------------------------------------------------------------------------------
  {
    auto a = std::make_shared<DemosArgs>();
    auto* sub = app.add_subcommand(
        "demos",
        "Synthesise demonstrations of the box task (a seeded stand-in for the paper's "
        "kinesthetic recordings): CSV in long format demo,t,<joint names> (s, rad).");
    sub->add_option("--scene", a->scene,
                    "Scene YAML, or a built-in scene: paper (the default) or panda");
    sub->add_option("--count", a->count, "Number of demonstrations")
        ->capture_default_str()
        ->transform(inRange<int>(OptionRange::closed(1, 100000)));
    sub->add_option("--seed", a->seed, "Seed of the demonstrator")->capture_default_str();
    sub->add_option("--out", a->out, "Output CSV")->required();
    addCommand(app, sub, [a]() {
      auto scene = resolveScene(a->scene);
      DemonstratorOptions o;
      o.count = a->count;
      const DemoSet set = synthesizeDemonstrations(scene->arm, scene->task, o, a->seed);
      writeDemoCsv(set, a->out);
      printJson({{"demos", set.demos.size()},
                 {"samples", set.totalSamples()},
                 {"dim", set.dim()},
                 {"seed", a->seed},
                 {"out", a->out}});
    });
  }
  // ---- learn ------------------------------------------------------------------------------
  {
    auto a = std::make_shared<LearnArgs>();
    auto* sub = app.add_subcommand(
        "learn",
        "Fit a GMM over [t; velocities] of demonstrations by EM and write the model JSON.");
    sub->add_option("--demos", a->demos, "Demonstrations CSV (demo,t,<names>)")->required();
    sub->add_option("--components,-K", a->components, "Number of Gaussians K")
        ->capture_default_str()
        ->transform(inRange<int>(OptionRange::closed(1, 1000)));
    sub->add_option("--init", a->init, "EM initialisation: slices (equal time slices) or kmeans")
        ->capture_default_str()
        ->check(CLI::IsMember({"slices", "kmeans"}));
    sub->add_option("--regularization", a->regularization,
                    "Fraction of each dimension's data variance added to covariance diagonals")
        ->capture_default_str()
        ->transform(inRange<double>(OptionRange::atLeast(0)));
    sub->add_option("--duration", a->duration,
                    "Common duration T the demos are aligned to [s] (0: their mean)")
        ->capture_default_str()
        ->transform(inRange<double>(OptionRange::atLeast(0), "s"));
    sub->add_option("--samples", a->samples, "Samples per aligned demo (0: their mean count)")
        ->capture_default_str()
        ->transform(inRange<int>(OptionRange::atLeast(0)));
    sub->add_option("--out", a->out, "Output model JSON")->required();
    addCommand(app, sub, [a]() {
      const DemoSet set = readDemoCsv(a->demos);
      GmmFitOptions fit;
      fit.components = a->components;
      fit.init = a->init == "kmeans" ? GmmInit::kKMeans : GmmInit::kTimeSlices;
      fit.regularization = a->regularization;
      AlignmentOptions align{a->duration, a->samples};
      GmmFitReport rep;
      const Eigen::MatrixXd data = velocityTrainingData(set, align, nullptr);
      VelocityModel model;
      try {
        model = learnVelocityModel(set, fit, align, &rep);
      } catch (const InputError& e) {
        throw InputError(a->demos + ": " + e.what());
      }
      saveVelocityModel(model, a->out);
      printJson({{"components", model.gmm.size()},
                 {"output_dim", model.outputDim()},
                 {"duration", model.duration},
                 {"samples", data.cols()},
                 {"iterations", rep.iterations},
                 {"converged", rep.converged},
                 {"log_likelihood", model.gmm.logLikelihood(data)},
                 {"bic", model.gmm.bic(data)},
                 {"out", a->out}});
    });
  }
  // ---- gmr --------------------------------------------------------------------------------
  {
    auto a = std::make_shared<GmrArgs>();
    auto* sub = app.add_subcommand(
        "gmr", "Evaluate the GMR velocity profile (paper eq. 5-7) of a model on a time grid.");
    sub->add_option("--model", a->model, "Model JSON")->required();
    auto* t1 = sub->add_option("--times", a->times, "Time grid a:b:n (s)");
    auto* t2 = sub->add_option("--times-file", a->times_file, "File with one time per line");
    t1->excludes(t2);
    sub->add_option("--variance", a->variance,
                    "paper: eq. 7 as printed (h_k^2); exact: the mixture's conditional covariance")
        ->capture_default_str();
    sub->add_option("--out", a->out, "Output CSV t,mean_*,cov_i_j")->required();
    addCommand(app, sub, [a]() {
      if (a->times.empty() && a->times_file.empty())
        throw InputError("give --times a:b:n or --times-file F");
      const Eigen::VectorXd times =
          a->times.empty() ? readTimesFile(a->times_file) : parseTimeGrid(a->times);
      const VelocityModel model = loadVelocityModel(a->model);
      const Gmr gmr(model.gmm);
      // The problem option `variance` (one parser for its names).
      ProblemOptions po;
      try {
        problemOptionTable().set(po, "variance", a->variance);
      } catch (const InputError& e) {
        throw InputError(std::string("--") + e.what());
      }
      const GmrTable tab = gmr.table(times, po.variance);
      writeProfileCsv(tab, a->out);
      printJson({{"times", times.size()},
                 {"output_dim", model.outputDim()},
                 {"variance", a->variance},
                 {"out", a->out}});
    });
  }
}

}  // namespace imitate::cli
