// Certified motion checks (ArmCheckerParams::certified): the kinematic displacement bound
// against measured sphere paths; an edge that the discrete rake passes but that grazes an
// obstacle between two rake points is rejected; and soundness on random edges in random
// primitive scenes: every edge the certified check accepts is free under a dense independent
// check in double precision (RobotModel::sphere_centres and the exact sphere-primitive
// distances, at 64x the discrete resolution, refined around the closest sample). FR3 always;
// the Panda from the shared directory and the UR5 from $REPLAN_VAMP_RESOURCES when present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "arm_reference.hpp"
#include "dense_truth.hpp"
#include "replan/collision/arm_check_data.hpp"
#include "replan/collision/arm_checker.hpp"
#include "replan/collision/arm_checker_kernel.hpp"
#include "replan/core/random.hpp"
#include "vamp_resources.hpp"

namespace replan {
namespace {

using test::DenseTruth;

constexpr int W = simd::kNativeLanes;

ArmCheckerParams certified_params(bool adaptive = true) {
  ArmCheckerParams p;
  p.certified = true;
  p.adaptive = adaptive;
  p.max_displacement = 0.008;
  p.min_end_inflation = 0.0005;
  return p;
}

std::vector<double> random_q(const RobotModel& m, Rng& rng) {
  std::vector<double> q(static_cast<std::size_t>(m.dof()));
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = rng.uniform(m.joints[j].lower, m.joints[j].upper);
  return q;
}

template <int D>
Vec<D> to_vec(const std::vector<double>& q) {
  Vec<D> v;
  for (int j = 0; j < D; ++j) v[j] = q[static_cast<std::size_t>(j)];
  return v;
}

// A random scene of primitives of every kind around the robot's base.
Scene random_scene(Rng& rng, double reach) {
  Scene s;
  auto centre = [&] {
    for (;;) {
      const Vec3 c{{rng.uniform(-reach, reach), rng.uniform(-reach, reach), rng.uniform(-0.2, reach)}};
      if (std::hypot(c[0], c[1]) > 0.25) return c;  // not on the base
    }
  };
  auto unit = [&] {
    for (;;) {
      const Vec3 v{{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}};
      const double n = norm(v);
      if (n > 0.1 && n < 1.0) return v * (1.0 / n);
    }
  };
  for (int i = 0; i < 8; ++i) s.spheres.push_back({centre(), rng.uniform(0.02, 0.12)});
  for (int i = 0; i < 8; ++i) {
    BoxObstacle b;
    b.centre = centre();
    b.rotation = rotation_from_rpy(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    b.half_extents = Vec3{{rng.uniform(0.005, 0.15), rng.uniform(0.005, 0.15), rng.uniform(0.005, 0.15)}};
    s.boxes.push_back(b);
  }
  for (int i = 0; i < 4; ++i) {
    CylinderObstacle c;
    c.centre = centre();
    c.axis = unit();
    c.half_height = rng.uniform(0.03, 0.3);
    c.radius = rng.uniform(0.01, 0.08);
    s.cylinders.push_back(c);
  }
  for (int i = 0; i < 4; ++i) {
    CapsuleObstacle c;
    c.a = centre();
    c.b = c.a + unit() * rng.uniform(0.05, 0.4);
    c.radius = rng.uniform(0.01, 0.06);
    s.capsules.push_back(c);
  }
  return s;
}

struct SoundnessStats {
  int edges = 0, accepted = 0, rejected_free = 0, near_contact = 0;
  double min_accepted_clearance = 1e300;
};

// Random edges between free states in random scenes: every accepted edge is free.
template <int D>
SoundnessStats check_soundness(const RobotModel& m, int scenes, int edges_per_scene, std::uint64_t seed,
                               const ArmCheckerParams& params = certified_params()) {
  Rng rng(seed);
  SoundnessStats st;
  double reach = 0.0;
  for (const RobotJoint& j : m.joints) reach += norm(j.origin.translation);
  reach = std::clamp(reach, 0.5, 1.2);
  for (int sc = 0; sc < scenes; ++sc) {
    const Scene scene = random_scene(rng, reach);
    const ArmCheckData data(m, scene, params, D);
    const ArmCheckerKernel<D, W> kernel(data);
    const DenseTruth truth(m, scene);
    int made = 0;
    for (int attempt = 0; attempt < 50 * edges_per_scene && made < edges_per_scene; ++attempt) {
      const std::vector<double> a = random_q(m, rng);
      if (!kernel.state_free(to_vec<D>(a))) continue;
      // A goal at a random distance in a random direction, within the limits.
      std::vector<double> b = random_q(m, rng);
      const double len = rng.uniform(0.02, 1.2);
      double n = 0.0;
      for (int j = 0; j < D; ++j)
        n += (b[static_cast<std::size_t>(j)] - a[static_cast<std::size_t>(j)]) *
             (b[static_cast<std::size_t>(j)] - a[static_cast<std::size_t>(j)]);
      n = std::sqrt(n);
      if (n < 1e-9) continue;
      for (int j = 0; j < D; ++j) {
        const auto u = static_cast<std::size_t>(j);
        b[u] =
            std::clamp(a[u] + (b[u] - a[u]) * std::min(1.0, len / n), m.joints[u].lower, m.joints[u].upper);
      }
      if (!kernel.state_free(to_vec<D>(b))) continue;
      ++made;
      ++st.edges;
      const bool ok = kernel.motion_free(to_vec<D>(a), to_vec<D>(b));
      double at = 0.0;
      const double c = truth.edge_clearance(a, b, &at);
      if (ok) {
        ++st.accepted;
        st.min_accepted_clearance = std::min(st.min_accepted_clearance, c);
        if (c < 0.01) ++st.near_contact;
        EXPECT_GT(c, 0.0) << m.name << ": scene " << sc << ", an accepted edge collides at t = " << at
                          << " (clearance " << c << " m)";
      } else if (c > 0.0) {
        ++st.rejected_free;
      }
    }
  }
  return st;
}

void report(const std::string& name, const SoundnessStats& st) {
  std::cout << "[          ] " << name << ": " << st.edges << " edges, " << st.accepted << " accepted ("
            << st.near_contact << " within 1 cm of contact, smallest clearance " << st.min_accepted_clearance
            << " m), " << st.rejected_free << " free edges rejected\n";
  EXPECT_GT(st.accepted, st.edges / 5) << name << ": the certified check accepts too little to be a test";
  EXPECT_GT(st.near_contact, 0) << name << ": no accepted edge came near contact";
}

// For random pairs of configurations, every sphere's path length along the segment (sampled
// densely, so at least its largest displacement) never exceeds the bound.
void check_bound(const RobotModel& m, int pairs, std::uint64_t seed) {
  Rng rng(seed);
  const ArmCheckData data(m, Scene{}, certified_params(), m.dof());
  ASSERT_EQ(data.robot.spheres.size(), m.spheres.size());
  std::vector<Vec3> prev(m.spheres.size()), cur(m.spheres.size());
  std::vector<double> path(m.spheres.size());
  double worst_ratio = 0.0;
  for (int p = 0; p < pairs; ++p) {
    const std::vector<double> a = random_q(m, rng);
    std::vector<double> b = random_q(m, rng);
    if (p % 2 == 1)  // short motions too
      for (std::size_t j = 0; j < b.size(); ++j) b[j] = a[j] + 0.05 * (b[j] - a[j]);
    std::vector<double> q = a;
    m.sphere_centres(q.data(), prev.data());
    std::fill(path.begin(), path.end(), 0.0);
    const int n = 2000;
    for (int i = 1; i <= n; ++i) {
      for (std::size_t j = 0; j < q.size(); ++j) q[j] = a[j] + (b[j] - a[j]) * i / n;
      m.sphere_centres(q.data(), cur.data());
      for (std::size_t s = 0; s < cur.size(); ++s) path[s] += distance(prev[s], cur[s]);
      std::swap(prev, cur);
    }
    // The model's and the checker's sphere order agree (SphereRobot keeps the model's).
    for (std::size_t s = 0; s < path.size(); ++s) {
      const double bound = data.displacement_bound(static_cast<int>(s), a.data(), b.data());
      EXPECT_LE(path[s], bound * (1 + 1e-9) + 1e-12) << m.name << ": sphere " << s << ", pair " << p;
      if (bound > 1e-6) worst_ratio = std::max(worst_ratio, path[s] / bound);
    }
  }
  std::cout << "[          ] " << m.name << ": largest measured path / bound " << worst_ratio << "\n";
}

RobotModel fr3() { return load_robot(test::fr3_urdf(), test::fr3_srdf()); }

TEST(ArmCertified, DisplacementBoundHoldsFr3) { check_bound(fr3(), 300, 11); }

TEST(ArmCertified, DisplacementBoundHoldsPanda) {
  REPLAN_REQUIRE_SHARED(urdf, "robots/panda/panda_spherized.urdf");
  REPLAN_REQUIRE_SHARED(srdf, "robots/panda/panda.srdf");
  check_bound(load_robot(urdf, srdf), 300, 12);
}

TEST(ArmCertified, DisplacementBoundHoldsUr5) {
  REPLAN_REQUIRE_VAMP(urdf, "ur5/ur5_spherized.urdf");
  check_bound(load_robot(urdf, test::vamp_file("ur5/ur5.srdf")), 300, 13);
}

// The longer arms, each as its problems plan it: Fetch's torso and arm (a prismatic joint
// first), Baxter's left arm (the right one held).
TEST(ArmCertified, DisplacementBoundHoldsFetchAndBaxter) {
  REPLAN_REQUIRE_VAMP(fetch, "fetch/fetch_spherized.urdf");
  REPLAN_REQUIRE_VAMP(baxter, "baxter/baxter_spherized.urdf");
  check_bound(
      make_robot_model(load_robot_description(fetch, test::vamp_file("fetch/fetch.srdf")), "arm_with_torso"),
      300, 15);
  check_bound(
      make_robot_model(load_robot_description(baxter, test::vamp_file("baxter/baxter.srdf")), "left_arm"),
      300, 16);
}

// The bound of a joint whose sphere sits on its own body is the sphere's distance from the axis
// (the first leg's part along the axis does not count), and joints below the sphere's body
// do not move it.
TEST(ArmCertified, ReachOfTheLastJointIsTheDistanceFromItsAxis) {
  const RobotModel m = fr3();
  const ArmCheckData data(m, Scene{}, certified_params(), 7);
  int s = 0;
  for (const RobotLink& l : m.links)
    for (int i = 0; i < l.sphere_count; ++i, ++s) {
      const Vec3& c = m.spheres[static_cast<std::size_t>(l.first_sphere + i)].centre;
      for (int j = 0; j < 7; ++j)
        if (j >= l.body) {
          EXPECT_EQ(data.reach(s, j), 0.0) << l.name << " joint " << j;
        }
      if (l.body > 0) {
        EXPECT_NEAR(data.reach(s, l.body - 1), std::hypot(c[0], c[1]), 1e-12) << l.name;
      }
    }
}

// FR3, turning joint 1 only (a to b, 1 rad): every sphere moves on a horizontal circle. A
// small ball beyond the outermost sphere's circle, midway between rake points 10 and 11 of the
// discrete check (resolution 32): its surface `gap` metres beyond the circle (< 0: the
// sphere passes through it).
struct GrazeEdge {
  std::vector<double> a = {-0.5, 0.3, 0.0, -1.2, 0.0, 1.6, 0.8}, b;
  Scene scene;
};

GrazeEdge graze_edge(const RobotModel& m, double gap) {
  GrazeEdge g;
  g.b = g.a;
  g.b[0] = 0.5;
  const int n = 32;
  std::vector<double> mid = g.a;
  mid[0] = g.a[0] + (g.b[0] - g.a[0]) * 10.5 / n;
  std::vector<Vec3> c(m.spheres.size());
  m.sphere_centres(mid.data(), c.data());
  std::size_t out = 0;
  double reach = 0.0;
  for (std::size_t s = 0; s < c.size(); ++s) {
    const double r = std::hypot(c[s][0], c[s][1]) + m.spheres[s].radius;
    if (r > reach) reach = r, out = s;
  }
  const double ball = 0.004;
  const double rho = std::hypot(c[out][0], c[out][1]);
  const double k = (reach + ball + gap) / rho;
  g.scene.spheres.push_back({Vec3{{c[out][0] * k, c[out][1] * k, c[out][2]}}, ball});
  return g;
}

// The rake points are clear, the configuration between them is not: the discrete rake
// (resolution 32, no motion padding) passes the motion, both certified checks reject it.
TEST(ArmCertified, RejectsAGrazeBetweenRakePoints) {
  const RobotModel m = fr3();
  const GrazeEdge g = graze_edge(m, -0.0005);
  const Vec<7> a = to_vec<7>(g.a), b = to_vec<7>(g.b);
  DenseTruth truth(m, g.scene);
  double at = 0.0;
  ASSERT_LT(truth.edge_clearance(g.a, g.b, &at), -0.0004) << "the edge grazes the ball";
  ArmCheckerParams discrete;
  discrete.resolution = 32.0;
  discrete.certified = false;
  const ArmChecker<7> plain(m, g.scene, discrete);
  ASSERT_TRUE(plain.state_valid(a));
  ASSERT_TRUE(plain.state_valid(b));
  EXPECT_TRUE(plain.motion_valid(a, b)) << "the discrete rake misses the graze";
  for (const bool adaptive : {true, false}) {
    const ArmChecker<7> certified(m, g.scene, certified_params(adaptive));
    EXPECT_FALSE(certified.motion_valid(a, b)) << (adaptive ? "adaptive" : "uniform");
    // Without the ball the certified check accepts the motion.
    const ArmChecker<7> empty(m, Scene{}, certified_params(adaptive));
    EXPECT_TRUE(empty.motion_valid(a, b)) << (adaptive ? "adaptive" : "uniform");
  }
  // The uniform grid reports its points (more than the rake's).
  const ArmChecker<7> uniform(m, Scene{}, certified_params(false));
  EXPECT_GT(uniform.motion_effort(a, b), 33.0);
}

// Adaptive: in open space the coarse level (its centres, then its intervals: 2 n0 points,
// what motion_effort reports) and a few splits where inflated links near each other certify
// the motion; with the ball 3 mm beyond the sphere's circle the intervals near it are refined
// further and the motion is accepted (it is free); the cap on intervals rejects it when the
// refinement needs more.
TEST(ArmCertified, AdaptiveRefinesNearAnObstacleOnly) {
  const RobotModel m = fr3();
  const GrazeEdge g = graze_edge(m, 0.003);
  const Vec<7> a = to_vec<7>(g.a), b = to_vec<7>(g.b);
  DenseTruth truth(m, g.scene);
  ASSERT_GT(truth.edge_clearance(g.a, g.b), 0.0025);
  ASSERT_LT(truth.edge_clearance(g.a, g.b), 0.0035);

  const ArmCheckData open(m, Scene{}, certified_params(), 7);
  const ArmCheckerKernel<7, W> open_kernel(open);
  int open_points = 0;
  EXPECT_TRUE(open_kernel.adaptive_motion_free(a, b, &open_points));
  double most = 0.0;
  for (int s = 0; s < static_cast<int>(m.spheres.size()); ++s)
    most = std::max(most, open.displacement_bound(s, g.a.data(), g.b.data()));
  const int n0 = open.coarse_intervals(most, W);
  EXPECT_EQ(n0 % W, 0);
  EXPECT_GE(n0 * open.params.coarse_displacement, most * (1 - 1e-6));
  EXPECT_GE(open_points, 2 * n0);
  EXPECT_EQ(ArmChecker<7>(m, Scene{}, certified_params()).motion_effort(a, b), 2.0 * n0);

  const ArmCheckData near(m, g.scene, certified_params(), 7);
  const ArmCheckerKernel<7, W> near_kernel(near);
  int near_points = 0;
  EXPECT_TRUE(near_kernel.adaptive_motion_free(a, b, &near_points));
  EXPECT_GT(near_points, open_points) << "the intervals near the ball are refined";
  // Local refinement: far fewer points than the uniform grid's at the same minimum step.
  EXPECT_LT(near_points, 200);
  std::cout << "[          ] " << n0 << " coarse intervals; points " << open_points << " in open space, "
            << near_points << " near the ball\n";

  // The cap: what open space needs is not enough near the ball.
  ArmCheckerParams capped = certified_params();
  capped.max_intervals = open_points - n0;  // the intervals open space visits, at most
  const ArmCheckData cap_open(m, Scene{}, capped, 7);
  EXPECT_TRUE((ArmCheckerKernel<7, W>(cap_open).adaptive_motion_free(a, b)));
  const ArmCheckData cap_near(m, g.scene, capped, 7);
  EXPECT_FALSE((ArmCheckerKernel<7, W>(cap_near).adaptive_motion_free(a, b)));
}

// The plan's points cover [0, 1]: each point's cover [t - e, t + e] reaches the next one's.
TEST(ArmCertified, PlanCoversTheMotion) {
  const RobotModel m = fr3();
  const ArmCheckData data(m, Scene{}, certified_params(), 7);
  for (const double most : {0.0, 1e-4, 0.003, 0.008, 0.0081, 0.02, 0.05, 0.3, 1.0, 2.5, 40.0}) {
    CertifiedPlan p;
    data.plan_certified(most, p);
    std::vector<std::pair<double, double>> pts;
    for (int i = 0; i < p.graded; ++i) pts.emplace_back(p.u[i], p.e[i]);
    for (int i = 0; i < p.grid; ++i) pts.emplace_back(static_cast<double>(p.first + i) / p.n, 0.5 / p.n);
    for (int i = p.graded - 1; i >= 0; --i) pts.emplace_back(1.0 - p.u[i], p.e[i]);
    ASSERT_EQ(static_cast<int>(pts.size()), p.points());
    EXPECT_EQ(pts.front().first, 0.0);
    EXPECT_EQ(pts.back().first, 1.0);
    double covered = 0.0;
    for (const auto& [t, e] : pts) {
      EXPECT_LE(t - e, covered + 1e-12) << "gap before t = " << t << " (most " << most << ")";
      EXPECT_LE(e * most, 0.5 * data.params.max_displacement * (1 + 1e-12));
      covered = std::max(covered, t + e);
    }
    EXPECT_GE(covered, 1.0 - 1e-12);
    if (most > 0.01) {
      EXPECT_NEAR(p.e[0] * most, data.params.min_end_inflation, 1e-12) << most;
    }
  }
}

TEST(ArmCertified, AcceptedEdgesAreFreeFr3) { report("fr3", check_soundness<7>(fr3(), 12, 30, 21)); }

TEST(ArmCertified, AcceptedEdgesAreFreeFr3Uniform) {
  report("fr3 uniform", check_soundness<7>(fr3(), 6, 30, 24, certified_params(false)));
}

// A small coarse displacement (many coarse intervals) and a large one (inflation beyond the
// largest one the cloud's tree answers for does not matter without a cloud, but the splits do).
TEST(ArmCertified, AcceptedEdgesAreFreeFr3CoarseLevels) {
  for (const double coarse : {0.01, 1.0}) {
    ArmCheckerParams p = certified_params();
    p.coarse_displacement = coarse;
    report("fr3 coarse " + std::to_string(coarse), check_soundness<7>(fr3(), 4, 30, 25, p));
  }
}

TEST(ArmCertified, AcceptedEdgesAreFreePanda) {
  REPLAN_REQUIRE_SHARED(urdf, "robots/panda/panda_spherized.urdf");
  REPLAN_REQUIRE_SHARED(srdf, "robots/panda/panda.srdf");
  report("panda", check_soundness<7>(load_robot(urdf, srdf), 12, 30, 22));
}

TEST(ArmCertified, AcceptedEdgesAreFreeFetchAndBaxter) {
  REPLAN_REQUIRE_VAMP(fetch, "fetch/fetch_spherized.urdf");
  REPLAN_REQUIRE_VAMP(baxter, "baxter/baxter_spherized.urdf");
  const RobotModel f =
      make_robot_model(load_robot_description(fetch, test::vamp_file("fetch/fetch.srdf")), "arm_with_torso");
  ASSERT_EQ(f.dof(), 8);
  report("fetch arm_with_torso", check_soundness<8>(f, 8, 30, 25));
  const RobotModel b =
      make_robot_model(load_robot_description(baxter, test::vamp_file("baxter/baxter.srdf")), "left_arm");
  ASSERT_EQ(b.dof(), 7);
  report("baxter left_arm", check_soundness<7>(b, 8, 30, 26));
}

TEST(ArmCertified, AcceptedEdgesAreFreeUr5) {
  REPLAN_REQUIRE_VAMP(urdf, "ur5/ur5_spherized.urdf");
  RobotModel m = load_robot(urdf, test::vamp_file("ur5/ur5.srdf"));
  ASSERT_EQ(m.dof(), 6);
  // VAMP's SRDF lacks this pair, which overlaps in every configuration (replan warns at load).
  const int a = m.link_index("wrist_2_link"), b = m.link_index("fts_robotside");
  std::erase_if(m.self_pairs, [&](const std::pair<int, int>& p) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
  });
  report("ur5", check_soundness<6>(m, 12, 30, 23));
}

TEST(ArmCertified, BadParametersAreErrors) {
  const RobotModel m = fr3();
  ArmCheckerParams p = certified_params();
  p.max_displacement = 0.0;
  EXPECT_THROW(ArmChecker<7>(m, Scene{}, p), Error);
  p = certified_params();
  p.min_end_inflation = 0.005;  // more than half the step
  EXPECT_THROW(ArmChecker<7>(m, Scene{}, p), Error);
  p.min_end_inflation = 0.0;
  EXPECT_THROW(ArmChecker<7>(m, Scene{}, p), Error);
  p = certified_params();
  p.coarse_displacement = 0.0;
  EXPECT_THROW(ArmChecker<7>(m, Scene{}, p), Error);
  p = certified_params();
  p.max_intervals = 0;
  EXPECT_THROW(ArmChecker<7>(m, Scene{}, p), Error);
}

}  // namespace
}  // namespace replan
