"""The exact-optimum oracle: optimal_query_cost and optimal_world_cost."""

import math

import numpy as np
import pytest

import replan
from conftest import path_length


def check_result(r, start, goal):
    assert r.status == "solved"
    assert r.reachable
    assert 0 < r.lower <= r.upper
    assert r.relative_gap == pytest.approx((r.upper - r.lower) / r.lower)
    assert r.relative_gap <= 1e-4
    assert r.path.dtype == np.float64 and r.path.shape[1] == 2 and len(r.path) >= 2
    assert np.allclose(r.path[0], start) and np.allclose(r.path[-1], goal)
    assert path_length(r.path) == pytest.approx(r.upper, rel=1e-9)
    assert r.refinements >= 0


def test_empty_view_is_the_straight_line():
    v = replan.SensedView()
    r = replan.optimal_query_cost(v, [-0.5, -0.5], [0.5, 0.5])
    check_result(r, [-0.5, -0.5], [0.5, 0.5])
    assert r.lower == pytest.approx(math.sqrt(2), rel=1e-12)


def test_wall_gap_world_and_query_agree(wall_gap):
    w = replan.optimal_world_cost(wall_gap)
    check_result(w, wall_gap.start, wall_gap.goal)
    q = replan.optimal_query_cost(replan.SensedView.full_knowledge(wall_gap), wall_gap.start, wall_gap.goal)
    check_result(q, wall_gap.start, wall_gap.goal)
    assert q.lower == pytest.approx(w.lower, rel=1e-9)
    # Through the gap: longer than the straight line, shorter than going round the wall.
    straight = float(np.linalg.norm(wall_gap.goal - wall_gap.start))
    assert w.lower > straight
    # The path keeps out of every rectangle.
    assert replan.SensedView.full_knowledge(wall_gap).path_valid(w.path)


def test_oracle_path_rechecked_exactly(random_world):
    exact = pytest.importorskip("replan_exact")
    r = replan.optimal_world_cost(random_world)
    check_result(r, random_world.start, random_world.goal)
    assert not exact.path_hits_boxes(r.path, random_world.rectangles)


def test_partial_knowledge_is_no_longer(random_world):
    full = replan.optimal_world_cost(random_world)
    v = replan.SensedView.of_world(random_world)
    v.sense(random_world, random_world.start, random_world.sensor_range)
    part = replan.optimal_query_cost(v, random_world.start, random_world.goal)
    check_result(part, random_world.start, random_world.goal)
    assert part.lower <= full.upper * (1 + 1e-9)


def test_unreachable_and_invalid():
    w = replan.World.builtin("wall-gap")
    v = replan.SensedView.full_knowledge(w)
    assert replan.optimal_query_cost(v, [0.0, 0.5], w.goal).status == "invalid_start"
    assert replan.optimal_query_cost(v, w.start, [0.0, -0.5]).status == "invalid_goal"
    ring = replan.SensedView()
    for rect in ([0.3, -0.2, 0.7, -0.15], [0.3, 0.15, 0.7, 0.2], [0.3, -0.2, 0.35, 0.2], [0.65, -0.2, 0.7, 0.2]):
        ring.add(rect, [0.0, 0.0], math.inf)
    r = replan.optimal_query_cost(ring, [-0.5, 0.0], [0.5, 0.0])
    assert r.status == "unreachable" and not r.reachable
    assert r.path.shape == (0, 2)
    assert math.isinf(r.upper)


@pytest.mark.parametrize("kwargs, argument", [
    (dict(tolerance=0.0), "tolerance"), (dict(tolerance=math.nan), "tolerance"),
    (dict(clearance=-1.0), "clearance"), (dict(max_refinements=-1), "max_refinements"),
    (dict(start=[0.0, 0.0, 0.0]), "start"), (dict(goal="x"), "goal"),
])
def test_oracle_bad_arguments(kwargs, argument):
    args = dict(view=replan.SensedView(), start=[0.0, 0.0], goal=[0.5, 0.5])
    args.update(kwargs)
    with pytest.raises(ValueError, match=argument):
        replan.optimal_query_cost(**args)
    if "tolerance" in kwargs:
        with pytest.raises(ValueError, match=argument):
            replan.optimal_world_cost(replan.World.builtin("wall-gap"), **kwargs)
