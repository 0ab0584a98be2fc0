#!/usr/bin/python3
"""What the Python module costs over the same C++ calls, measured in one process:

1. plan overhead: RRT-Connect on MotionBenchMaker problems. Per problem, the same solve (same
   checker, planner, seed: the same work) timed from Python around ArmPlanner.solve and
   replan.plan(checker, ...), and timed in a C++ loop inside the module (_cpp_solve_seconds),
   interleaved; overhead = median Python time - median C++ time.
2. validate_batch throughput: 100,000 random configurations, Python call against the C++
   states_free loop on the same array.
3. with --threads: two Python threads each planning in 2D (RRT*, a fixed iteration count)
   against one thread doing both solves: the speed-up the released GIL gives (about 2 on two
   idle cores; a loaded machine gives less, which is why no unit test asserts it).

Usage (pin it to one idle core; two for --threads):
  taskset -c 1 /usr/bin/python3 bench/python_bench.py [--robot-dir DIR --problems DIR] [--repeats N]
  taskset -c 1,2 /usr/bin/python3 bench/python_bench.py --threads
Without --robot-dir (a directory with panda_spherized.urdf and panda.srdf) it uses the built-in
FR3 and the tests' FR3 problems. PYTHONPATH must reach the built package (build/release/python).
"""

import argparse
import os
import statistics
import sys
import threading
import time

import numpy as np

import replan

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def median(v):
    return statistics.median(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--robot-dir", help="directory of panda_spherized.urdf and panda.srdf")
    ap.add_argument("--problems", help="MotionBenchMaker problems directory (families inside)")
    ap.add_argument("--per-family", type=int, default=10, help="problems per family (default 10)")
    ap.add_argument("--repeats", type=int, default=21, help="timed calls per problem and side (default 21)")
    ap.add_argument("--batch", type=int, default=100000, help="configurations for validate_batch")
    ap.add_argument("--threads", action="store_true", help="also the two-thread planning speed-up")
    a = ap.parse_args()

    if a.robot_dir:
        robot = replan.panda(a.robot_dir)
        problems_dir = a.problems or os.path.join(REPO, "..", "shared", "mbm", "panda")
    else:
        robot = replan.Robot.fr3()
        problems_dir = a.problems or os.path.join(REPO, "tests", "data", "mbm_fr3")
    problems = replan.list_mbm_problems(problems_dir)
    chosen, seen = [], {}
    for p in problems:
        if seen.get(p["family"], 0) < a.per_family:
            seen[p["family"]] = seen.get(p["family"], 0) + 1
            chosen.append(p)
    print(f"robot {robot.name} ({robot.dof} joints, {len(robot.sphere_radii)} spheres), "
          f"{len(chosen)} problems from {problems_dir}, {a.repeats} calls per side, replan {replan.__version__}")

    wall0, cpu0 = time.perf_counter(), time.process_time()
    planner = replan.ArmPlanner("rrt-connect")
    over_solve, over_plan, over_fresh, cpp_med = [], [], [], []
    for k, p in enumerate(chosen):
        prob = replan.load_mbm_problem(p["request_file"], p["scene_file"], robot)
        checker = replan.Checker(robot, prob.env)
        if not (checker.validate(prob.start) and checker.validate(prob.goal)):
            continue
        py_solve, py_plan, cpp, cpp_fresh = [], [], [], []
        for _ in range(a.repeats):
            t = time.perf_counter()
            r = planner.solve(checker, prob.start, prob.goal, 1.0, k)
            py_solve.append(time.perf_counter() - t)
            t = time.perf_counter()
            replan.plan(checker, prob.start, prob.goal, planner="rrt-connect", budget=1.0, seed=k)
            py_plan.append(time.perf_counter() - t)
            cpp.extend(planner._cpp_solve_seconds(checker, prob.start, prob.goal, 1.0, k, 1))
            cpp_fresh.extend(planner._cpp_solve_seconds(checker, prob.start, prob.goal, 1.0, k, 1, True))
        if not r.solved:
            continue
        over_solve.append(median(py_solve) - median(cpp))
        over_plan.append(median(py_plan) - median(cpp))
        over_fresh.append(median(py_plan) - median(cpp_fresh))
        cpp_med.append(median(cpp))
    print(f"plan: {len(cpp_med)} solved problems; C++ solve median of medians {1e6 * median(cpp_med):.1f} us")
    print(f"  overhead of ArmPlanner.solve over the C++ call: median {1e6 * median(over_solve):.2f} us "
          f"(p90 {1e6 * np.percentile(over_solve, 90):.2f} us)")
    print(f"  overhead of replan.plan(checker, ...) over the C++ call: median "
          f"{1e6 * median(over_plan):.2f} us (p90 {1e6 * np.percentile(over_plan, 90):.2f} us); "
          f"over C++ making a planner and solving: median {1e6 * median(over_fresh):.2f} us")

    rng = np.random.default_rng(1)
    env = replan.Environment()
    env.add_box([0.45, 0.0, 0.25], [0.3, 0.6, 0.5])
    env.add_sphere([0.0, 0.5, 0.4], 0.15)
    checker = replan.Checker(robot, env)
    Q = rng.uniform(robot.lower, robot.upper, size=(a.batch, robot.dof))
    py, cpp = [], []
    for _ in range(max(5, a.repeats // 2)):
        t = time.perf_counter()
        checker.validate_batch(Q)
        py.append(time.perf_counter() - t)
        cpp.extend(replan._replan._cpp_validate_batch_seconds(checker, Q, 1))
    ratio = median(cpp) / median(py)
    print(f"validate_batch of {a.batch} configurations ({checker.kernel}): Python {1e3 * median(py):.2f} ms, "
          f"C++ {1e3 * median(cpp):.2f} ms: {100 * ratio:.1f}% of the C++ throughput "
          f"({a.batch / median(py) / 1e6:.2f} M configurations/s)")
    if a.threads:
        thread_speedup(a.repeats)
    print(f"total: {time.perf_counter() - wall0:.2f} s wall, {time.process_time() - cpu0:.2f} s CPU")
    return 0


def thread_speedup(repeats):
    """Two 2D solves one after the other, then in two threads: the best ratio over the repeats."""
    world = replan.World.builtin("random-rectangles", seed=3)
    view = replan.SensedView.full_knowledge(world)

    def solve(seed):
        p = replan.Planner("rrt-star", {"max_iterations": 2500})
        p.solve(world.start, world.goal, view, budget=float("inf"), seed=seed)

    solve(1)  # warm up
    ratios = []
    for _ in range(max(3, repeats // 4)):
        t = time.perf_counter()
        solve(1)
        solve(2)
        one = time.perf_counter() - t
        threads = [threading.Thread(target=solve, args=(s,)) for s in (1, 2)]
        t = time.perf_counter()
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        ratios.append(one / (time.perf_counter() - t))
    print(f"threads: two RRT* solves in two threads vs one after the other: speed-up best "
          f"{max(ratios):.2f}x, median {median(ratios):.2f}x ({len(ratios)} repeats, {os.cpu_count()} CPUs)")


if __name__ == "__main__":
    sys.exit(main())
