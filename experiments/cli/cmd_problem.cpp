// `imitate problem` and `imitate evaluate`: the Problem opened to outside optimisers.
#include <condition_variable>
#include <deque>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include "cli_common.hpp"
#include "evaluate_line.hpp"
#include "imitate/core/error.hpp"
#include "imitate/core/trajectory_io.hpp"

namespace imitate::cli {

namespace {

struct ProblemArgs {
  ProblemFlags problem;
  std::string out;
  double bound_radius = 1.0;
};

struct EvaluateArgs {
  ProblemFlags problem;
  std::string problem_file, trajectory_dir;
  int jobs = 1;
};

struct Job {
  long seq = 0;
  std::string line;
};

// One input line -> one output object. Never throws.
nlohmann::json evaluateLine(const Problem& p, ProblemWorkspace& ws, const std::string& line,
                            long seq, const std::string& trajectory_dir) {
  nlohmann::json id = nullptr;
  try {
    EvaluateRequest req = parseEvaluateLine(line, seq, p.parameterCount(), p.components(), p.dim());
    if (!req.error.is_null()) return req.error;
    id = req.id;
    const Rollout& r = p.evaluate(req.params, ws);
    nlohmann::json out;
    out["id"] = id;
    out["reward"] = r.reward.total;
    out["parts"] = r.reward.labelled();
    out["final_distance"] = r.final_distance;
    out["min_clearance"] =
        std::isfinite(r.min_clearance) ? nlohmann::json(r.min_clearance) : nlohmann::json(nullptr);
    out["collided"] = r.collided;
    out["success"] = r.success;
    if (!trajectory_dir.empty()) {
      const std::string path = trajectory_dir + "/traj_" + std::to_string(seq) + ".csv";
      writeTrajectoryCsv(r.usedTrajectory(), p.arm(), path);
      out["trajectory"] = path;
    }
    return out;
  } catch (const std::exception& e) {
    return {{"id", id}, {"line", seq}, {"error", printableUtf8(e.what())}};
  }
}

// Reads stdin line by line, evaluates with `jobs` workers and writes the answers in input
// order, each as soon as it and all before it are done (so an ask/tell loop over a pipe works).
void evaluateStream(const Problem& p, int jobs, const std::string& trajectory_dir) {
  if (jobs <= 1) {
    auto ws = p.makeWorkspace();
    std::string line;
    long seq = 0;
    while (std::getline(std::cin, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      ++seq;
      std::cout << answerText(evaluateLine(p, *ws, line, seq, trajectory_dir)) << '\n'
                << std::flush;
    }
    return;
  }
  std::mutex mu;
  std::condition_variable cv_work, cv_done;
  std::deque<Job> queue;
  std::map<long, std::string> done;
  bool eof = false;
  long next_out = 1;
  std::vector<std::thread> workers;
  for (int w = 0; w < jobs; ++w) {
    workers.emplace_back([&]() {
      auto ws = p.makeWorkspace();
      for (;;) {
        Job job;
        {
          std::unique_lock<std::mutex> lock(mu);
          cv_work.wait(lock, [&] { return !queue.empty() || eof; });
          if (queue.empty()) return;
          job = std::move(queue.front());
          queue.pop_front();
        }
        std::string answer = answerText(evaluateLine(p, *ws, job.line, job.seq, trajectory_dir));
        {
          std::lock_guard<std::mutex> lock(mu);
          done[job.seq] = std::move(answer);
        }
        cv_done.notify_all();
      }
    });
  }
  long total = -1;  // number of jobs, known at end of input
  std::thread writer([&]() {
    std::unique_lock<std::mutex> lock(mu);
    for (;;) {
      cv_done.wait(lock, [&] { return done.count(next_out) || (total >= 0 && next_out > total); });
      while (done.count(next_out)) {
        std::cout << done[next_out] << '\n' << std::flush;
        done.erase(next_out);
        ++next_out;
      }
      if (total >= 0 && next_out > total) return;
    }
  });
  std::string line;
  long seq = 0;
  while (std::getline(std::cin, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    {
      std::lock_guard<std::mutex> lock(mu);
      queue.push_back({++seq, line});
    }
    cv_work.notify_one();
  }
  {
    std::lock_guard<std::mutex> lock(mu);
    eof = true;
    total = seq;
  }
  cv_work.notify_all();
  cv_done.notify_all();
  for (auto& t : workers) t.join();
  writer.join();
}

}  // namespace

void registerProblemCommands(CLI::App& app) {
  {
    auto a = std::make_shared<ProblemArgs>();
    auto* sub = app.add_subcommand(
        "problem",
        "Describe a Problem for outside optimisers as JSON: parameter layout and initial means, "
        "suggested bounds, the GMR-derived exploration covariance, reward and success settings, "
        "the embedded scene and model, and a content hash.");
    a->problem.add(sub);
    sub->add_option("--bound-radius", a->bound_radius,
                    "Half-width of the suggested box around the initial means [rad/s]")
        ->capture_default_str()
        ->transform(inRange<double>(OptionRange::above(0), "rad/s"));
    sub->add_option("--out", a->out, "Output JSON")->required();
    addCommand(app, sub, [a]() {
      const ProblemSetup setup = a->problem.toSetup();
      const ResolvedProblem rp = resolveProblem(setup);
      std::ofstream out(a->out);
      if (!out) throw InputError(a->out + ": cannot open for writing");
      out << describeProblem(setup, rp, a->bound_radius) << '\n';
      if (!out) throw InputError(a->out + ": write failed");
      printJson({{"parameters", rp.problem->parameterCount()},
                 {"hash", problemHash(setup, rp)},
                 {"out", a->out}});
    });
  }
  {
    auto a = std::make_shared<EvaluateArgs>();
    auto* sub = app.add_subcommand(
        "evaluate",
        "Score parameter vectors read as JSON lines on stdin ({\"id\": any, \"params\": [...]} "
        "or a bare array), one JSON line out per line in, in input order, flushed each time.");
    a->problem.add(sub);
    sub->add_option("--problem", a->problem_file, "Problem JSON written by `imitate problem`");
    sub->add_option("--jobs,-j", a->jobs, "Parallel workers (order and numbers do not change)")
        ->capture_default_str()
        ->transform(inRange<int>(OptionRange::closed(1, 256)));
    sub->add_option("--trajectory-dir", a->trajectory_dir,
                    "Write each rollout's trajectory CSV there as traj_<line>.csv");
    addCommand(app, sub, [a]() {
      const ProblemSetup setup =
          a->problem_file.empty() ? a->problem.toSetup() : setupFromDescription(a->problem_file);
      const ResolvedProblem rp = resolveProblem(setup);
      evaluateStream(*rp.problem, a->jobs, a->trajectory_dir);
    });
  }
}

}  // namespace imitate::cli
