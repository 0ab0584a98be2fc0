"""Figures of 2D runs with matplotlib (Debian: python3-matplotlib): the world, the area the
robot sensed, the paths it planned and the path it followed, the figure a researcher wants first.

    fig, ax = replan.plotting.plot_run(world, run)
    fig.savefig("run.png")
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from ._replan import Run, World


def _axes(ax):
    if ax is not None:
        return ax.figure, ax
    import matplotlib

    if not _has_display():
        matplotlib.use("Agg")  # no display: draw to files
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 6))
    return fig, ax


def _has_display() -> bool:
    import os

    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def plot_world(world: World, ax=None, time: float = 0.0, known: Optional[np.ndarray] = None):
    """Draws the bounds, the rectangles (at `time`), start (circle) and goal (star). Returns (fig, ax)."""
    from matplotlib.patches import Rectangle

    fig, ax = _axes(ax)
    b = world.bounds
    ax.add_patch(Rectangle(b[0], *(b[1] - b[0]), fill=False, edgecolor="black", linewidth=1.0))
    for r in world.rectangles_at(time):
        ax.add_patch(Rectangle((r[0], r[1]), r[2] - r[0], r[3] - r[1], facecolor="0.55", edgecolor="0.35",
                               linewidth=0.5, zorder=1))
    ax.plot(*world.start, "o", color="tab:green", markersize=7, zorder=5, label="start")
    ax.plot(*world.goal, "*", color="tab:red", markersize=12, zorder=5, label="goal")
    ax.set_xlim(b[0][0], b[1][0])
    ax.set_ylim(b[0][1], b[1][1])
    ax.set_aspect("equal")
    return fig, ax


def plot_run(world: World, run: Run, ax=None, show_sensed: bool = True, show_planned: bool = True,
             query: Optional[int] = None, title: Optional[str] = None):
    """Draws one incremental run: the world, the sensed discs (union of the sensor balls), every
    planned path (thin) and the followed global path (thick). With `query`, only the knowledge and
    the plan of that query, and the path followed up to it. Returns (fig, ax)."""
    from matplotlib.patches import Circle

    fig, ax = plot_world(world, ax)
    records = run.query_records
    last = len(records) - 1 if query is None else query
    if query is not None and not 0 <= query < len(records):
        raise ValueError(f"argument 'query': {query} is not a recorded query (0..{len(records) - 1})")
    first = records[last].first_sensed_query if records else 0
    if show_sensed:
        for q in records[first:last + 1]:
            ax.add_patch(Circle(q.start, run.sensor_range, facecolor="tab:blue", alpha=0.08, edgecolor="none",
                                zorder=0))
    if show_planned:
        shown = records[:last + 1] if query is None else [records[last]]
        for i, q in enumerate(shown):
            p = q.planned
            if len(p):
                ax.plot(p[:, 0], p[:, 1], "-", color="tab:orange", linewidth=0.7, alpha=0.7, zorder=2,
                        label="planned" if i == 0 else None)
    if query is None:
        g = run.global_path
    else:
        parts = [q.followed for q in records[:last]]
        g = np.concatenate(parts) if parts else records[last].start[None, :]
    ax.plot(g[:, 0], g[:, 1], "-", color="tab:blue", linewidth=2.0, zorder=3, label="followed")
    if records:
        starts = np.array([q.start for q in records[:last + 1]])
        ax.plot(starts[:, 0], starts[:, 1], ".", color="tab:blue", markersize=4, zorder=4)
    ax.set_title(title or f"{world.name}: {run.outcome}, length {run.path_length:.3f}, {run.queries} queries")
    ax.legend(loc="lower right", fontsize="small")
    return fig, ax


def plot_success_against_budget(rows, ax=None):
    """Success rate (with exact 95% intervals) against the planning budget, one line per planner.
    `rows`: dicts with planner, budget, successes, runs (e.g. from a Results table). Returns (fig, ax)."""
    fig, ax = _axes(ax)
    by_planner = {}
    for r in rows:
        by_planner.setdefault(r["planner"], []).append(r)
    for name, rs in by_planner.items():
        rs.sort(key=lambda r: r["budget"])
        b = np.array([r["budget"] for r in rs])
        s = np.array([r["success_rate"] for r in rs])
        ax.plot(b, s, "o-", label=name)
        if all("success_ci" in r for r in rs):
            lo = np.array([r["success_ci"][0] for r in rs])
            hi = np.array([r["success_ci"][1] for r in rs])
            ax.fill_between(b, lo, hi, alpha=0.15)
    ax.set_xscale("log")
    ax.set_xlabel("planning budget per query (s)")
    ax.set_ylabel("success rate")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize="small")
    return fig, ax
