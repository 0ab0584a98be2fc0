"""Worlds: built-in, files, TOML text and numpy arrays; their arrays and their errors."""

import math
import os

import numpy as np
import pytest

import replan
from conftest import DATA, WORLDS


def test_builtin_world_names_all_load():
    names = replan.builtin_world_names()
    assert {"wall-gap", "double-enclosure", "random-rectangles"} <= set(names)
    for name in names:
        w = replan.World.builtin(name)
        assert w.name == name
        assert isinstance(w, replan.World)
        assert name in repr(w)


def test_world_arrays_shapes_and_dtypes(wall_gap):
    w = wall_gap
    assert w.rectangles.dtype == np.float64 and w.rectangles.shape == (2, 4)
    assert w.bounds.dtype == np.float64 and w.bounds.shape == (2, 2)
    assert w.start.dtype == np.float64 and w.start.shape == (2,)
    assert w.goal.shape == (2,)
    assert w.velocities.shape == (2, 2)
    assert np.all(w.velocities == 0)
    assert w.is_static
    assert w.sensor_range > 0
    # Every rectangle is well formed and inside the bounds.
    r = w.rectangles
    assert np.all(r[:, 0] < r[:, 2]) and np.all(r[:, 1] < r[:, 3])
    assert np.all(r[:, :2] >= w.bounds[0]) and np.all(r[:, 2:] <= w.bounds[1])
    # The start and the goal are in no rectangle.
    for p in (w.start, w.goal):
        inside = (r[:, 0] <= p[0]) & (p[0] <= r[:, 2]) & (r[:, 1] <= p[1]) & (p[1] <= r[:, 3])
        assert not inside.any()


def test_arrays_are_copies(wall_gap):
    r = wall_gap.rectangles
    r[:] = 0.0
    assert not np.array_equal(wall_gap.rectangles, r)


def test_random_rectangles_seed_changes_world():
    a = replan.World.builtin("random-rectangles", seed=1)
    b = replan.World.builtin("random-rectangles", seed=1)
    c = replan.World.builtin("random-rectangles", seed=2)
    assert np.array_equal(a.rectangles, b.rectangles)
    assert not (a.rectangles.shape == c.rectangles.shape and np.array_equal(a.rectangles, c.rectangles))
    assert a.seed == 1 and c.seed == 2


def test_from_file_matches_builtin():
    w = replan.World.from_file(os.path.join(WORLDS, "wall-gap.toml"))
    b = replan.World.builtin("wall-gap")
    assert np.array_equal(w.rectangles, b.rectangles)
    assert np.array_equal(w.start, b.start) and np.array_equal(w.goal, b.goal)
    assert w.sensor_range == b.sensor_range


@pytest.mark.parametrize("name", ["wall-gap", "double-enclosure", "random-rectangles"])
def test_to_toml_round_trip(name):
    w = replan.World.builtin(name, seed=4)
    back = replan.World.from_toml(w.to_toml(), "round-trip")
    assert np.array_equal(back.rectangles, w.rectangles)
    assert np.array_equal(back.bounds, w.bounds)
    assert np.array_equal(back.start, w.start) and np.array_equal(back.goal, w.goal)
    assert back.sensor_range == w.sensor_range


def test_moving_world_rectangles_at():
    w = replan.World.from_file(os.path.join(WORLDS, "moving-box.toml"))
    assert not w.is_static
    v = w.velocities
    assert v.shape == (3, 2)
    r0, r2 = w.rectangles_at(0.0), w.rectangles_at(2.0)
    assert np.array_equal(r0, w.rectangles)
    # Each rectangle moved by velocity * t, the static ones not at all.
    shift = np.hstack([v, v]) * 2.0
    np.testing.assert_allclose(r2, r0 + shift, rtol=0, atol=1e-12)
    assert not np.array_equal(r0, r2)


def test_from_arrays():
    rects = np.array([[-0.1, -0.5, 0.1, 0.5]])
    w = replan.World.from_arrays(rects, (-0.5, 0.0), [0.5, 0.0], 0.2, name="bar")
    assert w.name == "bar"
    assert np.array_equal(w.rectangles, rects)
    assert np.array_equal(w.bounds, [[-1, -1], [1, 1]])
    assert w.is_static
    # Integers and lists are converted; velocities make it move.
    m = replan.World.from_arrays([[0, 0, 1, 1]], [-1.5, -1.5], [1.5, 1.5], 1,
                                 bounds=((-2, -2), (2, 2)), velocities=[[0.1, 0.0]])
    assert not m.is_static
    assert m.rectangles.dtype == np.float64
    np.testing.assert_allclose(m.rectangles_at(1.0), [[0.1, 0, 1.1, 1]])
    # An empty world is fine.
    e = replan.World.from_arrays(np.zeros((0, 4)), (-0.5, 0), (0.5, 0), 0.1)
    assert e.rectangles.shape == (0, 4)


# ---- errors ------------------------------------------------------------------------------

@pytest.mark.parametrize("file, field", [
    ("missing_field.toml", "sensor_range"),
    ("start_in_obstacle.toml", "start"),
    ("unreachable_goal.toml", "goal"),
])
def test_bad_world_file_names_file_and_field(file, field):
    with pytest.raises(replan.Error) as e:
        replan.World.from_file(os.path.join(DATA, file))
    msg = str(e.value)
    assert file in msg
    assert f"field '{field}'" in msg


def test_bad_syntax_names_file_and_line():
    with pytest.raises(replan.Error, match=r"bad_syntax\.toml.*line \d+"):
        replan.World.from_file(os.path.join(DATA, "bad_syntax.toml"))


def test_error_is_a_value_error():
    assert issubclass(replan.Error, ValueError)
    with pytest.raises(ValueError):
        replan.World.from_file(os.path.join(DATA, "missing_field.toml"))


def test_missing_file():
    with pytest.raises(replan.Error, match="no-such-world"):
        replan.World.from_file(os.path.join(DATA, "no-such-world.toml"))


def test_from_toml_names_source():
    text = open(os.path.join(DATA, "missing_field.toml")).read()
    with pytest.raises(replan.Error, match=r"my-source.*sensor_range"):
        replan.World.from_toml(text, "my-source")


def test_unknown_builtin_world():
    with pytest.raises(replan.Error, match="moon"):
        replan.World.builtin("moon")


@pytest.mark.parametrize("kwargs, argument", [
    (dict(rectangles=np.zeros((2, 3))), "rectangles"),
    (dict(rectangles=[[0, 0, 1]]), "rectangles"),
    (dict(rectangles="boxes"), "rectangles"),
    (dict(rectangles=None), "rectangles"),
    (dict(rectangles=[[0, 0, 0.1, 0.1], [0, 0]]), "rectangles"),  # ragged
    (dict(start=[0.0, 0.0, 0.0]), "start"),
    (dict(start="here"), "start"),
    (dict(goal=None), "goal"),
    (dict(goal=[float("nan"), 0.0]), "goal"),
    (dict(bounds=(0, 0, 1)), "bounds"),
    (dict(velocities=[[0.0, 0.0], [0.0, 0.0]]), "velocities"),
    (dict(velocities=np.zeros((1, 3))), "velocities"),
])
def test_from_arrays_bad_arguments(kwargs, argument):
    args = dict(rectangles=[[0.3, 0.3, 0.4, 0.4]], start=(-0.5, 0.0), goal=(0.5, 0.0), sensor_range=0.1)
    args.update(kwargs)
    with pytest.raises(ValueError, match=argument):
        replan.World.from_arrays(**args)


def test_from_arrays_checked_like_a_file():
    # The start inside the rectangle: the world file's own check.
    with pytest.raises(replan.Error, match="start"):
        replan.World.from_arrays([[-0.1, -0.1, 0.1, 0.1]], (0.0, 0.0), (0.5, 0.5), 0.1)


@pytest.mark.parametrize("bounds", [((-1.0, -1.0), (math.inf, 1.0)), ((math.nan, -1.0), (1.0, 1.0))])
def test_from_arrays_non_finite_bounds(bounds):
    # Planners sample inside the bounds: a world without finite bounds cannot be planned in.
    with pytest.raises(ValueError, match="bounds"):
        replan.World.from_arrays([[0.0, -0.5, 0.1, 0.5]], (-0.5, 0.0), (0.5, 0.0), 0.1, bounds=bounds)
