"""SensedView: what the robot knows, and the exact checks the planners use, single and batched."""

import math

import numpy as np
import pytest

import replan

INF = math.inf


def test_empty_view_is_free_inside_the_bounds(wall_gap):
    v = replan.SensedView.of_world(wall_gap)
    assert v.piece_count == 0
    assert v.pieces.shape == (0, 7)
    assert v.state_valid([0.0, 0.0])  # inside a rectangle, but nothing is sensed yet
    assert not v.state_valid([1.5, 0.0])  # outside the bounds
    assert v.motion_valid([-0.5, 0.0], [0.5, 0.0])
    assert not v.motion_valid([0.5, 0.0], [1.5, 0.0])
    assert "0 pieces" in repr(v)


def test_default_bounds():
    v = replan.SensedView()
    assert v.state_valid([0.99, -0.99])
    assert not v.state_valid([1.01, 0.0])
    v4 = replan.SensedView((0, 0, 2, 2))  # the flat form
    assert v4.state_valid([1.5, 1.5]) and not v4.state_valid([-0.5, 0.5])


def test_full_knowledge(wall_gap):
    v = replan.SensedView.full_knowledge(wall_gap)
    assert v.piece_count == len(wall_gap.rectangles)
    p = v.pieces
    assert p.dtype == np.float64 and p.shape == (len(wall_gap.rectangles), 7)
    assert np.array_equal(p[:, :4], wall_gap.rectangles)
    assert np.all(np.isinf(p[:, 6]))  # whole rectangles
    assert not v.state_valid([0.0, 0.5])  # inside the upper wall
    assert v.state_valid([0.0, 0.0])  # in the gap
    # Obstacles are closed: the wall's face is a collision.
    lo_x = wall_gap.rectangles[1, 0]
    assert not v.state_valid([lo_x, 0.5])
    assert v.state_valid([np.nextafter(lo_x, -1.0), 0.5])
    # Through the gap, not through the wall.
    assert v.motion_valid([-0.5, 0.0], [0.5, 0.0])
    assert not v.motion_valid([-0.5, 0.5], [0.5, 0.5])


def test_sense_keeps_only_the_disc(wall_gap):
    v = replan.SensedView.of_world(wall_gap)
    v.sense(wall_gap, [0.0, 0.0], 0.1)
    assert v.piece_count == 2
    assert np.all(v.pieces[:, 4:] == [0.0, 0.0, 0.1])
    assert not v.state_valid([0.0, 0.05])  # wall, inside the disc
    assert v.state_valid([0.0, 0.5])  # wall, outside the disc: not known
    v.clear()
    assert v.piece_count == 0
    assert v.state_valid([0.0, 0.05])


def test_sense_at_a_time_uses_moved_rectangles():
    w = replan.World.from_arrays([[0.0, 0.0, 0.1, 0.1]], (-0.5, -0.5), (0.5, -0.5), 0.2,
                                 velocities=[[0.5, 0.0]])
    v0, v1 = replan.SensedView.of_world(w), replan.SensedView.of_world(w)
    v0.sense(w, [0.55, 0.05], 0.2, time=0.0)
    v1.sense(w, [0.55, 0.05], 0.2, time=1.0)
    assert v0.piece_count == 0  # the box is still far away at t = 0
    assert v1.piece_count == 1
    assert not v1.state_valid([0.55, 0.05])


def test_add_whole_and_partial():
    v = replan.SensedView()
    v.add([0.0, 0.0, 0.2, 0.2], [5.0, 5.0], INF)  # the centre does not matter for a whole rectangle
    assert v.piece_count == 1
    assert math.isinf(v.pieces[0, 6])
    assert not v.state_valid([0.1, 0.1])
    v.add([-0.5, -0.5, -0.3, -0.3], [-0.5, -0.5], 0.1)
    assert v.pieces[1, 6] == 0.1
    assert not v.state_valid([-0.45, -0.45])
    assert v.state_valid([-0.32, -0.32])  # in the rectangle, not in the disc


def test_batched_checks_match_single_ones(random_world):
    v = replan.SensedView.full_knowledge(random_world)
    rng = np.random.default_rng(7)
    pts = rng.uniform(-1.1, 1.1, size=(300, 2))
    ok = v.states_valid(pts)
    assert ok.shape == (300,)
    assert [bool(x) for x in ok] == [v.state_valid(p) for p in pts]
    assert ok.any() and not ok.all()

    a, b = pts[:150], pts[150:]
    m = v.motions_valid(a, b)
    assert m.shape == (150,)
    assert [bool(x) for x in m] == [v.motion_valid(p, q) for p, q in zip(a, b)]
    assert m.any() and not m.all()

    # Lists and integer arrays convert.
    assert [bool(x) for x in v.states_valid([[0, 0], [2, 2]])] == [v.state_valid([0, 0]), False]
    assert v.states_valid(np.zeros((0, 2))).shape == (0,)


def test_batched_checks_return_bool_arrays(wall_gap):
    v = replan.SensedView.full_knowledge(wall_gap)
    pts = np.array([[0.0, 0.0], [0.0, 0.5]])
    ok = v.states_valid(pts)
    assert ok.dtype == np.bool_, f"states_valid returned {ok.dtype}, expected bool"
    assert list(ok) == [True, False]
    m = v.motions_valid(pts, pts[::-1])
    assert m.dtype == np.bool_, f"motions_valid returned {m.dtype}, expected bool"
    # Usable as masks.
    assert np.array_equal(pts[ok], [[0.0, 0.0]])


def test_path_valid(wall_gap):
    v = replan.SensedView.full_knowledge(wall_gap)
    through_gap = np.array([[-0.5, 0.0], [0.0, 0.0], [0.5, 0.0]])
    through_wall = np.array([[-0.5, 0.0], [0.0, 0.5], [0.5, 0.0]])
    assert v.path_valid(through_gap)
    assert not v.path_valid(through_wall)
    assert v.path_valid(through_gap[:1])  # one point: that state
    assert not v.path_valid(np.zeros((0, 2)))  # an empty path is not valid
    assert not v.path_valid([[0.0, 0.5]])


# ---- errors ------------------------------------------------------------------------------

@pytest.mark.parametrize("bad", [np.zeros((3, 3)), np.zeros(2), np.zeros((2, 2, 2)), "points", None,
                                 [[0.0, 0.0], [1.0]], [[object(), 1.0]], {"x": 1}])
def test_states_valid_bad_input(bad):
    v = replan.SensedView()
    with pytest.raises(ValueError, match="points"):
        v.states_valid(bad)


@pytest.mark.parametrize("call, argument", [
    (lambda v: v.state_valid([0.0, 0.0, 0.0]), "'p'"),
    (lambda v: v.state_valid("ab"), "'p'"),
    (lambda v: v.state_valid(None), "'p'"),
    (lambda v: v.state_valid([math.nan, 0.0]), "'p'"),
    (lambda v: v.motion_valid([0.0, 0.0], [1.0]), "'b'"),
    (lambda v: v.motions_valid(np.zeros((3, 2)), np.zeros((2, 2))), "'a' and 'b'"),
    (lambda v: v.motions_valid(np.zeros((3, 3)), np.zeros((3, 3))), "'a'"),
    (lambda v: v.path_valid(np.zeros((4, 3))), "'path'"),
    (lambda v: v.path_valid([[0.0, 0.0], [1.0]]), "'path'"),
    (lambda v: v.add([0.0, 0.0, 1.0], [0.0, 0.0], 1.0), "'rect'"),
    (lambda v: v.add([0.0, 0.0, 1.0, 1.0], [0.0, 0.0], -1.0), "'radius'"),
    (lambda v: v.sense(replan.World.builtin("wall-gap"), [0.0, 0.0], -0.1), "'radius'"),
    (lambda v: v.sense(replan.World.builtin("wall-gap"), [0.0], 0.1), "'centre'"),
    (lambda v: replan.SensedView((0.0, 0.0, 1.0)), "'bounds'"),
])
def test_bad_arguments_are_value_errors_naming_them(call, argument):
    with pytest.raises(ValueError, match=argument):
        call(replan.SensedView())


def test_non_finite_points_are_never_valid():
    """A NaN point is refused or reported invalid by every check, batched or not (the single
    check refuses it; the batched ones must not call it valid)."""
    v = replan.SensedView()
    nan_pts = np.array([[math.nan, 0.0], [0.0, math.inf]])
    for check in (lambda: v.states_valid(nan_pts),
                  lambda: v.motions_valid(nan_pts, np.zeros((2, 2))),
                  lambda: np.array([v.path_valid(np.vstack([p, [0.0, 0.0]])) for p in nan_pts])):
        try:
            result = check()
        except ValueError:
            continue
        assert not np.any(result), "a non-finite point was reported valid"


@pytest.mark.parametrize("bounds", [((1.0, 1.0), (-1.0, -1.0)), ((math.nan, -1.0), (1.0, 1.0)),
                                    ((-1.0, -1.0), (math.inf, 1.0))])
def test_bad_bounds_are_refused(bounds):
    with pytest.raises(ValueError, match="bounds"):
        replan.SensedView(bounds)


def test_array_layouts_and_dtypes(random_world):
    v = replan.SensedView.full_knowledge(random_world)
    pts = np.random.default_rng(3).uniform(-1, 1, (100, 2))
    expected = np.array([v.state_valid(p) for p in pts])
    got = lambda a: np.array([bool(x) for x in v.states_valid(a)])  # noqa: E731
    assert np.array_equal(got(np.asfortranarray(pts)), expected)
    assert np.array_equal(got(pts[::-1]), expected[::-1])
    assert np.array_equal(got(pts.T.copy().T), expected)
    wide = np.zeros((100, 4))
    wide[:, 1::2] = pts
    assert np.array_equal(got(wide[:, 1::2]), expected)
    ints = np.array([[0, 0], [1, 1], [2, 2]])
    assert np.array_equal(got(ints), [v.state_valid(p) for p in ints.astype(float)])
