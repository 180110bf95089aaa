// Internal to the runner: what the thread and the MPI runners share.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "imitate/core/error.hpp"

#include "imitate/experiments/problem_setup.hpp"
#include "imitate/experiments/runner.hpp"

namespace imitate {

std::string isoNow();

// Appends whole lines with one write(2) each.
class Appender {
 public:
  explicit Appender(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(path + ": cannot open for appending");
  }
  ~Appender() {
    if (fd_ >= 0) ::close(fd_);
  }
  void append(const std::string& line) {
    std::lock_guard<std::mutex> lock(mu_);
    const std::string l = line + "\n";
    size_t off = 0;
    while (off < l.size()) {
      const ssize_t w = ::write(fd_, l.data() + off, l.size() - off);
      if (w < 0) {
        if (errno == EINTR) continue;
        throw InputError(path_ + ": write failed");
      }
      off += static_cast<size_t>(w);
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mu_;
};

class Progress {
 public:
  Progress(long total, long skipped, bool enabled, double interval)
      : total_(total),
        done_(skipped),
        enabled_(enabled),
        interval_(interval),
        tty_(::isatty(STDERR_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}
  void cellDone(bool success) {
    std::lock_guard<std::mutex> lock(mu_);
    ++done_;
    ++run_;
    if (success) ++successes_;
    maybePrint(false);
  }
  void finish() {
    std::lock_guard<std::mutex> lock(mu_);
    maybePrint(true);
    if (enabled_ && tty_) std::cerr << '\n';
  }
  long successes() const { return successes_; }

 private:
  void maybePrint(bool force) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (tty_ ? 0.2 : interval_)) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - start_).count();
    const double eta = run_ > 0 ? el / run_ * (total_ - done_) : 0.0;
    char line[256];
    auto hms = [](double s) {
      char b[32];
      const long t = static_cast<long>(s);
      std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
      return std::string(b);
    };
    if (tty_) {
      const int width = 30;
      const int fill = total_ ? static_cast<int>(width * done_ / total_) : width;
      std::string bar(fill, '#');
      bar.resize(width, '.');
      std::snprintf(line, sizeof line, "\r[%s] %ld/%ld cells, %ld successes, elapsed %s, ETA %s ",
                    bar.c_str(), done_, total_, successes_, hms(el).c_str(), hms(eta).c_str());
      std::cerr << line << std::flush;
    } else {
      std::snprintf(line, sizeof line, "progress: %ld/%ld cells, %ld successes, elapsed %s, ETA %s",
                    done_, total_, successes_, hms(el).c_str(), hms(eta).c_str());
      std::cerr << line << std::endl;
    }
  }
  std::mutex mu_;
  long total_, done_, run_ = 0, successes_ = 0;
  bool enabled_;
  double interval_;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_{};
};

// The pieces shared by the thread and the MPI runners.
struct ExperimentContext {
  ExperimentSpec spec;
  /// One factory for a plain experiment (its starts are the tasks); one per instance for a suite.
  std::vector<std::unique_ptr<ProblemFactory>> factories;
  struct Task {
    int factory = 0;  ///< index into factories
    int start = 1;    ///< 1-based start of that factory
    int variant = 0;  ///< index into methods (the arm's method options for a suite)
  };
  std::vector<Task> tasks;  ///< by 1-based Cell::start - 1
  std::vector<Cell> cells;
  // One Method per spec method and variant (methods are immutable; cells share them), and the
  // Problems they need, by "<method index>|<task>".
  std::vector<std::vector<std::unique_ptr<Method>>> methods;
  std::map<std::string, std::shared_ptr<const Problem>> problems;
  /// Warm-start proposals per task (spec.warm_start_library); empty: cold starts.
  std::vector<Eigen::VectorXd> proposals;

  /// `spec` must have its suite instances prepared (prepareSuiteInstances) if it is a suite.
  explicit ExperimentContext(const ExperimentSpec& s);
  std::string headerLine(int workers, int ranks) const;
  std::string runCell(const Cell& c, const std::atomic<bool>* stop) const;
  const ProblemFactory& factoryOf(const Cell& c) const {
    return *factories[static_cast<size_t>(tasks[static_cast<size_t>(c.start - 1)].factory)];
  }
};

/// Throws InputError when --out is missing or already holds results without --resume.
void checkOutputFree(const RunnerOptions& o);

std::string prepareOutput(const ExperimentContext& ctx, const RunnerOptions& o, int workers,
                          int ranks, std::set<std::string>& done, long& skipped);

}  // namespace imitate
