// Forward kinematics against an independent reference: the URDF walked with Eigen transforms
// (tests/support/arm_reference.hpp), every sphere centre within 1e-5 m, for the double-precision model
// and every SIMD width.
#include <gtest/gtest.h>

#include <map>

#include "arm_reference.hpp"
#include "replan/core/random.hpp"
#include "replan/robots/robot_model.hpp"
#include "replan/robots/sphere_robot_simd.hpp"
#include "simd_centres.hpp"

namespace replan {
namespace {

std::vector<std::vector<double>> random_configs(const RobotModel& m, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<double>> out;
  for (int i = 0; i < n; ++i) {
    std::vector<double> q;
    for (const auto& j : m.joints) q.push_back(rng.uniform(j.lower, j.upper));
    out.push_back(q);
  }
  return out;
}

std::map<std::string, double> by_name(const RobotModel& m, const std::vector<double>& q) {
  std::map<std::string, double> r;
  for (int j = 0; j < m.dof(); ++j)
    r[m.joints[static_cast<std::size_t>(j)].name] = q[static_cast<std::size_t>(j)];
  return r;
}

using test::model_order;

template <int W>
double simd_error(const RobotModel& m, const test::ReferenceRobot& ref,
                  const std::vector<std::vector<double>>& qs) {
  const std::vector<int> order = model_order(m, ref);
  double worst = 0.0;
  // The reference sees the float-rounded angles the block holds.
  test::for_simd_centres<W>(m, qs, [&](const std::vector<double>& qf, const std::vector<Vec3>& got) {
    const auto c = ref.centres(by_name(m, qf));
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Vec3& g = got[static_cast<std::size_t>(order[i])];
      worst = std::max(worst, (Eigen::Vector3d(g[0], g[1], g[2]) - c[i]).norm());
    }
  });
  return worst;
}

void check_robot(const std::string& urdf, const std::string& srdf) {
  const RobotModel m = load_robot(urdf, srdf);
  const test::ReferenceRobot ref(urdf, srdf);
  ASSERT_EQ(ref.spheres().size(), m.spheres.size());
  const auto qs = random_configs(m, 300, 7);
  const std::vector<int> order = model_order(m, ref);

  double worst = 0.0;
  std::vector<Vec3> got(m.spheres.size());
  for (const auto& q : qs) {
    m.sphere_centres(q.data(), got.data());
    const auto c = ref.centres(by_name(m, q));
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Vec3& g = got[static_cast<std::size_t>(order[i])];
      worst = std::max(worst, (Eigen::Vector3d(g[0], g[1], g[2]) - c[i]).norm());
      EXPECT_EQ(m.spheres[static_cast<std::size_t>(order[i])].radius, ref.spheres()[i].radius);
    }
  }
  EXPECT_LT(worst, 1e-9) << "double FK";

  const double e1 = simd_error<1>(m, ref, qs), e4 = simd_error<4>(m, ref, qs), e8 = simd_error<8>(m, ref, qs),
               e16 = simd_error<16>(m, ref, qs);
  const double en = simd_error<simd::kNativeLanes>(m, ref, qs);
  ::testing::Test::RecordProperty("float_fk_error_m", std::to_string(std::max({e1, e4, e8, e16, en})));
  std::printf("float FK: largest sphere-centre error %.2e m (widths 1, 4, 8, 16, native)\n",
              std::max({e1, e4, e8, e16, en}));
  // The requirement is 1e-5 m; the float margin of the checker must also cover the error.
  for (double e : {e1, e4, e8, e16, en}) {
    EXPECT_LT(e, 1e-5);
    EXPECT_LT(e, kFloatMargin / 4);
  }
}

TEST(ArmFk, PandaSpheresMatchEigenReference) {
  REPLAN_REQUIRE_SHARED(urdf, "robots/panda/panda_spherized.urdf");
  check_robot(urdf, test::shared_file("robots/panda/panda.srdf"));
}

TEST(ArmFk, Fr3SpheresMatchEigenReference) { check_robot(test::fr3_urdf(), test::fr3_srdf()); }

TEST(ArmFk, PandaModelShape) {
  REPLAN_REQUIRE_SHARED(urdf, "robots/panda/panda_spherized.urdf");
  const RobotModel m = load_urdf(urdf);
  EXPECT_EQ(m.dof(), 7);
  EXPECT_EQ(m.spheres.size(), 59u);
  EXPECT_EQ(m.joints[3].name, "panda_joint4");
  EXPECT_DOUBLE_EQ(m.joints[3].lower, -3.1416);
  EXPECT_DOUBLE_EQ(m.joints[3].upper, 0.0873);
  // Hand and fingers are fixed to the last body.
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.link_index("panda_leftfinger"))].body, 7);
}

}  // namespace
}  // namespace replan
