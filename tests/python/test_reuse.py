"""Suites and reuse from Python: the standard suite's quick slice through run_experiment, a
SolutionLibrary built from NumPy arrays (round trip, proposals exact on stored instances), solve
warm-started from its own solution in one trial, and the transfer run."""

import json
import os

import numpy as np
import pytest

import imitate


def source(*parts):
    root = os.environ.get("IMITATE_SOURCE_DIR")
    if not root:
        pytest.skip("IMITATE_SOURCE_DIR is not set (run the tests through ctest)")
    return os.path.join(root, *parts)


def test_suite_quick_through_run_experiment(tmp_path):
    out = imitate.run_experiment(source("experiments", "suites", "standard.yaml"), tmp_path / "s",
                                 jobs=2, quick=True, report=False)
    assert out["cells_total"] == out["cells_run"] == 60
    records = imitate.load_results(tmp_path / "s")
    assert {r["family"] for r in records} == {"plate", "shelf", "slot", "bar", "clutter"}
    assert not any(r["success"] for r in records if r["method"] == "ds-only")


def test_library_round_trip_and_exact_proposals(tmp_path):
    rng = np.random.default_rng(3)
    lib = imitate.SolutionLibrary()
    feats = rng.uniform(-1, 1, size=(6, 4))
    means = rng.uniform(-1, 1, size=(6, 24))
    for i in range(6):
        lib.add("plate", "hoap3", feats[i], means[i], instance="plate/hoap3/%03d" % (i + 1),
                method="cmaes", trials=i + 2, verified=True)
    assert len(lib) == 6 and lib.count("plate", "hoap3") == 6
    lib.save(tmp_path / "lib.jsonl")
    back = imitate.SolutionLibrary.load(tmp_path / "lib.jsonl")
    assert back.entries == lib.entries
    for i in range(6):
        np.testing.assert_array_equal(back.propose("plate", "hoap3", feats[i]), means[i])
        np.testing.assert_allclose(back.propose("plate", "hoap3", feats[i], "regression"),
                                   means[i], atol=1e-6)
    with pytest.raises(ValueError):
        back.propose("plate", "hoap3", feats[0], "mean")
    with pytest.raises(ValueError):
        back.propose("slot", "hoap3", feats[0])


def test_solve_warm_started_from_its_own_solution_takes_one_trial():
    problem = imitate.Problem(scene="paper", start=4)
    cold = imitate.solve(problem, "cmaes", budget=500, seed=3)
    assert cold.success and cold.trials > 1
    warm = imitate.solve(problem, "cmaes", budget=500, seed=3, warm_start=cold.best_params)
    assert warm.success and warm.trials == 1
    assert warm.properties["warm_start_proposal_success"] == 1
    with pytest.raises(ValueError):
        imitate.solve(problem, "cmaes", warm_start=np.zeros(3))


def test_run_transfer_quick(tmp_path):
    t = imitate.run_transfer(source("experiments", "suites", "transfer.yaml"), tmp_path / "t",
                             jobs=2, quick=True, min_library=2)
    cold = [r for r in t["rows"] if r["mode"] == "cold"]
    assert len(cold) == 8  # 4 instances x 2 methods
    assert os.path.exists(t["report"])
    lib = imitate.SolutionLibrary.load(t["library"])
    assert len(lib) == sum(r["success"] for r in cold)
    for r in t["rows"]:
        if r["proposal_success"]:
            assert r["trials"] == 1
