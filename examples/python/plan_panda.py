#!/usr/bin/env python3
"""Plans a MotionBenchMaker problem with RRT-Connect and prints the path and the timing.

Uses the spherized Panda (replan.panda(): --robot-dir, else $REPLAN_PANDA_DIR, else
../shared/robots/panda beside the repository) with the MotionBenchMaker Panda problems
(--problems, else ../shared/mbm/panda) when both are there (a directory given by --robot-dir
or --problems is the only one tried); otherwise the built-in FR3 with the
problems of tests/data/mbm_fr3, and says so.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/plan_panda.py [--out DIR]

Writes only DIR/path.csv, the planned (simplified) path (default DIR: a new temp directory).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

import numpy as np

import replan

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SHARED = os.path.abspath(os.path.join(REPO, "..", "shared"))


def find_panda(robot_dir):
    """The Panda's directory, or (None, why not)."""
    if robot_dir:  # given: only that one
        candidates = [("--robot-dir", robot_dir)]
    else:
        candidates = [("$REPLAN_PANDA_DIR", os.environ.get("REPLAN_PANDA_DIR")),
                      ("shared/robots/panda", os.path.join(SHARED, "robots", "panda"))]
    tried = []
    for what, d in candidates:
        if not d:
            continue
        if os.path.isfile(os.path.join(d, "panda_spherized.urdf")):
            return os.path.abspath(d), ""
        tried.append(f"{what} ({os.path.abspath(d)})")
    return None, "no panda_spherized.urdf in " + (", ".join(tried) if tried else "any candidate directory")


def find_problems(problems_dir, default):
    d = problems_dir or default
    if d and os.path.isdir(d):
        try:
            found = replan.list_mbm_problems(d)
        except replan.Error as e:  # e.g. no requestNNNN.yaml in it
            return [], str(e)
        if found:
            return found, ""
        return [], f"no MotionBenchMaker problems under {os.path.abspath(d)}"
    return [], f"no problem directory {os.path.abspath(d) if d else '(none given)'}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="directory for path.csv (default: a new temp directory)")
    ap.add_argument("--robot-dir", help="directory of panda_spherized.urdf and panda.srdf")
    ap.add_argument("--problems", help="a MotionBenchMaker directory (<family>/requestNNNN.yaml, sceneNNNN.yaml)")
    ap.add_argument("--family", help="plan the first problem of this family")
    ap.add_argument("--budget", type=float, default=1.0, help="planning budget, seconds")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)

    out = args.out or tempfile.mkdtemp(prefix="replan-plan-panda-")
    os.makedirs(out, exist_ok=True)
    print(f"output directory: {out}")

    panda_dir, why_not = find_panda(args.robot_dir)
    problems, why_no_problems = find_problems(args.problems, os.path.join(SHARED, "mbm", "panda"))
    if panda_dir and problems:
        robot = replan.panda(panda_dir)
        print(f"robot: the Panda from {panda_dir}")
    else:
        reason = why_not if not panda_dir else why_no_problems
        print(f"no Panda setup ({reason}): using the built-in FR3 with tests/data/mbm_fr3 instead")
        robot = replan.Robot.fr3()
        problems, why = find_problems(None, os.path.join(REPO, "tests", "data", "mbm_fr3"))
        if not problems:
            print(f"error: {why}", file=sys.stderr)
            return 2
    if args.family:
        problems = [p for p in problems if p["family"] == args.family]
        if not problems:
            print(f"error: no problem of family '{args.family}'", file=sys.stderr)
            return 2
    p = problems[0]
    print(f"problem: {p['family']}/{p['id']} ({p['request_file']})")

    t0 = time.perf_counter()
    problem = replan.load_mbm_problem(p["request_file"], p["scene_file"], robot)
    checker = replan.Checker(robot, problem.env)
    load_seconds = time.perf_counter() - t0
    print(f"{robot.name}: {robot.dof} joints, {len(robot.sphere_radii)} spheres; scene: "
          f"{problem.env.primitive_count} primitives; SIMD kernel {checker.kernel}; "
          f"loaded in {load_seconds * 1e3:.1f} ms")
    print("start:", np.array2string(problem.start, precision=3))
    print("goal: ", np.array2string(problem.goal, precision=3))

    result = replan.plan(checker, problem.start, problem.goal, planner="rrt-connect", budget=args.budget,
                         seed=args.seed)
    print(f"rrt-connect: {result.status} in {result.seconds * 1e3:.3f} ms, {result.iterations} iterations, "
          f"{len(result.path)} waypoints, cost {result.cost:.3f} rad")
    if not result.solved:
        return 1
    t0 = time.perf_counter()
    path = replan.simplify(checker, result.path, smoothing_passes=2)
    simplify_seconds = time.perf_counter() - t0
    length = float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())
    print(f"simplified in {simplify_seconds * 1e3:.3f} ms: {len(path)} waypoints, cost {length:.3f} rad; "
          f"valid: {checker.validate_path(path)}")
    with np.printoptions(precision=3, suppress=True, linewidth=120):
        for i, q in enumerate(path):
            print(f"  {i:2d} {q}")
    csv = os.path.join(out, "path.csv")
    np.savetxt(csv, path, delimiter=",", header=",".join(robot.joint_names), comments="")
    print(f"path: {csv}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
