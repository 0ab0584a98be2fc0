#pragma once
// The SIMD forward kinematics (robots/sphere_robot_simd.hpp) over a list of configurations, W
// lanes at a time: visit(qf, centres) for each configuration, with the float-rounded joint
// values the block held (what a reference should be given) and every sphere centre of that
// lane, in the model's sphere order. Tests compare them with a double-precision reference.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "replan/robots/robot_model.hpp"
#include "replan/robots/sphere_robot_simd.hpp"

namespace replan::test {

template <int W, class Visit>
void for_simd_centres(const RobotModel& m, const std::vector<std::vector<double>>& qs, Visit&& visit) {
  const SphereRobot robot(m, 0.0);
  std::vector<Vec3> centres(robot.spheres.size());
  for (std::size_t start = 0; start < qs.size(); start += W) {
    ConfigBlock<W> block;
    for (int lane = 0; lane < W; ++lane)
      for (int j = 0; j < m.dof(); ++j)
        block.q[j][lane] =
            static_cast<float>(qs[std::min(start + lane, qs.size() - 1)][static_cast<std::size_t>(j)]);
    BodyFrames<W> frames;
    forward_kinematics<W>(robot, block, frames);
    std::vector<simd::F<W>> x(robot.spheres.size()), y(x.size()), z(x.size());
    sphere_centres<W>(robot, frames, x.data(), y.data(), z.data());
    for (int lane = 0; lane < W && start + lane < qs.size(); ++lane) {
      std::vector<double> qf;
      for (int j = 0; j < m.dof(); ++j) qf.push_back(block.q[j][lane]);
      for (std::size_t k = 0; k < centres.size(); ++k)
        centres[k] = Vec3{{x[k][lane], y[k][lane], z[k][lane]}};
      visit(qf, centres);
    }
  }
}

}  // namespace replan::test
