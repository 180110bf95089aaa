"""The experiment harness from Python: a small spec as a dict, records independent of the
thread count and equal to the CLI's, resume, the report, and bad specs."""

import json
import os

import pytest

import imitate

SPEC = {"name": "py", "scene": "default", "starts": {"indices": [1, 20]}, "runs": 2,
        "budget": {"trials": 300}, "seed": 5, "methods": ["ds-only", "cmaes", "pibb"]}
TIMING = {"wall_time_s", "host"}


def stable(records):
    return sorted((json.dumps({k: v for k, v in r.items() if k not in TIMING}, sort_keys=True)
                   for r in records))


def test_records_do_not_depend_on_jobs_and_equal_the_clis(tmp_path, cli):
    one = imitate.run_experiment(SPEC, tmp_path / "one", jobs=1, report=False)
    two = imitate.run_experiment(SPEC, tmp_path / "two", jobs=2)
    assert one["cells_total"] == two["cells_total"] == 12 and one["cells_run"] == 12
    assert two["report"] and os.path.exists(two["report"])
    assert one["report"] is None
    a, b = imitate.load_results(tmp_path / "one"), imitate.load_results(tmp_path / "two")
    assert len(a) == 12 and stable(a) == stable(b)
    spec_file = tmp_path / "spec.yaml"
    spec_file.write_text(json.dumps(SPEC))
    cli(["experiment", "--config", str(spec_file), "--out", str(tmp_path / "cli"), "--jobs", "2",
         "--no-report"])
    assert stable(imitate.load_results(tmp_path / "cli")) == stable(a)
    header, records = imitate.load_results(tmp_path / "one", with_header=True)
    assert header["type"] == "header" and len(records) == 12


def test_resume_runs_only_what_is_missing(tmp_path):
    out = tmp_path / "r"
    imitate.run_experiment(SPEC, out, jobs=2, report=False)
    again = imitate.run_experiment(SPEC, out, jobs=2, resume=True, report=False)
    assert again["cells_skipped"] == 12 and again["cells_run"] == 0
    assert len(imitate.load_results(out)) == 12
    rep = imitate.write_report(str(out))
    assert os.path.exists(rep["report"]) and "cmaes" in rep["method_table"]


def test_bad_specs_and_missing_results_raise(tmp_path):
    with pytest.raises(ValueError, match="unknown method"):
        imitate.run_experiment(dict(SPEC, methods=["nope"]), tmp_path / "x")
    with pytest.raises(ValueError, match="runs"):
        imitate.run_experiment(dict(SPEC, runs=0), tmp_path / "x")
    with pytest.raises(ValueError, match="out"):
        imitate.run_experiment(SPEC)
    with pytest.raises(FileNotFoundError):
        imitate.load_results(tmp_path / "nothing")
    with pytest.raises(FileNotFoundError, match="missing.yaml"):
        imitate.run_experiment(str(tmp_path / "missing.yaml"), tmp_path / "x")
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nruns: [\n")
    with pytest.raises(ValueError, match="bad.yaml"):
        imitate.run_experiment(str(bad), tmp_path / "x")
