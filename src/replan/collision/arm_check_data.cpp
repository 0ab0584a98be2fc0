#include "replan/collision/arm_check_data.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "replan/core/error.hpp"

namespace replan {

namespace {

double checked_padding(double padding, const char* name) {
  if (!(padding >= 0.0) || !(padding < 1.0))
    throw Error(std::string("arm checker: parameter '") + name + "' must be in [0, 1) m");
  return padding;
}

const RobotModel& checked_dof(const RobotModel& model, int dof) {
  if (model.dof() != dof)
    throw Error("robot '" + model.name + "' has " + std::to_string(model.dof()) +
                " movable joints, the checker " + std::to_string(dof));
  return model;
}

// reach(s, j) for the sphere with body-frame centre `centre` on `body`: see ArmCheckData::reach.
// For an ancestor joint j the centre, in j's joint frame, is the sum of the legs from j down
// the chain: L_0 (the next joint's origin, or the centre, in the body j moves), then each
// further joint's origin, then the centre, each turned by the revolute joints above it, plus
// the prismatic extensions. By the triangle inequality the distance from j's axis is at most
// |L_0's part across the axis| + the sum of the other legs' lengths. Tightened: a leg's
// component along the axis of the revolute joint that turns it is fixed in the frame above,
// so it is moved into the leg above (and, at the top, its part along j's axis drops out); a
// prismatic joint's whole frame is fixed in the frame above except for its extension, at most
// max(|lower|, |upper|) long.
std::vector<double> sphere_reach(const RobotModel& m, int body, const Vec3& centre) {
  const int dof = m.dof();
  std::vector<double> r(static_cast<std::size_t>(dof), 0.0);
  std::vector<int> chain;  // the joints from the base down to `body`
  for (int b = body; b > 0; b = m.joints[static_cast<std::size_t>(b - 1)].parent_body) chain.push_back(b - 1);
  std::reverse(chain.begin(), chain.end());
  for (std::size_t top = 0; top < chain.size(); ++top) {
    const RobotJoint& jt = m.joints[static_cast<std::size_t>(chain[top])];
    if (jt.type == JointType::prismatic) {
      r[static_cast<std::size_t>(chain[top])] = 1.0;
      continue;
    }
    // legs[i]: in the frame of the body that chain[top + i] moves.
    std::vector<Vec3> legs;
    for (std::size_t k = top + 1; k < chain.size(); ++k)
      legs.push_back(m.joints[static_cast<std::size_t>(chain[k])].origin.translation);
    legs.push_back(centre);
    double extension = 0.0;
    for (std::size_t i = legs.size() - 1; i >= 1; --i) {
      const RobotJoint& below = m.joints[static_cast<std::size_t>(chain[top + i])];
      if (below.type == JointType::prismatic) {
        legs[i - 1] = legs[i - 1] + below.origin.rotation * legs[i];
        legs[i] = Vec3{};
        extension += std::max(std::abs(below.lower), std::abs(below.upper));
      } else {
        legs[i - 1] = legs[i - 1] + below.origin.rotation * Vec3{{0.0, 0.0, legs[i][2]}};
        legs[i][2] = 0.0;
      }
    }
    double bound = std::hypot(legs[0][0], legs[0][1]) + extension;
    for (std::size_t i = 1; i < legs.size(); ++i) bound += norm(legs[i]);
    r[static_cast<std::size_t>(chain[top])] = bound;
  }
  return r;
}

}  // namespace

ArmCheckData::ArmCheckData(const RobotModel& model, const Scene& scene, const ArmCheckerParams& p, int dof)
    : robot(checked_dof(model, dof)),
      params(p),
      pad(static_cast<float>(checked_padding(p.padding, "padding"))),
      motion_pad(pad + static_cast<float>(checked_padding(p.motion_padding, "motion_padding"))),
      cloud_pad(static_cast<float>(checked_padding(p.cloud_padding, "cloud_padding"))) {
  if (!(p.resolution > 0.0) || !std::isfinite(p.resolution))
    throw Error("arm checker: parameter 'resolution' must be positive and finite");
  if (!(p.motion_padding_taper >= 1.0) || !std::isfinite(p.motion_padding_taper))
    throw Error("arm checker: parameter 'motion_padding_taper' must be at least 1");
  if (p.motion_padding_taper > 16)
    throw Error("arm checker: parameter 'motion_padding_taper' must be at most 16");
  if (p.end_refinement < 0 || p.end_refinement > 64)
    throw Error("arm checker: parameter 'end_refinement' must be in [0, 64]");
  inv_taper = static_cast<float>(1.0 / p.motion_padding_taper);
  zone_steps = static_cast<int>(std::ceil(p.motion_padding_taper - 1e-9));
  if (p.certified) {
    if (!(p.max_displacement > 0.0) || !(p.max_displacement < 1.0))
      throw Error("arm checker: parameter 'max_displacement' must be in (0, 1) m");
    if (!(p.min_end_inflation >= 1e-6 * p.max_displacement) ||
        !(p.min_end_inflation <= 0.5 * p.max_displacement))
      throw Error("arm checker: parameter 'min_end_inflation' must be in [1e-6, 0.5] x max_displacement");
    if (!(p.coarse_displacement > 0.0) || !(p.coarse_displacement < 10.0))
      throw Error("arm checker: parameter 'coarse_displacement' must be in (0, 10) m");
    if (p.max_intervals < 1 || p.max_intervals > (1 << 20))
      throw Error("arm checker: parameter 'max_intervals' must be in [1, 1 << 20]");
    motion_pad = pad;  // the certified check inflates by its own bound instead
  }
  // The same sphere order as SphereRobot: links in model order, each link's spheres.
  for (const RobotLink& ml : model.links)
    for (int i = 0; i < ml.sphere_count; ++i) {
      const RobotSphere& s = model.spheres[static_cast<std::size_t>(ml.first_sphere + i)];
      const std::vector<double> r = sphere_reach(model, ml.body, s.centre);
      reach_.insert(reach_.end(), r.begin(), r.end());
    }
  reach_f.reserve(reach_.size());
  for (const double r : reach_) {
    // Rounded up, and by 1e-6 relative on top: float sums of |dq| r never fall below the bound.
    float f = static_cast<float>(r * (1.0 + 1e-6));
    if (static_cast<double>(f) < r) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    reach_f.push_back(f);
  }
  // The joints that move each body: its chain to the base.
  const int dof_n = model.dof();
  auto moves = [&](int body) {
    std::vector<char> m(static_cast<std::size_t>(dof_n), 0);
    for (int bd = body; bd > 0; bd = model.joints[static_cast<std::size_t>(bd - 1)].parent_body)
      m[static_cast<std::size_t>(bd - 1)] = 1;
    return m;
  };
  for (const auto& [la, lb] : robot.self_pairs) {
    const SphereRobot::Link* links[2] = {&robot.links[static_cast<std::size_t>(la)],
                                         &robot.links[static_cast<std::size_t>(lb)]};
    const std::vector<char> ma = moves(links[0]->body), mb = moves(links[1]->body);
    for (int side = 0; side < 2; ++side) {
      const std::vector<char>& own = side == 0 ? ma : mb;
      const std::vector<char>& other = side == 0 ? mb : ma;
      for (int j = 0; j < dof_n; ++j) {
        float v = 0.0f;
        if (own[static_cast<std::size_t>(j)] && !other[static_cast<std::size_t>(j)])
          for (int i = links[side]->first; i < links[side]->first + links[side]->count; ++i)
            v = std::max(v, reach_f[static_cast<std::size_t>(i * dof_n + j)]);
        pair_reach_f.push_back(v);
      }
    }
  }
  set_scene(scene);
}

double ArmCheckData::displacement_bound(int s, const double* a, const double* b) const {
  double d = 0.0;
  for (int j = 0; j < robot.dof; ++j) d += std::abs(b[j] - a[j]) * reach(s, j);
  return d;
}

double ArmCheckData::certified_points(const double* a, const double* b, int lanes) const {
  double most = 0.0;
  for (int s = 0; s < static_cast<int>(robot.spheres.size()); ++s)
    most = std::max(most, displacement_bound(s, a, b));
  if (params.adaptive) return most > 0.0 ? 2.0 * coarse_intervals(most, lanes) : 1.0;
  CertifiedPlan plan;
  plan_certified(most, plan);
  return plan.points();
}

void ArmCheckData::plan_certified(double most, CertifiedPlan& p) const {
  const double steps = std::ceil(most / params.max_displacement);
  p.n = steps > 1e9 ? 1000000000 : std::max(1, static_cast<int>(steps));
  const double n = p.n;
  const double grid_e = 0.5 / n;
  double e = most > 0.0 ? std::min(params.min_end_inflation / most, grid_e) : grid_e;
  double u = 0.0;
  p.graded = 0;
  p.grid = 0;
  p.first = 0;
  for (;;) {
    p.u[p.graded] = u;
    p.e[p.graded] = e;
    ++p.graded;
    const double covered = u + e;
    if (covered >= 0.5) break;  // the two ends' graded points meet
    if (p.graded == CertifiedPlan::kMaxGraded) {
      // Unreachable with the parameter checks (at most about 25 graded points); the plain grid
      // is sound too.
      p.graded = 1;
      p.e[0] = grid_e;
      p.first = 1;
      p.grid = p.n - 1;
      break;
    }
    if (e >= grid_e) {
      // The grid point whose cover starts within the graded ones' (its cover starts at
      // (first - 1/2) / n <= covered): the last one whose cover does.
      const int first = static_cast<int>(std::floor(covered * n + 0.5));
      if (first >= 1 && 2 * first <= p.n) {
        p.first = first;
        p.grid = p.n - 2 * first + 1;
        break;
      }
    }
    const double next = std::min(2.0 * e, grid_e);
    u += e + next;
    e = next;
  }
}

int ArmCheckData::coarse_intervals(double most, int lanes) const {
  const double want = std::ceil(most / params.coarse_displacement / lanes);
  const int cap = std::max(1, kMaxCoarse / lanes);
  return lanes * (want >= cap ? cap : std::max(1, static_cast<int>(want)));
}

void ArmCheckData::set_scene(const Scene& scene) {
  // The largest motion inflation: the motion padding, or (certified) half the largest step.
  const double motion = params.certified ? 0.5 * params.max_displacement : params.motion_padding;
  const double r_max = robot.max_radius + params.padding + motion + params.cloud_padding;
  env = CollisionEnvironment(scene, robot.min_radius + params.padding + min_cloud_padding(), r_max);
  capt_r_max = static_cast<float>(r_max);
  if (static_cast<double>(capt_r_max) > r_max) capt_r_max = std::nextafter(capt_r_max, 0.0f);
}

}  // namespace replan
