"""The Python examples run as documented: examples/python/scipy_optimiser.py and
plot_hand_path.py, as subprocesses of this interpreter with small budgets, exit 0 and print
their summary lines; the plot script without matplotlib says so, with it writes the PNG."""

import os
import re
import subprocess
import sys

import pytest


def child_env():
    """This environment with PYTHONPATH made absolute: the examples run in a temporary
    directory, and a relative PYTHONPATH (build/release/python) would not reach the module."""
    env = dict(os.environ)
    if env.get("PYTHONPATH"):
        env["PYTHONPATH"] = os.pathsep.join(os.path.abspath(p)
                                            for p in env["PYTHONPATH"].split(os.pathsep) if p)
    return env


def run_example(source_dir, name, args, cwd, block_matplotlib=False):
    script = os.path.abspath(os.path.join(source_dir, "examples", "python", name))
    assert os.path.isfile(script), script
    if block_matplotlib:  # as if it were not installed: `import matplotlib` raises ImportError
        command = [sys.executable, "-c",
                   "import runpy, sys; sys.modules['matplotlib'] = None; "
                   "sys.argv = sys.argv[1:]; runpy.run_path(sys.argv[0], run_name='__main__')",
                   script] + args
    else:
        command = [sys.executable, script] + args
    proc = subprocess.run(command, cwd=str(cwd), env=child_env(), capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, "%s failed (%d):\n%s%s" % (name, proc.returncode, proc.stdout,
                                                          proc.stderr)
    return proc.stdout


def summary_line(stdout, name):
    """The evaluations and success of the summary line that starts with name + ':'."""
    for line in stdout.splitlines():
        if line.startswith(name + ":"):
            m = re.search(r"evaluations +(\d+), success (yes|no)", line)
            assert m, line
            assert re.search(r"final distance [0-9.]+ rad, min clearance [0-9.]+ mm", line), line
            return int(m.group(1)), m.group(2) == "yes"
    raise AssertionError("no line '%s:' in:\n%s" % (name, stdout))


@pytest.mark.parametrize("start", [1, 8])
def test_scipy_cobyla_and_the_librarys_cobyla(source_dir, tmp_path, start):
    pytest.importorskip("scipy")
    out = run_example(source_dir, "scipy_optimiser.py",
                      ["--start", str(start), "--max-evals", "300"], tmp_path)
    assert out.startswith("problem: scene paper, start %d, 24 parameters" % start), out
    assert summary_line(out, "DS alone") == (1, False)
    scipy_evals, scipy_success = summary_line(out, "scipy COBYLA")
    nlopt_evals, nlopt_success = summary_line(out, "nlopt:LN_COBYLA")
    assert 1 <= scipy_evals <= 300 and 1 <= nlopt_evals <= 300, out
    if start == 8:  # both succeed within a few evaluations from here
        assert scipy_success and nlopt_success, out


def test_scipy_nelder_mead_keeps_to_the_budget(source_dir, tmp_path):
    pytest.importorskip("scipy")
    out = run_example(source_dir, "scipy_optimiser.py",
                      ["--method", "Nelder-Mead", "--max-evals", "20", "--seed", "0"], tmp_path)
    evals, success = summary_line(out, "scipy Nelder-Mead")
    assert evals == 20 and not success, out
    assert summary_line(out, "nlopt:LN_COBYLA")[0] <= 20


def test_plot_hand_path_without_matplotlib(source_dir, tmp_path):
    png = tmp_path / "hand.png"
    out = run_example(source_dir, "plot_hand_path.py", ["--budget", "300", "--out", str(png)],
                      tmp_path, block_matplotlib=True)
    assert re.search(r"^cmaes on scene paper, start 1: \w+ after \d+ trials", out, re.M), out
    assert re.search(r"^DS: +start \(0\.130, -0\.150, -0\.180\) m, end \(", out, re.M), out
    assert re.search(r"^cmaes: +start .* min clearance [0-9.]+ mm", out, re.M), out
    assert "obstacle plate (box): centre (0.170, -0.100, -0.161) m" in out
    assert out.rstrip().endswith("matplotlib not installed: no figure"), out
    assert not png.exists()


def test_plot_hand_path_writes_the_png(source_dir, tmp_path):
    pytest.importorskip("matplotlib")
    png = tmp_path / "hand.png"
    out = run_example(source_dir, "plot_hand_path.py", ["--budget", "300", "--out", str(png)],
                      tmp_path)
    assert "wrote %s" % png in out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
