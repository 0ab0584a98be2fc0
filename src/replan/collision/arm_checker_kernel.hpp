#pragma once
// The arm's SIMD check, W configurations per block, over an ArmCheckData. Per block: forward
// kinematics of all lanes, then per link its bounding sphere against each obstacle (nearest
// first) before the link's own spheres, the point cloud through CAPT, and the SRDF's
// self-collision pairs (bounding spheres first); the first colliding lane ends the check.
// Motions are checked as a rake: the W lanes start spread evenly along the whole edge and
// step together. A certified motion check (ArmCheckerParams::certified) inflates each sphere
// by its share of a kinematic bound on how far it moves, so that the check points cover every
// configuration on the segment (adaptive: intervals split where they fail, one per lane;
// uniform: a fixed grid); the discrete one checks rake points only. Allocates nothing.
//
// This is the code the run-time dispatch compiles once per instruction set
// (collision/arm_kernels.cpp); ArmChecker (arm_checker.hpp) is what planners use. Tests and
// benchmarks use the kernel directly to compare widths.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "replan/collision/arm_check_data.hpp"
#include "replan/collision/capt_simd.hpp"
#include "replan/collision/obstacle_tests_simd.hpp"
#include "replan/geometry/vec.hpp"
#include "replan/robots/sphere_robot_simd.hpp"

namespace replan {
REPLAN_SIMD_NAMESPACE_BEGIN

template <int D, int W>
class ArmCheckerKernel {
 public:
  using F = simd::F<W>;
  using Block = ConfigBlock<W>;
  static constexpr int lanes = W;

  explicit ArmCheckerKernel(const ArmCheckData& data) : d_(data) {}

  // Free of collision (the joint limits are not checked).
  bool state_free(const Vec<D>& q) const {
    Block b;
    for (int j = 0; j < D; ++j) b.q[j] = simd::broadcast<W>(static_cast<float>(q[j]));
    return !block_collides(b);
  }

  // Free of collision for a motion whose ends are within the limits (so is the whole segment):
  // adaptive_motion_free, certified_motion_free or discrete_motion_free, as the parameters say.
  bool motion_free(const Vec<D>& a, const Vec<D>& b) const {
    if (!d_.params.certified) return discrete_motion_free(a, b);
    return d_.params.adaptive ? adaptive_motion_free(a, b) : certified_motion_free(a, b);
  }

  // Every configuration on the segment free, by adaptive subdivision (conservative advancement
  // with yes/no checks). Sphere s moves at most D_s = sum_j |b_j - a_j| reach(s, j) over the
  // motion, so at most D_s h within h (in t) of a point: the interval [c - h, c + h] is free
  // when the configuration at c is, with each sphere inflated by D_s h (each link's bounding
  // sphere by its spheres' largest, the cloud's padding on top, a self-collision pair by how
  // far its spheres move relative to each other). The segment starts as the coarse level's intervals
  // (ArmCheckData::coarse_intervals). First their centres are checked without inflation, as a
  // rake: a hit is a collision, the common way a motion fails, found in the first block. Then
  // the intervals, W at a time (one per lane, each with its own h), from a fixed stack: one
  // that fails is split into its two halves, unless its largest inflation is at most
  // min_end_inflation / 2 (then the motion is rejected); a centre that collides without
  // inflation ends the check, as do more than max_intervals intervals or a full stack. In
  // open space a motion is certified by its coarse level; near an obstacle only the intervals
  // there are refined. `points` (when given) counts the configurations checked, W per block
  // (for benchmarks).
  bool adaptive_motion_free(const Vec<D>& a, const Vec<D>& b, int* points = nullptr) const {
    Inflation inf;
    Segment seg;
    const float most = displacement_bounds(a, b, seg, inf);
    const F pad = simd::broadcast<W>(d_.pad);
    if (!(most > 0.0f)) {  // nothing moves: the segment is its start
      Block blk;
      for (int j = 0; j < D; ++j) blk.q[j] = simd::broadcast<W>(seg.base[j]);
      if (points != nullptr) *points += W;
      return check<true>(blk, pad) == 0;
    }
    const int n0 = d_.coarse_intervals(static_cast<double>(most), W);
    const int per_lane = n0 / W;
    const float h0 = 0.5f / static_cast<float>(n0);
    // The centres, without inflation, as a rake: lane k holds intervals k per_lane ...
    const F lane_first = simd::iota<W>() * static_cast<float>(per_lane);
    for (int s = 0; s < per_lane; ++s) {
      const F t = (lane_first + (static_cast<float>(s) + 0.5f)) * (2.0f * h0);
      Block blk;
      for (int j = 0; j < D; ++j) blk.q[j] = seg.base[j] + t * seg.delta[j];
      if (points != nullptr) *points += W;
      if (check<true>(blk, pad) != 0) return false;
    }
    // The intervals. Their inflation is a hair more than h: covers rounding t and h to float.
    Interval stack[kMaxPending];
    int top = 0;
    for (int i = n0 - 1; i >= 0; --i) stack[top++] = {(static_cast<float>(i) + 0.5f) * (2.0f * h0), h0};
    int visited = n0;
    if (visited > d_.params.max_intervals) return false;
    // An interval with h at most this is not split.
    const float h_final = static_cast<float>(0.5 * d_.params.min_end_inflation) / most;
    while (top > 0) {
      const int k = std::min(top, W);
      F t, h;
      for (int lane = 0; lane < W; ++lane) {
        const Interval& iv = stack[top - 1 - std::min(lane, k - 1)];
        t[lane] = iv.t;
        h[lane] = iv.h;
      }
      top -= k;
      Block blk;
      for (int j = 0; j < D; ++j) blk.q[j] = seg.base[j] + t * seg.delta[j];
      if (points != nullptr) *points += W;
      bool hard = false;
      std::uint32_t soft = check<false, true, true>(blk, pad, h * (1.0f + 1e-5f) + 1e-7f, &inf, &hard);
      if (hard) return false;
      soft &= k == 32 ? ~0u : (1u << k) - 1u;
      for (; soft != 0; soft &= soft - 1) {
        const int lane = __builtin_ctz(soft);
        const float hl = h[lane];
        if (hl <= h_final) return false;
        visited += 2;
        if (visited > d_.params.max_intervals || top + 2 > kMaxPending) return false;
        const float half = 0.5f * hl;
        stack[top++] = {t[lane] + half, half};
        stack[top++] = {t[lane] - half, half};
      }
    }
    return true;
  }

  // Every configuration on the segment free. Sphere s moves at most D_s = sum_j |b_j - a_j|
  // reach(s, j) over the motion (ArmCheckData::reach), so at most |dt| D_s between t and t + dt:
  // checked at the points of ArmCheckData::plan_certified, each sphere inflated by e D_s (and
  // each link's bounding sphere by the largest of its spheres'), every t in [0, 1] lies within
  // e of a point, and there the sphere at t lies inside the inflated one. Against obstacles, the
  // cloud and the other spheres of a self-collision pair (inflated by their relative motion).
  bool certified_motion_free(const Vec<D>& a, const Vec<D>& b) const {
    Inflation inf;
    Segment seg;
    const float most = displacement_bounds(a, b, seg, inf);
    CertifiedPlan plan;
    d_.plan_certified(static_cast<double>(most), plan);
    const int total = plan.points();
    const int per_lane = (total + W - 1) / W;
    const int end_from = plan.graded + plan.grid;  // the first of b's graded points
    const float inv_n = 1.0f / static_cast<float>(plan.n);
    // A hair more than the plan's inflation: covers rounding t and e to float.
    const F grid_e = simd::broadcast<W>(0.5f * inv_n * (1.0f + 1e-5f));
    const F grid_off = simd::broadcast<W>(static_cast<float>(plan.first - plan.graded));
    const F pad = simd::broadcast<W>(d_.pad);
    const F lane_start = simd::iota<W>() * static_cast<float>(per_lane);
    const F last = simd::broadcast<W>(static_cast<float>(total - 1));
    for (int s = 0; s < per_lane; ++s) {
      const F p = simd::min<W>(lane_start + static_cast<float>(s), last);  // point index
      F t = (p + grid_off) * inv_n;
      F e = grid_e;
      // Lane 0 holds the block's smallest index, lane W - 1 its largest.
      if (s < plan.graded || static_cast<int>(p[W - 1]) >= end_from) {
        for (int lane = 0; lane < W; ++lane) {
          const int k = static_cast<int>(p[lane]);
          if (k < plan.graded) {
            t[lane] = static_cast<float>(plan.u[k]);
            e[lane] = static_cast<float>(plan.e[k] * (1.0 + 1e-5));
          } else if (k >= end_from) {
            const int g = total - 1 - k;
            t[lane] = static_cast<float>(1.0 - plan.u[g]);
            e[lane] = static_cast<float>(plan.e[g] * (1.0 + 1e-5));
          }
        }
      }
      Block blk;
      for (int j = 0; j < D; ++j) blk.q[j] = seg.base[j] + t * seg.delta[j];
      if (check<true, true>(blk, pad, e, &inf) != 0) return false;
    }
    return true;
  }

  // Every rake point free, for a motion whose ends are within the limits (so is the whole
  // segment): points t = k/n, k = 0..n, n = ceil(resolution * |b - a|) (at least 1). With
  // motion_padding the motion is free when either
  //  1. every rake point, the ends included, is free with the full motion padding, or
  //  2. (tried only when 1 fails within `taper` steps of an end: a start or goal near contact)
  //     the padding of a point u rake steps from the nearer end is motion_padding *
  //     min(1, u / taper), and the steps of those tapers are also checked end_refinement
  //     times finer.
  bool discrete_motion_free(const Vec<D>& a, const Vec<D>& b) const {
    const double len = distance(a, b);
    const double steps = std::ceil(len * d_.params.resolution);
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
    const F full = simd::broadcast<W>(d_.motion_pad);
    bool near_end_hit = false;
    for (int s = 0; s < per_lane && !near_end_hit; ++s) {
      const F u = simd::min<W>(lane_start + static_cast<float>(s), last);
      const std::uint32_t h = check<true>(point_block(seg, u), full);
      if (h == 0) continue;
      if (d_.motion_pad == d_.pad) return false;  // no motion padding: a hit is a hit
      for (int lane = 0; lane < W; ++lane)
        if ((h >> lane) & 1u) {
          const float k = u[lane];
          if (k > static_cast<float>(d_.zone_steps) && k < seg.n - static_cast<float>(d_.zone_steps))
            return false;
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
    const int e = d_.params.motion_padding > 0.0 ? d_.params.end_refinement : 0;
    const int per_end = e > 1 ? (e - 1) * d_.zone_steps : 0;
    const int refine = 2 * per_end;
    const int spare = per_lane * W - (n + 1);
    auto refine_u = [&](int r) {
      const int q = r < per_end ? r : r - per_end;
      const float off =
          static_cast<float>(q / (e - 1)) + static_cast<float>(q % (e - 1) + 1) / static_cast<float>(e);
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
  bool motion_free_at(const Vec<D>& a, const Vec<D>& b, int k) const {
    const float inv = 1.0f / static_cast<float>(k + 1);
    for (int first = 1; first <= k; first += W) {
      const F i = simd::min<W>(simd::iota<W>() + static_cast<float>(first),
                               simd::broadcast<W>(static_cast<float>(k)));
      const F t = i * inv;
      Block blk;
      for (int j = 0; j < D; ++j) blk.q[j] = static_cast<float>(a[j]) + t * static_cast<float>(b[j] - a[j]);
      if (check<true>(blk, simd::broadcast<W>(d_.motion_pad)) != 0) return false;
    }
    return true;
  }

  // Block level: does any lane collide (joint limits not checked)?
  bool block_collides(const Block& q) const { return check<true>(q, simd::broadcast<W>(d_.pad)) != 0; }
  // Block level: one bit per colliding lane.
  std::uint32_t block_collision_mask(const Block& q) const {
    return check<false>(q, simd::broadcast<W>(d_.pad));
  }

  static void set_lane(Block& b, int lane, const Vec<D>& q) {
    for (int j = 0; j < D; ++j) b.q[j][lane] = static_cast<float>(q[j]);
  }

 private:
  struct Segment {
    float base[D], delta[D];
    float n, inv_n;
  };
  // A certified motion's displacement bounds: per sphere D_s, per link the largest of its
  // spheres'.
  struct Inflation {
    float ds[kMaxArmSpheres];
    float dl[kMaxArmLinks];
    float dq[D];  // |b_j - a_j|: self-collision pairs (ArmCheckData::pair_reach_f)
  };

  struct Interval {
    float t, h;  // centre and half-width, in t
  };
  // Adaptive: pending intervals (more is a rejection; the coarse level is at most
  // ArmCheckData::kMaxCoarse).
  static constexpr int kMaxPending = 2 * ArmCheckData::kMaxCoarse;

  // The segment a -> b in float and the displacement bounds of its spheres and links; returns
  // the largest.
  float displacement_bounds(const Vec<D>& a, const Vec<D>& b, Segment& seg, Inflation& inf) const {
    float* dq = inf.dq;
    for (int j = 0; j < D; ++j) {
      seg.base[j] = static_cast<float>(a[j]);
      seg.delta[j] = static_cast<float>(b[j] - a[j]);
      dq[j] = std::abs(seg.delta[j]);
    }
    const int nlinks = static_cast<int>(d_.robot.links.size());
    const float* reach = d_.reach_f.data();
    float most = 0.0f;
    for (int l = 0; l < nlinks; ++l) {
      const SphereRobot::Link& link = d_.robot.links[static_cast<std::size_t>(l)];
      float link_most = 0.0f;
      for (int i = link.first; i < link.first + link.count; ++i) {
        float v = 0.0f;
        for (int j = 0; j < D; ++j) v += dq[j] * reach[i * D + j];
        inf.ds[i] = v;
        link_most = std::max(link_most, v);
      }
      inf.dl[l] = link_most;
      most = std::max(most, link_most);
    }
    return most;
  }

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
    const F taper = simd::min<W>(from_end * d_.inv_taper, simd::broadcast<W>(1.0f));
    return check<true>(blk, d_.pad + (d_.motion_pad - d_.pad) * taper) != 0;
  }

  struct Workspace {
    BodyFrames<W> frames;
    F sx[kMaxArmSpheres], sy[kMaxArmSpheres], sz[kMaxArmSpheres];
    F bx[kMaxArmLinks], by[kMaxArmLinks], bz[kMaxArmLinks];  // link bounding sphere centres
    bool done[kMaxArmLinks];
  };

  void link_spheres(Workspace& ws, int l) const {
    if (ws.done[l]) return;
    const SphereRobot::Link& link = d_.robot.links[static_cast<std::size_t>(l)];
    for (int i = link.first; i < link.first + link.count; ++i) {
      const SphereRobot::Sphere& s = d_.robot.spheres[static_cast<std::size_t>(i)];
      const float v[3] = {s.x, s.y, s.z};
      body_point<W>(ws.frames, link.body, v, ws.sx[i], ws.sy[i], ws.sz[i]);
    }
    ws.done[l] = true;
  }

  // kAny: stop at the first collision and return nonzero; else the mask of colliding lanes.
  // kInflate: sphere i of lane k is inflated by e[k] * inf->ds[i] on top of its padding, each
  // link's bound by e[k] * inf->dl[l]; a self-collision pair by e[k] times the bound on how far
  // its spheres move relative to each other (ArmCheckData::pair_reach_f); a sphere that the
  // cloud's CAPT cannot answer for (radius beyond ArmCheckData::capt_r_max) counts as hitting
  // it.
  // kHard (with kInflate, not kAny): where an inflated sphere hits, the sphere is also tested
  // without its inflation, and a hit there sets *hard and ends the check (the configuration
  // itself collides); lanes with an inflated hit are not tested further, so a clear *hard
  // does not mean the configurations are free.
  template <bool kAny, bool kInflate = false, bool kHard = false>
  std::uint32_t check(const Block& q, F pad, F e = F{}, const Inflation* inf = nullptr,
                      bool* hard = nullptr) const {
    static_assert(!kHard || (kInflate && !kAny));
    constexpr std::uint32_t kAll = simd::all_bits<W>();
    Workspace ws;
    forward_kinematics<W>(d_.robot, q, ws.frames);
    const int nlinks = static_cast<int>(d_.robot.links.size());
    for (int l = 0; l < nlinks; ++l) ws.done[l] = false;
    std::uint32_t hit = 0;
    const auto& obstacles = d_.env.obstacles();
    const Capt* cloud = d_.env.cloud();
    const CaptLayout tree = cloud != nullptr ? cloud->layout() : CaptLayout{};

    // Tip links first: they reach into the scene, so they collide most often.
    for (int l = nlinks - 1; l >= 0; --l) {
      const SphereRobot::Link& link = d_.robot.links[static_cast<std::size_t>(l)];
      body_point<W>(ws.frames, link.body, link.bc, ws.bx[l], ws.by[l], ws.bz[l]);
      const F bx = ws.bx[l], by = ws.by[l], bz = ws.bz[l];
      F br = link.br + pad;
      if constexpr (kInflate) br += e * inf->dl[l];
      for (const PackedObstacle& o : obstacles) {
        if ((simd::bits<W>(sphere_near<W>(o, bx, by, bz, br)) & ~hit) == 0) continue;
        std::uint32_t near = simd::bits<W>(sphere_hits<W>(o, bx, by, bz, br)) & ~hit;
        if (near == 0) continue;
        link_spheres(ws, l);
        for (int i = link.first; i < link.first + link.count; ++i) {
          const F r0 = d_.robot.spheres[static_cast<std::size_t>(i)].r + pad;
          F r = r0;
          if constexpr (kInflate) r += e * inf->ds[i];
          const std::uint32_t h = simd::bits<W>(sphere_hits<W>(o, ws.sx[i], ws.sy[i], ws.sz[i], r)) & near;
          if (h == 0) continue;
          if constexpr (kHard) {
            if ((simd::bits<W>(sphere_hits<W>(o, ws.sx[i], ws.sy[i], ws.sz[i], r0)) & h) != 0) {
              *hard = true;
              return h;
            }
          }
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
          const F r0 = d_.robot.spheres[static_cast<std::size_t>(i)].r + pad + d_.cloud_pad;
          F r = r0;
          if constexpr (kInflate) r += e * inf->ds[i];
          for (int lane = 0; lane < W; ++lane) {
            if (hit & (1u << lane)) continue;
            bool beyond = false;
            if constexpr (kInflate) beyond = r[lane] > d_.capt_r_max;
            if (beyond || capt_collides<W>(tree, ws.sx[i][lane], ws.sy[i][lane], ws.sz[i][lane], r[lane])) {
              if constexpr (kHard) {
                if (capt_collides<W>(tree, ws.sx[i][lane], ws.sy[i][lane], ws.sz[i][lane], r0[lane])) {
                  *hard = true;
                  return 1u << lane;
                }
              }
              if constexpr (kAny) return 1u << lane;
              hit |= 1u << lane;
            }
          }
          if (hit == kAll) return hit;
        }
      }
    }

    if (!d_.params.self_collision) return hit;
    const float* pair_reach = d_.pair_reach_f.data();
    for (const auto& [la, lb] : d_.robot.self_pairs) {
      const SphereRobot::Link& a = d_.robot.links[static_cast<std::size_t>(la)];
      const SphereRobot::Link& b = d_.robot.links[static_cast<std::size_t>(lb)];
      const F dx = ws.bx[la] - ws.bx[lb], dy = ws.by[la] - ws.by[lb], dz = ws.bz[la] - ws.bz[lb];
      F rr = simd::broadcast<W>(a.br + b.br);
      // Inflated: by how far the pair's spheres can move relative to each other (ArmCheckData::
      // pair_reach_f), all on link a's side (ea; eb = 0): only their distance matters.
      F ea{};
      if constexpr (kInflate) {
        float rel = 0.0f;
        for (int j = 0; j < 2 * D; ++j) rel += inf->dq[j % D] * pair_reach[j];
        ea = e * rel;
        rr += ea;
      }
      pair_reach += 2 * D;
      const std::uint32_t near = simd::bits<W>(dx * dx + dy * dy + dz * dz <= rr * rr) & ~hit;
      if (near == 0) continue;
      link_spheres(ws, la);
      link_spheres(ws, lb);
      // Each sphere of a against b's bounding sphere, then against b's spheres.
      for (int i = a.first; i < a.first + a.count; ++i) {
        F ri = simd::broadcast<W>(d_.robot.spheres[static_cast<std::size_t>(i)].r);
        if constexpr (kInflate) ri += ea;
        const F cx = ws.sx[i] - ws.bx[lb], cy = ws.sy[i] - ws.by[lb], cz = ws.sz[i] - ws.bz[lb];
        const F rb = ri + b.br;
        std::uint32_t close = simd::bits<W>(cx * cx + cy * cy + cz * cz <= rb * rb) & near & ~hit;
        if (close == 0) continue;
        for (int k = b.first; k < b.first + b.count; ++k) {
          const F ex = ws.sx[i] - ws.sx[k], ey = ws.sy[i] - ws.sy[k], ez = ws.sz[i] - ws.sz[k];
          const float rk = d_.robot.spheres[static_cast<std::size_t>(k)].r;
          const F rs = ri + rk;
          const F dd = ex * ex + ey * ey + ez * ez;
          const std::uint32_t h = simd::bits<W>(dd <= rs * rs) & close;
          if (h == 0) continue;
          if constexpr (kHard) {
            const F r0 = simd::broadcast<W>(d_.robot.spheres[static_cast<std::size_t>(i)].r + rk);
            if ((simd::bits<W>(dd <= r0 * r0) & h) != 0) {
              *hard = true;
              return h;
            }
          }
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

  const ArmCheckData& d_;
};

REPLAN_SIMD_NAMESPACE_END
}  // namespace replan
