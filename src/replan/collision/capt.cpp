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

// Up to kNeighbours near points of every point, nearest first (from a uniform grid, so not
// always the true nearest): the points that may shadow it in the build below.
constexpr int kNeighbours = 10;
constexpr std::size_t kSample = 24;        // candidates that choose a split
constexpr std::size_t kShadowMin = 64;     // lists this short do not shadow
constexpr std::size_t kPlainEntries = 16;  // stored entries per point a build may need unshadowed
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct Grid {
  double lo[3], g;
  std::uint64_t cell(const P3& p) const {
    std::uint64_t key = 0;
    for (int d = 0; d < 3; ++d) {
      const double c = std::floor((p[static_cast<std::size_t>(d)] - lo[d]) / g);
      key = key << 21 | static_cast<std::uint64_t>(std::clamp(c, 0.0, 2097151.0));
    }
    return key;
  }
};

// Mean points per non-empty cell of side g.
double occupancy(const std::vector<P3>& pts, Grid grid, std::vector<std::uint64_t>& keys) {
  keys.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) keys[i] = grid.cell(pts[i]);
  std::sort(keys.begin(), keys.end());
  const auto cells = std::unique(keys.begin(), keys.end()) - keys.begin();
  return static_cast<double>(pts.size()) / static_cast<double>(cells);
}

std::vector<std::uint32_t> neighbours(const std::vector<P3>& pts, const float lo[3], const float hi[3]) {
  const std::size_t n = pts.size();
  std::vector<std::uint32_t> out(n * kNeighbours, kNone);
  if (n < 2) return out;
  // A cell side that puts about 4 points in a non-empty cell: measured at two sides, the
  // occupancy's growth gives the cloud's dimension (2 for a surface, 3 for a filled solid).
  double ext = 0.0, vol = 1.0;
  for (int d = 0; d < 3; ++d) ext = std::max(ext, static_cast<double>(hi[d]) - lo[d]);
  if (!(ext > 0.0)) ext = 1.0;
  for (int d = 0; d < 3; ++d) vol *= std::max(static_cast<double>(hi[d]) - lo[d], 1e-3 * ext);
  const double g_min = ext / 1e6;
  Grid grid{{lo[0], lo[1], lo[2]}, std::max(g_min, std::cbrt(vol / static_cast<double>(n)))};
  std::vector<std::uint64_t> keys;
  const double m0 = occupancy(pts, grid, keys);
  const double g0 = grid.g, g1 = m0 > 4.0 ? 0.5 * g0 : 2.0 * g0;
  grid.g = std::max(g_min, g1);
  const double m1 = occupancy(pts, grid, keys);
  const double dim = std::clamp(std::log(m1 / m0) / std::log(grid.g / g0), 1.0, 3.0);
  grid.g = std::max(g_min, g0 * std::pow(4.0 / m0, 1.0 / (std::isfinite(dim) ? dim : 2.0)));

  std::vector<std::pair<std::uint64_t, std::uint32_t>> cell(n);
  for (std::uint32_t i = 0; i < n; ++i) cell[i] = {grid.cell(pts[i]), i};
  std::sort(cell.begin(), cell.end());
  keys.clear();
  std::vector<std::uint32_t> start;
  for (std::uint32_t i = 0; i < n; ++i)
    if (i == 0 || cell[i].first != cell[i - 1].first) keys.push_back(cell[i].first), start.push_back(i);
  start.push_back(static_cast<std::uint32_t>(n));
  std::vector<P3> at(n);  // the points in cell order, for locality
  for (std::size_t a = 0; a < n; ++a) at[a] = pts[cell[a].second];
  std::vector<std::uint32_t> near_cells;
  for (std::size_t c = 0; c < keys.size(); ++c) {
    near_cells.clear();
    const std::int64_t ix = static_cast<std::int64_t>(keys[c] >> 42), iy = (keys[c] >> 21) & 2097151,
                       iz = keys[c] & 2097151;
    for (std::int64_t x = ix - 1; x <= ix + 1; ++x)
      for (std::int64_t y = iy - 1; y <= iy + 1; ++y)
        for (std::int64_t z = iz - 1; z <= iz + 1; ++z) {
          if (x < 0 || y < 0 || z < 0 || x > 2097151 || y > 2097151 || z > 2097151) continue;
          const std::uint64_t k = static_cast<std::uint64_t>(x) << 42 | static_cast<std::uint64_t>(y) << 21 |
                                  static_cast<std::uint64_t>(z);
          const auto it = std::lower_bound(keys.begin(), keys.end(), k);
          if (it != keys.end() && *it == k)
            near_cells.push_back(static_cast<std::uint32_t>(it - keys.begin()));
        }
    for (std::uint32_t a = start[c]; a < start[c + 1]; ++a) {
      const std::uint32_t i = cell[a].second;
      float best[kNeighbours];
      std::uint32_t id[kNeighbours];
      int have = 0;
      for (std::uint32_t nc : near_cells)
        for (std::uint32_t b = start[nc]; b < start[nc + 1]; ++b) {
          if (b == a) continue;
          float d2 = 0.0f;
          for (std::size_t d = 0; d < 3; ++d) d2 += (at[b][d] - at[a][d]) * (at[b][d] - at[a][d]);
          if (have == kNeighbours && d2 >= best[have - 1]) continue;
          int k = have < kNeighbours ? have++ : have - 1;
          for (; k > 0 && best[k - 1] > d2; --k) best[k] = best[k - 1], id[k] = id[k - 1];
          best[k] = d2, id[k] = cell[b].second;
        }
      std::copy(id, id + have, &out[static_cast<std::size_t>(i) * kNeighbours]);
    }
  }
  return out;
}

struct Builder {
  const std::vector<P3>& pts;
  const float* box_lo;  // the cloud's bounding box
  const float* box_hi;
  std::vector<std::uint32_t> nbr;  // neighbours(), made when a list first needs them
  double reach;                    // r_max + point radius (+ a float guard)
  double cover;                    // r_min + point radius
  double clip_lo[3], clip_hi[3];   // outside this box no query can touch any point
  int depth;
  std::vector<float>& splits;
  std::vector<std::uint32_t>& leaf_start;
  std::vector<float>& xs;
  std::vector<float>& ys;
  std::vector<float>& zs;
  // Candidate lists of the nodes on the current path, one after another.
  std::vector<std::uint32_t> stack;
  // Per point: the last child list that held it (its id) and its squared distance to that
  // child's cell; drop flags of the list being pruned.
  std::vector<std::uint32_t> seen;
  std::vector<float> dist2;
  // Per point dropped on the current path: the candidate that shadows it there (kNone: out of
  // reach).
  std::vector<std::uint32_t> shadow;
  std::vector<std::uint8_t> drop;
  std::uint32_t visit = 0;
  bool shadowing = false;
  std::size_t limit = 0;  // more stored entries than this per leaf: stop (over)
  bool over = false;

  void emit(std::uint32_t p) {
    xs.push_back(pts[p][0]);
    ys.push_back(pts[p][1]);
    zs.push_back(pts[p][2]);
  }

  static double near2(const P3& p, const double lo[3], const double hi[3]) {
    double s = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double v = p[static_cast<std::size_t>(d)];
      const double below = lo[d] - v, above = v - hi[d];
      const double out = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
      s += out * out;
    }
    return s;
  }

  // The candidates of the cell [lo, hi] from its parent's list [first, last): every point
  // within reach, minus those another point shadows. p shadows q when every centre c of the
  // cell within reach of q has |c - p| <= |c - q|: a sphere there touching q touches p.
  // Shadowing carries to every sub-cell, so shadows chain over levels: p may be a point
  // dropped higher up (on the current path), and the chain of shadows from it ends in a
  // candidate here, `rep`, which must come strictly before q in (distance to the cell,
  // index), so chains never loop and end in a leaf's set.
  // The cell is its parent's with the side `dim` moved to `split` (the upper child's low side,
  // else the lower's high side).
  std::size_t child_list(std::size_t first, std::size_t last, const double lo[3], const double hi[3], int dim,
                         double split, bool upper) {
    const std::size_t begin = stack.size();
    // Within reach across the new side (the others are the parent's): the whole test while
    // the list is short.
    for (std::size_t i = first; i < last; ++i) {
      const std::uint32_t p = stack[i];
      const double v = pts[p][static_cast<std::size_t>(dim)];
      if ((upper ? split - v : v - split) > reach) {
        if (shadowing) shadow[p] = kNone;  // out of reach of this cell and all below: shadows nothing
        continue;
      }
      stack.push_back(p);
    }
    // A short list costs little to store and scan, less than shadowing would to build; so does
    // one of mostly the cell's own points (high in the tree), which nothing shadows. So a
    // sparse cloud, like the replanning loop's, never shadows.
    if (!shadowing || stack.size() - begin <= kShadowMin) return begin;
    const std::uint32_t id = ++visit;
    const double reach2 = reach * reach;
    std::size_t kept = begin, outside = 0;
    for (std::size_t i = begin; i < stack.size(); ++i) {
      const std::uint32_t p = stack[i];
      const double n2 = near2(pts[p], lo, hi);
      if (n2 > reach2) {
        shadow[p] = kNone;
        continue;
      }
      seen[p] = id;
      dist2[p] = static_cast<float>(n2);
      outside += n2 > 0.0;
      stack[kept++] = p;
    }
    stack.resize(kept);
    if (outside <= kShadowMin || 2 * outside < kept - begin) return begin;
    if (nbr.empty()) nbr = neighbours(pts, box_lo, box_hi);
    double clo[3], chi[3];
    for (int d = 0; d < 3; ++d) clo[d] = std::max(lo[d], clip_lo[d]), chi[d] = std::min(hi[d], clip_hi[d]);
    std::size_t out = begin;
    for (std::size_t i = begin; i < stack.size(); ++i) {
      const std::uint32_t q = stack[i];
      const float dq = dist2[q];
      bool shadowed = false;
      if (dq > 0.0f) {
        const P3& b = pts[q];
        double blo[3], bhi[3];  // the cell's centres within reach of q
        for (int d = 0; d < 3; ++d) {
          blo[d] = std::max(clo[d], b[static_cast<std::size_t>(d)] - reach);
          bhi[d] = std::min(chi[d], b[static_cast<std::size_t>(d)] + reach);
        }
        const std::uint32_t* nq = &nbr[static_cast<std::size_t>(q) * kNeighbours];
        for (int k = 0; k < kNeighbours && !shadowed; ++k) {
          const std::uint32_t p = nq[k];
          if (p == kNone) break;
          // max over the box of |c - p|^2 - |c - q|^2 = sum (p - q)(p + q - 2c), linear in c.
          double m = 0.0;
          for (int d = 0; d < 3; ++d) {
            const double pd = pts[p][static_cast<std::size_t>(d)], qd = b[static_cast<std::size_t>(d)];
            m += (pd - qd) * (pd + qd - 2.0 * (pd > qd ? blo[d] : bhi[d]));
          }
          if (m > 0.0) continue;
          std::uint32_t rep = p;
          for (int step = 0; step < 8 && rep != kNone && seen[rep] != id; ++step) rep = shadow[rep];
          if (rep == kNone || seen[rep] != id || !(dist2[rep] < dq || (dist2[rep] == dq && rep < q)))
            continue;
          shadowed = true;
          shadow[q] = rep;
        }
      }
      drop[i - begin] = shadowed;
    }
    for (std::size_t i = begin; i < stack.size(); ++i)
      if (!drop[i - begin]) stack[out++] = stack[i];
    stack.resize(out);
    return begin;
  }

  void leaf(std::size_t first, std::size_t last, const double lo[3], const double hi[3]) {
    const std::size_t start = xs.size();
    double clo[3], chi[3];
    for (int d = 0; d < 3; ++d) {
      clo[d] = std::max(lo[d], clip_lo[d]);
      chi[d] = std::min(hi[d], clip_hi[d]);
    }
    const double cover2 = cover * cover;
    // One point can cover the cell only if the cell fits in a ball of radius `cover`.
    double half_diag2 = 0.0;
    for (int d = 0; d < 3; ++d) half_diag2 += 0.25 * (chi[d] - clo[d]) * (chi[d] - clo[d]);
    const bool may_cover = half_diag2 <= cover2;
    const double reach2 = reach * reach;
    for (std::size_t i = first; i < last; ++i) {
      const std::uint32_t p = stack[i];
      if (near2(pts[p], lo, hi) > reach2) continue;  // lists that did not shadow are looser
      if (may_cover) {
        double far2 = 0.0;
        for (int d = 0; d < 3; ++d) {
          const double v = pts[p][static_cast<std::size_t>(d)];
          const double f = std::max(std::abs(v - clo[d]), std::abs(v - chi[d]));
          far2 += f * f;
        }
        if (far2 <= cover2) {  // p alone decides every query of radius >= r_min in this cell
          xs.resize(start), ys.resize(start), zs.resize(start);
          emit(p);
          break;
        }
      }
      emit(p);
    }
    // Pad to whole SIMD vectors with points no sphere reaches.
    while ((xs.size() - start) % Capt::kPadLanes != 0) {
      xs.push_back(1e18f);
      ys.push_back(1e18f);
      zs.push_back(1e18f);
    }
    leaf_start.push_back(static_cast<std::uint32_t>(xs.size()));
    // Over the limit per point so far (the leaves come in order, about per_leaf points each).
    over = xs.size() > limit * (leaf_start.size() + 64);
  }

  // This node's candidates are stack[first, end).
  void build(std::uint32_t node, int level, double lo[3], double hi[3], std::size_t first) {
    const std::size_t last = stack.size();
    if (over) return;
    if (level == depth) {
      leaf(first, last, lo, hi);
      return;
    }
    // Split where the candidates divide best: at the median of a sample of them (inside the
    // cell), on the axis that leaves the fewest of the sample in the larger child (a point
    // within reach of the plane goes to both); ties go to the axis widest in both the
    // sample and the cell. So a surface is
    // cut across, never along its own plane, and a leaf sees a patch of it as small as the
    // tree's depth allows.
    int dim = 0;
    float split = 0.0f;
    const std::size_t n = last - first, step = std::max<std::size_t>(1, n / kSample);
    float sample[kSample + 1];
    std::size_t best = std::numeric_limits<std::size_t>::max();
    double best_width = -1.0;
    for (int d = 0; d < 3; ++d) {
      const double cl = std::max(lo[d], clip_lo[d]), ch = std::min(hi[d], clip_hi[d]);
      std::size_t m = 0;
      for (std::size_t i = first; i < last && m < kSample; i += step)
        sample[m++] = pts[stack[i]][static_cast<std::size_t>(d)];
      float med = static_cast<float>(0.5 * (cl + ch));
      double width = ch - cl;
      if (m > 0) {
        std::nth_element(sample, sample + m / 2, sample + m);
        if (sample[m / 2] > cl && sample[m / 2] < ch) med = sample[m / 2];
        const auto [smin, smax] = std::minmax_element(sample, sample + m);
        width = std::min<double>(*smax - *smin, ch - cl);
      }
      std::size_t lower = 0, upper = 0;
      for (std::size_t i = 0; i < m; ++i) {
        lower += sample[i] - static_cast<double>(med) <= reach;
        upper += static_cast<double>(med) - sample[i] <= reach;
      }
      const std::size_t score = std::max(lower, upper);
      if (!(med > cl && med < ch)) continue;  // no room in the cell
      if (score < best || (score == best && width > best_width))
        best = score, best_width = width, dim = d, split = med;
    }
    if (best == std::numeric_limits<std::size_t>::max()) {  // a cell too thin to split: any axis
      dim = 0;
      split = static_cast<float>(std::max(lo[0], clip_lo[0]));
    }
    split = capt_encode_split(split, dim);
    splits[node] = split;
    // Lower cell {x[dim] < split}.
    const double saved_hi = hi[dim];
    hi[dim] = split;
    build(2 * node + 1, level + 1, lo, hi, child_list(first, last, lo, hi, dim, split, false));
    hi[dim] = saved_hi;
    stack.resize(last);
    // Upper cell {x[dim] >= split}.
    const double saved_lo = lo[dim];
    lo[dim] = split;
    build(2 * node + 2, level + 1, lo, hi, child_list(first, last, lo, hi, dim, split, true));
    lo[dim] = saved_lo;
    stack.resize(last);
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
  // Two passes: first without shadowing, the cheapest build, stopped as soon as it stores more
  // than kPlainEntries per point; then, for a cloud dense enough to need it, with shadowing.
  for (const bool shadowing : {false, true}) {
    Builder b{
        pts, lo_, hi_, {}, reach, r_min + point_radius, {}, {}, depth_, splits_, leaf_start_, xs_, ys_, zs_,
        {},  {},  {},  {}, {}};
    b.shadowing = shadowing;
    b.limit =
        shadowing ? std::numeric_limits<std::size_t>::max() / (2 * leaves_ + 64) : kPlainEntries * per_leaf;
    for (int d = 0; d < 3; ++d) {
      b.clip_lo[d] = lo_[d] - reach;
      b.clip_hi[d] = hi_[d] + reach;
    }
    splits_.assign(leaves_ - 1, 0.0f);
    leaf_start_.clear();
    leaf_start_.reserve(leaves_ + 1);
    leaf_start_.push_back(0);
    if (shadowing) {
      b.seen.assign(pts.size(), 0);
      b.dist2.assign(pts.size(), 0.0f);
      b.shadow.assign(pts.size(), kNone);
      b.drop.resize(pts.size());
    }
    b.stack.reserve(2 * pts.size());
    // Room for a typical set (a padded vector or two per leaf); the rest grows as needed.
    for (auto* v : {&xs_, &ys_, &zs_}) v->clear(), v->reserve(leaves_ * 2 * Capt::kPadLanes);
    for (std::uint32_t i = 0; i < pts.size(); ++i) b.stack.push_back(i);
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = -std::numeric_limits<double>::infinity();
      hi[d] = std::numeric_limits<double>::infinity();
    }
    b.build(0, 0, lo, hi, 0);
    if (!b.over) break;
  }
  for (auto* v : {&xs_, &ys_, &zs_}) v->shrink_to_fit();
}

bool Capt::collides(float x, float y, float z, float r) const {
  return capt_collides<simd::kNativeLanes>(layout(), x, y, z, r);
}

}  // namespace replan
