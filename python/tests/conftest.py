"""Shared fixtures of the replan Python tests.

Run with Debian's interpreter and the build tree on the path:

    PYTHONPATH=build/release/python /usr/bin/python3 -m pytest -q python/tests

Everything here is small and deterministic: planners are bounded by `max_iterations` (with an
infinite or large wall-clock budget) so that a seed fixes a run exactly, whatever the load of
the machine.
"""

from __future__ import annotations

import os

import matplotlib

matplotlib.use("Agg")  # never open a window, whatever DISPLAY says

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import replan  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DATA = os.path.join(REPO, "tests", "data")
WORLDS = os.path.join(REPO, "worlds")
FR3_PROBLEMS = os.path.join(DATA, "mbm_fr3")
INF = float("inf")


@pytest.fixture(scope="session")
def repo() -> str:
    return REPO


@pytest.fixture(scope="session")
def data_dir() -> str:
    return DATA


@pytest.fixture(scope="session")
def wall_gap():
    return replan.World.builtin("wall-gap")


@pytest.fixture(scope="session")
def random_world():
    return replan.World.builtin("random-rectangles", seed=3)


@pytest.fixture(scope="session")
def fr3():
    return replan.Robot.fr3()


@pytest.fixture(scope="session")
def fr3_problem(fr3):
    """The first FR3 MotionBenchMaker problem of tests/data (a post beside the arm)."""
    return replan.load_mbm_problem(os.path.join(FR3_PROBLEMS, "post", "request0001.yaml"),
                                   os.path.join(FR3_PROBLEMS, "post", "scene0001.yaml"), fr3)


@pytest.fixture(scope="session")
def fr3_checker(fr3, fr3_problem):
    return replan.Checker(fr3, fr3_problem.env)


@pytest.fixture(scope="session")
def tiny_db(tmp_path_factory):
    """tests/data/experiment_tiny.toml run once into a database shared by the experiment tests."""
    db = str(tmp_path_factory.mktemp("tiny") / "tiny.sqlite")
    lines = []
    result = replan.run_experiment(os.path.join(DATA, "experiment_tiny.toml"), db, progress=lines.append)
    return {"db": db, "result": result, "lines": lines}


def random_configs(robot, n: int, seed: int, margin: float = 0.0) -> np.ndarray:
    """n configurations uniform in the joint limits widened by `margin` (rad) on each side."""
    rng = np.random.default_rng(seed)
    lo, hi = robot.lower - margin, robot.upper + margin
    return lo + rng.random((n, robot.dof)) * (hi - lo)


def subprocess_env() -> dict:
    """The environment for a child Python: this one, with the replan that was imported first on
    PYTHONPATH as an absolute path (so it holds in any working directory)."""
    env = dict(os.environ)
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(replan.__file__)))
    paths = [package_parent] + [os.path.abspath(p) for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    env["PYTHONPATH"] = os.pathsep.join(paths)
    env["MPLBACKEND"] = "Agg"
    return env


def path_length(path: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum()) if len(path) > 1 else 0.0
