#include "replan/collision/capt.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "replan/collision/capt_simd.hpp"
#include "replan/core/error.hpp"

namespace replan {

namespace {

using P3 = std::array<float, 3>;

struct Builder {
  const std::vector<P3>& pts;
  double reach;                   // r_max + point radius (+ a float guard)
  double cover;                   // r_min + point radius
  double clip_lo[3], clip_hi[3];  // outside this box no query can touch any point
  int depth;
  std::vector<float>& splits;
  std::vector<std::uint32_t>& leaf_start;
  std::vector<float>& xs;
  std::vector<float>& ys;
  std::vector<float>& zs;
  std::vector<std::vector<std::uint32_t>> scratch;  // candidate lists per level

  void emit(std::uint32_t p) {
    xs.push_back(pts[p][0]);
    ys.push_back(pts[p][1]);
    zs.push_back(pts[p][2]);
  }

  void leaf(const std::vector<std::uint32_t>& cand, const double lo[3], const double hi[3]) {
    const std::size_t first = xs.size();
    double clo[3], chi[3];
    for (int d = 0; d < 3; ++d) {
      clo[d] = std::max(lo[d], clip_lo[d]);
      chi[d] = std::min(hi[d], clip_hi[d]);
    }
    const double reach2 = reach * reach, cover2 = cover * cover;
    // One point can cover the cell only if the cell fits in a ball of radius `cover`.
    double half_diag2 = 0.0;
    for (int d = 0; d < 3; ++d) half_diag2 += 0.25 * (chi[d] - clo[d]) * (chi[d] - clo[d]);
    const bool may_cover = half_diag2 <= cover2;
    for (std::uint32_t p : cand) {
      double near2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double v = pts[p][static_cast<std::size_t>(d)];
        const double below = lo[d] - v, above = v - hi[d];
        const double out = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
        near2 += out * out;
      }
      if (near2 > reach2) continue;
      if (may_cover) {
        double far2 = 0.0;
        for (int d = 0; d < 3; ++d) {
          const double v = pts[p][d];
          const double f = std::max(std::abs(v - clo[d]), std::abs(v - chi[d]));
          far2 += f * f;
        }
        if (far2 <= cover2) {  // p alone decides every query of radius >= r_min in this cell
          xs.resize(first), ys.resize(first), zs.resize(first);
          emit(p);
          break;
        }
      }
      emit(p);
    }
    // Pad to whole SIMD vectors with points no sphere reaches.
    while ((xs.size() - first) % Capt::kPadLanes != 0) {
      xs.push_back(1e18f);
      ys.push_back(1e18f);
      zs.push_back(1e18f);
    }
    leaf_start.push_back(static_cast<std::uint32_t>(xs.size()));
  }

  // own: this node's tree points (padded index list); the node's candidates are scratch[level].
  void build(std::uint32_t node, int level, std::uint32_t* own, std::size_t count, double lo[3],
             double hi[3]) {
    const std::vector<std::uint32_t>& cand = scratch[static_cast<std::size_t>(level)];
    if (level == depth) {
      leaf(cand, lo, hi);
      return;
    }
    const int dim = level % 3;
    const std::size_t half = count / 2;
    std::nth_element(own, own + half, own + count,
                     [&](std::uint32_t a, std::uint32_t b) { return pts[a][dim] < pts[b][dim]; });
    const float split = pts[own[half]][dim];
    splits[node] = split;
    std::vector<std::uint32_t>& next = scratch[static_cast<std::size_t>(level) + 1];
    // Lower cell {x[dim] < split}: every candidate within reach of it.
    next.clear();
    for (std::uint32_t p : cand)
      if (pts[p][dim] - static_cast<double>(split) <= reach) next.push_back(p);
    const double saved_hi = hi[dim];
    hi[dim] = split;
    build(2 * node + 1, level + 1, own, half, lo, hi);
    hi[dim] = saved_hi;
    // Upper cell {x[dim] >= split}: every candidate within reach of it (including the lower
    // half's points near the plane).
    next.clear();
    for (std::uint32_t p : cand)
      if (static_cast<double>(split) - pts[p][dim] <= reach) next.push_back(p);
    const double saved_lo = lo[dim];
    lo[dim] = split;
    build(2 * node + 2, level + 1, own + half, count - half, lo, hi);
    lo[dim] = saved_lo;
  }
};

}  // namespace

Capt::Capt(const std::vector<Vec3>& points, double r_min, double r_max, double point_radius, int leaf_points)
    : point_count_(points.size()),
      r_min_(r_min),
      r_max_(r_max),
      point_radius_(static_cast<float>(point_radius)) {
  if (!(r_min >= 0.0 && r_min <= r_max) || !(point_radius >= 0.0))
    throw Error("CAPT: need 0 <= r_min <= r_max and point_radius >= 0");
  if (leaf_points < 1) throw Error("CAPT: leaf_points must be at least 1");
  if (points.empty()) return;
  std::vector<P3> pts(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(points[i][d])) throw Error("CAPT: point " + std::to_string(i) + " is not finite");
      pts[i][static_cast<std::size_t>(d)] = static_cast<float>(points[i][d]);
    }
  }
  for (int d = 0; d < 3; ++d) {
    lo_[d] = hi_[d] = pts[0][static_cast<std::size_t>(d)];
    for (const auto& p : pts) {
      lo_[d] = std::min(lo_[d], p[static_cast<std::size_t>(d)]);
      hi_[d] = std::max(hi_[d], p[static_cast<std::size_t>(d)]);
    }
  }
  // A few points per leaf: a shallower tree (the descent is a chain of dependent loads) for
  // larger affordance sets.
  const std::size_t per_leaf = static_cast<std::size_t>(leaf_points);
  leaves_ = 1;
  depth_ = 0;
  while (leaves_ * per_leaf < pts.size()) leaves_ *= 2, ++depth_;

  // The float query compares |c - p|^2 <= (r + pr)^2 in float; a guard keeps every point that
  // float rounding could make touch a cell's sphere.
  const double reach = r_max + point_radius + 1e-5 * (1.0 + r_max);
  Builder b{pts, reach, r_min + point_radius, {}, {}, depth_, splits_, leaf_start_, xs_, ys_, zs_, {}};
  for (int d = 0; d < 3; ++d) {
    b.clip_lo[d] = lo_[d] - reach;
    b.clip_hi[d] = hi_[d] + reach;
  }
  splits_.assign(leaves_ - 1, 0.0f);
  leaf_start_.reserve(leaves_ + 1);
  leaf_start_.push_back(0);
  b.scratch.resize(static_cast<std::size_t>(depth_) + 1);
  for (auto& level : b.scratch) level.reserve(pts.size());
  // Room for a typical affordance set per leaf, so the arrays rarely move while growing.
  for (auto* v : {&xs_, &ys_, &zs_}) v->reserve(leaves_ * 64);
  std::vector<std::uint32_t>& all = b.scratch[0];
  for (std::uint32_t i = 0; i < pts.size(); ++i) all.push_back(i);
  std::vector<std::uint32_t> own(leaves_ * per_leaf);
  for (std::size_t i = 0; i < own.size(); ++i)
    own[i] = static_cast<std::uint32_t>(std::min(i, pts.size() - 1));
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    lo[d] = -std::numeric_limits<double>::infinity();
    hi[d] = std::numeric_limits<double>::infinity();
  }
  b.build(0, 0, own.data(), own.size(), lo, hi);
}

bool Capt::collides(float x, float y, float z, float r) const {
  return capt_collides<simd::kNativeLanes>(layout(), x, y, z, r);
}

}  // namespace replan
