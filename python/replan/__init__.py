"""replan: real-time incremental motion planning, from Python, at C++ speed.

2D incremental planning: World, SensedView, Planner, simulate_run, simulate_runs, the oracle's
optimal_query_cost and optimal_world_cost. Experiments: Experiment, run_experiment, Results
(rows as dicts or pandas DataFrames), ResultsSummary (statistics), write_report. Arm: Robot,
Environment, Checker, ArmPlanner, plan, simplify, load_mbm_problem, arm_replanning. Plotting:
replan.plotting. Arrays in and out are numpy float64; errors are replan.Error (a ValueError)
with the command line's messages. Lengths are in world units (2D) or metres (arm), joint
values in rad, times in seconds.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from types import SimpleNamespace
from typing import Any, Callable, Iterable, Optional, Sequence, Union

from ._replan import (  # noqa: F401  (re-exported)
    ArmPlanner,
    Checker,
    Environment,
    Error,
    Experiment,
    Planner,
    Query,
    ResultsSummary,
    Robot,
    Run,
    Solution,
    SensedView,
    World,
    __version__,
    arm_planner_info,
    arm_planner_names,
    arm_replanning,
    arm_scenario_names,
    builtin_world_names,
    derive_seed,
    list_mbm_problems,
    load_motion_request,
    optimal_query_cost,
    optimal_world_cost,
    planner_info,
    planner_names,
    query_view,
    replanning_param_names,
    run_experiment,
    simplify,
    simulate_run,
    simulate_runs,
    summarize_runs,
)
from . import _replan, plotting  # noqa: F401  (plotting imports matplotlib only when it draws)
from .results import Results  # noqa: F401

__all__ = [
    "ArmPlanner", "Checker", "Environment", "Error", "Experiment", "Planner", "Query", "Results",
    "ResultsSummary", "Robot", "Run", "SensedView", "Solution", "World", "arm_planner_info", "arm_planner_names",
    "arm_replanning", "arm_scenario_names", "builtin_world_names", "derive_seed", "list_mbm_problems",
    "load_mbm_problem", "load_motion_request", "optimal_query_cost", "optimal_world_cost", "panda",
    "plan", "planner_info", "planner_names", "query_view", "replanning_param_names", "run_experiment",
    "simplify", "simulate_run", "simulate_runs", "summarize_runs", "write_report",
]

_FIGURES_SCRIPT = os.path.join(os.path.dirname(__file__), "figures_script.py")


def plan(robot: Union[Robot, Checker], *args: Any, planner: str = "rrt-connect", budget: float = 1.0,
         seed: int = 0, simplify: bool = False, checker: Optional[dict] = None, **params: Any) -> Solution:
    """Plans an arm motion: plan(robot, env, start, goal, ...) or plan(checker, start, goal, ...).

    start and goal hold one value per joint of the robot (rad; any joint count from 2 to 14).
    With a Robot and an Environment a Checker is built with the arm's planning defaults, changed
    by the `checker` dict (e.g. {"resolution": 64}); a ready Checker is reused as it is. planner: arm_planner_names(); budget: seconds of wall
    time; seed: the planner's random stream; **params: the planner's parameters
    (arm_planner_info(planner)). simplify=True shortcuts and smooths the path with the same checker.

    Returns a Solution: status, solved, path (n, dof) float64, cost, iterations, improvements,
    seconds (planning wall time), and checker (the Checker used, to re-check or reuse).
    """
    if isinstance(robot, Checker):
        if len(args) != 2:
            raise TypeError("plan(checker, start, goal, ...): expected start and goal after the checker")
        chk, (start, goal) = robot, args
    else:
        if len(args) != 3:
            raise TypeError("plan(robot, env, start, goal, ...): expected env, start and goal after the robot")
        env, start, goal = args
        chk = Checker(robot, env, **(checker or {}))
    result = _planner_for(planner, params).solve(chk, start, goal, budget, seed)
    if simplify and result.solved:
        result.path = _replan.simplify(chk, result.path, smoothing_passes=2)
        steps = result.path[1:] - result.path[:-1]
        result.cost = float(sum((d @ d) ** 0.5 for d in steps))
    result.checker = chk
    return result


_planners = threading.local()


def _planner_for(name: str, params: dict) -> ArmPlanner:
    """A planner per thread and (name, params), made once: the arm's planners keep nothing between
    queries (each solve starts afresh from its seed), so reusing one only saves its set-up."""
    cache = getattr(_planners, "cache", None)
    if cache is None:
        cache = _planners.cache = {}
    try:
        key = (name, tuple(sorted(params.items())))
        hash(key)
    except TypeError:  # an unhashable value: let ArmPlanner say what is wrong with it
        return ArmPlanner(name, params)
    p = cache.get(key)
    if p is None:
        if len(cache) >= 16:
            cache.clear()
        p = cache[key] = ArmPlanner(name, params)
    return p


def load_mbm_problem(request_file: str, scene_file: str, robot: Robot) -> SimpleNamespace:
    """A MotionBenchMaker problem: namespace(start, goal, env) for `robot` (joints matched by name;
    finger joints ignored)."""
    start, goal = load_motion_request(request_file, robot)
    return SimpleNamespace(start=start, goal=goal, env=Environment.from_moveit(scene_file),
                           request_file=request_file, scene_file=scene_file)


def panda(directory: Optional[str] = None) -> Robot:
    """The spherized Panda of VAMP and MotionBenchMaker (panda_spherized.urdf and panda.srdf) from
    `directory`, else $REPLAN_PANDA_DIR. replan does not ship it; Robot.fr3() is built in."""
    directory = directory or os.environ.get("REPLAN_PANDA_DIR")
    if not directory:
        raise Error("panda(): give the directory of panda_spherized.urdf and panda.srdf (or set REPLAN_PANDA_DIR)")
    urdf = os.path.join(directory, "panda_spherized.urdf")
    srdf = os.path.join(directory, "panda.srdf")
    return Robot.from_urdf(urdf, srdf if os.path.exists(srdf) else "")


def _draw_figures(formats: Sequence[str], python: str, progress: Optional[Callable[[str], None]]):
    def draw(figures_json: str, figure_dir: str) -> str:
        if not os.path.exists(_FIGURES_SCRIPT):
            return "the figure script is missing from the package (" + _FIGURES_SCRIPT + ")"
        cmd = [python, _FIGURES_SCRIPT, figures_json, figure_dir, "--formats", ",".join(formats)]
        with open(os.path.join(figure_dir, "figures.log"), "w") as log:
            proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            last = ""
            for line in proc.stdout:
                log.write(line)
                line = line.rstrip("\n")
                if line:
                    last = line
                if progress and line.startswith("figure "):
                    progress(line)
            code = proc.wait()
        if code != 0:
            return f"{python} {_FIGURES_SCRIPT} failed (exit {code}): {last} (see {figure_dir}/figures.log)"
        return ""
    return draw


def write_report(db: str, out_dir: str, *, figures: bool = True, formats: Sequence[str] = ("png",),
                 python: Optional[str] = None, progress: Union[bool, Callable[[str], None]] = False) -> dict:
    """Writes the report of a results database into `out_dir`, rebuilt from the database alone:
    report.md, Table I per budget (Markdown and LaTeX), the timing table and the figures (drawn by
    matplotlib with `python`, default Debian's /usr/bin/python3 when present, else this one).
    Returns a dict: report_md, files, figures_problem ("" when the figures were drawn)."""
    formats = list(formats)
    for f in formats:
        if f not in ("png", "svg", "pdf"):
            raise ValueError(f"argument 'formats': '{f}' is not png, svg or pdf")
    if "png" in formats:
        formats.remove("png")
    formats.insert(0, "png")  # report.md shows the PNGs
    if python is None:
        python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    callback = progress if callable(progress) else (
        (lambda line: print(line, file=sys.stderr)) if progress else None)
    drawer = _draw_figures(formats, python, callback) if figures else None
    return _replan._write_report(db, out_dir, figures, formats, drawer, callback)

