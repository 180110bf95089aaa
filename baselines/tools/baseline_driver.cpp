// Measurement driver for the solver baselines (not a test, not installed): runs methods on the
// default scene from given starts and seeds, one run per line (TSV), then a table per method and
// start: success rate, median rollouts to success (successful runs), median wall time (all runs,
// ms).
//
//   baseline_driver --methods nlopt:LN_COBYLA,ipopt --starts 5,12,17 --seeds 1-12
//                   [--budget 10000] [--continue] [--properties] [--set key=value ...]
//
// Each run uses Rng(seed), as `imitate adapt --seed` does.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "imitate/baselines/baseline_registry.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/experiments/method_registry.hpp"
#include "imitate/experiments/problem_setup.hpp"

namespace {
using namespace imitate;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<long> numbers(const std::string& s) {
  std::vector<long> out;
  for (const auto& part : split(s, ',')) {
    const auto dash = part.find('-');
    if (dash != std::string::npos && dash > 0) {
      const long a = std::stol(part.substr(0, dash)), b = std::stol(part.substr(dash + 1));
      for (long v = a; v <= b; ++v) out.push_back(v);
    } else {
      out.push_back(std::stol(part));
    }
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> methods = {"nlopt:LN_COBYLA"};
  std::vector<long> starts = {15}, seeds = {1};
  long budget = 10000;
  bool keep_going = false, properties = false;
  std::map<std::string, std::string> options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--methods")
      methods = split(next(), ',');
    else if (a == "--starts")
      starts = numbers(next());
    else if (a == "--seeds")
      seeds = numbers(next());
    else if (a == "--budget")
      budget = std::stol(next());
    else if (a == "--continue")
      keep_going = true;
    else if (a == "--properties")
      properties = true;
    else if (a == "--set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      options[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  try {
    struct Cell {
      long runs = 0, successes = 0;
      std::vector<double> rollouts, walls;
    };
    std::map<std::pair<std::string, long>, Cell> cells;
    std::printf(
        "method\tstart\tseed\tstatus\ttrials\trollouts\tfirst_success_rollout\twall_s\t"
        "final_distance\tmin_clearance\tmessage\n");
    for (long start : starts) {
      ProblemSetup setup;
      setup.start_index = static_cast<int>(start);
      const ResolvedProblem rp = resolveProblem(setup);
      for (const auto& name : methods) {
        // Baselines first; any other name (e.g. "nac", for comparison) from the experiments
        // registry.
        std::unique_ptr<Method> method = makeBaselineMethod(name, options);
        if (!method) method = makeMethod(MethodSpec{name, options});
        for (long seed : seeds) {
          Budget b;
          b.max_trials = budget;
          b.stop_at_success = !keep_going;
          Rng rng(static_cast<std::uint64_t>(seed));
          const Summary s = method->solve(*rp.problem, b, rng);
          Cell& c = cells[{name, start}];
          ++c.runs;
          c.walls.push_back(s.wall_time_s);
          if (s.success()) {
            ++c.successes;
            c.rollouts.push_back(static_cast<double>(s.first_success_rollout));
          }
          std::printf("%s\t%ld\t%ld\t%s\t%ld\t%ld\t%ld\t%.5f\t%.5f\t%.5f\t%s\n", name.c_str(),
                      start, seed, toString(s.status), s.trials, s.rollouts,
                      s.first_success_rollout, s.wall_time_s,
                      s.final_rollout ? s.final_rollout->final_distance : -1.0,
                      s.final_rollout ? s.final_rollout->min_clearance : -1.0, s.message.c_str());
          if (properties) {
            for (const auto& [k, v] : s.properties) std::printf("#   %s = %.9g\n", k.c_str(), v);
          }
          std::fflush(stdout);
        }
      }
    }
    std::printf("\n# method\tstart\tsuccess\tmedian_rollouts_to_success\tmedian_wall_ms\n");
    for (const auto& [key, c] : cells)
      std::printf("# %s\t%ld\t%ld/%ld\t%.0f\t%.2f\n", key.first.c_str(), key.second, c.successes,
                  c.runs, median(c.rollouts), 1e3 * median(c.walls));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
