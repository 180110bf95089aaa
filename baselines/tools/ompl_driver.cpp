// Measurement driver for the OMPL baselines and ompl+nac (not a test, not installed; build it by
// name): for each method, start and seed one run with Rng(seed); one TSV line per run, then per
// method and start: success rate, median planning time (ms), median rollouts, median reward.
//
//   ompl_driver --methods ompl:RRTConnect:projected,ompl+nac --starts 3,9,16 --seeds 1-12
//               [--budget 10000] [--set key=value ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "imitate/baselines/baseline_registry.hpp"
#include "imitate/collision/scene.hpp"
#include "imitate/core/error.hpp"
#include "imitate/experiments/hybrid_methods.hpp"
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
      for (long v = std::stol(part.substr(0, dash)); v <= std::stol(part.substr(dash + 1)); ++v)
        out.push_back(v);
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
  std::vector<std::string> methods{"ompl:RRTConnect:projected"};
  std::vector<long> starts{9}, seeds{1};
  long budget = 10000;
  std::map<std::string, std::string> options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a + " needs a value");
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
    else if (a == "--set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      options[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  std::map<long, ResolvedProblem> problems;
  for (long st : starts) {
    ProblemSetup setup;
    setup.start_index = static_cast<int>(st);
    problems[st] = resolveProblem(setup);
  }
  std::printf("# method\tstart\tseed\tstatus\ttrials\trollouts\tplanning_ms\treward\twall_ms\n");
  struct Agg {
    int ok = 0, runs = 0;
    std::vector<double> plan_ms, rollouts, reward;
  };
  std::map<std::pair<std::string, long>, Agg> agg;
  for (const auto& name : methods) {
    std::unique_ptr<Method> m = makeHybridMethod(name, options);
    if (!m) m = makeBaselineMethod(name, options);
    if (!m) throw InputError("unknown method " + name);
    for (long st : starts)
      for (long seed : seeds) {
        Rng rng(static_cast<std::uint64_t>(seed));
        Budget b;
        b.max_trials = budget;
        const Summary s = m->solve(*problems[st].problem, b, rng);
        double plan = 0.0;
        for (const char* k : {"planning_time_s", "ompl.planning_time_s"})
          if (s.properties.count(k)) plan = 1e3 * s.properties.at(k);
        std::printf("%s\t%ld\t%ld\t%s\t%ld\t%ld\t%.3f\t%.4f\t%.2f\n", name.c_str(), st, seed,
                    toString(s.status), s.trials, s.rollouts, plan, s.best_reward,
                    1e3 * s.wall_time_s);
        Agg& g = agg[{name, st}];
        ++g.runs;
        g.ok += s.success();
        g.plan_ms.push_back(plan);
        g.rollouts.push_back(static_cast<double>(s.rollouts));
        g.reward.push_back(s.best_reward);
      }
  }
  std::printf("\n# method\tstart\tsuccess\tmedian_planning_ms\tmedian_rollouts\tmedian_reward\n");
  for (const auto& [key, g] : agg)
    std::printf("# %s\t%ld\t%d/%d\t%.2f\t%.0f\t%.3f\n", key.first.c_str(), key.second, g.ok, g.runs,
                median(g.plan_ms), median(g.rollouts), median(g.reward));
  return 0;
}
