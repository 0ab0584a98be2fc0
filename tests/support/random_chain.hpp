#pragma once
// Random serial arms for tests: URDF and SRDF text from a seed and a joint count. Links of
// 0.05-0.3 m with spheres (radius 0.02-0.05) along them; joints about or along random unit
// axes, from randomly turned origins; about one in four prismatic with a small range, some
// continuous; a fixed tool link at the tip. The SRDF names one group "arm" (a <chain> from the
// base to the tool) and disables the pairs of adjacent links.
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>

#include "replan/core/random.hpp"

namespace replan::test {

struct RandomChain {
  std::string urdf, srdf;
  int joints = 0;
};

inline RandomChain random_chain(std::uint64_t seed, int joints) {
  Rng rng(seed);
  std::ostringstream u, s;
  u.precision(17);
  u << "<?xml version=\"1.0\"?>\n<robot name=\"chain" << joints << "_" << seed << "\">\n";
  s << "<?xml version=\"1.0\"?>\n<robot name=\"chain" << joints << "_" << seed << "\">\n"
    << "  <group name=\"arm\"><chain base_link=\"link0\" tip_link=\"tool\"/></group>\n";
  auto link = [&](const std::string& name, double length) {
    u << "  <link name=\"" << name << "\">\n";
    const int spheres = 1 + static_cast<int>(length / 0.06);
    for (int k = 0; k < spheres; ++k) {
      const double z = spheres == 1 ? 0.5 * length : length * k / (spheres - 1);
      u << "    <collision><origin xyz=\"" << rng.uniform(-0.01, 0.01) << " " << rng.uniform(-0.01, 0.01)
        << " " << z << "\"/><geometry><sphere radius=\"" << rng.uniform(0.02, 0.05)
        << "\"/></geometry></collision>\n";
    }
    u << "  </link>\n";
  };
  auto origin = [&](double z) {
    u << "    <origin xyz=\"" << rng.uniform(-0.02, 0.02) << " " << rng.uniform(-0.02, 0.02) << " " << z
      << "\" rpy=\"" << rng.uniform(-3.1, 3.1) << " " << rng.uniform(-1.5, 1.5) << " "
      << rng.uniform(-3.1, 3.1) << "\"/>\n";
  };
  double length = rng.uniform(0.05, 0.3);
  link("link0", length);
  for (int j = 1; j <= joints; ++j) {
    const double next = rng.uniform(0.05, 0.3);
    link("link" + std::to_string(j), next);
    const double kind = rng.uniform01();
    const char* type = kind < 0.25 ? "prismatic" : kind < 0.35 ? "continuous" : "revolute";
    u << "  <joint name=\"joint" << j << "\" type=\"" << type << "\">\n    <parent link=\"link" << j - 1
      << "\"/><child link=\"link" << j << "\"/>\n";
    origin(length);
    // A unit axis, uniform on the sphere (then written with 17 digits).
    double ax = 0, ay = 0, az = 0, n2 = 0;
    do {
      ax = rng.uniform(-1, 1), ay = rng.uniform(-1, 1), az = rng.uniform(-1, 1);
      n2 = ax * ax + ay * ay + az * az;
    } while (n2 > 1.0 || n2 < 0.01);
    const double n = std::sqrt(n2);
    u << "    <axis xyz=\"" << ax / n << " " << ay / n << " " << az / n << "\"/>\n";
    if (kind < 0.25)
      u << "    <limit lower=\"" << rng.uniform(-0.1, -0.01) << "\" upper=\"" << rng.uniform(0.01, 0.1)
        << "\" velocity=\"0.5\"/>\n";
    else if (kind >= 0.35)
      u << "    <limit lower=\"" << rng.uniform(-3.0, -0.3) << "\" upper=\"" << rng.uniform(0.3, 3.0)
        << "\" velocity=\"2\"/>\n";
    u << "  </joint>\n";
    s << "  <disable_collisions link1=\"link" << j - 1 << "\" link2=\"link" << j
      << "\" reason=\"Adjacent\"/>\n";
    length = next;
  }
  link("tool", 0.04);
  u << "  <joint name=\"tool_joint\" type=\"fixed\"><parent link=\"link" << joints
    << "\"/><child link=\"tool\"/>\n";
  origin(length);
  u << "  </joint>\n</robot>\n";
  s << "  <disable_collisions link1=\"link" << joints << "\" link2=\"tool\" reason=\"Adjacent\"/>\n";
  s << "  <disable_collisions link1=\"link" << joints - 1
    << "\" link2=\"tool\" reason=\"Adjacent\"/>\n</robot>\n";
  return {u.str(), s.str(), joints};
}

}  // namespace replan::test
