#!/usr/bin/python3
"""Writes tests/data/arm_trace_small.json: a small synthetic arm trace for the viewer tests.

Not a planner's output: an FR3-like arm (Franka's published DH parameters) moving from a start to
a goal configuration with a hold in the middle, a table under it and a box carried across.
Spheres are laid along each link's segment; plan_ee is the end effector along the rest of the
motion; each frame has a small cloud sampled on the box. Deterministic (no randomness).

    /usr/bin/python3 tests/data/make_arm_trace_small.py > tests/data/arm_trace_small.json
"""
import json
import math

# Craig (modified) DH: a_{i-1}, d_i, alpha_{i-1}; then the flange.
DH = [(0, 0.333, 0), (0, 0, -math.pi / 2), (0, 0.316, math.pi / 2), (0.0825, 0, math.pi / 2),
      (-0.0825, 0.384, -math.pi / 2), (0, 0, math.pi / 2), (0.088, 0, math.pi / 2)]
FLANGE_D = 0.107 + 0.1034  # flange plus the hand's tool centre point
LINKS = ["fr3_link0", "fr3_link1", "fr3_link2", "fr3_link3", "fr3_link4", "fr3_link5",
         "fr3_link6", "fr3_link7", "fr3_hand"]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def dh(a, d, alpha, theta):
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return [[ct, -st, 0, a], [st * ca, ct * ca, -sa, -d * sa], [st * sa, ct * sa, ca, d * ca],
            [0, 0, 0, 1]]


def joint_origins(q):
    """World positions of the base, each joint frame and the tool centre point."""
    t = [[1 if i == j else 0 for j in range(4)] for i in range(4)]
    points = [(0.0, 0.0, 0.0)]
    for (a, d, alpha), theta in zip(DH, q):
        t = matmul(t, dh(a, d, alpha, theta))
        points.append((t[0][3], t[1][3], t[2][3]))
    tcp = matmul(t, dh(0, FLANGE_D, 0, -math.pi / 4))
    points.append((tcp[0][3], tcp[1][3], tcp[2][3]))
    return points


def spheres(q):
    """Centres and radii along the chain: link k spans origin k..k+1 (coincident ones skipped)."""
    pts = joint_origins(q)
    centres, radii, links = [], [], []
    radius = [0.08, 0.07, 0.07, 0.065, 0.065, 0.06, 0.055, 0.05, 0.04]
    for i in range(len(pts) - 1):
        a, b = pts[i], pts[i + 1]
        if math.dist(a, b) < 1e-6:
            continue  # link i has no length in this chain (its joint axes intersect)
        count = 10
        for s in range(count):
            u = (s + 0.5) / count
            link = 8 if i == 7 and u > 0.5 else i  # the last segment: link7, then the hand
            centres.append([a[j] + u * (b[j] - a[j]) for j in range(3)])
            radii.append(radius[link])
            links.append(link)
    return centres, radii, links


def r4(x):
    return round(x, 4)


START = [0.0, -0.6, 0.0, -2.2, 0.0, 1.6, 0.785]
GOAL = [1.2, 0.3, 0.1, -1.5, 0.0, 1.9, 0.785]
FRAMES = 40
PERIOD = 0.02
HOLD = range(14, 20)  # the arm holds while the box passes


def configuration(progress):
    s = 0.5 - 0.5 * math.cos(math.pi * min(max(progress, 0.0), 1.0))
    return [a + s * (b - a) for a, b in zip(START, GOAL)]


def main():
    moving_steps = [k for k in range(FRAMES) if k not in HOLD]
    steps = [k for k in moving_steps if k < FRAMES - 4]
    progress = [sum(1 for j in steps if j < k) / len(steps) for k in range(FRAMES)]
    _, radii, links = spheres(START)
    half = [0.08, 0.1, 0.12]
    frames = []
    for k in range(FRAMES):
        t = k * PERIOD
        q = configuration(progress[k])
        centres, _, _ = spheres(q)
        box_y = -0.6 + 1.2 * k / (FRAMES - 1)
        yaw = 0.4 * k / (FRAMES - 1)
        c, s = math.cos(yaw), math.sin(yaw)
        box = [0.45, box_y, 0.35, c, -s, 0, s, c, 0, 0, 0, 1]
        plan = []
        if progress[k] < 1.0:
            for j in range(12):
                pj = progress[k] + (1.0 - progress[k]) * j / 11
                plan.append([r4(v) for v in joint_origins(configuration(pj))[-1]])
        cloud = []
        for i in range(5):  # the face towards a camera at +x, and the top
            for j in range(6):
                u, v = -1 + 2 * i / 4, -1 + 2 * j / 5
                lx, ly, lz = half[0], u * half[1], v * half[2]
                cloud += [0.45 + c * lx - s * ly, box_y + s * lx + c * ly, 0.35 + lz]
                lx, ly, lz = v * half[0], u * half[1], half[2]
                cloud += [0.45 + c * lx - s * ly, box_y + s * lx + c * ly, 0.35 + lz]
        status = "reached" if progress[k] >= 1.0 else ("holding" if k in HOLD else "moving")
        frames.append({"t": r4(t), "q": [r4(v) for v in q],
                       "spheres": [r4(v) for p3 in centres for v in p3],
                       "obstacles": [[r4(v) for v in box]], "status": status,
                       "plan_ee": plan, "cloud": [r4(v) for v in cloud]})
    trace = {
        "format": "replan-arm-trace", "version": 1, "replan_version": "0.1.0",
        "scenario": "box-crossing (synthetic test fixture)", "planner": "aorrtc", "seed": 1,
        "control_period": PERIOD,
        "robot": {"name": "fr3", "sphere_radii": radii, "sphere_links": links,
                  "link_names": LINKS},
        "static_obstacles": [{"name": "table", "shape": "box", "half_extents": [0.6, 0.8, 0.02],
                              "centre": [0.45, 0.0, -0.021], "rotation": [1, 0, 0, 0, 1, 0, 0, 0, 1]}],
        "obstacles": [{"name": "carried box", "shape": "box", "half_extents": half}],
        "frames": frames,
        "summary": {"reached_goal": True, "collisions": 0, "time_to_goal": r4((FRAMES - 4) * PERIOD),
                    "stopped_time": r4(len(HOLD) * PERIOD), "cycle_time_p99": 0.0081},
    }
    print(json.dumps(trace, separators=(",", ":")))


if __name__ == "__main__":
    main()
