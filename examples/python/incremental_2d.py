#!/usr/bin/env python3
"""One incremental run in a built-in 2D world, compared with the full-knowledge optimum.

The robot plans with `--planner` for `--budget` seconds per query, follows the path to the edge
of what it has sensed, senses, and plans again until it reaches the goal. The run's length is
compared with the oracle's exact optimum of the fully known world (the competitive ratio), and
the run is drawn with replan.plotting.plot_run.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/incremental_2d.py [--out DIR]

Writes only DIR/incremental_2d.png (default DIR: a new directory under the system temp dir).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")  # draw to a file, never a window

import replan  # noqa: E402
import replan.plotting  # noqa: E402


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="directory for the figure (default: a new temp directory)")
    ap.add_argument("--world", default="random-rectangles", choices=replan.builtin_world_names())
    ap.add_argument("--world-seed", type=int, default=3, help="generator seed of random-rectangles")
    ap.add_argument("--planner", default="aorrtc", help="a 2D planner (replan.planner_names())")
    ap.add_argument("--budget", type=float, default=0.001, help="planning budget per query, seconds")
    ap.add_argument("--seed", type=int, default=1, help="the run's random seed")
    args = ap.parse_args(argv)

    out = args.out or tempfile.mkdtemp(prefix="replan-incremental-2d-")
    os.makedirs(out, exist_ok=True)
    print(f"output directory: {out}")

    world = replan.World.builtin(args.world, seed=args.world_seed)
    planner = replan.Planner(args.planner)
    print(f"world {world.name} (seed {args.world_seed}): {len(world.rectangles)} rectangles, "
          f"start {tuple(world.start)}, goal {tuple(world.goal)}, sensor range {world.sensor_range}")
    print(f"planner {planner.name}, budget {args.budget * 1e3:g} ms per query, run seed {args.seed}")

    run = replan.simulate_run(world, planner, budget=args.budget, seed=args.seed)
    print(f"outcome: {run.outcome}")
    times = sorted(q.planning_time for q in run.query_records)
    print(f"path length: {run.path_length:.4f} over {run.queries} queries "
          f"(median planning time {times[len(times) // 2] * 1e6:.1f} us per query, "
          f"max overrun {run.max_overrun * 1e6:.1f} us)")

    optimum = replan.optimal_world_cost(world)
    print(f"full-knowledge optimum: {optimum.lower:.4f} (oracle: {optimum.status}, "
          f"relative gap {optimum.relative_gap:.1e})")
    if run.success and optimum.reachable:
        print(f"competitive ratio: {run.path_length / optimum.lower:.3f}")
    else:
        print("competitive ratio: undefined (the run did not reach the goal)")

    fig, ax = replan.plotting.plot_run(world, run)
    ax.plot(optimum.path[:, 0], optimum.path[:, 1], "--", color="tab:green", linewidth=1.0, zorder=3,
            label="optimum (full knowledge)")
    ax.legend(loc="lower right", fontsize="small")
    png = os.path.join(out, "incremental_2d.png")
    fig.savefig(png, dpi=120)
    print(f"figure: {png}")
    return 0 if run.success else 1


if __name__ == "__main__":
    sys.exit(main())
