"""2D planners: the catalog, parameters and their errors, one solve, determinism, an independent
re-check of the paths (replan_exact) and the cost against the exact-optimum oracle."""

import math

import numpy as np
import pytest

import replan
from conftest import INF, path_length

# The catalog's own planners with an iteration cap (the OMPL ones and the oracle have none).
CAPPED = [n for n in replan.planner_names()
          if any(p["name"] == "max_iterations" for p in replan.planner_info(n)["params"])]
ASAO = ["rrt-star", "eit-star", "aorrtc"]


def test_catalog():
    names = replan.planner_names()
    assert len(names) == len(set(names))
    assert {"rrt-connect", "rrt-star", "aorrtc", "eit-star", "rrtx"} <= set(CAPPED)
    for name in names:
        info = replan.planner_info(name)
        assert info["name"] == name
        assert info["display_name"] and isinstance(info["summary"], str)
        for p in info["params"]:
            assert p["type"] in ("real", "integer", "bool")
            assert p["min"] <= p["default"] <= p["max"]
            assert isinstance(p["doc"], str)


@pytest.mark.parametrize("name", CAPPED)
def test_defaults_and_overrides(name):
    info = replan.planner_info(name)
    p = replan.Planner(name)
    assert p.name == name
    assert set(p.params) == {q["name"] for q in info["params"]}
    for q in info["params"]:
        assert p.params[q["name"]] == q["default"]
    p2 = replan.Planner(name, {"max_iterations": 123})
    assert p2.params["max_iterations"] == 123
    assert isinstance(p2.params["max_iterations"], int)
    assert name in repr(p2)


def test_param_types():
    p = replan.Planner("rrt-star", {"informed": True, "range": 1, "max_iterations": np.int64(7)})
    assert p.params["informed"] is True
    assert p.params["range"] == 1.0 and isinstance(p.params["range"], float)
    assert p.params["max_iterations"] == 7


def test_unknown_planner():
    with pytest.raises(ValueError, match="warp-drive") as e:
        replan.Planner("warp-drive")
    assert "rrt-connect" in str(e.value)  # the known names are listed
    with pytest.raises(replan.Error, match="warp-drive"):
        replan.planner_info("warp-drive")


def test_unknown_parameter():
    with pytest.raises(ValueError, match="'speed'") as e:
        replan.Planner("aorrtc", {"speed": 1.0})
    assert "range" in str(e.value)


@pytest.mark.parametrize("params, name", [
    ({"range": -1.0}, "range"),
    ({"range": math.nan}, "range"),
    ({"range": math.inf}, "range"),
    ({"max_iterations": 1.5}, "max_iterations"),
    ({"max_iterations": -1}, "max_iterations"),
    ({"goal_bias": 2.0}, "goal_bias"),
])
def test_out_of_range_parameter(params, name):
    planner = "rrt-star"
    with pytest.raises(ValueError, match=f"'{name}'"):
        replan.Planner(planner, params)


@pytest.mark.parametrize("params", [{"range": "far"}, {"range": None}, {"range": [1.0]}, [("range", 1.0)], "range"])
def test_bad_parameter_values(params):
    with pytest.raises(ValueError, match="params"):
        replan.Planner("rrt-connect", params)


@pytest.mark.parametrize("name", CAPPED)
def test_solve_result(name, wall_gap):
    view = replan.SensedView.full_knowledge(wall_gap)
    r = replan.Planner(name, {"max_iterations": 3000}).solve(wall_gap.start, wall_gap.goal, view,
                                                             budget=INF, seed=1)
    assert r.solved and r.status == "solved"
    assert r.path.dtype == np.float64 and r.path.ndim == 2 and r.path.shape[1] == 2
    assert np.array_equal(r.path[0], wall_gap.start) and np.array_equal(r.path[-1], wall_gap.goal)
    assert view.path_valid(r.path)
    assert r.cost == pytest.approx(path_length(r.path), rel=1e-9)
    assert 0 <= r.iterations <= 3000
    assert r.improvements.dtype == np.float64 and r.improvements.shape[1] == 2
    assert len(r.improvements) >= 1
    assert np.all(np.diff(r.improvements[:, 1]) <= 0)  # costs only improve
    assert r.improvements[-1, 1] == pytest.approx(r.cost)
    assert r.uncounted_seconds >= 0 and r.setup_seconds >= 0


def test_iteration_cap_without_solution(wall_gap):
    view = replan.SensedView.full_knowledge(wall_gap)
    r = replan.Planner("rrtx", {"max_iterations": 5}).solve(wall_gap.start, wall_gap.goal, view, budget=INF)
    assert not r.solved and r.status == "iteration_cap"
    assert r.path.shape == (0, 2) and r.cost == INF
    assert r.iterations == 5


def test_invalid_start_and_goal(wall_gap):
    view = replan.SensedView.full_knowledge(wall_gap)
    p = replan.Planner("rrt-connect", {"max_iterations": 100})
    assert p.solve([0.0, 0.5], wall_gap.goal, view, budget=INF).status == "invalid_start"
    assert p.solve([5.0, 0.0], wall_gap.goal, view, budget=INF).status == "invalid_start"
    assert p.solve(wall_gap.start, [0.0, -0.5], view, budget=INF).status == "invalid_goal"


def test_wall_clock_budget_is_respected(random_world):
    view = replan.SensedView.full_knowledge(random_world)
    r = replan.Planner("rrt-star").solve(random_world.start, random_world.goal, view, budget=0.002, seed=1)
    assert r.status in ("solved", "timeout")
    assert r.iterations > 0


@pytest.mark.parametrize("name", ["rrt-connect", "rrt-star", "aorrtc", "eit-star", "rrtx"])
def test_same_seed_same_path_other_seed_other_path(name, random_world):
    view = replan.SensedView.full_knowledge(random_world)
    p = replan.Planner(name, {"max_iterations": 1500})
    a = p.solve(random_world.start, random_world.goal, view, budget=INF, seed=11)
    b = p.solve(random_world.start, random_world.goal, view, budget=INF, seed=11)
    c = replan.Planner(name, {"max_iterations": 1500}).solve(random_world.start, random_world.goal, view,
                                                            budget=INF, seed=11)
    d = p.solve(random_world.start, random_world.goal, view, budget=INF, seed=12)
    assert a.solved and d.solved
    assert np.array_equal(a.path, b.path) and a.iterations == b.iterations  # the same object again
    assert np.array_equal(a.path, c.path)  # a fresh object
    assert not (a.path.shape == d.path.shape and np.array_equal(a.path, d.path))


@pytest.mark.parametrize("bad, argument", [
    (dict(start=[0.0, 0.0, 0.0]), "start"), (dict(start="ab"), "start"), (dict(start=None), "start"),
    (dict(goal=[[0.1, 0.1]]), "goal"), (dict(goal=[math.nan, 0.0]), "goal"), (dict(goal=[0.1, [0.2]]), "goal"),
    (dict(budget=0.0), "budget"), (dict(budget=-1.0), "budget"), (dict(budget=math.nan), "budget"),
])
def test_solve_bad_arguments(bad, argument, wall_gap):
    view = replan.SensedView.full_knowledge(wall_gap)
    args = dict(start=[-0.5, 0.0], goal=[0.5, 0.0], view=view, budget=0.01)
    args.update(bad)
    with pytest.raises(ValueError, match=argument):
        replan.Planner("rrt-connect").solve(**args)


def test_solve_wrong_types(wall_gap):
    p = replan.Planner("rrt-connect")
    with pytest.raises(TypeError):
        p.solve([-0.5, 0.0], [0.5, 0.0], wall_gap)  # a World is not a SensedView
    with pytest.raises(TypeError):
        p.solve([-0.5, 0.0], [0.5, 0.0], replan.SensedView(), seed=-1)


# ---- independent re-check ------------------------------------------------------------------

@pytest.mark.parametrize("name", ["rrt-connect", "rrt-connect-smoothed", "aorrtc", "eit-star", "rrt-star"])
def test_paths_recheck_exact_full_knowledge(name):
    exact = pytest.importorskip("replan_exact")
    for seed in (3, 4):
        world = replan.World.builtin("random-rectangles", seed=seed)
        view = replan.SensedView.full_knowledge(world)
        r = replan.Planner(name, {"max_iterations": 1000}).solve(world.start, world.goal, view, budget=INF,
                                                                 seed=seed)
        assert r.solved
        assert not exact.path_hits_boxes(r.path, world.rectangles)
        assert not exact.path_hits_sensed(r.path, view.pieces)


def test_paths_recheck_exact_partial_view():
    """A view of rectangle ∩ disc pieces: a path that is valid there may cross the unsensed
    parts of the rectangles, never the sensed ones."""
    exact = pytest.importorskip("replan_exact")
    world = replan.World.builtin("random-rectangles", seed=5)
    view = replan.SensedView.of_world(world)
    for c in ([-0.1, -0.1], [0.1, 0.1], [0.3, 0.3]):
        view.sense(world, c, 0.25)
    assert view.piece_count > 0
    r = replan.Planner("aorrtc", {"max_iterations": 2000}).solve(world.start, world.goal, view, budget=INF,
                                                                 seed=2)
    assert r.solved
    assert not exact.path_hits_sensed(r.path, view.pieces)


def test_exact_checker_agrees_on_collisions(wall_gap):
    """The reference itself sees the collisions the view sees (so the re-checks above can fail)."""
    exact = pytest.importorskip("replan_exact")
    view = replan.SensedView.full_knowledge(wall_gap)
    through_wall = np.array([[-0.5, 0.5], [0.5, 0.5]])
    assert exact.path_hits_boxes(through_wall, wall_gap.rectangles)
    assert exact.path_hits_sensed(through_wall, view.pieces)
    assert not exact.path_hits_boxes(np.array([[-0.5, 0.0], [0.5, 0.0]]), wall_gap.rectangles)
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-0.95, 0.95, (60, 2)), rng.uniform(-0.95, 0.95, (60, 2))
    valid = view.motions_valid(a, b)
    for p, q, ok in zip(a, b, valid):
        hit = exact.path_hits_sensed(np.array([p, q]), view.pieces)
        if ok:
            assert not hit, f"the view passes {p} -> {q}, the exact checker finds a collision"
    assert not valid.all()


# ---- cost against the oracle ---------------------------------------------------------------

@pytest.fixture(scope="module")
def wall_gap_optimum(wall_gap):
    view = replan.SensedView.full_knowledge(wall_gap)
    return view, replan.optimal_query_cost(view, wall_gap.start, wall_gap.goal)


@pytest.mark.parametrize("name", CAPPED)
def test_cost_never_below_the_optimum(name, wall_gap, wall_gap_optimum):
    view, opt = wall_gap_optimum
    assert opt.status == "solved"
    for seed in (1, 2):
        r = replan.Planner(name, {"max_iterations": 2000}).solve(wall_gap.start, wall_gap.goal, view,
                                                                 budget=INF, seed=seed)
        if r.solved:
            assert r.cost >= opt.lower * (1 - 1e-9)
            assert path_length(r.path) >= opt.lower * (1 - 1e-9)


@pytest.mark.parametrize("name, iterations", [("aorrtc", 5000), ("eit-star", 3000), ("rrt-star", 4000)])
def test_asao_planner_close_to_the_optimum(name, iterations, wall_gap, wall_gap_optimum):
    view, opt = wall_gap_optimum
    r = replan.Planner(name, {"max_iterations": iterations}).solve(wall_gap.start, wall_gap.goal, view,
                                                                   budget=INF, seed=1)
    assert r.solved
    assert r.cost <= 1.5 * opt.upper
    # More iterations: no worse (an ASAO planner keeps its best path).
    short = replan.Planner(name, {"max_iterations": iterations // 10}).solve(
        wall_gap.start, wall_gap.goal, view, budget=INF, seed=1)
    assert not short.solved or r.cost <= short.cost * (1 + 1e-12)


def test_oracle_planner_matches_the_oracle(wall_gap, wall_gap_optimum):
    view, opt = wall_gap_optimum
    r = replan.Planner("oracle").solve(wall_gap.start, wall_gap.goal, view, budget=10.0)
    assert r.solved
    assert opt.lower * (1 - 1e-9) <= r.cost <= opt.upper * (1 + 1e-6)
