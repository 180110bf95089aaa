// `imitate problem` and `imitate evaluate`: the Problem opened to outside optimisers.
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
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

// Standard input split into lines ('\n' removed, as std::getline), read with read(2) in 64 KiB
// blocks: std::cin, synchronised with stdio, costs a locked getc per character, which made the
// one reader thread the evaluation's bottleneck (a fifth of its CPU time on 10,000 lines).
class StdinLines {
 public:
  /// The next line; false at end of input (a last line without '\n' still counts). Throws
  /// InputError when stdin cannot be read.
  bool next(std::string& line) {
    for (;;) {
      const size_t nl = buf_.find('\n', pos_);
      if (nl != std::string::npos) {
        line.assign(buf_, pos_, nl - pos_);
        pos_ = nl + 1;
        return true;
      }
      if (eof_) {
        if (pos_ >= buf_.size()) return false;
        line.assign(buf_, pos_, std::string::npos);
        pos_ = buf_.size();
        return true;
      }
      fill();
    }
  }
  /// Whether a whole further line is already read (so an answer's flush can wait for it).
  bool lineBuffered() const { return buf_.find('\n', pos_) != std::string::npos; }

 private:
  void fill() {
    buf_.erase(0, pos_);
    pos_ = 0;
    char chunk[65536];
    for (;;) {
      const ssize_t r = ::read(STDIN_FILENO, chunk, sizeof chunk);
      if (r < 0 && errno == EINTR) continue;
      if (r < 0) throw InputError(std::string("stdin: read failed: ") + std::strerror(errno));
      if (r == 0) eof_ = true;
      buf_.append(chunk, static_cast<size_t>(r > 0 ? r : 0));
      return;
    }
  }
  std::string buf_;
  size_t pos_ = 0;
  bool eof_ = false;
};

// Reads stdin line by line, evaluates with `jobs` workers and writes the answers in input
// order, each as soon as it and all before it are done (so an ask/tell loop over a pipe works).
// The work moves in batches: a worker takes every queued line up to kBatch at once, the reader
// wakes a worker only when one waits, and the writer writes each run of consecutive finished
// answers with one write and one flush; so the locks and the system calls do not grow with the
// lines when input comes faster than one line at a time.
void evaluateStream(const Problem& p, int jobs, const std::string& trajectory_dir) {
  if (jobs <= 1) {
    auto ws = p.makeWorkspace();
    StdinLines input;
    std::string line, out;
    long seq = 0;
    while (input.next(line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      ++seq;
      out = answerText(evaluateLine(p, *ws, line, seq, trajectory_dir));
      out += '\n';
      // Flush only when no further input is already buffered: a pipe read ahead gives whole
      // runs of lines one write, and an ask/tell partner still gets each answer at once.
      std::cout << out;
      if (!input.lineBuffered()) std::cout << std::flush;
    }
    std::cout << std::flush;
    return;
  }
  constexpr size_t kBatch = 64;
  std::mutex mu;
  std::condition_variable cv_work, cv_done;
  std::deque<Job> queue;
  std::map<long, std::string> done;
  bool eof = false;
  int idle = 0;               // workers waiting for work
  bool writer_waits = false;  // the writer waits for next_out
  long next_out = 1;
  long total = -1;  // number of jobs, known at end of input
  std::vector<std::thread> workers;
  for (int w = 0; w < jobs; ++w) {
    workers.emplace_back([&]() {
      auto ws = p.makeWorkspace();
      std::vector<Job> batch;
      std::vector<std::pair<long, std::string>> answers;
      for (;;) {
        batch.clear();
        {
          std::unique_lock<std::mutex> lock(mu);
          ++idle;
          cv_work.wait(lock, [&] { return !queue.empty() || eof; });
          --idle;
          if (queue.empty()) return;
          // A fair share of what is queued, so both workers get lines from a short queue.
          const size_t take =
              std::min(kBatch, std::max<size_t>(1, queue.size() / static_cast<size_t>(jobs)));
          for (size_t i = 0; i < take; ++i) {
            batch.push_back(std::move(queue.front()));
            queue.pop_front();
          }
        }
        answers.clear();
        for (const Job& job : batch)
          answers.emplace_back(job.seq,
                               answerText(evaluateLine(p, *ws, job.line, job.seq, trajectory_dir)));
        bool wake = false;
        {
          std::lock_guard<std::mutex> lock(mu);
          for (auto& [seq, text] : answers) {
            wake = wake || seq == next_out;
            done[seq] = std::move(text);
          }
          wake = wake && writer_waits;
        }
        if (wake) cv_done.notify_one();
      }
    });
  }
  std::thread writer([&]() {
    std::string chunk;
    std::unique_lock<std::mutex> lock(mu);
    for (;;) {
      writer_waits = true;
      cv_done.wait(lock, [&] { return done.count(next_out) || (total >= 0 && next_out > total); });
      writer_waits = false;
      chunk.clear();
      for (auto it = done.find(next_out); it != done.end() && it->first == next_out;
           it = done.erase(it), ++next_out) {
        chunk += it->second;
        chunk += '\n';
      }
      const bool finished = total >= 0 && next_out > total;
      lock.unlock();
      std::cout << chunk << std::flush;
      lock.lock();
      if (finished) return;
    }
  });
  StdinLines input;
  std::string line;
  long seq = 0;
  // A read error ends the input: the lines before it are answered, then it is reported.
  std::exception_ptr read_error;
  try {
    while (input.next(line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      bool wake;
      {
        std::lock_guard<std::mutex> lock(mu);
        queue.push_back({++seq, line});
        wake = idle > 0;
      }
      if (wake) cv_work.notify_one();
    }
  } catch (...) {
    read_error = std::current_exception();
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
  if (read_error) std::rethrow_exception(read_error);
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
      ProblemSetup setup =
          a->problem_file.empty() ? a->problem.toSetup() : setupFromDescription(a->problem_file);
      // The workers also share the model's EM (the same model for any count).
      setup.default_model.fit.threads = a->jobs;
      const ResolvedProblem rp = resolveProblem(setup);
      evaluateStream(*rp.problem, a->jobs, a->trajectory_dir);
    });
  }
}

}  // namespace imitate::cli
