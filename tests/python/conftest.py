"""Shared fixtures of the Python tests. ctest sets PYTHONPATH to the build tree's python/ and
names the CLI, the source tree and the shared data in the environment."""

import os
import subprocess

import pytest


def _env_path(name):
    value = os.environ.get(name)
    if not value:
        pytest.skip("%s is not set (run the tests through ctest)" % name)
    return value


@pytest.fixture(scope="session")
def cli():
    """Runs the `imitate` CLI: cli(args, input=None) -> CompletedProcess (text)."""
    exe = _env_path("IMITATE_CLI")

    def run(args, input=None, check=True):
        proc = subprocess.run([exe] + list(args), input=input, capture_output=True, text=True)
        if check and proc.returncode != 0:
            raise AssertionError("imitate %s failed (%d): %s" % (" ".join(args), proc.returncode,
                                                                 proc.stderr))
        return proc

    return run


@pytest.fixture(scope="session")
def shared_dir():
    return _env_path("IMITATE_SHARED_DIR")


@pytest.fixture(scope="session")
def source_dir():
    return _env_path("IMITATE_SOURCE_DIR")


@pytest.fixture(scope="session")
def paper_problem():
    import imitate
    return imitate.Problem(scene="paper", start=1)
