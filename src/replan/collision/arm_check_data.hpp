#pragma once
// What an arm check needs, with one layout for every instruction set: the robot compiled for
// checking, the obstacles, the parameters and the paddings derived from them. ArmChecker
// (arm_checker.hpp) owns one; the SIMD kernels (arm_checker_kernel.hpp) read it.
#include <algorithm>
#include <vector>

#include "replan/collision/environment.hpp"
#include "replan/robots/robot_model.hpp"
#include "replan/robots/sphere_robot.hpp"

namespace replan {

struct ArmCheckerParams {
  double resolution = 32.0;    // discrete: motion checks per unit of configuration-space distance
  bool self_collision = true;  // check the robot's self-collision pairs
  // Metres added to every robot sphere (and link bound, and the CAPT radius range) when it is
  // checked against obstacles (never for self collision), at every state and rake point:
  // what point-cloud planning needs to cover the gaps between the cloud's points.
  double padding = 0.0;
  // Metres added on top for motions only, a margin for the motion between rake points: at
  // every rake point, or (when that fails near an end) tapered to 0 at the motion's ends, so a
  // start or goal near contact stays reachable (see ArmCheckerKernel::motion_free). States
  // never carry it.
  double motion_padding = 0.0;
  // Metres added on top for the point cloud only (states and motions): covers the cloud's gaps
  // and, when replanning around moving obstacles, how far they can move before the motion
  // ends, without inflating known primitives (the table) as well.
  double cloud_padding = 0.0;
  // The smallest cloud padding set_cloud_padding may choose later (CAPT is built for it);
  // < 0: cloud_padding, fixed.
  double cloud_padding_min = -1.0;
  double motion_padding_taper = 4.0;  // rake steps over which motion_padding grows from 0 (<= 16)
  int end_refinement = 4;             // with motion_padding: those steps are split this finely
  // How motions are checked (ArmCheckerKernel::motion_free). Certified: every configuration on
  // the segment is covered, by a bound on how far each sphere moves (max_displacement,
  // min_end_inflation). Discrete (false): rake points at `resolution`, with the optional
  // motion padding; what the benchmarks' independent fine re-check uses. Every checker is
  // certified unless it asks for the discrete rake.
  bool certified = true;
  // Certified: how the segment is covered (motion_padding, motion_padding_taper and
  // end_refinement are unused). Adaptive (the default): intervals of the segment, each
  // certified by one check at its centre with every sphere inflated by how far it can move
  // within the interval; an interval that fails is split in two, down to min_end_inflation
  // (ArmCheckerKernel::adaptive_motion_free). Uniform (false): a fixed grid at max_displacement
  // with graded points at the ends (CertifiedPlan).
  bool adaptive = true;
  // Certified, uniform: metres that any robot sphere may move, by the kinematic bound, between
  // neighbouring check points; each sphere is checked inflated by half its own step (at most
  // max_displacement / 2). Both modes: the cloud's CAPT is built for spheres inflated by up to
  // max_displacement / 2 (an adaptive interval inflated by more splits before the cloud).
  double max_displacement = 0.008;
  // Certified, adaptive: metres that any sphere may move, by the bound, within one interval of
  // the coarse level, the first the check visits: at least one interval per SIMD lane, a
  // multiple of the lanes, each sphere inflated by at most coarse_displacement / 2.
  double coarse_displacement = 0.2;
  // Certified, adaptive: the most intervals one motion check visits (coarse ones included);
  // a motion that needs more is rejected. In [1, 1 << 20].
  int max_intervals = 4096;
  // Certified: near a motion end the steps shrink (halving) down to this inflation at the end
  // state itself (for the sphere that moves farthest; the others in proportion), so a start or
  // goal near contact stays reachable; an end state with less clearance than this may fail
  // every motion from it. Adaptive: no interval is split once its largest inflation is at most
  // min_end_inflation / 2 (its cover then reaches at most min_end_inflation beyond an end
  // state), and a motion that still fails such an interval is rejected. Metres, in
  // [1e-6, 0.5] x max_displacement.
  double min_end_inflation = 0.0005;
};

// The check points of a certified motion (ArmCheckerKernel::motion_free), in t along the segment
// (t = 0 at a, 1 at b) with their inflation e in t: sphere s is checked at t inflated by e D_s,
// D_s its displacement bound over the whole motion, and so covers every configuration within
// e of t (it moves at most |dt| D_s). In order of t: `graded` points from a, (u[i], e[i]), then
// `grid` points t = (first + i) / n with e = 1 / (2 n) (neighbours one step D_s / n apart), then
// the graded points mirrored from b, (1 - u[i], e[i]) for i = graded - 1 .. 0. The graded
// points start at the end state with e = min_end_inflation / max_s D_s and double their
// inflation, each cover touching the last, until it reaches the grid's; their covers reach the
// first grid point's. Every t in [0, 1] is covered.
struct CertifiedPlan {
  static constexpr int kMaxGraded = 48;
  int n = 1;       // grid steps: ceil(max_s D_s / max_displacement)
  int first = 0;   // the first grid point
  int grid = 0;    // grid points (0: the graded points of the two ends cover the motion)
  int graded = 0;  // graded points at each end
  double u[kMaxGraded], e[kMaxGraded];
  int points() const { return 2 * graded + grid; }
};

struct ArmCheckData {
  // Checks the parameters (replan::Error naming the one that is wrong) and builds the
  // environment; the robot must have `dof` movable joints.
  ArmCheckData(const RobotModel& model, const Scene& scene, const ArmCheckerParams& params, int dof);

  // New obstacles (a new cloud each control cycle): the robot and parameters stay.
  void set_scene(const Scene& scene);
  double min_cloud_padding() const {
    return params.cloud_padding_min < 0.0 ? params.cloud_padding
                                          : std::min(params.cloud_padding_min, params.cloud_padding);
  }

  // Certified motions: an upper bound on the distance that sphere s (SphereRobot order) moves
  // between configurations a and b, sum over joints j of |b_j - a_j| * reach(s, j) (see
  // reach); in double, for tests and ArmChecker::motion_effort.
  double displacement_bound(int s, const double* a, const double* b) const;
  // The check points a certified motion check from a to b visits when nothing collides:
  // CertifiedPlan::points(), or adaptive (with `lanes` lanes) twice the coarse intervals (their
  // centres unpadded, then the intervals), what an edge in open space costs.
  double certified_points(const double* a, const double* b, int lanes = 1) const;
  // The check points of a certified uniform motion whose largest displacement bound is `most`
  // metres.
  void plan_certified(double most, CertifiedPlan& plan) const;
  // Certified, adaptive: the coarse level's intervals for a motion whose largest displacement
  // bound is `most` metres, with `lanes` lanes: the smallest multiple of lanes that is at
  // least most / coarse_displacement (at most kMaxCoarse rounded down to lanes).
  int coarse_intervals(double most, int lanes) const;
  static constexpr int kMaxCoarse = 512;
  // reach(s, j): 0 when joint j does not move sphere s; 1 for a prismatic joint that does (its
  // motion is along its axis); for a revolute one, a bound on the distance of the sphere's
  // centre from the joint's axis over all configurations within the limits.
  double reach(int s, int j) const { return reach_[static_cast<std::size_t>(s * robot.dof + j)]; }

  SphereRobot robot;
  CollisionEnvironment env;
  ArmCheckerParams params;
  float pad = 0.0f;         // params.padding
  float motion_pad = 0.0f;  // params.padding + params.motion_padding
  float cloud_pad = 0.0f;   // the cloud padding in force (set_cloud_padding)
  float inv_taper = 0.25f;
  int zone_steps = 4;  // ceil(motion_padding_taper): rake steps refined at each end
  // The largest sphere radius the cloud's CAPT answers for (rounded down): an inflated sphere
  // beyond it counts as a hit of its interval (adaptive certified checks).
  float capt_r_max = 0.0f;
  // reach() in float, sphere-major (robot.dof entries per sphere), rounded up: what the kernels
  // read.
  std::vector<float> reach_f;
  // Per self-collision pair (robot.self_pairs order), 2 x robot.dof entries: for its link a,
  // then its link b, reach_f's largest over the link's spheres for each joint that moves that
  // link but not the other, else 0. The distance between a sphere of a and one of b depends on
  // those joints only (the joints that move both move them together), so over a motion it
  // changes by at most sum_j |b_j - a_j| (pair_reach_f(a, j) + pair_reach_f(b, j)): what the
  // certified checks inflate a pair by, instead of both spheres' whole displacement bounds.
  std::vector<float> pair_reach_f;

 private:
  std::vector<double> reach_;
};

}  // namespace replan
