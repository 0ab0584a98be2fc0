// The whole-robot check against brute force in double precision (tests/support/arm_reference.hpp:
// independent FK, every sphere against every primitive and self pair), on MotionBenchMaker
// scenes and near contact; SIMD widths agree; the rake against the dense reference; every
// kernel this CPU runs gives the same verdicts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <memory>

#include "arm_reference.hpp"
#include "replan/collision/arm_checker.hpp"
#include "replan/collision/arm_checker_kernel.hpp"
#include "replan/collision/point_cloud.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/core/random.hpp"
#include "replan/planners/problem.hpp"

namespace replan {
namespace {

static_assert(MotionValidator<ArmChecker<7>, 7>);

// Largest clearance at which the float path may still report a collision: the margin on
// each of two spheres plus float rounding.
constexpr double kTolerance = 2 * kFloatMargin + 1e-5;

std::map<std::string, double> by_name(const RobotModel& m, const Vec<7>& q) {
  std::map<std::string, double> r;
  for (int j = 0; j < 7; ++j) r[m.joints[static_cast<std::size_t>(j)].name] = q[j];
  return r;
}

Vec<7> random_q(const RobotModel& m, Rng& rng) {
  Vec<7> q;
  for (int j = 0; j < 7; ++j)
    q[j] =
        rng.uniform(m.joints[static_cast<std::size_t>(j)].lower, m.joints[static_cast<std::size_t>(j)].upper);
  return q;
}

struct Stats {
  int checked = 0, colliding = 0, false_positive = 0;
};

// Every configuration's SIMD verdict (block mask of width W) against the reference.
template <int W>
void compare(const RobotModel& m, const test::ReferenceRobot& ref, const Scene& scene,
             const std::vector<Vec<7>>& qs, Stats& st, bool self = true) {
  const ArmChecker<7> checker(m, scene, ArmCheckerParams{32.0, self});
  const ArmCheckerKernel<7, W> kernel(checker.data());
  for (std::size_t start = 0; start < qs.size(); start += W) {
    typename ArmCheckerKernel<7, W>::Block b;
    for (int lane = 0; lane < W; ++lane)
      ArmCheckerKernel<7, W>::set_lane(b, lane, qs[std::min(start + lane, qs.size() - 1)]);
    const std::uint32_t mask = kernel.block_collision_mask(b);
    EXPECT_EQ(kernel.block_collides(b), mask != 0);
    for (int lane = 0; lane < W && start + lane < qs.size(); ++lane) {
      const Vec<7>& q = qs[start + lane];
      // The reference sees the float-rounded angles the block holds.
      Vec<7> qf;
      for (int j = 0; j < 7; ++j) qf[j] = static_cast<float>(q[j]);
      const double c = ref.clearance(by_name(m, qf), scene, self);
      const bool got = (mask >> lane) & 1u;
      ++st.checked;
      if (c <= 0.0) {
        ++st.colliding;
        EXPECT_TRUE(got) << "false negative: clearance " << c << " at config " << start + lane;
      } else if (got) {
        ++st.false_positive;
        EXPECT_LT(c, kTolerance) << "false positive far from contact";
      }
      if (checker.in_limits(q)) {
        EXPECT_EQ(got, !checker.state_valid(q)) << "block and state_valid disagree";
      }
    }
  }
}

// Configurations within 1e-4 m of contact: bisect between a free and a colliding one.
std::vector<Vec<7>> near_contact(const RobotModel& m, const test::ReferenceRobot& ref, const Scene& scene,
                                 Rng& rng, int count) {
  std::vector<Vec<7>> out;
  for (int tries = 0; tries < 10 * count && static_cast<int>(out.size()) < 2 * count; ++tries) {
    Vec<7> a = random_q(m, rng), b = random_q(m, rng);
    double ca = ref.clearance(by_name(m, a), scene, true), cb = ref.clearance(by_name(m, b), scene, true);
    if ((ca > 0) == (cb > 0)) continue;
    if (ca <= 0) std::swap(a, b), std::swap(ca, cb);
    for (int it = 0; it < 24; ++it) {  // to ~1e-7 of the segment
      const Vec<7> mid = lerp(a, b, 0.5);
      (ref.clearance(by_name(m, mid), scene, true) > 0 ? a : b) = mid;
    }
    out.push_back(a);  // just free
    out.push_back(b);  // just colliding
  }
  return out;
}

Scene mbm_scene(const std::string& family, int index) {
  char name[64];
  std::snprintf(name, sizeof name, "mbm/panda/%s/scene%04d.yaml", family.c_str(), index);
  const std::string p = test::shared_file(name);
  return p.empty() ? Scene{} : load_moveit_scene(p);
}

TEST(ArmChecker, PandaOnMbmScenesMatchesBruteForce) {
  REPLAN_REQUIRE_SHARED(urdf, "robots/panda/panda_spherized.urdf");
  REPLAN_REQUIRE_SHARED(srdf, "robots/panda/panda.srdf");
  REPLAN_REQUIRE_SHARED(probe, "mbm/panda/box/scene0001.yaml");
  const RobotModel m = load_robot(urdf, srdf);
  const test::ReferenceRobot ref(urdf, srdf);
  Rng rng(11);
  Stats random_stats, near_stats;
  for (const char* family : {"bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage",
                             "table_pick", "table_under_pick"}) {
    const Scene scene = mbm_scene(family, 1);
    ASSERT_GT(scene.primitive_count(), 0u) << family;
    std::vector<Vec<7>> qs;
    for (int i = 0; i < 64; ++i) qs.push_back(random_q(m, rng));
    compare<simd::kNativeLanes>(m, ref, scene, qs, random_stats);
    compare<1>(m, ref, scene, qs, random_stats);
    const auto near = near_contact(m, ref, scene, rng, 6);
    compare<4>(m, ref, scene, near, near_stats);
    compare<8>(m, ref, scene, near, near_stats);
    compare<16>(m, ref, scene, near, near_stats);
  }
  // Random configurations collide often in these scenes; near-contact pairs were found.
  EXPECT_GT(random_stats.colliding, random_stats.checked / 10);
  EXPECT_GT(near_stats.checked, 40);
  ::testing::Test::RecordProperty("near_contact_false_positives", near_stats.false_positive);
  std::printf(
      "random: %d checked, %d colliding, %d false positives; near contact: %d checked, %d colliding, %d "
      "false positives\n",
      random_stats.checked, random_stats.colliding, random_stats.false_positive, near_stats.checked,
      near_stats.colliding, near_stats.false_positive);
}

TEST(ArmChecker, Fr3SelfCollisionMatchesBruteForce) {
  const RobotModel m = load_robot(test::fr3_urdf(), test::fr3_srdf());
  const test::ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  Rng rng(12);
  std::vector<Vec<7>> qs;
  for (int i = 0; i < 400; ++i) qs.push_back(random_q(m, rng));
  Stats st;
  compare<simd::kNativeLanes>(m, ref, Scene{}, qs, st);
  compare<1>(m, ref, Scene{}, qs, st);
  const auto near = near_contact(m, ref, Scene{}, rng, 10);
  compare<4>(m, ref, Scene{}, near, st);
  compare<8>(m, ref, Scene{}, near, st);
  EXPECT_GT(st.colliding, 0) << "random FR3 configurations should sometimes self-collide";
  EXPECT_LT(st.colliding, st.checked) << "and sometimes not";
}

// Every primitive kind, and a point cloud, around the FR3 (no shared data needed).
Scene fr3_scene(Rng& rng) {
  Scene s;
  s.boxes.push_back(
      BoxObstacle{Vec3{{0.45, 0.0, 0.2}}, rotation_from_rpy(0.1, 0.2, 0.3), Vec3{{0.1, 0.2, 0.05}}});
  s.boxes.push_back(
      BoxObstacle{Vec3{{0.0, 0.0, -0.1}}, Mat3{}, Vec3{{1.0, 1.0, 0.04}}});  // a floor below the base
  s.cylinders.push_back(CylinderObstacle{Vec3{{-0.3, 0.35, 0.4}}, Vec3{{0.0, 0.6, 0.8}}, 0.2, 0.05});
  s.spheres.push_back(SphereObstacle{Vec3{{0.1, -0.45, 0.6}}, 0.12});
  s.capsules.push_back(CapsuleObstacle{Vec3{{0.3, 0.3, 0.8}}, Vec3{{0.5, -0.2, 0.9}}, 0.04});
  Scene cloud_src;
  cloud_src.boxes.push_back(
      BoxObstacle{Vec3{{-0.4, -0.3, 0.3}}, rotation_from_rpy(0, 0, 0.5), Vec3{{0.08, 0.15, 0.2}}});
  s.points =
      filter_point_cloud(sample_scene_surface(cloud_src, 0.01, rng), PointCloudFilter{0.02, {}, 0.0, 1e300});
  s.point_radius = 0.005;
  return s;
}

TEST(ArmChecker, Fr3EveryPrimitiveAndCloudMatchesBruteForce) {
  const RobotModel m = load_robot(test::fr3_urdf(), test::fr3_srdf());
  const test::ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  Rng rng(13);
  const Scene scene = fr3_scene(rng);
  std::vector<Vec<7>> qs;
  for (int i = 0; i < 256; ++i) qs.push_back(random_q(m, rng));
  Stats st;
  compare<simd::kNativeLanes>(m, ref, scene, qs, st);
  compare<1>(m, ref, scene, qs, st);
  const auto near = near_contact(m, ref, scene, rng, 15);
  compare<16>(m, ref, scene, near, st);
  compare<4>(m, ref, scene, near, st);
  compare<1>(m, ref, scene, near, st);
  EXPECT_GT(st.colliding, 10);
  EXPECT_LT(st.colliding, st.checked - 10);
}

TEST(ArmChecker, RakeMatchesDenseReferenceOnEveryKernel) {
  const RobotModel m = load_robot(test::fr3_urdf(), test::fr3_srdf());
  const test::ReferenceRobot ref(test::fr3_urdf(), test::fr3_srdf());
  for (const SimdKernelInfo& k : available_simd_kernels()) {
    SCOPED_TRACE(k.name);
    Rng rng(14);
    const Scene scene = fr3_scene(rng);
    const double resolution = 16.0;
    ArmCheckerParams discrete{resolution, true};
    discrete.certified = false;  // the rake itself is what is compared
    ArmChecker<7> checker(m, scene, discrete);
    checker.use_kernel(k.name);
    EXPECT_STREQ(checker.kernel().name, k.name);
    int invalid = 0, valid = 0;
    for (int e = 0; e < 120; ++e) {
      Vec<7> a = random_q(m, rng), b;
      for (int t = 0; t < 1000 && !checker.state_valid(a); ++t) a = random_q(m, rng);
      ASSERT_TRUE(checker.state_valid(a)) << "no free configuration found";
      b = a;
      for (int j = 0; j < 7; ++j) b[j] += rng.uniform(-0.4, 0.4);
      if (!checker.in_limits(b)) continue;
      const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) * resolution)));
      double worst = 1e300;
      for (int k = 0; k <= n; ++k) {
        // The rake's points, as the checker computes them in float.
        Vec<7> q;
        for (int j = 0; j < 7; ++j)
          q[j] = static_cast<float>(a[j]) +
                 static_cast<float>(k) * (1.0f / static_cast<float>(n)) * static_cast<float>(b[j] - a[j]);
        worst = std::min(worst, ref.clearance(by_name(m, q), scene, true));
      }
      const bool ok = checker.motion_valid(a, b);
      if (worst <= 0.0) {
        EXPECT_FALSE(ok) << "edge " << e << " collides at a rake point";
      }
      if (!ok) {
        EXPECT_LT(worst, kTolerance) << "edge " << e << " reported invalid but clear";
      }
      (ok ? valid : invalid)++;
    }
    EXPECT_GT(valid, 5);
    EXPECT_GT(invalid, 5);
  }
}

// The kernels of every instruction set this CPU runs (a portable build has several) give the
// same verdicts on states, batches and motions, with and without motion padding and a cloud.
TEST(ArmChecker, EveryKernelGivesTheSameVerdicts) {
  const RobotModel m = load_robot(test::fr3_urdf(), test::fr3_srdf());
  Rng scene_rng(15);
  const Scene scene = fr3_scene(scene_rng);
  ArmCheckerParams params{32.0, true};
  params.motion_padding = 0.004;
  const std::vector<SimdKernelInfo> kernels = available_simd_kernels();
  ASSERT_FALSE(kernels.empty());
  const char* forced = std::getenv("REPLAN_SIMD");
  if (forced == nullptr || std::string(forced).empty() || std::string(forced) == "auto") {
    EXPECT_STREQ(default_simd_kernel().name, kernels.front().name) << "the widest kernel is the default";
  } else {
    EXPECT_STREQ(default_simd_kernel().name, forced);
  }
  std::vector<std::string> verdicts;
  for (const SimdKernelInfo& k : kernels) {
    ArmChecker<7> checker(m, scene, params);
    checker.use_kernel(k.name);
    EXPECT_EQ(checker.kernel().lanes, k.lanes);
    Rng rng(16);
    std::vector<double> batch;
    std::string v;
    for (int i = 0; i < 300; ++i) {
      const Vec<7> a = random_q(m, rng);
      Vec<7> b = a;
      for (int j = 0; j < 7; ++j) b[j] += rng.uniform(-0.3, 0.3);
      v += checker.state_valid(a) ? 's' : '-';
      v += checker.motion_valid(a, b) ? 'm' : '-';
      v += checker.motion_valid_at(a, b, 5) ? 'k' : '-';
      for (int j = 0; j < 7; ++j) batch.push_back(a[j]);
    }
    const std::unique_ptr<bool[]> free(new bool[300]);
    checker.states_free(batch.data(), 300, free.get());
    for (int i = 0; i < 300; ++i) {
      Vec<7> q;
      for (int j = 0; j < 7; ++j) q[j] = batch[static_cast<std::size_t>(7 * i + j)];
      if (checker.in_limits(q)) {
        EXPECT_EQ(free[static_cast<std::size_t>(i)], checker.state_valid(q)) << i;
      }
    }
    verdicts.push_back(v);
  }
  for (std::size_t i = 1; i < verdicts.size(); ++i)
    EXPECT_EQ(verdicts[i], verdicts[0]) << kernels[i].name << " vs " << kernels[0].name;
  // Some of each verdict, so the comparison means something.
  EXPECT_NE(verdicts[0].find('s'), std::string::npos);
  EXPECT_NE(verdicts[0].find('m'), std::string::npos);
  EXPECT_NE(verdicts[0].find('-'), std::string::npos);
}

TEST(ArmChecker, UnknownKernelIsAClearError) {
  const RobotModel m = load_robot(test::fr3_urdf(), test::fr3_srdf());
  ArmChecker<7> checker(m, Scene{});
  try {
    checker.use_kernel("avx1024");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("no SIMD kernel 'avx1024'"));
    EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr(available_simd_kernels().front().name));
  }
}

TEST(ArmChecker, LimitsAndParameters) {
  const RobotModel m = load_robot(test::fr3_urdf(), test::fr3_srdf());
  ArmChecker<7> checker(m, Scene{});
  Vec<7> q;
  for (int j = 0; j < 7; ++j)
    q[j] = 0.5 * (m.joints[static_cast<std::size_t>(j)].lower + m.joints[static_cast<std::size_t>(j)].upper);
  Vec<7> out = q;
  out[0] = m.joints[0].upper + 0.01;
  EXPECT_FALSE(checker.state_valid(out));
  EXPECT_FALSE(checker.motion_valid(q, out));
  EXPECT_EQ(checker.motion_valid(q, q), checker.state_valid(q));
  EXPECT_THROW((ArmChecker<6>(m, Scene{})), Error);
  EXPECT_THROW((ArmChecker<7>(m, Scene{}, ArmCheckerParams{0.0, true})), Error);
}

}  // namespace
}  // namespace replan
