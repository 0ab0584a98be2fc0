"""The arm API for every joint count the arm pipeline is compiled for (REPLAN_ARM_DIMS, 2 to 14),
not only the FR3's 7: chains of revolute joints written by the test as URDF and SRDF files, and
the FR3 with its last joint fixed (6 joints), check states, batches, motions and paths and plan
with every arm planner; an array whose length is not the robot's joint count is a ValueError
that says so; one ArmPlanner object serves checkers of different joint counts."""

import math
import os

import numpy as np
import pytest

import replan
from conftest import REPO, path_length, random_configs

INF = math.inf
LINK = 0.15  # m from one joint to the next


def chain_urdf(dof: int, name: str) -> str:
    """A chain of `dof` revolute joints: joint 1 about z (a turntable), then about y, with every
    third joint about z again; each link a sphere on its axis and a smaller one beside it."""
    parts = [f'<robot name="{name}">',
             '<link name="base"><collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.05"/>'
             '</geometry></collision></link>']
    for i in range(1, dof + 1):
        parts.append(
            f'<link name="l{i}">'
            f'<collision><origin xyz="0 0 {LINK / 2}"/><geometry><sphere radius="0.03"/></geometry></collision>'
            f'<collision><origin xyz="0.04 0 {LINK / 2}"/><geometry><sphere radius="0.02"/></geometry></collision>'
            '</link>')
        parent = "base" if i == 1 else f"l{i - 1}"
        axis = "0 0 1" if i % 3 == 1 else "0 1 0"
        z = 0.1 if i == 1 else LINK
        parts.append(
            f'<joint name="j{i}" type="revolute"><parent link="{parent}"/><child link="l{i}"/>'
            f'<origin xyz="0 0 {z}"/><axis xyz="{axis}"/>'
            '<limit lower="-1.5" upper="1.5" velocity="1" effort="1"/></joint>')
    parts.append("</robot>")
    return "\n".join(parts)


def chain_srdf(dof: int, name: str) -> str:
    """Adjacent links may touch at their joint."""
    names = ["base"] + [f"l{i}" for i in range(1, dof + 1)]
    pairs = "\n".join(f'<disable_collisions link1="{a}" link2="{b}" reason="Adjacent"/>'
                      for a, b in zip(names, names[1:]))
    return f'<robot name="{name}">\n{pairs}\n</robot>'


def chain_robot(tmp_path, dof: int) -> "replan.Robot":
    name = f"chain{dof}"
    urdf, srdf = tmp_path / f"{name}.urdf", tmp_path / f"{name}.srdf"
    urdf.write_text(chain_urdf(dof, name))
    srdf.write_text(chain_srdf(dof, name))
    return replan.Robot.from_urdf(str(urdf), str(srdf))


def chain_env() -> "replan.Environment":
    """A post beside the turntable and a ball above it: some configurations of every chain collide."""
    env = replan.Environment()
    env.add_box([0.14, 0.0, 0.3], [0.08, 0.08, 0.6])
    env.add_sphere([0.0, 0.2, 0.45], 0.08)
    return env


def fr3_six_joints(tmp_path) -> "replan.Robot":
    """The FR3 with fr3_joint7 fixed at 0: a 6-joint robot from the same URDF and SRDF."""
    text = open(os.path.join(REPO, "robots", "fr3", "fr3.urdf")).read()
    fixed = text.replace('<joint name="fr3_joint7" type="revolute">', '<joint name="fr3_joint7" type="fixed">')
    assert fixed != text
    urdf = tmp_path / "fr3_6.urdf"
    urdf.write_text(fixed)
    return replan.Robot.from_urdf(str(urdf), os.path.join(REPO, "robots", "fr3", "fr3.srdf"))


def hard_query(checker, robot, seed: int):
    """Deterministically, a valid start and goal whose straight motion is not valid."""
    qs = random_configs(robot, 400, seed=seed)
    ok = checker.validate_batch(qs)
    valid = qs[ok]
    for s in valid:
        for g in valid[::-1]:
            if not checker.validate_motion(s, g):
                return s, g
    raise AssertionError("no query whose straight motion collides")


@pytest.fixture(scope="module")
def chains(tmp_path_factory):
    d = tmp_path_factory.mktemp("chains")
    return {dof: chain_robot(d, dof) for dof in (2, 3, 6, 14)}


@pytest.fixture(scope="module")
def fr3_6(tmp_path_factory):
    return fr3_six_joints(tmp_path_factory.mktemp("fr3_6"))


# ---- robots and checkers -----------------------------------------------------------------------

@pytest.mark.parametrize("dof", [2, 3, 6, 14])
def test_chain_checks_states_batches_and_motions(chains, dof):
    robot = chains[dof]
    assert robot.dof == dof and robot.joint_names == [f"j{i}" for i in range(1, dof + 1)]
    checker = replan.Checker(robot, chain_env())
    assert checker.dof == dof and checker.kernel and f"{dof} joints" in repr(checker)
    zero = np.zeros(dof)
    assert checker.in_limits(zero) and checker.validate(zero) and checker.validate(list(zero))
    assert not checker.in_limits(robot.upper + 0.1) and not checker.validate(robot.lower - 0.1)

    qs = random_configs(robot, 300, seed=dof, margin=0.1)  # some out of limits
    free = checker.validate_batch(qs)
    assert free.dtype == np.bool_ and free.shape == (300,)
    single = np.array([checker.validate(q) for q in qs])
    assert np.array_equal(free, single)
    in_limits = np.array([checker.in_limits(q) for q in qs])
    assert not free[~in_limits].any()
    assert free.any() and (in_limits & ~free).any(), "both free and colliding configurations occur"
    assert list(checker.validate_batch(qs[0])) == [single[0]]
    assert checker.validate_batch(np.zeros((0, dof))).shape == (0,)
    assert not checker.validate_batch(np.full((2, dof), math.nan)).any()

    # Motions and paths: a motion is valid only between valid ends, and a path is valid exactly
    # when its first state and every motion are.
    valid = qs[free]
    a, b = valid[0], valid[1]
    assert checker.validate_motion(a, a)
    path = np.array([a, 0.5 * (a + b), b])
    motions = [checker.validate_motion(path[i], path[i + 1]) for i in range(2)]
    assert checker.validate_path(path) == (checker.validate(a) and all(motions))
    assert checker.validate_path(a[None, :]) and not checker.validate_path(np.zeros((0, dof)))
    collides = qs[in_limits & ~free][0]
    assert not checker.validate_motion(a, collides) and not checker.validate_path(np.array([a, collides]))


def test_the_fr3_with_six_joints_matches_the_fr3(fr3, fr3_6, fr3_problem):
    assert fr3_6.dof == 6 and fr3_6.joint_names == fr3.joint_names[:6]
    # With joint 7 at 0 both robots put every sphere in the same place.
    q7 = random_configs(fr3, 20, seed=4)
    q7[:, 6] = 0.0
    for q in q7:
        np.testing.assert_allclose(fr3_6.sphere_centres(q[:6]), fr3.sphere_centres(q), atol=1e-12)
    c6 = replan.Checker(fr3_6, fr3_problem.env)
    c7 = replan.Checker(fr3, fr3_problem.env)
    assert c6.dof == 6
    assert np.array_equal(c6.validate_batch(q7[:, :6]), c7.validate_batch(q7))
    assert c6.validate_motion(q7[0, :6], q7[0, :6]) == c7.validate_motion(q7[0], q7[0])


def test_robots_with_joint_counts_not_compiled(tmp_path):
    for dof in (1, 15):
        robot = chain_robot(tmp_path, dof)
        assert robot.dof == dof
        with pytest.raises(ValueError, match=f"{dof} movable joints.*2, 3, 4"):
            replan.Checker(robot, replan.Environment())


# ---- the length of arrays ----------------------------------------------------------------------

@pytest.mark.parametrize("call, argument", [
    (lambda c, n: c.validate(np.zeros(n + 1)), "'q'"),
    (lambda c, n: c.in_limits(np.zeros(n - 1)), "'q'"),
    (lambda c, n: c.validate([0.0] * 7 if n != 7 else [0.0] * 6), "'q'"),
    (lambda c, n: c.validate_motion(np.zeros(n), np.zeros(n + 1)), "'b'"),
    (lambda c, n: c.validate_motion(np.zeros(n - 1), np.zeros(n)), "'a'"),
    (lambda c, n: c.validate_batch(np.zeros((4, n + 1))), "'Q'"),
    (lambda c, n: c.validate_batch(np.zeros(n + 1)), "'Q'"),
    (lambda c, n: c.validate_path(np.zeros((3, n - 1))), "'path'"),
    (lambda c, n: replan.ArmPlanner("rrt-connect").solve(c, np.zeros(n + 1), np.zeros(n)), "'start'"),
    (lambda c, n: replan.ArmPlanner("rrt-connect").solve(c, np.zeros(n), np.zeros(n - 1)), "'goal'"),
    (lambda c, n: replan.simplify(c, np.zeros((2, n + 1))), "'path'"),
    (lambda c, n: replan._replan._cpp_validate_batch_seconds(c, np.zeros((4, n + 1)), 1), "'Q'"),
])
@pytest.mark.parametrize("dof", [3, 6, 7])
def test_wrong_array_length_is_a_value_error(chains, fr3, fr3_6, dof, call, argument):
    robot = {3: chains[3], 6: fr3_6, 7: fr3}[dof]
    checker = replan.Checker(robot, replan.Environment())
    with pytest.raises(ValueError, match=f"{argument}: robot '{robot.name}' has {dof} joints") as e:
        call(checker, dof)
    assert "got shape" in str(e.value)


def test_plan_takes_the_robots_joint_count(chains):
    robot = chains[3]
    with pytest.raises(ValueError, match="'start': robot 'chain3' has 3 joints"):
        replan.plan(robot, chain_env(), np.zeros(7), np.zeros(7))


# ---- planning ------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def chain3_query(chains):
    robot = chains[3]
    checker = replan.Checker(robot, chain_env())
    start, goal = hard_query(checker, robot, seed=7)
    return checker, start, goal


@pytest.fixture(scope="module")
def fr3_6_query(fr3_6, fr3_problem):
    checker = replan.Checker(fr3_6, fr3_problem.env)
    start, goal = fr3_problem.start[:6].copy(), fr3_problem.goal[:6].copy()
    return checker, start, goal


@pytest.mark.parametrize("name", replan.arm_planner_names())
@pytest.mark.parametrize("query", ["chain3_query", "fr3_6_query"])
def test_every_arm_planner_plans_for_other_joint_counts(request, query, name):
    checker, start, goal = request.getfixturevalue(query)
    dof = checker.dof
    assert checker.validate(start) and checker.validate(goal) and not checker.validate_motion(start, goal)
    planner = replan.ArmPlanner(name, {"max_iterations": 3000})
    r = planner.solve(checker, start, goal, budget=INF, seed=1)
    assert r.solved and r.status == "solved", f"{name} on {dof} joints: {r.status}"
    assert r.path.dtype == np.float64 and r.path.ndim == 2 and r.path.shape[1] == dof and len(r.path) >= 3
    assert np.array_equal(r.path[0], start) and np.array_equal(r.path[-1], goal)
    assert checker.validate_path(r.path)
    assert r.cost == pytest.approx(path_length(r.path), rel=1e-9)
    # The same planner object again, and a fresh one: the same answer for the same seed.
    again = planner.solve(checker, start, goal, budget=INF, seed=1)
    assert np.array_equal(again.path, r.path)
    short = replan.simplify(checker, r.path, smoothing_passes=2)
    assert short.shape[1] == dof and checker.validate_path(short)
    assert path_length(short) <= path_length(r.path) * (1 + 1e-12)


def test_plan_and_simplify_on_three_joints(chain3_query, chains):
    checker, start, goal = chain3_query
    a = replan.plan(chains[3], chain_env(), start, goal, budget=INF, seed=2, max_iterations=3000, simplify=True)
    assert a.solved and a.path.shape[1] == 3 and a.checker.dof == 3 and a.checker.validate_path(a.path)
    b = replan.plan(checker, start, goal, budget=INF, seed=2, max_iterations=3000)
    assert b.solved and b.checker is checker and checker.validate_path(b.path)
    unreachable = replan.ArmPlanner("rrt-connect").solve(checker, start, np.full(3, 10.0), budget=0.05)
    assert not unreachable.solved and unreachable.path.shape == (0, 3)


def test_one_planner_serves_every_joint_count(chain3_query, fr3_6_query, fr3_checker, fr3_problem):
    """A planner object keeps one planner per joint count: solving for other counts in between
    changes nothing."""
    queries = [chain3_query, fr3_6_query, (fr3_checker, fr3_problem.start, fr3_problem.goal)]
    fresh = [replan.ArmPlanner("aorrtc", {"max_iterations": 1500}).solve(c, s, g, budget=INF, seed=3)
             for c, s, g in queries]
    shared = replan.ArmPlanner("aorrtc", {"max_iterations": 1500})
    for _ in range(2):
        for (c, s, g), expected in zip(queries, fresh):
            r = shared.solve(c, s, g, budget=INF, seed=3)
            assert r.solved and r.path.shape[1] == c.dof and np.array_equal(r.path, expected.path)


def test_benchmark_entry_points_take_any_joint_count(chain3_query, chains):
    checker, start, goal = chain3_query
    p = replan.ArmPlanner("rrt-connect", {"max_iterations": 3000})
    for fresh in (False, True):
        times = p._cpp_solve_seconds(checker, start, goal, INF, 1, 2, fresh)
        assert len(times) == 2 and all(t >= 0 for t in times)
    times = replan._replan._cpp_validate_batch_seconds(checker, random_configs(chains[3], 100, seed=1), 3)
    assert len(times) == 3 and all(t >= 0 for t in times)



def test_a_group_plans_some_joints_and_holds_the_rest(tmp_path):
    urdf = tmp_path / "chain6.urdf"
    srdf = tmp_path / "chain6.srdf"
    urdf.write_text(chain_urdf(6, "chain6"))
    groups = (
        '<group name="first4"><joint name="j1"/><joint name="j2"/><joint name="j3"/><joint name="j4"/></group>'
    )
    srdf.write_text(chain_srdf(6, "chain6").replace("</robot>", groups + "\n</robot>"))
    full = replan.Robot.from_urdf(str(urdf), str(srdf))
    part = replan.Robot.from_urdf(str(urdf), str(srdf), group="first4", held={"j5": 0.3, "j6": -0.2})
    assert full.dof == 6 and part.dof == 4 and part.group == "first4"
    assert part.joint_names == full.joint_names[:4]
    # The held joints are where they were asked to be: the same spheres as the full robot there.
    q = np.array([0.1, -0.2, 0.3, 0.4])
    checker_full = replan.Checker(full, chain_env())
    checker_part = replan.Checker(part, chain_env())
    assert checker_part.validate(q) == checker_full.validate(np.concatenate([q, [0.3, -0.2]]))
    with pytest.raises(ValueError, match="group 'nope'"):
        replan.Robot.from_urdf(str(urdf), str(srdf), group="nope")
