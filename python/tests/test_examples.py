"""The Python examples run, say what they did and write only into --out."""

import os
import subprocess
import sys

import pytest

from conftest import REPO, subprocess_env

EXAMPLES = os.path.join(REPO, "examples", "python")


def run_example(name, tmp_path, *args):
    out = tmp_path / "out"
    env = subprocess_env()
    proc = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), "--out", str(out), *args],
                          capture_output=True, text=True, timeout=120, env=env, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # Nothing but --out was written (the working directory holds only it).
    assert sorted(os.listdir(tmp_path)) == ["out"]
    return proc.stdout, out


def test_incremental_2d(tmp_path):
    stdout, out = run_example("incremental_2d.py", tmp_path)
    assert "outcome: reached_goal" in stdout
    assert "competitive ratio:" in stdout and "full-knowledge optimum" in stdout
    assert (out / "incremental_2d.png").stat().st_size > 1000


def test_plan_panda_falls_back_to_the_fr3(tmp_path):
    empty = tmp_path / "out" / "no-robot"
    empty.mkdir(parents=True)
    stdout, out = run_example("plan_panda.py", tmp_path, "--robot-dir", str(empty))
    assert "built-in FR3" in stdout
    assert "rrt-connect: solved" in stdout
    assert "valid: True" in stdout
    lines = (out / "path.csv").read_text().splitlines()
    assert lines[0].startswith("fr3_joint1") and len(lines) >= 3


def test_plan_panda_default(tmp_path):
    stdout, out = run_example("plan_panda.py", tmp_path)
    assert "rrt-connect: solved" in stdout
    assert ("the Panda from" in stdout) or ("built-in FR3" in stdout)
    assert (out / "path.csv").exists()


def test_experiment(tmp_path):
    pytest.importorskip("pandas")
    stdout, out = run_example("experiment.py", tmp_path)
    assert "ran 32 runs" in stdout
    assert "RRT-Connect (smoothed)" in stdout
    pngs = [f for f in os.listdir(out) if f.endswith(".png")]
    assert len(pngs) == 2
    assert (out / "results.sqlite").exists()
    again, _ = run_example("experiment.py", tmp_path)
    assert "ran 0 runs (32 already" in again
