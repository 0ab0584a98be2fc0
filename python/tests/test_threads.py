"""Threads: planners and checkers release the GIL, so Python threads that each run their own
Planner plan in parallel, and their results do not depend on the threads. Nothing here measures
speed (bench/python_bench.py --threads prints the two-thread speed-up): the GIL tests count the
main thread's bytecode while a call runs, which a loaded machine slows but cannot break."""

import os
import sys
import threading
import time

import numpy as np
import pytest

import replan
from conftest import DATA, INF, random_configs

ITERATIONS = 2500  # one solve: ~0.1-0.2 s of one core


@pytest.fixture(scope="module")
def problem():
    world = replan.World.builtin("random-rectangles", seed=3)
    return world, replan.SensedView.full_knowledge(world)


def solve(problem, seed):
    world, view = problem
    planner = replan.Planner("rrt-star", {"max_iterations": ITERATIONS})
    return planner.solve(world.start, world.goal, view, budget=INF, seed=seed)


def in_threads(fn, args_list):
    results = [None] * len(args_list)
    errors = []
    barrier = threading.Barrier(len(args_list))

    def work(i, args):
        try:
            barrier.wait()
            results[i] = fn(*args)
        except BaseException as e:  # noqa: BLE001 - re-raised below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i, a)) for i, a in enumerate(args_list)]
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    elapsed = time.perf_counter() - start
    if errors:
        raise errors[0]
    return results, elapsed


def test_threads_match_the_single_thread_results(problem):
    seeds = [21, 22, 23, 24]
    serial = [solve(problem, s) for s in seeds]
    parallel, _ = in_threads(lambda s: solve(problem, s), [(s,) for s in seeds])
    for a, b in zip(serial, parallel):
        assert a.solved
        assert np.array_equal(a.path, b.path)
        assert a.iterations == b.iterations and a.cost == b.cost


# ---- the GIL is released during every check and plan -------------------------------------------
# Deterministic, whatever the load of the machine: with a switch interval far longer than the
# test, a thread that holds the GIL keeps it until it blocks or releases it (Python never takes
# it from C++ code). So the main thread's counter loop advances while a worker thread is inside
# a call only if that call released the GIL; were it held, the count would be exactly 0. A busy
# machine only makes the loop slower: the worker repeats its call until the main thread has
# counted enough (or a generous deadline passes).

COUNT = 200  # main-thread loop iterations to see inside the calls
DEADLINE = 120.0  # seconds: only reached when the GIL is held


def bytecode_runs_during(call, deadline=DEADLINE):
    """Loop iterations the main thread ran while another thread was inside call()."""
    state = {"inside": False, "count": 0, "error": None}
    done = threading.Event()

    def work():
        try:
            give_up = time.monotonic() + deadline
            while state["count"] < COUNT and time.monotonic() < give_up:
                state["inside"] = True
                call()
                state["inside"] = False
        except BaseException as e:  # noqa: BLE001 - re-raised below
            state["error"] = e
        finally:
            state["inside"] = False
            done.set()

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        t = threading.Thread(target=work)
        t.start()
        while not done.is_set():
            if state["inside"]:
                state["count"] += 1
            # Blocks for a moment, so the worker takes the GIL back when its call has returned;
            # the main thread runs again when the worker's next call releases it.
            time.sleep(0.0001)
        t.join()
    finally:
        sys.setswitchinterval(old)
    if state["error"] is not None:
        raise state["error"]
    return state["count"]


def assert_releases_the_gil(what, call):
    n = bytecode_runs_during(call)
    assert n >= COUNT, f"the main thread ran {n} loop iterations while {what} ran: is the GIL released?"


def test_the_counter_sees_a_held_gil():
    """The probe itself: a call that holds the GIL (a pure-Python loop cannot release it between
    bytecodes, given the switch interval) lets the main thread count nothing."""
    def spin():
        x = 0
        for i in range(20000):
            x += i

    assert bytecode_runs_during(spin, deadline=0.3) == 0


def test_gil_is_released_while_planning(problem):
    assert_releases_the_gil("Planner.solve", lambda: solve(problem, 5))


def test_gil_is_released_while_simulating(problem):
    world, _ = problem
    planner = replan.Planner("rrt-connect", {"max_iterations": 2000})
    assert_releases_the_gil("simulate_run", lambda: replan.simulate_run(world, planner, budget=10.0, seed=1))


def test_gil_is_released_while_planning_the_arm(fr3_checker, fr3_problem):
    planner = replan.ArmPlanner("rrt-connect", {"max_iterations": 3000})
    assert_releases_the_gil("ArmPlanner.solve", lambda: planner.solve(fr3_checker, fr3_problem.start,
                                                                      fr3_problem.goal, budget=INF, seed=1))


def test_gil_is_released_while_checking(fr3, fr3_checker, fr3_problem):
    qs = random_configs(fr3, 20000, seed=8)
    path = np.array([fr3_problem.start, fr3_problem.start + 0.01, fr3_problem.start])
    assert_releases_the_gil("validate_batch", lambda: fr3_checker.validate_batch(qs))
    assert_releases_the_gil("validate_motion",
                            lambda: fr3_checker.validate_motion(fr3_problem.start, fr3_problem.goal))
    assert_releases_the_gil("validate_path", lambda: fr3_checker.validate_path(path))


def test_gil_is_released_while_simplifying(fr3_checker, fr3_problem):
    r = replan.ArmPlanner("rrt-connect", {"max_iterations": 3000}).solve(
        fr3_checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=2)
    assert r.solved
    assert_releases_the_gil("simplify", lambda: replan.simplify(fr3_checker, r.path, smoothing_passes=2))


def test_shared_checker_from_threads(fr3, fr3_problem):
    checker = replan.Checker(fr3, fr3_problem.env)
    qs = random_configs(fr3, 4000, seed=3)
    expected = checker.validate_batch(qs)
    chunks = np.array_split(qs, 4)
    results, _ = in_threads(lambda q: checker.validate_batch(q), [(c,) for c in chunks])
    assert np.array_equal(np.concatenate(results), expected)


def test_arm_planners_in_threads(fr3, fr3_problem):
    checker = replan.Checker(fr3, fr3_problem.env)

    def plan(seed):
        p = replan.ArmPlanner("rrt-connect", {"max_iterations": 3000})
        return p.solve(checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=seed)

    serial = [plan(s) for s in (1, 2, 3)]
    parallel, _ = in_threads(plan, [(s,) for s in (1, 2, 3)])
    for a, b in zip(serial, parallel):
        assert a.solved and np.array_equal(a.path, b.path)


def test_experiment_progress_from_worker_threads(tmp_path):
    lines = []
    r = replan.run_experiment(os.path.join(DATA, "experiment_tiny.toml"), str(tmp_path / "t.sqlite"), jobs=2,
                              progress=lines.append)
    assert r["ran"] == 32 and lines
    assert len(replan.Results(str(tmp_path / "t.sqlite")).runs()) == 32


# ---- one planner object used by two threads at once ------------------------------------------
# The GIL is released while a planner runs, so nothing but the binding can stop two Python
# threads from running the same Planner at once. Whatever the binding does about it (serialise
# the calls, or refuse the second with a Python exception), the interpreter must not crash and a
# result it returns must be the one a single thread gets. Run in a subprocess: a crash fails
# this test instead of ending the whole suite.

SHARED_SCRIPT = r"""
import sys, threading
import numpy as np
import replan
INF = float("inf")
kind = sys.argv[1]
if kind == "arm":
    robot = replan.Robot.fr3()
    prob = replan.load_mbm_problem(sys.argv[2] + "/post/request0001.yaml", sys.argv[2] + "/post/scene0001.yaml", robot)
    checker = replan.Checker(robot, prob.env)
    make = lambda: replan.ArmPlanner("aorrtc", {"max_iterations": 1500})
    call = lambda p, s: p.solve(checker, prob.start, prob.goal, budget=INF, seed=s).path
else:
    world = replan.World.builtin("random-rectangles", seed=3)
    view = replan.SensedView.full_knowledge(world)
    make = lambda: replan.Planner("rrt-star", {"max_iterations": 1500})
    if kind == "solve":
        call = lambda p, s: p.solve(world.start, world.goal, view, budget=INF, seed=s).path
    else:
        call = lambda p, s: replan.simulate_run(world, p, budget=10.0, seed=s).global_path
reference = {s: call(make(), s) for s in (1, 2)}
shared = make()
bad, refused = [], []
def work(s):
    for _ in range(4):
        try:
            out = call(shared, s)
        except Exception as e:  # a clear refusal is acceptable
            refused.append(repr(e))
            continue
        if not np.array_equal(out, reference[s]):
            bad.append(s)
threads = [threading.Thread(target=work, args=(s,)) for s in (1, 2)]
for t in threads: t.start()
for t in threads: t.join()
print("wrong results:", len(bad), "refused:", len(refused), refused[:1])
sys.exit(1 if bad else 0)
"""


@pytest.mark.parametrize("kind", ["solve", "simulate_run", "arm"])
def test_one_planner_shared_by_two_threads_does_not_crash(kind):
    import subprocess
    import sys

    from conftest import FR3_PROBLEMS, subprocess_env

    env = subprocess_env()
    proc = subprocess.run([sys.executable, "-c", SHARED_SCRIPT, kind, FR3_PROBLEMS], env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, (
        f"two threads sharing one {kind} planner: exit code {proc.returncode} "
        f"({'crashed, signal ' + str(-proc.returncode) if proc.returncode < 0 else 'wrong results'})\n"
        f"{proc.stdout}{proc.stderr[-2000:]}")
