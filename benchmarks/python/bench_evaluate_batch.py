#!/usr/bin/env python3
"""Rollout rate of the Python module against the C++ library, measured in one run.

For one problem (default: the paper's scene, start 1, blocking contact) and B random parameter
vectors around the model's means, it times
  cpp      a plain C++ loop of Problem::evaluate on one thread (imitate._imitate._time_cpp_loop),
  batch1   problem.evaluate_batch(X, threads=1),
  batch2   problem.evaluate_batch(X, threads=2),
  pyloop   a Python loop of problem.evaluate(x) (per-call overhead, for reference),
each `--repeats` times interleaved, and prints the median rate of each and the ratios
batch1/cpp (target >= 0.8) and batch2/batch1 (target >= 1.7 on 2 free cores). The machine is
shared: read the ratios, not the absolute rates.

  PYTHONPATH=build/release/python /usr/bin/python3 benchmarks/python/bench_evaluate_batch.py
"""

import argparse
import json
import statistics
import time

import numpy as np

import imitate


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", default="paper")
    ap.add_argument("--start", type=int, default=1)
    ap.add_argument("--vectors", type=int, default=10000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--pyloop-vectors", type=int, default=2000)
    ap.add_argument("--json", action="store_true", help="print the figures as one JSON line")
    args = ap.parse_args()

    problem = imitate.Problem(scene=args.scene, start=args.start)
    rng = np.random.default_rng(1)
    X = problem.initial_parameters + 0.3 * rng.standard_normal(
        (args.vectors, problem.parameter_count))
    Xs = X[: args.pyloop_vectors]

    rates = {"cpp": [], "batch1": [], "batch2": [], "pyloop": []}
    reference = None
    for _ in range(args.repeats):
        seconds, total = imitate._imitate._time_cpp_loop(problem, X)
        rates["cpp"].append(len(X) / seconds)
        for threads, key in ((1, "batch1"), (2, "batch2")):
            t0 = time.perf_counter()
            out = problem.evaluate_batch(X, threads=threads)
            rates[key].append(len(X) / (time.perf_counter() - t0))
            # Same numbers as the C++ loop, whatever the thread count.
            assert out["reward"].sum() == total or np.isclose(out["reward"].sum(), total), key
            if reference is None:
                reference = out["reward"]
            assert np.array_equal(out["reward"], reference), key
        t0 = time.perf_counter()
        for x in Xs:
            problem.evaluate(x)
        rates["pyloop"].append(len(Xs) / (time.perf_counter() - t0))

    med = {k: statistics.median(v) for k, v in rates.items()}
    figures = {
        "problem": "%s start %d, %d parameters, %d steps" % (args.scene, args.start,
                                                             problem.parameter_count,
                                                             problem.steps),
        "vectors": args.vectors, "repeats": args.repeats,
        "rate_per_s": {k: round(v) for k, v in med.items()},
        "batch1_over_cpp": round(med["batch1"] / med["cpp"], 3),
        "batch2_over_batch1": round(med["batch2"] / med["batch1"], 3),
        "pyloop_over_cpp": round(med["pyloop"] / med["cpp"], 3),
    }
    if args.json:
        print(json.dumps(figures))
        return
    print("problem: %s" % figures["problem"])
    print("median rollouts/s over %d repeats of %d vectors:" % (args.repeats, args.vectors))
    for k in ("cpp", "batch1", "batch2", "pyloop"):
        print("  %-7s %10.0f" % (k, med[k]))
    print("batch(1 thread) / C++ loop   = %.3f  (target >= 0.8)" % figures["batch1_over_cpp"])
    print("batch(2 threads) / 1 thread  = %.3f  (target >= 1.7)" % figures["batch2_over_batch1"])
    print("python loop / C++ loop       = %.3f" % figures["pyloop_over_cpp"])


if __name__ == "__main__":
    main()
