#pragma once
// The arm's motion validator: a SphereRobot against a CollisionEnvironment, W configurations
// per SIMD block. Per block: forward kinematics of all lanes, then per link its bounding
// sphere against each obstacle (nearest first) before the link's own spheres, the point
// cloud through CAPT, and the SRDF's self-collision pairs (bounding spheres first); the first
// colliding lane ends the check. Motions are checked as a rake: the W lanes start spread
// evenly along the whole edge and step together. Satisfies MotionValidator<D>
// (planners/problem.hpp) and allocates nothing per call.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "replan/collision/environment.hpp"
#include "replan/core/error.hpp"
#include "replan/geometry/vec.hpp"
#include "replan/robots/sphere_robot.hpp"

namespace replan {

struct ArmCheckerParams {
  double resolution = 32.0;      // motion checks per unit of configuration-space distance
  bool self_collision = true;    // check the robot's self-collision pairs
  // Metres added to every robot sphere (and link bound, and the CAPT radius range) when it is
  // checked against obstacles (never for self collision), at every state and rake point:
  // what point-cloud planning needs to cover the gaps between the cloud's points.
  double padding = 0.0;
  // Metres added on top for motions only, a margin for the motion between rake points: at
  // every rake point, or (when that fails near an end) tapered to 0 at the motion's ends, so a
  // start or goal near contact stays reachable (see motion_valid). States never carry it.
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
};

template <int D, int W = simd::kNativeLanes>
class ArmChecker {
 public:
  using F = simd::F<W>;
  using Block = ConfigBlock<W>;
  static constexpr int lanes = W;

  ArmChecker(const RobotModel& model, const Scene& scene, ArmCheckerParams params = {})
      : robot_(model),
        params_(params),
        pad_(static_cast<float>(checked_padding(params.padding, "padding"))),
        motion_pad_(pad_ + static_cast<float>(checked_padding(params.motion_padding, "motion_padding"))),
        cloud_pad_(static_cast<float>(checked_padding(params.cloud_padding, "cloud_padding"))) {
    if (model.dof() != D)
      throw Error("robot '" + model.name + "' has " + std::to_string(model.dof()) + " movable joints, the checker " +
                  std::to_string(D));
    if (!(params.resolution > 0.0) || !std::isfinite(params.resolution))
      throw Error("arm checker: parameter 'resolution' must be positive and finite");
    if (!(params.motion_padding_taper >= 1.0) || !std::isfinite(params.motion_padding_taper))
      throw Error("arm checker: parameter 'motion_padding_taper' must be at least 1");
    if (params.motion_padding_taper > 16)
      throw Error("arm checker: parameter 'motion_padding_taper' must be at most 16");
    if (params.end_refinement < 0 || params.end_refinement > 64)
      throw Error("arm checker: parameter 'end_refinement' must be in [0, 64]");
    inv_taper_ = static_cast<float>(1.0 / params.motion_padding_taper);
    zone_steps_ = static_cast<int>(std::ceil(params.motion_padding_taper - 1e-9));
    set_scene(scene);
  }

  // New obstacles (a new cloud each control cycle): the robot and parameters stay.
  void set_scene(const Scene& scene) {
    env_ = CollisionEnvironment(scene, robot_.min_radius + params_.padding + min_cloud_padding(),
                                robot_.max_radius + params_.padding + params_.motion_padding + params_.cloud_padding);
  }

  // Checks from now on pad the cloud by `padding`, in [cloud_padding_min, cloud_padding]: one
  // CAPT answers at several clearances (how far a replanning arm may evade).
  void set_cloud_padding(double padding) {
    if (!(padding >= min_cloud_padding() - 1e-12 && padding <= params_.cloud_padding + 1e-12))
      throw Error("arm checker: cloud padding " + std::to_string(padding) + " is outside [cloud_padding_min, cloud_padding]");
    cloud_pad_ = static_cast<float>(padding);
  }
  double cloud_padding() const { return cloud_pad_; }
  double min_cloud_padding() const {
    return params_.cloud_padding_min < 0.0 ? params_.cloud_padding : std::min(params_.cloud_padding_min, params_.cloud_padding);
  }

  const SphereRobot& robot() const { return robot_; }
  const CollisionEnvironment& environment() const { return env_; }
  const ArmCheckerParams& params() const { return params_; }

  bool in_limits(const Vec<D>& q) const {
    for (int j = 0; j < D; ++j)
      if (!(q[j] >= robot_.lower[static_cast<std::size_t>(j)] && q[j] <= robot_.upper[static_cast<std::size_t>(j)]))
        return false;
    return true;
  }

  // Within the joint limits and free of collision.
  bool state_valid(const Vec<D>& q) const {
    if (!in_limits(q)) return false;
    Block b;
    for (int j = 0; j < D; ++j) b.q[j] = simd::broadcast<W>(static_cast<float>(q[j]));
    return !block_collides(b);
  }

  // Both ends within the limits (so is the whole segment) and every rake point free: points
  // t = k/n, k = 0..n, n = ceil(resolution * |b - a|) (at least 1). With motion_padding the
  // motion is valid when either
  //  1. every rake point, the ends included, is free with the full motion padding, or
  //  2. (tried only when 1 fails within `taper` steps of an end: a start or goal near contact)
  //     the padding of a point u rake steps from the nearer end is motion_padding *
  //     min(1, u / taper), and the steps of those tapers are also checked end_refinement
  //     times finer.
  bool motion_valid(const Vec<D>& a, const Vec<D>& b) const {
    if (!in_limits(a) || !in_limits(b)) return false;
    const double len = distance(a, b);
    const double steps = std::ceil(len * params_.resolution);
    const int n = std::max(1, steps > 1e9 ? 1000000000 : static_cast<int>(steps));
    const int per_lane = (n + 1 + W - 1) / W;  // points each lane visits
    const F lane_start = simd::iota<W>() * static_cast<float>(per_lane);
    const F last = simd::broadcast<W>(static_cast<float>(n));
    Segment seg;
    seg.n = static_cast<float>(n);
    seg.inv_n = 1.0f / seg.n;
    for (int j = 0; j < D; ++j) {
      seg.base[j] = static_cast<float>(a[j]);
      seg.delta[j] = static_cast<float>(b[j] - a[j]);
    }
    // 1: the full padding everywhere. A hit farther than the taper from both ends fails 2 too.
    const F full = simd::broadcast<W>(motion_pad_);
    bool near_end_hit = false;
    for (int s = 0; s < per_lane && !near_end_hit; ++s) {
      const F u = simd::min<W>(lane_start + static_cast<float>(s), last);
      const std::uint32_t h = check<true>(point_block(seg, u), full);
      if (h == 0) continue;
      if (motion_pad_ == pad_) return false;  // no motion padding: a hit is a hit
      for (int lane = 0; lane < W; ++lane)
        if ((h >> lane) & 1u) {
          const float k = u[lane];
          if (k > static_cast<float>(zone_steps_) && k < seg.n - static_cast<float>(zone_steps_)) return false;
        }
      // The same points with 2's tapered padding: a hit now fails 2 as well (the common case
      // of a motion running into an obstacle near its far end costs one block, not a rerun).
      if (points_collide(seg, u)) return false;
      near_end_hit = true;
    }
    if (!near_end_hit) return true;

    // 2. The taper zones (the first and last ceil(taper) steps), E times finer: u = j + i / E and
    // n - u, i = 1..E-1. They fill the rake's spare lanes (slots k > n) first, then blocks of
    // their own.
    const int e = params_.motion_padding > 0.0 ? params_.end_refinement : 0;
    const int per_end = e > 1 ? (e - 1) * zone_steps_ : 0;
    const int refine = 2 * per_end;
    const int spare = per_lane * W - (n + 1);
    auto refine_u = [&](int r) {
      const int q = r < per_end ? r : r - per_end;
      const float off = static_cast<float>(q / (e - 1)) + static_cast<float>(q % (e - 1) + 1) / static_cast<float>(e);
      return r < per_end ? std::min(off, seg.n) : std::max(seg.n - off, 0.0f);
    };
    for (int s = 0; s < per_lane; ++s) {
      F u = lane_start + static_cast<float>(s);
      if (simd::bits<W>(u > last) != 0) {  // spare slots: refinement points, else the end
        for (int lane = 0; lane < W; ++lane) {
          const int k = static_cast<int>(u[lane]);
          if (k <= n) continue;
          const int r = k - n - 1;
          u[lane] = r < refine ? refine_u(r) : seg.n;
        }
      }
      u = simd::min<W>(u, last);
      if (points_collide(seg, u)) return false;
    }
    for (int first = std::max(spare, 0); first < refine; first += W) {
      F u{};
      for (int lane = 0; lane < W; ++lane) u[lane] = refine_u(std::min(first + lane, refine - 1));
      if (points_collide(seg, u)) return false;
    }
    return true;
  }

  // The motion at k evenly spaced interior points t = i / (k + 1), i = 1..k, W at a time (a
  // sparse check for EIT*: false means the motion certainly collides).
  bool motion_valid_at(const Vec<D>& a, const Vec<D>& b, int k) const {
    if (!in_limits(a) || !in_limits(b)) return false;
    const float inv = 1.0f / static_cast<float>(k + 1);
    for (int first = 1; first <= k; first += W) {
      const F i = simd::min<W>(simd::iota<W>() + static_cast<float>(first), simd::broadcast<W>(static_cast<float>(k)));
      const F t = i * inv;
      Block blk;
      for (int j = 0; j < D; ++j)
        blk.q[j] = static_cast<float>(a[j]) + t * static_cast<float>(b[j] - a[j]);
      if (check<true>(blk, simd::broadcast<W>(motion_pad_)) != 0) return false;
    }
    return true;
  }

  // What a full motion check costs, in rake points (EIT*'s effort heuristic).
  double motion_effort(const Vec<D>& a, const Vec<D>& b) const {
    return std::max(1.0, std::ceil(distance(a, b) * params_.resolution)) + 1.0;
  }

  // Block level: does any lane collide (joint limits not checked)?
  bool block_collides(const Block& q) const { return check<true>(q, simd::broadcast<W>(pad_)) != 0; }
  // Block level: one bit per colliding lane.
  std::uint32_t block_collision_mask(const Block& q) const { return check<false>(q, simd::broadcast<W>(pad_)); }

  static void set_lane(Block& b, int lane, const Vec<D>& q) {
    for (int j = 0; j < D; ++j) b.q[j][lane] = static_cast<float>(q[j]);
  }

 private:
  struct Segment {
    float base[D], delta[D];
    float n, inv_n;
  };

  // Do the points u rake steps along the segment (u in [0, n]) collide, with padding tapered
  // toward the ends?
  static Block point_block(const Segment& seg, F u) {
    Block blk;
    const F t = u * seg.inv_n;
    for (int j = 0; j < D; ++j) blk.q[j] = seg.base[j] + t * seg.delta[j];
    return blk;
  }

  bool points_collide(const Segment& seg, F u) const {
    const Block blk = point_block(seg, u);
    const F from_end = simd::min<W>(u, seg.n - u);
    const F taper = simd::min<W>(from_end * inv_taper_, simd::broadcast<W>(1.0f));
    return check<true>(blk, pad_ + (motion_pad_ - pad_) * taper) != 0;
  }

  static double checked_padding(double padding, const char* name) {
    if (!(padding >= 0.0) || !(padding < 1.0))
      throw Error(std::string("arm checker: parameter '") + name + "' must be in [0, 1) m");
    return padding;
  }

  struct Workspace {
    BodyFrames<W> frames;
    F sx[kMaxArmSpheres], sy[kMaxArmSpheres], sz[kMaxArmSpheres];
    F bx[kMaxArmLinks], by[kMaxArmLinks], bz[kMaxArmLinks];  // link bounding sphere centres
    bool done[kMaxArmLinks];
  };

  void link_spheres(Workspace& ws, int l) const {
    if (ws.done[l]) return;
    const SphereRobot::Link& link = robot_.links[static_cast<std::size_t>(l)];
    for (int i = link.first; i < link.first + link.count; ++i) {
      const SphereRobot::Sphere& s = robot_.spheres[static_cast<std::size_t>(i)];
      const float v[3] = {s.x, s.y, s.z};
      body_point<W>(ws.frames, link.body, v, ws.sx[i], ws.sy[i], ws.sz[i]);
    }
    ws.done[l] = true;
  }

  // kAny: stop at the first collision and return nonzero; else the mask of colliding lanes.
  template <bool kAny>
  std::uint32_t check(const Block& q, F pad) const {
    constexpr std::uint32_t kAll = simd::all_bits<W>();
    Workspace ws;
    forward_kinematics<W>(robot_, q, ws.frames);
    const int nlinks = static_cast<int>(robot_.links.size());
    std::fill(ws.done, ws.done + nlinks, false);
    std::uint32_t hit = 0;
    const auto& obstacles = env_.obstacles();
    const Capt* cloud = env_.cloud();

    // Tip links first: they reach into the scene, so they collide most often.
    for (int l = nlinks - 1; l >= 0; --l) {
      const SphereRobot::Link& link = robot_.links[static_cast<std::size_t>(l)];
      body_point<W>(ws.frames, link.body, link.bc, ws.bx[l], ws.by[l], ws.bz[l]);
      const F bx = ws.bx[l], by = ws.by[l], bz = ws.bz[l];
      const F br = link.br + pad;
      for (const PackedObstacle& o : obstacles) {
        if ((simd::bits<W>(sphere_near<W>(o, bx, by, bz, br)) & ~hit) == 0) continue;
        std::uint32_t near = simd::bits<W>(sphere_hits<W>(o, bx, by, bz, br)) & ~hit;
        if (near == 0) continue;
        link_spheres(ws, l);
        for (int i = link.first; i < link.first + link.count; ++i) {
          const F r = robot_.spheres[static_cast<std::size_t>(i)].r + pad;
          const std::uint32_t h = simd::bits<W>(sphere_hits<W>(o, ws.sx[i], ws.sy[i], ws.sz[i], r)) & near;
          if (h == 0) continue;
          if constexpr (kAny) return h;
          hit |= h;
          near &= ~h;
          if (hit == kAll) return hit;
          if (near == 0) break;
        }
      }
      if (cloud != nullptr) {
        link_spheres(ws, l);
        for (int i = link.first; i < link.first + link.count; ++i) {
          const float r = robot_.spheres[static_cast<std::size_t>(i)].r;
          for (int lane = 0; lane < W; ++lane) {
            if (hit & (1u << lane)) continue;
            if (cloud->collides(ws.sx[i][lane], ws.sy[i][lane], ws.sz[i][lane], r + pad[lane] + cloud_pad_)) {
              if constexpr (kAny) return 1u << lane;
              hit |= 1u << lane;
            }
          }
          if (hit == kAll) return hit;
        }
      }
    }

    if (!params_.self_collision) return hit;
    for (const auto& [la, lb] : robot_.self_pairs) {
      const SphereRobot::Link& a = robot_.links[static_cast<std::size_t>(la)];
      const SphereRobot::Link& b = robot_.links[static_cast<std::size_t>(lb)];
      const F dx = ws.bx[la] - ws.bx[lb], dy = ws.by[la] - ws.by[lb], dz = ws.bz[la] - ws.bz[lb];
      const float rr = a.br + b.br;
      const std::uint32_t near = simd::bits<W>(dx * dx + dy * dy + dz * dz <= rr * rr) & ~hit;
      if (near == 0) continue;
      link_spheres(ws, la);
      link_spheres(ws, lb);
      // Each sphere of a against b's bounding sphere, then against b's spheres.
      for (int i = a.first; i < a.first + a.count; ++i) {
        const float ri = robot_.spheres[static_cast<std::size_t>(i)].r;
        const F cx = ws.sx[i] - ws.bx[lb], cy = ws.sy[i] - ws.by[lb], cz = ws.sz[i] - ws.bz[lb];
        const float rb = ri + b.br;
        std::uint32_t close = simd::bits<W>(cx * cx + cy * cy + cz * cz <= rb * rb) & near & ~hit;
        if (close == 0) continue;
        for (int k = b.first; k < b.first + b.count; ++k) {
          const F ex = ws.sx[i] - ws.sx[k], ey = ws.sy[i] - ws.sy[k], ez = ws.sz[i] - ws.sz[k];
          const float rs = ri + robot_.spheres[static_cast<std::size_t>(k)].r;
          const std::uint32_t h = simd::bits<W>(ex * ex + ey * ey + ez * ez <= rs * rs) & close;
          if (h == 0) continue;
          if constexpr (kAny) return h;
          hit |= h;
          close &= ~h;
          if (hit == kAll) return hit;
          if (close == 0) break;
        }
      }
    }
    return hit;
  }

  SphereRobot robot_;
  CollisionEnvironment env_;
  ArmCheckerParams params_;
  float pad_ = 0.0f;         // params_.padding
  float motion_pad_ = 0.0f;  // params_.padding + params_.motion_padding
  float cloud_pad_ = 0.0f;   // params_.cloud_padding
  float inv_taper_ = 0.25f;
  int zone_steps_ = 4;  // ceil(motion_padding_taper): rake steps refined at each end
};

}  // namespace replan
