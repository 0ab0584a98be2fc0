"""The arm: robots, environments, the SIMD checker, the arm planners, simplification, the
MotionBenchMaker loader, point clouds and the replanning demo (all on the built-in FR3; the
Panda tests skip when no Panda model is found)."""

import math
import os

import numpy as np
import pytest

import replan
from conftest import DATA, FR3_PROBLEMS, REPO, path_length, random_configs

INF = math.inf

TWO_JOINTS = """<robot name="two">
<link name="base"><collision><origin xyz="0 0 0"/><geometry><sphere radius="0.05"/></geometry></collision></link>
<link name="l1"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.05"/></geometry></collision></link>
<link name="l2"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.05"/></geometry></collision></link>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.2"/>
  <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2"/>
  <axis xyz="0 1 0"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>"""


def mid(robot):
    return 0.5 * (robot.lower + robot.upper)


# ---- robots --------------------------------------------------------------------------------

def test_fr3_model(fr3):
    assert fr3.name == "fr3" and fr3.dof == 7
    assert len(fr3.joint_names) == 7 and all(n.startswith("fr3_joint") for n in fr3.joint_names)
    for arr in (fr3.lower, fr3.upper, fr3.velocity_limits, fr3.sphere_radii):
        assert arr.dtype == np.float64 and arr.ndim == 1
    assert fr3.lower.shape == fr3.upper.shape == fr3.velocity_limits.shape == (7,)
    assert np.all(fr3.lower < fr3.upper) and np.all(fr3.velocity_limits > 0)
    s = len(fr3.sphere_radii)
    assert s > 7 and np.all(fr3.sphere_radii > 0)
    assert len(fr3.sphere_links) == s and set(fr3.sphere_links) <= set(fr3.link_names)
    assert "fr3" in repr(fr3)


def test_fr3_forward_kinematics(fr3):
    q = mid(fr3)
    c = fr3.sphere_centres(q)
    s = len(fr3.sphere_radii)
    assert c.shape == (s, 3) and c.dtype == np.float64
    assert np.array_equal(c, fr3.sphere_centres(list(q)))
    # Joint 1 turns about the base's z axis: every sphere keeps its height and its distance
    # from the axis, the base link's spheres stay put, and the others move.
    q2 = q.copy()
    q2[0] += 0.7
    c2 = fr3.sphere_centres(q2)
    np.testing.assert_allclose(c2[:, 2], c[:, 2], atol=1e-12)
    np.testing.assert_allclose(np.hypot(c2[:, 0], c2[:, 1]), np.hypot(c[:, 0], c[:, 1]), atol=1e-12)
    base = np.array([lk == "fr3_link0" for lk in fr3.sphere_links])
    assert base.any() and np.array_equal(c2[base], c[base])
    moved = np.linalg.norm(c2 - c, axis=1) > 1e-6
    assert moved[~base].sum() > 0
    # The last joint moves only the spheres after it.
    q3 = q.copy()
    q3[6] += 0.5
    c3 = fr3.sphere_centres(q3)
    before_wrist = np.array([lk in ("fr3_link0", "fr3_link1", "fr3_link2", "fr3_link3", "fr3_link4",
                                    "fr3_link5", "fr3_link6") for lk in fr3.sphere_links])
    assert np.array_equal(c3[before_wrist], c[before_wrist])


def test_fr3_from_urdf_files_matches_builtin(fr3):
    r = replan.Robot.from_urdf(os.path.join(REPO, "robots", "fr3", "fr3.urdf"),
                               os.path.join(REPO, "robots", "fr3", "fr3.srdf"))
    assert r.joint_names == fr3.joint_names
    assert np.array_equal(r.lower, fr3.lower) and np.array_equal(r.sphere_radii, fr3.sphere_radii)
    for q in random_configs(fr3, 5, seed=1):
        assert np.allclose(r.sphere_centres(q), fr3.sphere_centres(q), atol=1e-12)


def test_robot_from_urdf_text():
    r = replan.Robot.from_urdf_text(TWO_JOINTS, "", "two.urdf")
    assert r.name == "two" and r.dof == 2 and r.joint_names == ["j1", "j2"]
    c = r.sphere_centres([0.0, 1.0])
    np.testing.assert_allclose(c, [[0, 0, 0], [0, 0, 0.3], [0.1 * math.sin(1.0), 0, 0.4 + 0.1 * math.cos(1.0)]],
                               atol=1e-12)
    with pytest.raises(ValueError, match="'q'"):
        r.sphere_centres(np.zeros(7))
    # The checker takes every joint count the arm pipeline is compiled for (test_arm_dims.py).
    c = replan.Checker(r, replan.Environment())
    assert c.dof == 2 and c.validate([0.0, 0.5])
    with pytest.raises(ValueError, match="'q': robot 'two' has 2 joints"):
        c.validate(np.zeros(7))


def test_robot_errors(tmp_path):
    with pytest.raises(replan.Error, match="nope.urdf"):
        replan.Robot.from_urdf(str(tmp_path / "nope.urdf"))
    with pytest.raises(replan.Error, match="mine.urdf"):
        replan.Robot.from_urdf_text("<robot", "", "mine.urdf")


@pytest.mark.parametrize("bad", [np.zeros(6), np.zeros(8), np.zeros((1, 7)), "1234567", None,
                                 [0.0] * 6 + [[0.0]], [math.nan] * 7])
def test_fk_bad_input(fr3, bad):
    with pytest.raises(ValueError, match="'q'"):
        fr3.sphere_centres(bad)


# ---- environments ----------------------------------------------------------------------------

def test_environment_primitives():
    e = replan.Environment()
    assert e.primitive_count == 0 and e.points.shape == (0, 3)
    e.add_sphere([0.5, 0.0, 0.5], 0.1)
    e.add_capsule([0.0, 0.5, 0.0], [0.0, 0.5, 1.0], 0.05)
    e.add_cylinder([-0.5, 0.0, 0.2], 0.05, 0.4)
    e.add_box([0.0, -0.5, 0.2], [0.2, 0.1, 0.4])
    assert e.primitive_count == 4
    assert "4 primitives" in repr(e)
    # Closed obstacles, exact tests.
    assert e.sphere_collides([0.5, 0.0, 0.5], 0.0)
    assert e.sphere_collides([0.5, 0.0, 0.69], 0.09 + 1e-9)
    assert not e.sphere_collides([0.5, 0.0, 0.71], 0.1)
    assert e.sphere_collides([0.0, 0.5, 0.5], 0.0) and not e.sphere_collides([0.0, 0.6, 0.5], 0.04)
    assert e.sphere_collides([-0.5, 0.0, 0.39], 0.0) and not e.sphere_collides([-0.5, 0.0, 0.41], 0.0)
    assert e.sphere_collides([0.09, -0.5, 0.2], 0.0) and not e.sphere_collides([0.0, -0.5, 0.2 + 0.21], 0.0)


def test_rotations_matrix_and_quaternion_agree():
    c = math.cos(math.pi / 8)
    s = math.sin(math.pi / 8)
    quat = [0.0, 0.0, s, c]  # 45 degrees about z
    m = np.array([[math.cos(math.pi / 4), -math.sin(math.pi / 4), 0],
                  [math.sin(math.pi / 4), math.cos(math.pi / 4), 0], [0, 0, 1]])
    a, b, plain = replan.Environment(), replan.Environment(), replan.Environment()
    a.add_box([0, 0, 0], [1.0, 0.1, 0.1], rotation=quat)
    b.add_box([0, 0, 0], [1.0, 0.1, 0.1], rotation=m)
    plain.add_box([0, 0, 0], [1.0, 0.1, 0.1])
    p_diag = [0.3, 0.3, 0.0]  # on the rotated box's long axis
    p_x = [0.4, 0.0, 0.0]  # on the unrotated box's long axis
    assert a.sphere_collides(p_diag, 0.0) and b.sphere_collides(p_diag, 0.0)
    assert not a.sphere_collides(p_x, 0.0) and not b.sphere_collides(p_x, 0.0)
    assert plain.sphere_collides(p_x, 0.0) and not plain.sphere_collides(p_diag, 0.0)
    cyl = replan.Environment()
    cyl.add_cylinder([0, 0, 0], 0.05, 1.0, rotation=[0.0, math.sin(math.pi / 4), 0.0, math.cos(math.pi / 4)])
    assert cyl.sphere_collides([0.45, 0, 0], 0.0) and not cyl.sphere_collides([0, 0, 0.45], 0.0)


@pytest.mark.parametrize("call, argument", [
    (lambda e: e.add_sphere([0.0, 0.0], 0.1), "centre"),
    (lambda e: e.add_sphere([0.0, 0.0, 0.0], -0.1), "radius"),
    (lambda e: e.add_sphere([0.0, 0.0, 0.0], math.nan), "radius"),
    (lambda e: e.add_sphere("abc", 0.1), "centre"),
    (lambda e: e.add_capsule([0, 0, 0], [1, 1], 0.1), "'b'"),
    (lambda e: e.add_cylinder([0, 0, 0], 0.1, -1.0), "height"),
    (lambda e: e.add_box([0, 0, 0], [1, 1], None), "size"),
    (lambda e: e.add_box([0, 0, 0], [1, 1, 1], np.eye(2)), "rotation"),
    (lambda e: e.add_box([0, 0, 0], [1, 1, 1], [0, 0, 0, 0]), "rotation"),
    (lambda e: e.add_box([0, 0, 0], [1, 1, 1], "identity"), "rotation"),
    (lambda e: e.set_points(np.zeros((4, 2))), "points"),
    (lambda e: e.set_points(np.full((4, 3), math.nan)), "points"),
    (lambda e: e.set_points([[0, 0, 0], [1, 1]]), "points"),
    (lambda e: e.set_points(None), "points"),
    (lambda e: e.set_points(np.zeros((4, 3)), radius=-1.0), "radius"),
    (lambda e: e.sphere_collides([0, 0], 0.1), "centre"),
])
def test_environment_bad_input(call, argument):
    with pytest.raises(ValueError, match=argument):
        call(replan.Environment())


def test_moveit_scene():
    e = replan.Environment.from_moveit(os.path.join(FR3_PROBLEMS, "post", "scene0001.yaml"))
    assert e.primitive_count == 3
    assert e.sphere_collides([0.55, 0.0, 0.35], 0.0)  # in the post
    text = open(os.path.join(FR3_PROBLEMS, "post", "scene0001.yaml")).read()
    t = replan.Environment.from_moveit_text(text, "inline")
    assert t.primitive_count == 3
    with pytest.raises(replan.Error, match=r"scene0001\.yaml.*cone"):
        replan.Environment.from_moveit(os.path.join(DATA, "mbm_bad_scene", "post", "scene0001.yaml"))


def test_set_points():
    e = replan.Environment()
    pts = np.random.default_rng(0).uniform(-1, 1, (50, 3))
    e.set_points(pts, radius=0.01)
    assert e.points.shape == (50, 3) and e.points.dtype == np.float64
    assert np.array_equal(e.points, pts)
    assert e.point_radius == 0.01
    assert e.sphere_collides(pts[3] + [0.015, 0, 0], 0.006)
    e.set_points(pts[:10].tolist())  # replaces
    assert e.points.shape == (10, 3) and e.point_radius == 0.0


# ---- the checker -----------------------------------------------------------------------------

def test_checker_on_the_mbm_problem(fr3, fr3_problem, fr3_checker):
    c = fr3_checker
    assert c.dof == 7 and isinstance(c.kernel, str) and c.kernel
    assert c.validate(fr3_problem.start) and c.validate(fr3_problem.goal)
    assert c.in_limits(fr3_problem.start)
    far = fr3.upper + 10.0
    assert not c.in_limits(far) and not c.validate(far)
    assert not c.validate(fr3.lower - 0.1)


def test_validate_batch_agrees_with_validate(fr3, fr3_checker):
    qs = random_configs(fr3, 200, seed=5, margin=0.2)  # some out of limits
    free = fr3_checker.validate_batch(qs)
    assert free.dtype == np.bool_ and free.shape == (200,)
    single = np.array([fr3_checker.validate(q) for q in qs])
    assert np.array_equal(free, single)
    # Both kinds occur, and out-of-limits configurations are never free.
    assert free.any() and not free.all()
    in_limits = np.array([fr3_checker.in_limits(q) for q in qs])
    assert (~in_limits).any() and not free[~in_limits].any()
    collide = in_limits & ~free
    assert collide.any(), "no configuration in collision among the random ones"
    # One row given as a flat array; lists; no rows.
    assert list(fr3_checker.validate_batch(qs[0])) == [single[0]]
    assert np.array_equal(fr3_checker.validate_batch(qs[:5].tolist()), single[:5])
    assert fr3_checker.validate_batch(np.zeros((0, 7))).shape == (0,)


def test_non_finite_configurations_are_not_valid(fr3_checker):
    bad = np.full((3, 7), math.nan)
    assert not fr3_checker.validate_batch(bad).any()
    with pytest.raises(ValueError, match="'q'"):
        fr3_checker.validate([math.nan] * 7)


def test_everything_collides_inside_a_big_sphere(fr3):
    e = replan.Environment()
    e.add_sphere([0.0, 0.0, 0.3], 0.2)  # around the base
    c = replan.Checker(fr3, e)
    assert not c.validate_batch(random_configs(fr3, 50, seed=2)).any()


def test_padding_and_self_collision_are_monotone(fr3, fr3_problem):
    qs = random_configs(fr3, 300, seed=9)
    plain = replan.Checker(fr3, fr3_problem.env).validate_batch(qs)
    padded = replan.Checker(fr3, fr3_problem.env, padding=0.05).validate_batch(qs)
    no_self = replan.Checker(fr3, fr3_problem.env, self_collision=False).validate_batch(qs)
    assert not (padded & ~plain).any()  # padding only removes free configurations
    assert padded.sum() < plain.sum()
    assert not (plain & ~no_self).any()  # ignoring self collisions only adds them
    assert no_self.sum() > plain.sum()


def test_validate_motion_and_path(fr3, fr3_problem, fr3_checker):
    c = fr3_checker
    s, g = fr3_problem.start, fr3_problem.goal
    assert c.validate_motion(s, s)
    assert not c.validate_motion(s, g)  # straight through the post
    assert not c.validate_path(np.array([s, g]))
    assert c.validate_path(s[None, :])
    assert not c.validate_path(np.zeros((0, 7)))
    assert not c.validate_motion(s, fr3.upper + 1.0)


@pytest.mark.parametrize("call, argument", [
    (lambda c: c.validate(np.zeros(6)), "'q'"),
    (lambda c: c.validate("1234567"), "'q'"),
    (lambda c: c.validate(None), "'q'"),
    (lambda c: c.in_limits(np.zeros(8)), "'q'"),
    (lambda c: c.validate_batch(np.zeros((5, 6))), "'Q'"),
    (lambda c: c.validate_batch(np.zeros((2, 2, 7))), "'Q'"),
    (lambda c: c.validate_batch([[0.0] * 7, [0.0] * 6]), "'Q'"),
    (lambda c: c.validate_batch("Q"), "'Q'"),
    (lambda c: c.validate_motion(np.zeros(7), np.zeros(6)), "'b'"),
    (lambda c: c.validate_path(np.zeros((3, 6))), "'path'"),
    (lambda c: c.validate_path(None), "'path'"),
])
def test_checker_bad_input(fr3_checker, call, argument):
    with pytest.raises(ValueError, match=argument):
        call(fr3_checker)


def test_unknown_kernel(fr3):
    with pytest.raises(ValueError):
        replan.Checker(fr3, replan.Environment(), kernel="no-such-kernel")
    c = replan.Checker(fr3, replan.Environment(), kernel=replan.Checker(fr3, replan.Environment()).kernel)
    assert c.validate(mid(fr3))


# ---- point clouds ----------------------------------------------------------------------------

def test_point_cloud_is_conservative(fr3):
    e = replan.Environment()
    e.add_sphere([0.45, 0.0, 0.45], 0.15)
    e.add_sphere([0.2, 0.45, 0.35], 0.1)
    e.add_sphere([-0.3, -0.35, 0.6], 0.12)
    cloud, padding = e.as_point_cloud(0.02)
    assert isinstance(cloud, replan.Environment)
    assert cloud.primitive_count == 0
    pts = cloud.points
    assert pts.ndim == 2 and pts.shape[1] == 3 and len(pts) > 100
    assert padding > 0
    prim = replan.Checker(fr3, e)
    cl = replan.Checker(fr3, cloud, cloud_padding=padding)
    qs = random_configs(fr3, 1500, seed=4)
    free_prim = prim.validate_batch(qs)
    free_cloud = cl.validate_batch(qs)
    bad = free_cloud & ~free_prim
    assert not bad.any(), f"{bad.sum()} configurations free of the cloud collide with the primitives"
    assert free_cloud.any() and (~free_prim).any()
    # The same cloud given by hand answers the same.
    by_hand = replan.Environment()
    by_hand.set_points(pts, radius=cloud.point_radius)
    assert np.array_equal(replan.Checker(fr3, by_hand, cloud_padding=padding).validate_batch(qs), free_cloud)


def test_point_cloud_of_box(fr3):
    e = replan.Environment()
    e.add_box([0.5, 0.0, 0.3], [0.2, 0.4, 0.3])
    cloud, padding = e.as_point_cloud(spacing=0.03)
    # Every point is on (or within the padding of) the box's surface.
    for p in cloud.points[::7]:
        assert e.sphere_collides(p, padding + 1e-9)
    qs = random_configs(fr3, 600, seed=8)
    assert not (replan.Checker(fr3, cloud, cloud_padding=padding).validate_batch(qs)
                & ~replan.Checker(fr3, e).validate_batch(qs)).any()


# ---- planners --------------------------------------------------------------------------------

def test_arm_planner_catalog():
    names = replan.arm_planner_names()
    assert "rrt-connect" in names and "aorrtc" in names
    for n in names:
        info = replan.arm_planner_info(n)
        assert info["name"] == n
        assert any(p["name"] == "max_iterations" for p in info["params"])
    p = replan.ArmPlanner("rrt-connect", {"range": 0.5})
    assert p.name == "rrt-connect" and p.params["range"] == 0.5
    assert "rrt-connect" in repr(p)
    with pytest.raises(ValueError, match="warp-drive"):
        replan.ArmPlanner("warp-drive")
    with pytest.raises(ValueError, match="'speed'"):
        replan.ArmPlanner("rrt-connect", {"speed": 1.0})
    with pytest.raises(ValueError, match="'range'"):
        replan.ArmPlanner("rrt-connect", {"range": -1.0})
    with pytest.raises(replan.Error, match="warp-drive"):
        replan.arm_planner_info("warp-drive")


@pytest.mark.parametrize("name", ["rrt-connect", "aorrtc"])
def test_arm_solve(name, fr3_problem, fr3_checker):
    r = replan.ArmPlanner(name, {"max_iterations": 3000}).solve(fr3_checker, fr3_problem.start, fr3_problem.goal,
                                                                budget=INF, seed=1)
    assert r.solved and r.status == "solved"
    assert r.path.dtype == np.float64 and r.path.ndim == 2 and r.path.shape[1] == 7 and len(r.path) >= 2
    assert np.array_equal(r.path[0], fr3_problem.start) and np.array_equal(r.path[-1], fr3_problem.goal)
    assert fr3_checker.validate_path(r.path)
    assert r.cost == pytest.approx(path_length(r.path), rel=1e-9)
    assert r.seconds >= 0 and r.iterations > 0
    assert r.improvements.shape[1] == 2


def test_arm_waypoints_valid_at_finer_resolution(fr3, fr3_problem, fr3_checker):
    r = replan.plan(fr3_checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=3, max_iterations=3000)
    assert r.solved
    fine = replan.Checker(fr3, fr3_problem.env, resolution=4 * 32, motion_padding=0.0)
    assert fine.validate_batch(r.path).all()
    assert all(fine.validate(q) for q in r.path)


def test_arm_determinism(fr3_problem, fr3_checker):
    p = replan.ArmPlanner("rrt-connect", {"max_iterations": 3000})
    a = p.solve(fr3_checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=5)
    b = replan.ArmPlanner("rrt-connect", {"max_iterations": 3000}).solve(
        fr3_checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=5)
    c = p.solve(fr3_checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=6)
    assert a.solved and c.solved
    assert np.array_equal(a.path, b.path)
    assert not (a.path.shape == c.path.shape and np.array_equal(a.path, c.path))


def test_arm_solve_bad_input(fr3_problem, fr3_checker):
    p = replan.ArmPlanner("rrt-connect")
    with pytest.raises(ValueError, match="start"):
        p.solve(fr3_checker, np.zeros(6), fr3_problem.goal)
    with pytest.raises(ValueError, match="goal"):
        p.solve(fr3_checker, fr3_problem.start, "goal")
    with pytest.raises(ValueError, match="budget"):
        p.solve(fr3_checker, fr3_problem.start, fr3_problem.goal, budget=0.0)
    r = p.solve(fr3_checker, fr3_problem.start, np.full(7, 10.0), budget=0.05)
    assert not r.solved and r.status == "invalid_goal" and r.path.shape == (0, 7)


def test_plan_forms(fr3, fr3_problem):
    a = replan.plan(fr3, fr3_problem.env, fr3_problem.start, fr3_problem.goal, budget=INF, seed=2,
                    max_iterations=3000)
    b = replan.plan(a.checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=2, max_iterations=3000)
    assert isinstance(a.checker, replan.Checker)
    assert b.checker is a.checker
    assert a.solved and np.array_equal(a.path, b.path)
    fine = replan.plan(fr3, fr3_problem.env, fr3_problem.start, fr3_problem.goal, planner="aorrtc", budget=INF,
                       seed=2, checker={"resolution": 64}, max_iterations=500)
    assert fine.solved and fine.checker.validate_path(fine.path)
    with pytest.raises(TypeError):
        replan.plan(fr3, fr3_problem.start, fr3_problem.goal)
    with pytest.raises(TypeError):
        replan.plan(a.checker, fr3_problem.env, fr3_problem.start, fr3_problem.goal)
    with pytest.raises(ValueError, match="'bogus'"):
        replan.plan(a.checker, fr3_problem.start, fr3_problem.goal, bogus=1)


def test_plan_with_simplify(fr3, fr3_problem):
    raw = replan.plan(fr3, fr3_problem.env, fr3_problem.start, fr3_problem.goal, budget=INF, seed=4,
                      max_iterations=3000)
    simp = replan.plan(fr3, fr3_problem.env, fr3_problem.start, fr3_problem.goal, budget=INF, seed=4,
                       max_iterations=3000, simplify=True)
    assert simp.solved and simp.checker.validate_path(simp.path)
    assert simp.cost <= raw.cost * (1 + 1e-12)
    assert simp.cost == pytest.approx(path_length(simp.path), rel=1e-9)
    assert np.array_equal(simp.path[0], fr3_problem.start) and np.array_equal(simp.path[-1], fr3_problem.goal)


def test_simplify_never_lengthens(fr3_problem, fr3_checker):
    for seed in range(3):
        r = replan.plan(fr3_checker, fr3_problem.start, fr3_problem.goal, budget=INF, seed=seed,
                        max_iterations=3000)
        assert r.solved
        for passes in (0, 3):
            s = replan.simplify(fr3_checker, r.path, smoothing_passes=passes)
            assert s.dtype == np.float64 and s.shape[1] == 7
            assert path_length(s) <= path_length(r.path) * (1 + 1e-12)
            assert fr3_checker.validate_path(s)
            assert np.array_equal(s[0], r.path[0]) and np.array_equal(s[-1], r.path[-1])
    with pytest.raises(ValueError, match="path"):
        replan.simplify(fr3_checker, np.zeros((3, 6)))
    with pytest.raises(ValueError, match="smoothing_passes"):
        replan.simplify(fr3_checker, r.path, smoothing_passes=-1)
    with pytest.raises(ValueError, match="cut_fraction"):
        replan.simplify(fr3_checker, r.path, cut_fraction=0.0)


# ---- MotionBenchMaker files ------------------------------------------------------------------

def test_mbm_files(fr3):
    problems = replan.list_mbm_problems(FR3_PROBLEMS)
    assert [(p["family"], p["id"]) for p in problems] == [("post", "0001"), ("post", "0002")]
    for p in problems:
        assert os.path.isfile(p["request_file"]) and os.path.isfile(p["scene_file"])
        start, goal = replan.load_motion_request(p["request_file"], fr3)
        assert start.shape == goal.shape == (7,) and start.dtype == np.float64
        prob = replan.load_mbm_problem(p["request_file"], p["scene_file"], fr3)
        assert np.array_equal(prob.start, start) and np.array_equal(prob.goal, goal)
        assert isinstance(prob.env, replan.Environment) and prob.env.primitive_count > 0
        assert prob.request_file == p["request_file"]


def test_mbm_errors(fr3, tmp_path):
    with pytest.raises(replan.Error, match=r"request0001\.yaml.*joint_constraints\[3\]"):
        replan.load_motion_request(os.path.join(DATA, "mbm_bad_request", "post", "request0001.yaml"), fr3)
    with pytest.raises(replan.Error, match="not a directory"):
        replan.list_mbm_problems(str(tmp_path / "nope"))


# ---- the Panda (only with its model) -------------------------------------------------------

def panda_dir():
    for d in (os.environ.get("REPLAN_PANDA_DIR"), os.path.join(REPO, "..", "shared", "robots", "panda")):
        if d and os.path.isfile(os.path.join(d, "panda_spherized.urdf")):
            return d
    return None


def panda_problems():
    for d in (os.path.join(REPO, "..", "shared", "mbm", "panda"), "/work/shared/mbm/panda"):
        if os.path.isdir(d):
            return d
    return None


def test_panda_needs_a_directory(monkeypatch, tmp_path):
    monkeypatch.delenv("REPLAN_PANDA_DIR", raising=False)
    with pytest.raises(replan.Error, match="REPLAN_PANDA_DIR"):
        replan.panda()
    with pytest.raises(replan.Error, match="panda_spherized.urdf"):
        replan.panda(str(tmp_path))


def test_panda_mbm_problem():
    d, problems = panda_dir(), panda_problems()
    if d is None:
        pytest.skip("no Panda model (panda_spherized.urdf) in $REPLAN_PANDA_DIR or shared/robots/panda")
    if problems is None:
        pytest.skip("no MotionBenchMaker Panda problems")
    robot = replan.panda(d)
    assert robot.dof == 7
    p = replan.list_mbm_problems(problems)[0]
    prob = replan.load_mbm_problem(p["request_file"], p["scene_file"], robot)
    checker = replan.Checker(robot, prob.env)
    assert checker.validate(prob.start) and checker.validate(prob.goal)
    r = replan.plan(checker, prob.start, prob.goal, budget=2.0, seed=1)
    assert r.solved and checker.validate_path(r.path)


# ---- replanning ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def replanning():
    return replan.arm_replanning("box-crossing", seed=1, planner="aorrtc", params={"planning_iterations": 100})


def test_arm_replanning(replanning, fr3):
    out = replanning
    assert "box-crossing" in out.scenario and out.planner == "aorrtc" and out.seed == 1
    s = out.summary
    assert s["cycles"] > 0
    assert isinstance(s["reached_goal"], bool)
    assert s["audit_samples"] > 0
    cyc = out.cycles
    n = len(cyc["t"])
    assert n == s["cycles"]
    for key in ("t", "filter_seconds", "capt_seconds", "plan_seconds", "cycle_seconds", "plan_cost", "points"):
        assert cyc[key].shape == (n,) and cyc[key].dtype == np.float64, key
    assert len(cyc["status"]) == n
    assert np.all(np.diff(cyc["t"]) > 0)
    ex = out.executed
    assert ex.dtype == np.float64 and ex.ndim == 2 and ex.shape[1] == 1 + fr3.dof and len(ex) > 0
    assert np.all(np.diff(ex[:, 0]) >= 0)
    q = ex[:, 1:]
    assert np.all(q >= fr3.lower - 1e-9) and np.all(q <= fr3.upper + 1e-9)


def test_arm_replanning_scenarios_and_file():
    assert set(replan.arm_scenario_names()) >= {"box-crossing", "swinging-sphere", "blocking-box"}
    assert "planning_iterations" in replan.replanning_param_names()
    out = replan.arm_replanning(os.path.join(DATA, "arm_scenario_tiny.yaml"), robot=replan.Robot.fr3(), seed=2,
                                planner="rrt-connect", planner_params={"max_iterations": 2000},
                                params={"planning_iterations": 100})
    assert out.summary["cycles"] > 0
    assert out.executed.shape[1] == 8


def test_arm_replanning_errors():
    with pytest.raises(replan.Error, match="moon"):
        replan.arm_replanning("moon")
    with pytest.raises(replan.Error, match="'warp'"):
        replan.arm_replanning(params={"warp": 1})
    with pytest.raises(ValueError, match="planning_iterations"):
        replan.arm_replanning(params={"planning_iterations": "many"})
    with pytest.raises(ValueError, match="'bogus'"):
        replan.arm_replanning(planner_params={"bogus": 1}, params={"planning_iterations": 10})
    # The built-in scenarios hold 7 joint values: a 2-joint robot cannot run them.
    with pytest.raises(ValueError, match="need 2 joint values"):
        replan.arm_replanning(robot=replan.Robot.from_urdf_text(TWO_JOINTS, "", "two.urdf"))


@pytest.mark.parametrize("radius", [-0.5, math.nan])
def test_sphere_collides_bad_radius(radius):
    e = replan.Environment()
    e.add_sphere([0.5, 0.0, 0.5], 0.2)
    # Far from the obstacle; a negative or NaN radius is refused like everywhere else.
    with pytest.raises(ValueError, match="radius"):
        e.sphere_collides([0.0, 0.0, 0.0], radius)


def test_array_layouts_and_dtypes(fr3, fr3_checker):
    qs = random_configs(fr3, 64, seed=12)
    expected = fr3_checker.validate_batch(qs)
    assert np.array_equal(fr3_checker.validate_batch(np.asfortranarray(qs)), expected)
    assert np.array_equal(fr3_checker.validate_batch(qs[::2]), expected[::2])
    wide = np.zeros((64, 14))
    wide[:, ::2] = qs
    assert np.array_equal(fr3_checker.validate_batch(wide[:, ::2]), expected)  # strided columns
    as32 = qs.astype(np.float32)
    assert np.array_equal(fr3_checker.validate_batch(as32),
                          np.array([fr3_checker.validate(q) for q in as32.astype(np.float64)]))
    assert fr3_checker.validate(list(qs[0])) == expected[0]
    assert np.array_equal(fr3.sphere_centres(qs[0].astype(np.float32)),
                          fr3.sphere_centres(qs[0].astype(np.float32).astype(np.float64)))


def test_arm_paths_may_be_pathlib(fr3):
    import pathlib

    root = pathlib.Path(REPO)
    robot = replan.Robot.from_urdf(root / "robots" / "fr3" / "fr3.urdf", root / "robots" / "fr3" / "fr3.srdf")
    assert robot.dof == 7
    post = pathlib.Path(FR3_PROBLEMS) / "post"
    assert replan.Environment.from_moveit(post / "scene0001.yaml").primitive_count == 3
    start, _ = replan.load_motion_request(post / "request0001.yaml", fr3)
    assert start.shape == (7,)
    assert len(replan.list_mbm_problems(pathlib.Path(FR3_PROBLEMS))) == 2
    assert replan.load_mbm_problem(post / "request0001.yaml", post / "scene0001.yaml", fr3).env.primitive_count == 3


def test_arm_replanning_is_deterministic_with_an_iteration_cap(replanning):
    again = replan.arm_replanning("box-crossing", seed=1, planner="aorrtc", params={"planning_iterations": 100})
    assert np.array_equal(again.executed, replanning.executed)
    assert again.summary["cycles"] == replanning.summary["cycles"]
    other = replan.arm_replanning("box-crossing", seed=2, planner="aorrtc", params={"planning_iterations": 100})
    assert not (other.executed.shape == replanning.executed.shape
                and np.array_equal(other.executed, replanning.executed))
