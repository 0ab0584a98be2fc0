#!/usr/bin/python3
"""Draws the figures of a replan experiment report from the figure data that
`replan experiment report` writes (figures.json), with matplotlib.

usage: /usr/bin/python3 scripts/figures.py FIGURES.json OUT_DIR [--formats png,svg,pdf] [--jobs N]

Kinds (Sabbadini et al.'s figures):
  paths              the paths travelled in the first runs, coloured by run order, one panel
                     per planner (Fig. 2)
  snapshots          the intermediate paths of one run at chosen queries, sensed area shaded
                     (Fig. 3)
  success_vs_query   success rate at query n with its 95% Clopper-Pearson band (Fig. 4)
  success_vs_budget  total success over a set of worlds against the planning budget (Fig. 5)
Every figure is written as OUT_DIR/<file>.<format> for each of --formats (default png; svg
and pdf are vector copies, slower to write). Figures are drawn by --jobs worker processes
(default: one per CPU). One line "figure K/N FILE" is printed as each figure is done.
Uses Debian's python3-matplotlib (the install script installs it).
"""
import argparse
import json
import math
import multiprocessing
import os
import sys

try:
    import matplotlib
except ImportError:
    sys.stderr.write("figures.py: matplotlib is not installed for %s (Debian: apt-get install "
                     "python3-matplotlib, or bash scripts/install-deps.sh)\n" % sys.executable)
    sys.exit(3)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

FORMATS = ("png", "svg", "pdf")
DATA = {}  # the figure data; main() loads it before the workers fork
UNSENSED = "#c8c8c8"
OBSTACLE = "#303030"
TRAVELLED = "#1a9641"
PLANNED = "#2b6cb0"
START = "#006400"
GOAL = "#d7191c"


def rect_collection(rects, alpha=1.0):
    """The obstacles as one artist (one per rectangle is slow to draw with hundreds of them)."""
    return PatchCollection([Rectangle((r[0], r[1]), r[2] - r[0], r[3] - r[1]) for r in rects],
                           facecolor=OBSTACLE, edgecolor="none", alpha=alpha, zorder=2)


def draw_world(ax, world, obstacle_alpha=1.0):
    lox, loy, hix, hiy = world["bounds"]
    ax.set_xlim(lox, hix)
    ax.set_ylim(loy, hiy)
    ax.set_aspect("equal")  # worlds to scale
    ax.add_collection(rect_collection(world["rects"], alpha=obstacle_alpha))
    ax.set_xlabel("x")
    ax.set_ylabel("y")


def mark_start_goal(ax, start, goal, size=6):
    ax.plot([start[0]], [start[1]], "o", color=START, markersize=size, zorder=6, label="start")
    ax.plot([goal[0]], [goal[1]], "o", color=GOAL, markersize=size, zorder=6, label="goal")


def view_box(world, paths, margin=0.08):
    """The part of the world the paths use, with a margin, kept square and inside the bounds."""
    xs = [world["start"][0], world["goal"][0]]
    ys = [world["start"][1], world["goal"][1]]
    for p in paths:
        xs += [q[0] for q in p]
        ys += [q[1] for q in p]
    lox, loy, hix, hiy = world["bounds"]
    x0, x1, y0, y1 = min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin
    side = max(x1 - x0, y1 - y0)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    side = min(side, hix - lox, hiy - loy)
    x0 = min(max(cx - side / 2, lox), hix - side)
    y0 = min(max(cy - side / 2, loy), hiy - side)
    return x0, x0 + side, y0, y0 + side


def panel_grid(n, max_cols=3, size=4.0, constrained=True):
    cols = min(n, max_cols)
    rows = int(math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(size * cols + 1.2, size * rows + 1.0), squeeze=False,
                             layout="constrained" if constrained else None)
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].set_visible(False)
    return fig, [axes[k // cols][k % cols] for k in range(n)]


def fig_paths(f, data):
    world = data["worlds"][f["world"]]
    panels = f["panels"]
    # Fixed margins: constrained layout measures every tick label of every panel, which took
    # longer than drawing the paths.
    fig, axes = panel_grid(len(panels), constrained=False)
    all_paths = [r["path"] for p in panels for r in p["runs"]]
    box = view_box(world, all_paths)
    runs_drawn = max(1, max(len(p["runs"]) for p in panels))
    # Hue by run order (red ... violet), as in Sabbadini et al.'s Fig. 2.
    cmap = ListedColormap(plt.get_cmap("hsv")([0.85 * k / 255 for k in range(256)]))
    norm = plt.Normalize(0, max(1, runs_drawn - 1))
    for ax, panel in zip(axes, panels):
        draw_world(ax, world)
        # One collection per line style: drawing hundreds of paths as separate lines is slow.
        for success, style in ((True, "solid"), (False, "dotted")):
            picked = [(k, run["path"]) for k, run in enumerate(panel["runs"])
                      if run["success"] == success and len(run["path"]) >= 2]
            if picked:
                ax.add_collection(LineCollection([pts for _, pts in picked], colors=[cmap(norm(k)) for k, _ in picked],
                                                 linestyles=style, linewidths=1.0, alpha=0.8, zorder=4))
        mark_start_goal(ax, world["start"], world["goal"])
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[2], box[3])
        median = panel["median_path_length"]
        median_text = "inf" if median is None else "%.3g" % median
        ax.set_title("%s\nsuccess %.0f%%, median length %s" % (panel["planner"], 100 * panel["success_rate"],
                                                              median_text), fontsize=10)
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=norm)
    width, height = fig.get_size_inches()
    # Room in inches: the suptitle and two-line panel titles above, tick labels around.
    fig.subplots_adjust(left=0.7 / width, right=1 - 1.3 / width, bottom=0.5 / height, top=1 - 0.85 / height,
                        wspace=0.3, hspace=0.35)
    fig.colorbar(sm, cax=fig.add_axes([1 - 1.0 / width, 0.15, 0.2 / width, 0.7]),
                 label="run index (order in the experiment)")
    moving = "; moving obstacles drawn at time 0" if world.get("moving") else ""
    fig.suptitle(f["title"] + " (first %d runs; dotted = failed%s)" % (runs_drawn, moving))
    return fig


def fig_snapshots(f, data):
    world = data["worlds"][f["world"]]
    panels = f["panels"]
    radius = f["radius"]
    fig, axes = panel_grid(len(panels), max_cols=4, size=3.6, constrained=False)
    paths = [p["travelled"] + p["planned"] for p in panels]
    box = view_box(world, paths, margin=radius + 0.03)
    for ax, panel in zip(axes, panels):
        lox, loy, hix, hiy = world["bounds"]
        ax.add_patch(Rectangle((lox, loy), hix - lox, hiy - loy, facecolor=UNSENSED, edgecolor="none", zorder=0))
        ax.add_collection(PatchCollection([Circle((c[0], c[1]), radius) for c in panel["discs"]], facecolor="white",
                                          edgecolor="#9a9a9a", linewidth=0.4, zorder=1))
        # Obstacles: faint where unsensed (the planner assumes free space there), dark where sensed:
        # per disc, the rectangles it touches as one collection clipped to the disc.
        draw_world(ax, world, obstacle_alpha=0.18)
        for c in panel["discs"]:
            near = [r for r in world["rects"]
                    if max(r[0] - c[0], 0, c[0] - r[2]) ** 2 + max(r[1] - c[1], 0, c[1] - r[3]) ** 2 <= radius * radius]
            if near:
                sensed = ax.add_collection(rect_collection(near))
                sensed.set_clip_path(Circle((c[0], c[1]), radius, transform=ax.transData))
        if len(panel["planned"]) >= 2:
            ax.plot([q[0] for q in panel["planned"]], [q[1] for q in panel["planned"]], "-", color=PLANNED,
                    linewidth=1.2, zorder=4, label="planned path")
        if len(panel["travelled"]) >= 2:
            ax.plot([q[0] for q in panel["travelled"]], [q[1] for q in panel["travelled"]], "-", color=TRAVELLED,
                    linewidth=2.0, zorder=5, label="travelled path")
        ax.plot([panel["start"][0]], [panel["start"][1]], "o", color=START, markersize=6, zorder=6, label="query start")
        ax.plot([world["goal"][0]], [world["goal"][1]], "o", color=GOAL, markersize=6, zorder=6, label="goal")
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[2], box[3])
        ax.set_title("query %d (%d sensed discs)" % (panel["query"], len(panel["discs"])), fontsize=10)
    handles, labels = axes[0].get_legend_handles_labels()
    for ax in axes[1:]:
        h, l = ax.get_legend_handles_labels()
        for hh, ll in zip(h, l):
            if ll not in labels:
                handles.append(hh)
                labels.append(ll)
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), frameon=False)
    moving = "; moving obstacles drawn at time 0" if world.get("moving") else ""
    fig.suptitle(f["title"] + "\nwhite: sensed area, grey: unsensed (assumed free); obstacles dark where sensed, faint where not"
                 + moving)
    fig.subplots_adjust(bottom=0.22, top=0.76, wspace=0.3)
    return fig


def fig_success_vs_query(f, data):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    longest = 1
    for s in f["series"]:
        rate = [100 * v for v in s["rate"]]
        if not rate:
            continue
        x = list(range(1, len(rate) + 1))
        longest = max(longest, len(rate))
        line, = ax.step(x, rate, where="post", linewidth=1.6, label="%s (%d runs)" % (s["planner"], s["runs"]))
        ax.fill_between(x, [100 * v for v in s["lo"]], [100 * v for v in s["hi"]], step="post",
                        color=line.get_color(), alpha=0.15, linewidth=0)
    ax.set_xlim(1, longest)
    ax.set_ylim(-2, 102)
    ax.set_xlabel("query n")
    ax.set_ylabel("success rate at query n (%)")
    ax.set_title(f["title"], fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", fontsize=9)
    fig.text(0.99, 0.01, "band: Clopper-Pearson 95%; a failed run stays failed", ha="right", fontsize=7, color="#555")
    fig.tight_layout()
    return fig


def fig_success_vs_budget(f, data):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    markers = "os^Dvp*hX"
    count = len(f["series"])
    for i, s in enumerate(f["series"]):
        # A small sideways offset per planner (on the log axis) keeps equal values visible.
        dodge = 1.0 + 0.04 * (i - (count - 1) / 2)
        b = [1e3 * v * dodge for v in s["budgets"]]
        rate = [100 * v for v in s["rate"]]
        lo = [100 * (r - l) for r, l in zip(s["rate"], s["lo"])]
        hi = [100 * (h - r) for r, h in zip(s["rate"], s["hi"])]
        ax.errorbar(b, rate, yerr=[lo, hi], marker=markers[i % len(markers)], capsize=3, linewidth=1.6,
                    label=s["planner"])
    ax.set_xscale("log")
    budgets_ms = sorted({1e3 * v for s in f["series"] for v in s["budgets"]})
    ax.set_xticks(budgets_ms)
    ax.set_xticklabels(["%g" % v for v in budgets_ms])
    ax.minorticks_off()
    ax.set_xlabel("planning budget per query (ms)")
    ax.set_ylabel("total success over all runs (%)")
    ax.set_ylim(-2, 102)
    ax.set_title(f["title"], fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="lower right", fontsize=9)
    fig.text(0.99, 0.01, "error bars: Clopper-Pearson 95%", ha="right", fontsize=7, color="#555")
    fig.tight_layout()
    return fig


KINDS = {"paths": fig_paths, "snapshots": fig_snapshots, "success_vs_query": fig_success_vs_query,
         "success_vs_budget": fig_success_vs_budget}


def draw(task):
    """Draws one figure in every format; runs in a worker process."""
    index, formats, out = task
    f = DATA["figures"][index]
    fig = KINDS[f["kind"]](f, DATA)
    for fmt in formats:
        path = os.path.join(out, f["file"] + "." + fmt)
        tmp = path + ".tmp." + str(os.getpid()) + "." + fmt
        fig.savefig(tmp, dpi=130, format=fmt)
        os.replace(tmp, path)  # whole or absent
    plt.close(fig)
    return f["file"]


def formats_list(text):
    formats = [f for f in text.split(",") if f]
    for f in formats:
        if f not in FORMATS:
            raise argparse.ArgumentTypeError("'%s' is not one of %s" % (f, ", ".join(FORMATS)))
    if not formats:
        raise argparse.ArgumentTypeError("no format given")
    return formats


def main(argv):
    parser = argparse.ArgumentParser(prog="figures.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("data", metavar="FIGURES.json")
    parser.add_argument("out", metavar="OUT_DIR")
    parser.add_argument("--formats", type=formats_list, default=["png"], help="comma-separated: png, svg, pdf")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes")
    args = parser.parse_args(argv[1:])
    global DATA
    with open(args.data) as fh:
        DATA = json.load(fh)
    os.makedirs(args.out, exist_ok=True)
    figures = DATA["figures"]
    # The heaviest figures (most path points) first, so that no worker is left with one at the end.
    order = sorted(range(len(figures)), key=lambda i: -len(json.dumps(figures[i])))
    tasks = [(i, args.formats, args.out) for i in order]
    done = 0

    def report(name):
        nonlocal done
        done += 1
        print("figure %d/%d %s" % (done, len(figures), name), flush=True)

    jobs = max(1, min(args.jobs, len(tasks)))
    if jobs == 1:
        for t in tasks:
            report(draw(t))
    else:
        # fork: the workers inherit DATA and the imported matplotlib instead of loading them again.
        with multiprocessing.get_context("fork").Pool(jobs) as pool:
            for name in pool.imap_unordered(draw, tasks):
                report(name)
    print("%d figures in %s" % (len(figures), args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
