"""Incremental runs: simulate_run, its records and arrays, simulate_runs, summarize_runs,
derive_seed and query_view."""

import math

import numpy as np
import pytest

import replan
from conftest import path_length

BUDGET = 10.0  # s per query: never reached, the iteration cap decides (deterministic)


def capped(name="aorrtc", iterations=300):
    return replan.Planner(name, {"max_iterations": iterations})


@pytest.fixture(scope="module")
def run(random_world):
    return replan.simulate_run(random_world, capped(), budget=BUDGET, seed=1)


def test_run_fields(run, random_world):
    assert run.outcome == "reached_goal" and run.success
    assert run.seed == 1
    assert run.sensor_range == random_world.sensor_range
    assert run.queries == len(run.query_records) > 1
    g = run.global_path
    assert g.dtype == np.float64 and g.ndim == 2 and g.shape[1] == 2
    assert np.array_equal(g[0], random_world.start)
    assert np.allclose(g[-1], random_world.goal)
    assert run.path_length == pytest.approx(path_length(g), rel=1e-9)
    assert run.solution_time >= 0 and run.max_overrun >= 0
    assert "reached_goal" in repr(run)


def test_query_records(run, random_world):
    recs = run.query_records
    assert all(isinstance(q, replan.Query) for q in recs)
    assert [q.index for q in recs] == list(range(len(recs)))
    assert np.array_equal(recs[0].start, random_world.start)
    followed_total = 0.0
    for i, q in enumerate(recs):
        assert q.status == "solved"
        assert q.planned.dtype == np.float64 and q.planned.shape[1] == 2
        assert q.followed.shape[1] == 2
        assert np.array_equal(q.planned[0], q.start)
        assert np.array_equal(q.followed[0], q.start)
        if i + 1 < len(recs):
            # The next query starts where this one's followed part ends.
            assert np.array_equal(q.followed[-1], recs[i + 1].start)
        assert q.followed_length == pytest.approx(path_length(q.followed), rel=1e-9, abs=1e-12)
        followed_total += q.followed_length
        assert q.first_sensed_query == 0  # tau = inf: nothing is forgotten
        assert q.sensed_pieces >= 0 and q.iterations >= 0
        assert q.planning_time >= 0 and q.robot_time >= 0 and q.overrun >= 0
        assert q.uncounted_time >= 0 and q.setup_time >= 0
    assert followed_total == pytest.approx(run.path_length, rel=1e-9)
    times = [q.robot_time for q in recs]
    assert times == sorted(times)


def test_query_arrays(run):
    a = run.query_arrays
    n = run.queries
    assert a["start"].shape == (n, 2) and a["start"].dtype == np.float64
    for key in ("robot_time", "planning_time", "uncounted_time", "setup_time", "overrun", "followed_length"):
        assert a[key].shape == (n,) and a[key].dtype == np.float64, key
    for key in ("first_sensed_query", "sensed_pieces", "iterations"):
        assert a[key].shape == (n,) and a[key].dtype == np.int64, key
    assert a["status"] == [q.status for q in run.query_records]
    assert np.array_equal(a["start"], np.array([q.start for q in run.query_records]))
    assert np.array_equal(a["sensed_pieces"], [q.sensed_pieces for q in run.query_records])
    assert np.array_equal(a["followed_length"], [q.followed_length for q in run.query_records])


def test_no_records(random_world):
    r = replan.simulate_run(random_world, capped(), budget=BUDGET, seed=1, record_queries=False)
    assert r.query_records == []
    assert r.queries > 0
    assert all(len(v) == 0 for v in r.query_arrays.values())


def test_run_is_deterministic(random_world):
    p = capped()
    a = replan.simulate_run(random_world, p, budget=BUDGET, seed=4)
    b = replan.simulate_run(random_world, p, budget=BUDGET, seed=4)
    c = replan.simulate_run(random_world, p, budget=BUDGET, seed=5)
    assert np.array_equal(a.global_path, b.global_path) and a.queries == b.queries
    for qa, qb in zip(a.query_records, b.query_records):
        assert np.array_equal(qa.planned, qb.planned)
    assert not (a.global_path.shape == c.global_path.shape and np.array_equal(a.global_path, c.global_path))


def test_followed_path_is_collision_free(run, random_world):
    """The global path never meets a rectangle: the view's own check at full knowledge, and the
    independent exact checker when it is built."""
    full = replan.SensedView.full_knowledge(random_world)
    assert full.path_valid(run.global_path)
    exact = pytest.importorskip("replan_exact")
    assert not exact.path_hits_boxes(run.global_path, random_world.rectangles)


def test_query_view_rebuilds_the_simulators_view(run, random_world):
    exact = None
    try:
        import replan_exact as exact
    except ImportError:
        pass
    for i, q in enumerate(run.query_records):
        view = replan.query_view(random_world, run, i)
        assert isinstance(view, replan.SensedView)
        assert view.piece_count == q.sensed_pieces
        assert view.path_valid(q.planned)
        if exact is not None:
            assert not exact.path_hits_sensed(q.planned, view.pieces)
    with pytest.raises(ValueError, match="index"):
        replan.query_view(random_world, run, run.queries)
    with pytest.raises(ValueError, match="index"):
        replan.query_view(random_world, run, -1)


def test_options(wall_gap):
    p = capped("rrt-connect", 2000)
    r = replan.simulate_run(wall_gap, p, budget=BUDGET, seed=1, sensor_range=0.3)
    assert r.sensor_range == 0.3
    capped_run = replan.simulate_run(wall_gap, p, budget=BUDGET, seed=1, max_queries=1)
    assert capped_run.queries == 1 and capped_run.outcome == "query_cap" and not capped_run.success
    slow = replan.simulate_run(wall_gap, p, budget=BUDGET, seed=1, robot_speed=0.5)
    assert slow.success


def test_moving_world_with_tau(repo):
    import os
    w = replan.World.from_file(os.path.join(repo, "worlds", "moving-box.toml"))
    r = replan.simulate_run(w, capped("rrt-connect", 3000), budget=BUDGET, seed=2, tau=0.1)
    assert r.outcome in ("reached_goal", "collision", "planning_failed", "query_cap")
    # With a horizon, old sightings expire: some query forgets the first ones.
    assert any(q.first_sensed_query > 0 for q in r.query_records)


@pytest.mark.parametrize("kwargs, option", [
    (dict(budget=0.0), "budget"), (dict(budget=-1.0), "budget"), (dict(max_queries=0), "max_queries"),
    (dict(robot_speed=0.0), "robot_speed"), (dict(sensor_range=-1.0), "sensor_range"), (dict(tau=0.0), "tau"),
])
def test_simulate_run_bad_options(kwargs, option, wall_gap):
    with pytest.raises(ValueError, match=option):
        replan.simulate_run(wall_gap, capped(), **kwargs)


def test_simulate_runs_seeds_and_jobs(random_world):
    params = {"max_iterations": 200}
    runs = replan.simulate_runs(random_world, "aorrtc", params, budget=BUDGET, runs=4, seed=7, jobs=2)
    assert len(runs) == 4 and all(isinstance(r, replan.Run) for r in runs)
    assert [r.seed for r in runs] == [replan.derive_seed(7, k) for k in range(4)]
    serial = replan.simulate_runs(random_world, "aorrtc", params, budget=BUDGET, runs=4, seed=7, jobs=1)
    for a, b in zip(runs, serial):
        assert np.array_equal(a.global_path, b.global_path)
    one = replan.simulate_run(random_world, replan.Planner("aorrtc", params), budget=BUDGET,
                              seed=replan.derive_seed(7, 2))
    assert np.array_equal(one.global_path, runs[2].global_path)
    assert replan.simulate_runs(random_world, "aorrtc", params, budget=BUDGET, runs=0) == []


def test_derive_seed():
    seeds = [replan.derive_seed(1, k) for k in range(50)]
    assert len(set(seeds)) == 50
    assert seeds == [replan.derive_seed(1, k) for k in range(50)]
    assert replan.derive_seed(2, 0) != seeds[0]
    assert all(0 <= s < 2 ** 64 for s in seeds)


def test_simulate_runs_errors(wall_gap):
    with pytest.raises(ValueError, match="warp-drive"):
        replan.simulate_runs(wall_gap, "warp-drive")
    with pytest.raises(ValueError, match="'bogus'"):
        replan.simulate_runs(wall_gap, "aorrtc", {"bogus": 1})
    with pytest.raises(ValueError, match="jobs"):
        replan.simulate_runs(wall_gap, "aorrtc", jobs=0)
    with pytest.raises(ValueError, match="runs"):
        replan.simulate_runs(wall_gap, "aorrtc", runs=-1)


def test_summarize_runs(random_world):
    runs = replan.simulate_runs(random_world, "rrt-connect", {"max_iterations": 2000}, budget=BUDGET, runs=5,
                                seed=3)
    s = replan.summarize_runs(runs)
    assert s["runs"] == 5
    assert s["successes"] == sum(r.success for r in runs)
    assert s["success_rate"] == pytest.approx(s["successes"] / 5)
    assert s["total_queries"] == sum(r.queries for r in runs)
    lengths = sorted(r.path_length if r.success else math.inf for r in runs)
    assert s["median_path_length"] == pytest.approx(lengths[2])
    assert s["median_queries"] == np.median([r.queries for r in runs])
    assert s["max_overrun"] == pytest.approx(max(r.max_overrun for r in runs))
    empty = replan.summarize_runs([])
    assert empty["runs"] == 0 and empty["successes"] == 0
    with pytest.raises(TypeError):
        replan.summarize_runs([1, 2])
