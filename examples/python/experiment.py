#!/usr/bin/env python3
"""Runs an experiment file into a results database, reads it back as a table and plots the
success rate against the planning budget, per world.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/experiment.py [EXPERIMENT.toml] [--out DIR]

EXPERIMENT.toml defaults to tests/data/experiment_tiny.toml. Writes only into DIR (default: a
new directory under the system temp dir): results.sqlite and success-<world>.png. Running it
again with the same --out resumes: finished runs are not run again.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")

import replan  # noqa: E402
import replan.plotting  # noqa: E402

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").lower()


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("experiment", nargs="?", default=os.path.join(REPO, "tests", "data", "experiment_tiny.toml"))
    ap.add_argument("--out", help="directory for the database and the figures (default: a new temp directory)")
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args(argv)

    out = args.out or tempfile.mkdtemp(prefix="replan-experiment-")
    os.makedirs(out, exist_ok=True)
    print(f"output directory: {out}")
    db = os.path.join(out, "results.sqlite")

    experiment = replan.Experiment.from_file(args.experiment)
    print(f"experiment '{experiment.name}' ({args.experiment}): {experiment.total_runs} runs, "
          f"budgets {experiment.budgets} s, master seed {experiment.seed}")
    r = replan.run_experiment(experiment, db, jobs=args.jobs, progress=lambda line: print("  " + line.strip()))
    print(f"ran {r['ran']} runs ({r['already_done']} already in {db}) in {r['seconds']:.2f} s")

    # The rows: a pandas DataFrame when pandas is there, else plain dicts.
    results = replan.Results(db)
    try:
        frame = results.runs_frame()
    except ImportError:
        frame = None
    if frame is not None:
        table = frame.pivot_table(index="planner", columns="budget", values="success", aggfunc="mean")
        print("\nsuccess rate over all worlds (pandas):")
        print(table.to_string(float_format=lambda x: f"{x:.2f}"))
    else:
        rows = results.runs()
        print(f"\n{len(rows)} runs (pandas is not installed: rows as dicts)")
        cells = {}
        for row in rows:
            cells.setdefault((row["planner"], row["budget"]), []).append(row["success"])
        for (planner, budget), ok in sorted(cells.items()):
            print(f"  {planner:28s} {budget:8g} s  {sum(ok) / len(ok):.2f}")

    # The statistics per cell, with exact intervals, and one figure per world.
    summary = replan.ResultsSummary(db)
    print("\nsuccess per planner x budget (ResultsSummary.cell, 95% Clopper-Pearson intervals):")
    for world in summary.worlds:
        print(f"  {world}")
        rows = []
        for planner in summary.planners:
            for budget in summary.budgets:
                c = summary.cell(planner, world, budget)
                lo, hi = c["success_ci"]
                rows.append({"planner": planner, "budget": budget, "success_rate": c["success_rate"],
                             "success_ci": c["success_ci"]})
                median = c["path_length"]["median"]
                print(f"    {planner:28s} {budget:8g} s  {c['successes']:3d}/{c['runs']:<3d} "
                      f"= {c['success_rate']:.2f} [{lo:.2f}, {hi:.2f}]  median length {median:.3f}")
        fig, ax = replan.plotting.plot_success_against_budget(rows)
        ax.set_title(f"{summary.name}: {world}")
        png = os.path.join(out, f"success-{slug(world)}.png")
        fig.savefig(png, dpi=110)
        print(f"    figure: {png}")
    print(f"\noutput: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
