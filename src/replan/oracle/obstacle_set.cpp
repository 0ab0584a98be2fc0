#include "replan/oracle/obstacle_set.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "replan/core/random.hpp"
#include "replan/oracle/internal/boost_geometry.hpp"

namespace replan::oracle {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Box2 box_of(const std::vector<Vec2>& pts, std::size_t begin, std::size_t end) {
  Box2 b{{kInf, kInf}, {-kInf, -kInf}};
  for (std::size_t i = begin; i < end; ++i)
    for (int k = 0; k < 2; ++k) {
      b.lo[k] = std::min(b.lo[k], pts[i][k]);
      b.hi[k] = std::max(b.hi[k], pts[i][k]);
    }
  return b;
}

// Squared distance from p to the segment ab.
double squared_distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double dd = squared_norm(d);
  const double t = dd > 0.0 ? std::clamp(dot(p - a, d) / dd, 0.0, 1.0) : 0.0;
  return squared_distance(p, a + d * t);
}

struct DisjointSets {
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

void append_ring(const BgPolygon::ring_type& ring, ObstacleSet& out) {
  const auto begin = static_cast<std::uint32_t>(out.pts.size());
  for (const auto& p : ring) out.pts.push_back({p.x(), p.y()});
  if (out.pts.size() > begin + 1u && out.pts.back() == out.pts[begin]) out.pts.pop_back();
  const auto end = static_cast<std::uint32_t>(out.pts.size());
  if (end - begin < 3) {
    out.pts.resize(begin);
    return;
  }
  out.rings.push_back({begin, end, box_of(out.pts, begin, end)});
}

void append_region(const BgPolygon& poly, ObstacleSet& out) {
  const auto first = static_cast<std::uint32_t>(out.rings.size());
  append_ring(poly.outer(), out);
  if (out.rings.size() == first) return;  // no area
  for (const auto& hole : poly.inners()) append_ring(hole, out);
  out.regions.push_back({first, static_cast<std::uint32_t>(out.rings.size()), out.rings[first].box});
}

}  // namespace

void ObstacleSet::clear() {
  pts.clear();
  rings.clear();
  regions.clear();
  pinches.clear();
  merged = true;
}

bool ObstacleSet::in_interior(std::size_t r, const Vec2& p) const { return classify(r, p) > 0; }

bool ObstacleSet::touches(std::size_t r, const Vec2& p) const { return classify(r, p) >= 0; }

int ObstacleSet::classify(std::size_t r, const Vec2& p) const {
  const Region& region = regions[r];
  const double tol = boundary_tolerance;
  if (p[0] < region.box.lo[0] - tol || p[0] > region.box.hi[0] + tol || p[1] < region.box.lo[1] - tol ||
      p[1] > region.box.hi[1] + tol)
    return -1;
  const double tol2 = boundary_tolerance * boundary_tolerance;
  bool inside = false;
  for (std::uint32_t k = region.ring_begin; k < region.ring_end; ++k) {
    const Ring& ring = rings[k];
    for (std::uint32_t i = ring.begin, j = ring.end - 1; i < ring.end; j = i++) {
      const Vec2& a = pts[j];
      const Vec2& b = pts[i];
      if (squared_distance_to_segment(p, a, b) <= tol2) return 0;
      // Crossing number of the ray from p toward +x.
      if ((a[1] > p[1]) != (b[1] > p[1])) {
        const double x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
        if (x > p[0]) inside = !inside;
      }
    }
  }
  return inside ? 1 : -1;
}

namespace {

// A bit pattern hash: equal keys only for bitwise equal inputs (checked again on a hit).
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  std::uint64_t s = h ^ (v * 0xD6E8FEB86659FD93ull);
  return splitmix64(s);
}

std::uint64_t hash_of(const Vec2* pts, std::size_t count, std::uint64_t h) {
  for (std::size_t i = 0; i < count; ++i)
    h = mix(mix(h, std::bit_cast<std::uint64_t>(pts[i][0])), std::bit_cast<std::uint64_t>(pts[i][1]));
  return mix(h, count);
}

bool same_bits(const Polygon& a, const Polygon& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0);
}

bool same_bits(const Box2& a, const Box2& b) { return std::memcmp(&a, &b, sizeof(Box2)) == 0; }

constexpr std::uint64_t kFrameKey = 0x6672616D65ull;  // the frame's stand-in in a group's key

}  // namespace

// Unions of groups by their polygons (bitwise) in union order: the union of the first k
// polygons of a group, and of all of them with the frame when the frame belongs to it.
struct ObstacleSetBuilder::Cache {
  struct Entry {
    Box2 bounds;
    std::vector<Polygon> members;  // in union order, the frame excluded
    bool frame = false;            // the frame unioned after the members
    BgMultiPolygon united;
    std::uint64_t used = 0;  // the build that last used or made it
  };
  // A union unused for this many builds is dropped: one query's refinement rounds take two
  // builds each (lower and upper), and the next query's first round needs the first round's.
  static constexpr std::uint64_t kKeep = 64;

  std::unordered_map<std::uint64_t, Entry> entries;
  std::uint64_t builds = 0;
  std::vector<std::uint64_t> prefix;
  BgPolygon poly;
  BgMultiPolygon acc, next;

  const Entry* find(std::uint64_t key, const std::vector<std::size_t>& group, std::size_t count, bool frame,
                    const std::vector<Polygon>& polygons, const Box2& bounds) {
    const auto it = entries.find(key);
    if (it == entries.end()) return nullptr;
    Entry& e = it->second;
    if (e.frame != frame || e.members.size() != count || !same_bits(e.bounds, bounds)) return nullptr;
    for (std::size_t k = 0; k < count; ++k)
      if (!same_bits(e.members[k], polygons[group[k]])) return nullptr;
    e.used = builds;
    return &e;
  }

  const BgMultiPolygon& store(std::uint64_t key, const std::vector<std::size_t>& group, std::size_t count,
                              bool frame, const std::vector<Polygon>& polygons, const Box2& bounds,
                              const BgMultiPolygon& united) {
    Entry& e = entries[key];  // a hash collision overwrites: find checks the contents
    e.bounds = bounds;
    e.members.resize(count);
    for (std::size_t k = 0; k < count; ++k) e.members[k] = polygons[group[k]];
    e.frame = frame;
    e.united = united;
    e.used = builds;
    return e.united;
  }

  // The union of one group (polygon indices ascending, n = the frame, last), as
  // unite_from_scratch computes it: the remembered union of its longest known prefix, then
  // the remaining polygons one at a time.
  const BgMultiPolygon& unite(const std::vector<std::size_t>& group, const std::vector<Polygon>& polygons,
                              std::size_t n, const Box2& bounds, const BgPolygon& frame) {
    const bool has_frame = group.back() == n;
    const std::size_t m = group.size() - (has_frame ? 1 : 0);
    prefix.resize(m + 1);
    prefix[0] = hash_of(&bounds.lo, 1, hash_of(&bounds.hi, 1, 0));
    for (std::size_t k = 0; k < m; ++k) {
      const Polygon& p = polygons[group[k]];
      prefix[k + 1] = hash_of(p.data(), p.size(), prefix[k]);
    }
    const std::uint64_t full = has_frame ? mix(prefix[m], kFrameKey) : prefix[m];
    if (const Entry* e = find(full, group, m, has_frame, polygons, bounds)) return e->united;

    const Entry* known = nullptr;
    std::size_t k = m;
    for (; k >= 2 && known == nullptr; --k) known = find(prefix[k], group, k, false, polygons, bounds);
    if (known != nullptr) ++k;  // the loop stepped past the hit
    const BgMultiPolygon* src = known != nullptr ? &known->united : &acc;
    if (known == nullptr) {
      acc.clear();
      to_bg(polygons[group[0]], poly);
      acc.push_back(poly);
      k = 1;
    }
    for (std::size_t j = k; j < group.size(); ++j) {
      next.clear();
      if (j < m) {
        to_bg(polygons[group[j]], poly);
        bg::union_(*src, poly, next);
      } else {
        // The polygons' union before the frame: the prefix a later group most likely shares
        // (new pieces come after the known ones, the frame after them all).
        if (m >= 2 && j > k) store(prefix[m], group, m, false, polygons, bounds, acc);
        bg::union_(*src, frame, next);
      }
      acc.swap(next);
      src = &acc;
    }
    if (!has_frame && m == k) return *src;  // unreachable: the full key would have matched
    return store(full, group, m, has_frame, polygons, bounds, acc);
  }

  void finish_build() {
    ++builds;
    if (builds % 16 != 0) return;
    std::erase_if(entries, [&](const auto& kv) { return kv.second.used + kKeep < builds; });
  }
};

namespace {

const BgMultiPolygon& unite_from_scratch(const std::vector<std::size_t>& group,
                                         const std::vector<Polygon>& polygons, std::size_t n,
                                         const BgPolygon& frame, BgPolygon& poly, BgMultiPolygon& acc,
                                         BgMultiPolygon& next) {
  auto as_bg = [&](std::size_t i) -> const BgPolygon& {
    if (i == n) return frame;
    to_bg(polygons[i], poly);
    return poly;
  };
  acc.clear();
  acc.push_back(as_bg(group[0]));
  for (std::size_t k = 1; k < group.size(); ++k) {
    next.clear();
    bg::union_(acc, as_bg(group[k]), next);
    acc.swap(next);
  }
  return acc;
}

void build(const std::vector<Polygon>& polygons, const Box2& bounds, ObstacleSet& out,
           ObstacleSetBuilder::Cache* cache) {
  out.clear();
  const double extent = std::max(bounds.hi[0] - bounds.lo[0], bounds.hi[1] - bounds.lo[1]);
  out.boundary_tolerance = 1e-12 * extent;

  // Polygon n (one past the last) is the frame: everything outside the bounds.
  const std::size_t n = polygons.size();
  std::vector<Box2> boxes(n);
  for (std::size_t i = 0; i < n; ++i) boxes[i] = box_of(polygons[i], 0, polygons[i].size());
  // Groups: polygons whose boxes meet, and those reaching the bounds with the frame. Joining
  // every such pair (i, j), i ascending, then j ascending, would be quadratic in the pieces
  // (hundreds in a long run, most overlapping). Only the first j of each group met by i changes
  // the sets, so i is joined with just those, in the same order: the groups' roots, hence the
  // regions' order, are those of the pairwise joins. Each group keeps its members (ascending)
  // and their bounding box to find them.
  DisjointSets groups(n + 1);
  std::vector<std::vector<std::size_t>> group_members(n + 1);
  std::vector<Box2> group_box(n + 1, Box2{{kInf, kInf}, {-kInf, -kInf}});
  std::vector<std::size_t> live;                            // the groups' roots
  std::vector<std::pair<std::size_t, std::size_t>> firsts;  // (first member met, root)
  for (std::size_t i = 0; i < n; ++i) {
    if (polygons[i].empty()) continue;
    const Box2& b = boxes[i];
    firsts.clear();
    for (const std::size_t r : live) {
      if (!b.intersects(group_box[r])) continue;
      for (const std::size_t j : group_members[r])
        if (b.intersects(boxes[j])) {
          firsts.emplace_back(j, r);
          break;
        }
    }
    std::sort(firsts.begin(), firsts.end());
    const bool framed = b.lo[0] <= bounds.lo[0] || b.lo[1] <= bounds.lo[1] || b.hi[0] >= bounds.hi[0] ||
                        b.hi[1] >= bounds.hi[1];
    // The groups merged into i's: the frame's (when framed), then those met.
    std::vector<std::size_t> merged_roots;
    if (framed) {
      merged_roots.push_back(groups.find(n));
      groups.join(i, n);
    }
    for (const auto& [j, r] : firsts) {
      if (std::find(merged_roots.begin(), merged_roots.end(), r) == merged_roots.end())
        merged_roots.push_back(r);
      groups.join(i, j);
    }
    const std::size_t root = groups.find(i);
    std::vector<std::size_t> all = {i};
    Box2 box = b;
    for (const std::size_t r : merged_roots) {
      for (int k = 0; k < 2; ++k) {
        box.lo[k] = std::min(box.lo[k], group_box[r].lo[k]);
        box.hi[k] = std::max(box.hi[k], group_box[r].hi[k]);
      }
      if (all.size() < group_members[r].size()) all.swap(group_members[r]);
      all.insert(all.end(), group_members[r].begin(), group_members[r].end());
      group_members[r].clear();
      std::erase(live, r);
    }
    if (!std::is_sorted(all.begin(), all.end())) std::sort(all.begin(), all.end());
    group_members[root] = std::move(all);
    group_box[root] = box;
    live.push_back(root);
  }

  BgPolygon frame;
  {
    const double m = extent;
    to_bg_ring({{bounds.lo[0] - m, bounds.lo[1] - m},
                {bounds.hi[0] + m, bounds.lo[1] - m},
                {bounds.hi[0] + m, bounds.hi[1] + m},
                {bounds.lo[0] - m, bounds.hi[1] + m}},
               frame.outer());
    frame.inners().emplace_back();
    to_bg_ring({bounds.lo, {bounds.lo[0], bounds.hi[1]}, bounds.hi, {bounds.hi[0], bounds.lo[1]}},
               frame.inners().back());
  }

  std::vector<std::vector<std::size_t>> members(n + 1);
  for (std::size_t i = 0; i <= n; ++i)
    if (i == n || !polygons[i].empty()) members[groups.find(i)].push_back(i);

  BgPolygon poly;
  BgMultiPolygon acc, next;
  for (const auto& group : members) {
    if (group.empty()) continue;
    auto as_bg = [&](std::size_t i) -> const BgPolygon& {
      if (i == n) return frame;
      to_bg(polygons[i], poly);
      return poly;
    };
    if (group.size() == 1) {
      append_region(as_bg(group[0]), out);
      continue;
    }
    try {
      const BgMultiPolygon& united = cache != nullptr
                                         ? cache->unite(group, polygons, n, bounds, frame)
                                         : unite_from_scratch(group, polygons, n, frame, poly, acc, next);
      for (const auto& p : united) append_region(p, out);
    } catch (const std::exception&) {
      // Boost.Geometry refuses some nearly degenerate inputs; keep the polygons apart.
      out.merged = false;
      for (const std::size_t i : group) append_region(as_bg(i), out);
    }
  }
  if (cache != nullptr) cache->finish_build();

  // Pinches: a vertex that occurs twice in the union's boundary. (Polygons kept apart share
  // vertices without pinching, so then none are recorded: passable pinches only lower the
  // lower bound, never make it wrong.)
  if (!out.merged) return;
  std::vector<Vec2> sorted = out.pts;
  std::sort(sorted.begin(), sorted.end(),
            [](const Vec2& a, const Vec2& b) { return a[0] < b[0] || (a[0] == b[0] && a[1] < b[1]); });
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1] && (out.pinches.empty() || out.pinches.back() != sorted[i]))
      out.pinches.push_back(sorted[i]);
}

}  // namespace

void build_obstacle_set(const std::vector<Polygon>& polygons, const Box2& bounds, ObstacleSet& out) {
  build(polygons, bounds, out, nullptr);
}

ObstacleSetBuilder::ObstacleSetBuilder() : cache_(std::make_unique<Cache>()) {}
ObstacleSetBuilder::~ObstacleSetBuilder() = default;
ObstacleSetBuilder::ObstacleSetBuilder(ObstacleSetBuilder&&) noexcept = default;
ObstacleSetBuilder& ObstacleSetBuilder::operator=(ObstacleSetBuilder&&) noexcept = default;

void ObstacleSetBuilder::build(const std::vector<Polygon>& polygons, const Box2& bounds, ObstacleSet& out) {
  oracle::build(polygons, bounds, out, cache_.get());
}

void ObstacleSetBuilder::clear() { cache_->entries.clear(); }

std::size_t ObstacleSetBuilder::cached() const { return cache_->entries.size(); }

}  // namespace replan::oracle
