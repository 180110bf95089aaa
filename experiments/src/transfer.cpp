// The transfer experiment (transfer.hpp).
#include "imitate/experiments/transfer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "imitate/baselines/ompl_method.hpp"
#include "imitate/core/error.hpp"
#include "imitate/experiments/solution_library.hpp"
#include "imitate/experiments/warm_start.hpp"
#include "parallel_for.hpp"
#include "report/gnuplot.hpp"
#include "runner_internal.hpp"

namespace imitate {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string num(double v, int decimals = 1) {
  if (std::isnan(v)) return "–";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

}  // namespace

TransferOutcome runTransfer(ExperimentSpec spec, const TransferOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!spec.suite) throw InputError(spec.source + ": the transfer experiment needs a suite spec");
  if (o.out_dir.empty()) throw InputError("--out DIR is required");
  const fs::path dir(o.out_dir);
  if (fs::exists(dir / "transfer.jsonl"))
    throw InputError((dir / "transfer.jsonl").string() + " already exists; use another --out");
  fs::create_directories(dir);
  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  spec.runs = 1;
  prepareSuiteInstances(spec, jobs, o.out_dir, /*write=*/true, o.progress ? &std::cerr : nullptr);
  const ExperimentContext ctx(spec);
  const auto& instances = spec.generated->instances;
  const int M = static_cast<int>(spec.methods.size());
  const int N = static_cast<int>(instances.size());
  const long cap = spec.budget.max_trials;

  auto problemOf = [&](int m, int start) {
    return ctx.problems.at(std::to_string(m) + "|" + std::to_string(start));
  };
  auto methodOf = [&](int m, int start) {
    const auto& t = ctx.tasks[static_cast<size_t>(start - 1)];
    return ctx.methods[static_cast<size_t>(t.variant)][static_cast<size_t>(m)].get();
  };
  auto seedOf = [&](int m, int start) { return cellSeed(spec, Cell{m, start, 1}); };

  // 1. Cold runs: every instance and method, from the demonstrated means.
  std::vector<Summary> cold(static_cast<size_t>(M * N));
  parallelFor(M * N, jobs, [&](int k) {
    const int m = k / N, start = k % N + 1;
    Rng rng(seedOf(m, start));
    cold[static_cast<size_t>(k)] =
        methodOf(m, start)->solve(*problemOf(m, start), spec.budget, rng);
  });
  if (o.progress) std::cerr << "transfer: " << M * N << " cold runs done\n";

  // 2. The library: every cold success, in instance order; `verified` when a deterministic
  // rollout of its means succeeds (the best trial's, else the final ones).
  SolutionLibrary all;
  std::vector<int> entry_of(static_cast<size_t>(M * N), -1);
  for (int m = 0; m < M; ++m)
    for (int start = 1; start <= N; ++start) {
      const Summary& s = cold[static_cast<size_t>(m * N + start - 1)];
      if (!s.success()) continue;
      const auto& p = problemOf(m, start);
      auto ws = p->makeWorkspace();
      StoredSolution e;
      const SuiteInstance& inst = instances[static_cast<size_t>(start - 1)];
      e.family = inst.family;
      e.arm = inst.arm;
      e.instance = inst.id;
      e.method = spec.methods[static_cast<size_t>(m)].name;
      e.features = inst.features;
      e.start.assign(p->start().data(), p->start().data() + p->start().size());
      Eigen::VectorXd means = s.best_params;
      bool ok = means.size() == p->parameterCount() && p->evaluate(means, *ws).success;
      if (!ok && s.final_params.size() == p->parameterCount() &&
          p->evaluate(s.final_params, *ws).success) {
        means = s.final_params;
        ok = true;
      }
      if (!ok && s.final_rollout) {
        // A method whose trials explore around its means (NAC) succeeded with a rollout its
        // means alone need not reproduce: the least-squares means whose profile follows that
        // rollout's velocities (as OMPL's projection does), when their own rollout succeeds.
        const Trajectory& tr = s.final_rollout->traj;
        const Eigen::MatrixXd V = tr.dq.rightCols(tr.dq.cols() - 1);
        const Eigen::VectorXd projected = OmplMethod::projectVelocitiesToMeans(*p, V);
        if (p->evaluate(projected, *ws).success) {
          means = projected;
          ok = true;
        }
      }
      if (means.size() != p->parameterCount()) continue;
      e.means.assign(means.data(), means.data() + means.size());
      e.trials = s.first_success_trial;
      e.verified = ok;
      entry_of[static_cast<size_t>(m * N + start - 1)] = static_cast<int>(all.entries().size());
      all.add(std::move(e));
    }
  all.save((dir / "library.jsonl").string());

  // 3. Warm runs: from the library of the earlier instances (same family and arm, any method).
  struct Warm {
    int m, start;
    ProposalKind kind;
    int library = 0;
    Eigen::VectorXd proposal;
    Summary s;
  };
  std::vector<Warm> warm;
  for (int m = 0; m < M; ++m)
    for (int start = 1; start <= N; ++start) {
      const SuiteInstance& inst = instances[static_cast<size_t>(start - 1)];
      SolutionLibrary before;
      for (int j = 1; j <= N; ++j) {
        const SuiteInstance& other = instances[static_cast<size_t>(j - 1)];
        const int e = entry_of[static_cast<size_t>(m * N + j - 1)];
        (void)e;
        if (other.family != inst.family || other.arm != inst.arm || other.index >= inst.index)
          continue;
        // Every method's solution of an earlier instance: what worked last time, whoever found
        // it (a method's own library is the subset of its entries).
        for (int mm = 0; mm < M; ++mm) {
          if (o.same_method_library && mm != m) continue;
          const int em = entry_of[static_cast<size_t>(mm * N + j - 1)];
          if (em >= 0) before.add(all.entries()[static_cast<size_t>(em)]);
        }
      }
      if (before.entries().empty()) continue;
      for (ProposalKind kind : {ProposalKind::kNearest, ProposalKind::kRegression}) {
        std::set<std::string> solved;
        for (const auto& e : before.entries()) solved.insert(e.instance);
        Warm w{m, start, kind, static_cast<int>(solved.size()), {}, {}};
        w.proposal = before.propose(inst.family, inst.arm, inst.features, kind);
        warm.push_back(std::move(w));
      }
    }
  parallelFor(static_cast<int>(warm.size()), jobs, [&](int k) {
    Warm& w = warm[static_cast<size_t>(k)];
    // A non-owning view of the shared method for the wrapper.
    const std::shared_ptr<const Method> inner(methodOf(w.m, w.start), [](const Method*) {});
    const WarmStartMethod method(inner, w.proposal);
    Rng rng(seedOf(w.m, w.start));
    w.s = method.solve(*problemOf(w.m, w.start), spec.budget, rng);
  });
  if (o.progress) std::cerr << "transfer: " << warm.size() << " warm runs done\n";

  // 4. Records and the summary.
  TransferOutcome out;
  auto trialsOf = [&](const Summary& s) { return s.success() ? s.first_success_trial : cap; };
  for (int m = 0; m < M; ++m)
    for (int start = 1; start <= N; ++start) {
      const SuiteInstance& inst = instances[static_cast<size_t>(start - 1)];
      const Summary& s = cold[static_cast<size_t>(m * N + start - 1)];
      out.rows.push_back({inst.family, inst.arm, inst.id, spec.methods[static_cast<size_t>(m)].name,
                          "cold", inst.index, 0, s.success(), trialsOf(s), false,
                          seedOf(m, start)});
    }
  for (const Warm& w : warm) {
    const SuiteInstance& inst = instances[static_cast<size_t>(w.start - 1)];
    const auto it = w.s.properties.find("warm_start_proposal_success");
    out.rows.push_back({inst.family, inst.arm, inst.id, spec.methods[static_cast<size_t>(w.m)].name,
                        toString(w.kind), inst.index, w.library, w.s.success(), trialsOf(w.s),
                        it != w.s.properties.end() && it->second > 0, seedOf(w.m, w.start)});
  }
  std::sort(out.rows.begin(), out.rows.end(), [](const TransferRow& a, const TransferRow& b) {
    return std::tie(a.family, a.arm, a.method, a.index, a.mode) <
           std::tie(b.family, b.arm, b.method, b.index, b.mode);
  });
  {
    std::string lines, csv =
                           "family,arm,instance,index,method,mode,library_size,success,trials,"
                           "proposal_success,seed\n";
    for (const auto& r : out.rows) {
      lines += json({{"family", r.family},
                     {"arm", r.arm},
                     {"instance", r.instance},
                     {"index", r.index},
                     {"method", r.method},
                     {"mode", r.mode},
                     {"library_size", r.library_size},
                     {"success", r.success},
                     {"trials", r.trials},
                     {"proposal_success", r.proposal_success},
                     {"seed", r.seed}})
                   .dump() +
               "\n";
      csv += r.family + "," + r.arm + "," + r.instance + "," + std::to_string(r.index) + "," +
             r.method + "," + r.mode + "," + std::to_string(r.library_size) + "," +
             (r.success ? "1" : "0") + "," + std::to_string(r.trials) + "," +
             (r.proposal_success ? "1" : "0") + "," + std::to_string(r.seed) + "\n";
    }
    std::ofstream(dir / "transfer.jsonl") << lines;
    std::ofstream(dir / "transfer.csv") << csv;
  }
  // Per family, arm, method and mode over the instances with a large enough library (for cold:
  // the same instances, so the columns compare like with like).
  std::map<std::tuple<std::string, std::string, std::string, std::string>,
           std::vector<const TransferRow*>>
      groups;
  std::map<std::tuple<std::string, std::string, std::string, int>, int> library_at;
  for (const auto& r : out.rows)
    if (r.mode != "cold") library_at[{r.family, r.arm, r.method, r.index}] = r.library_size;
  for (const auto& r : out.rows) {
    const auto l = library_at.find({r.family, r.arm, r.method, r.index});
    if (l == library_at.end() || l->second < o.min_library) continue;
    groups[{r.family, r.arm, r.method, r.mode}].push_back(&r);
  }
  for (const auto& [k, rows] : groups) {
    TransferSummaryRow t{std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k)};
    std::vector<double> trials;
    for (const TransferRow* r : rows) {
      ++t.instances;
      t.successes += r->success;
      t.proposal_successes += r->proposal_success;
      trials.push_back(static_cast<double>(r->trials));
    }
    t.median_trials = median(trials);
    out.summary.push_back(t);
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // transfer.md
  std::ostringstream md;
  md << "# Transfer: reuse when the obstacle moves\n\n"
     << "Each instance of a family is learned cold (from the demonstration) and warm (from a "
        "proposal made from the library of the cold solutions, by every method, of the instances "
        "before it in the same family and arm; the proposal is trial 1). Same seed for both. Cap "
     << cap
     << " trials; failures count as the cap. The table covers the instances whose library "
        "held solutions of at least "
     << o.min_library << " earlier instances. Wall time " << num(out.wall_time_s) << " s.\n\n"
     << "| family | arm | method | instances | cold: success, median trials | nearest: success, "
        "median trials, proposal alone | regression: success, median trials, proposal alone | "
        "warm / cold (best proposal) |\n|---|---|---|---|---|---|---|---|\n";
  std::map<std::tuple<std::string, std::string, std::string>,
           std::map<std::string, TransferSummaryRow>>
      by;
  for (const auto& t : out.summary) by[{t.family, t.arm, t.method}][t.mode] = t;
  for (const auto& kv : by) {
    const auto& k = kv.first;
    const auto& modes = kv.second;  // a named reference: C++17 lambdas cannot capture bindings
    auto cell = [&](const std::string& mode, bool proposal) {
      const auto it = modes.find(mode);
      if (it == modes.end()) return std::string("–");
      const auto& t = it->second;
      std::string s = std::to_string(t.successes) + "/" + std::to_string(t.instances) + ", " +
                      num(t.median_trials);
      if (proposal)
        s += ", " + std::to_string(t.proposal_successes) + "/" + std::to_string(t.instances);
      return s;
    };
    const auto c = modes.find("cold");
    double ratio = std::numeric_limits<double>::quiet_NaN();
    if (c != modes.end() && c->second.median_trials > 0)
      for (const char* w : {"nearest", "regression"}) {
        const auto it = modes.find(w);
        if (it == modes.end()) continue;
        const double r = it->second.median_trials / c->second.median_trials;
        if (std::isnan(ratio) || r < ratio) ratio = r;
      }
    md << "| " << std::get<0>(k) << " | " << std::get<1>(k) << " | `" << std::get<2>(k) << "` | "
       << (c != modes.end() ? c->second.instances : 0) << " | " << cell("cold", false) << " | "
       << cell("nearest", true) << " | " << cell("regression", true) << " | " << num(ratio, 2)
       << " |\n";
  }
  md << "\n## Trials against library size\n\nPer family, arm and method: the trials (failures "
        "at the cap) at each instance, in order, with the size of the library its proposals came "
        "from (`transfer.csv` has every run).\n\n";
  std::map<std::tuple<std::string, std::string, std::string>,
           std::map<int, std::map<std::string, const TransferRow*>>>
      curve;
  for (const auto& r : out.rows) curve[{r.family, r.arm, r.method}][r.index][r.mode] = &r;
  for (const auto& [k, per] : curve) {
    md << "### " << std::get<0>(k) << ", " << std::get<1>(k) << ", `" << std::get<2>(k)
       << "`\n\n| instance | library size | cold | nearest | regression |\n|---|---|---|---|---|\n";
    for (const auto& ip : per) {
      const int index = ip.first;
      const auto& modes = ip.second;
      auto v = [&](const char* m) {
        const auto it = modes.find(m);
        return it == modes.end() ? std::string("–") : std::to_string(it->second->trials);
      };
      const auto w = modes.find("nearest");
      md << "| " << index << " | " << (w == modes.end() ? 0 : w->second->library_size) << " | "
         << v("cold") << " | " << v("nearest") << " | " << v("regression") << " |\n";
    }
    md << "\n";
  }
  // Figures: per family and arm, the trials of each instance against its library size, cold and
  // warm, one colour per method (DIR/figures/transfer_<family>_<arm>.png).
  {
    const bool gnuplot = report::gnuplotAvailable();
    const report::FigureMaker fm(o.out_dir, gnuplot);
    std::map<std::pair<std::string, std::string>, std::vector<const TransferRow*>> fa;
    for (const auto& r : out.rows) fa[{r.family, r.arm}].push_back(&r);
    md << "## Figures\n\n";
    const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
    for (const auto& kv : fa) {
      const std::string name = "transfer_" + kv.first.first + "_" + kv.first.second;
      std::ostringstream d, plot;
      int block = 0;
      for (int m = 0; m < M; ++m) {
        const std::string& method = spec.methods[static_cast<size_t>(m)].name;
        for (const char* mode : {"cold", "nearest", "regression"}) {
          d << "# " << method << " " << mode << "\n";
          int rows = 0;
          for (const TransferRow* r : kv.second) {
            if (r->method != method || r->mode != mode) continue;
            // Cold rows sit at their instance's library size, read from its warm row.
            const auto l = library_at.find({r->family, r->arm, r->method, r->index});
            const int lib = r->mode == std::string("cold") ? (l == library_at.end() ? 0 : l->second)
                                                           : r->library_size;
            d << lib << ' ' << r->trials << '\n';
            ++rows;
          }
          d << "\n\n";
          if (rows)
            plot << (block ? ", \\\n     " : "") << "'" << name << ".dat' index " << block
                 << " u 1:2 w lp lw 1.5 pt " << (mode == std::string("cold") ? 6 : 7) << " dt "
                 << (mode == std::string("cold")      ? 1
                     : mode == std::string("nearest") ? 2
                                                      : 3)
                 << " lc rgb '" << colours[m % 4] << "' title '" << method << " " << mode << "'";
          ++block;
        }
      }
      fm.writeFile(name + ".dat", d.str());
      std::ostringstream g;
      g << fm.preamble(name, 1000, 560) << "set title 'Transfer, " << kv.first.first << " / "
        << kv.first.second << ": trials against the library size (failures at " << cap
        << ")'\nset xlabel 'earlier instances solved (library size)'\n"
        << "set ylabel 'trials to success (log scale)'\nset logscale y\nset yrange [0.7:"
        << static_cast<double>(cap) * 1.6 << "]\nset grid\nset key outside right top\nplot "
        << plot.str() << "\n";
      if (fm.render(name, g.str()))
        md << "![" << name << "](figures/" << name << ".png)\n\n";
      else
        md << "- `figures/" << name << ".gp`" << (gnuplot ? ": gnuplot failed" : " (no gnuplot)")
           << "\n\n";
    }
  }
  std::ofstream(dir / "transfer.md") << md.str();
  return out;
}

}  // namespace imitate
