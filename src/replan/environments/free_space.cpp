#include "replan/environments/free_space.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace replan {

bool point_in_boxes(const Vec2& p, const std::vector<Box2>& boxes) {
  return std::any_of(boxes.begin(), boxes.end(), [&](const Box2& b) { return b.contains(p); });
}

namespace {

// The y axis as elements: element 2j is the coordinate ys[j] itself, element 2j + 1 the open
// interval (ys[j], ys[j + 1]). A closed box [lo, hi] covers the elements from lo's to hi's; a
// box that covers an open interval covers both its ends, so an uncovered run of elements
// always holds an open interval: a gap of zero width is never free.
class YAxis {
 public:
  explicit YAxis(std::vector<double> ys) : ys_(std::move(ys)) {}
  int elements() const { return static_cast<int>(2 * ys_.size() - 1); }
  // The element of a coordinate that is one of ys.
  int of_coordinate(double y) const {
    return 2 * static_cast<int>(std::lower_bound(ys_.begin(), ys_.end(), y) - ys_.begin());
  }
  // The element holding y (within the first and last coordinate).
  int of_point(double y) const {
    const auto it = std::lower_bound(ys_.begin(), ys_.end(), y);
    const int j = static_cast<int>(it - ys_.begin());
    return (it != ys_.end() && *it == y) ? 2 * j : 2 * j - 1;
  }

 private:
  std::vector<double> ys_;
};

// How many boxes cover each element: range add, and the first covered / uncovered element of
// a range, each O(log n). A node's add applies to its whole subtree; min_ and max_ of a node
// include its own add, not its ancestors'.
class CoverCounts {
 public:
  explicit CoverCounts(int n) : n_(n), add_(4 * static_cast<std::size_t>(n), 0), min_(add_), max_(add_) {}
  void add(int lo, int hi, int delta) { add(1, 0, n_ - 1, lo, hi, delta); }
  // The first element in [lo, hi] with no cover (want_free) or some cover, or -1.
  int first(int lo, int hi, bool want_free) const { return first(1, 0, n_ - 1, lo, hi, 0, want_free); }

 private:
  void add(std::size_t node, int nl, int nr, int lo, int hi, int delta) {
    if (hi < nl || nr < lo) return;
    if (lo <= nl && nr <= hi) {
      add_[node] += delta;
      min_[node] += delta;
      max_[node] += delta;
      return;
    }
    const int mid = nl + (nr - nl) / 2;
    add(2 * node, nl, mid, lo, hi, delta);
    add(2 * node + 1, mid + 1, nr, lo, hi, delta);
    min_[node] = add_[node] + std::min(min_[2 * node], min_[2 * node + 1]);
    max_[node] = add_[node] + std::max(max_[2 * node], max_[2 * node + 1]);
  }
  int first(std::size_t node, int nl, int nr, int lo, int hi, int above, bool want_free) const {
    if (hi < nl || nr < lo) return -1;
    if (want_free ? above + min_[node] > 0 : above + max_[node] == 0) return -1;
    if (nl == nr) return nl;
    const int mid = nl + (nr - nl) / 2;
    const int in = above + add_[node];
    const int left = first(2 * node, nl, mid, lo, hi, in, want_free);
    return left >= 0 ? left : first(2 * node + 1, mid + 1, nr, lo, hi, in, want_free);
  }

  int n_;
  std::vector<int> add_, min_, max_;
};

// A maximal run of free elements [lo, hi] and its connected component (a union-find node).
struct Run {
  int lo, hi;
  std::uint32_t id;
};

class Components {
 public:
  std::uint32_t make() {
    parent_.push_back(static_cast<std::uint32_t>(parent_.size()));
    return parent_.back();
  }
  std::uint32_t find(std::uint32_t a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// The free runs of [lo, hi], in order.
void free_runs(const CoverCounts& cover, int lo, int hi, std::vector<Run>& out) {
  out.clear();
  for (int p = lo; p <= hi;) {
    const int a = cover.first(p, hi, true);
    if (a < 0) break;
    const int b = cover.first(a, hi, false);
    out.push_back({a, b < 0 ? hi : b - 1, 0});
    if (b < 0) break;
    p = b;
  }
}

}  // namespace

// A sweep in x over the slabs between consecutive box edges (clipped to the bounds). Inside a
// slab the boxes covering it do not change, so its free space is the slab times the free runs
// of y; on an edge line the free runs are those of the boxes touching the line, which lie
// inside free runs of both neighbouring slabs, and join the two runs they lie in. Connectivity
// is a union-find over the runs. A run whose elements no box starting or ending at a line
// touches (nor one next to them) stays the same run across the line: only the windows of y
// around the boxes of each line are recomputed, from a segment tree of cover counts, so the
// cost is O((n + R) log n) for n boxes and R runs created (R = O(n) for scattered boxes,
// O(n^2) at worst, e.g. tall thin boxes crossing many wide ones).
bool path_exists(const Box2& bounds, const std::vector<Box2>& boxes, const Vec2& start, const Vec2& goal) {
  if (!bounds.contains(start) || !bounds.contains(goal)) return false;
  if (point_in_boxes(start, boxes) || point_in_boxes(goal, boxes)) return false;
  if (!(bounds.lo[0] < bounds.hi[0]) || !(bounds.lo[1] < bounds.hi[1])) return false;  // degenerate

  // The boxes clipped to the bounds (a box touching them from outside keeps its contact).
  std::vector<Box2> clipped;
  clipped.reserve(boxes.size());
  for (const Box2& b : boxes) {
    Box2 c;
    bool empty = false;
    for (int a = 0; a < 2; ++a) {
      c.lo[a] = std::max(b.lo[a], bounds.lo[a]);
      c.hi[a] = std::min(b.hi[a], bounds.hi[a]);
      empty = empty || !(c.lo[a] <= c.hi[a]);
    }
    if (!empty) clipped.push_back(c);
  }
  std::vector<double> xs{bounds.lo[0], bounds.hi[0]}, ys{bounds.lo[1], bounds.hi[1]};
  for (const Box2& c : clipped) {
    xs.insert(xs.end(), {c.lo[0], c.hi[0]});
    ys.insert(ys.end(), {c.lo[1], c.hi[1]});
  }
  for (auto* v : {&xs, &ys}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  const YAxis axis(ys);
  const int elements = axis.elements();
  struct Span {
    int lo, hi;  // its elements in y
  };
  std::vector<Span> span(clipped.size());
  for (std::size_t i = 0; i < clipped.size(); ++i)
    span[i] = {axis.of_coordinate(clipped[i].lo[1]), axis.of_coordinate(clipped[i].hi[1])};
  // Boxes in order of their left and of their right edges.
  std::vector<std::uint32_t> by_lo(clipped.size()), by_hi(clipped.size());
  std::iota(by_lo.begin(), by_lo.end(), 0u);
  std::iota(by_hi.begin(), by_hi.end(), 0u);
  std::sort(by_lo.begin(), by_lo.end(), [&](auto a, auto b) { return clipped[a].lo[0] < clipped[b].lo[0]; });
  std::sort(by_hi.begin(), by_hi.end(), [&](auto a, auto b) { return clipped[a].hi[0] < clipped[b].hi[0]; });

  CoverCounts cover(elements);
  Components components;
  std::map<int, Run> runs;  // the free runs of the current slab, by first element
  const auto component_at = [&](int element) -> std::int64_t {
    auto it = runs.upper_bound(element);
    if (it == runs.begin()) return -1;
    --it;
    return it->second.hi >= element ? components.find(it->second.id) : -1;
  };
  std::int64_t start_component = -1, goal_component = -1;
  const Vec2* ends[2] = {&start, &goal};
  std::int64_t* found[2] = {&start_component, &goal_component};

  struct Window {
    int lo, hi;
    std::vector<Run> left, line, right;
  };
  std::vector<Window> windows;
  std::vector<Span> touched;
  std::size_t next_lo = 0, next_hi = 0;
  const std::size_t lines = xs.size();
  for (std::size_t i = 0; i < lines; ++i) {
    const double x = xs[i];
    // Start or goal on this line: the slab on its left holds it too (not on the first line).
    if (i > 0)
      for (int k = 0; k < 2; ++k)
        if ((*ends[k])[0] == x) *found[k] = component_at(axis.of_point((*ends[k])[1]));
    if (i + 1 == lines) break;

    const std::size_t lo_begin = next_lo, hi_begin = next_hi;
    while (next_lo < by_lo.size() && clipped[by_lo[next_lo]].lo[0] == x) ++next_lo;
    while (next_hi < by_hi.size() && clipped[by_hi[next_hi]].hi[0] == x) ++next_hi;
    // The elements whose cover changes at this line, with one element either side (a run next
    // to a box that ends grows into its elements), merged into windows with every run of the
    // left slab that meets them.
    touched.clear();
    const auto touch = [&](std::uint32_t b) {
      touched.push_back({std::max(0, span[b].lo - 1), std::min(elements - 1, span[b].hi + 1)});
    };
    for (std::size_t k = lo_begin; k < next_lo; ++k) touch(by_lo[k]);
    for (std::size_t k = hi_begin; k < next_hi; ++k) touch(by_hi[k]);
    if (i == 0) touched.push_back({0, elements - 1});  // the first slab: every run is new
    std::sort(touched.begin(), touched.end(), [](const Span& a, const Span& b) { return a.lo < b.lo; });
    windows.clear();
    for (std::size_t k = 0; k < touched.size();) {
      Window w{touched[k].lo, touched[k].hi, {}, {}, {}};
      ++k;
      auto it = runs.upper_bound(w.lo);
      if (it != runs.begin() && std::prev(it)->second.hi >= w.lo) {
        --it;
        w.lo = it->first;
      }
      for (;;) {
        for (; it != runs.end() && it->first <= w.hi; ++it) {
          w.left.push_back(it->second);
          w.hi = std::max(w.hi, it->second.hi);
        }
        if (k < touched.size() && touched[k].lo <= w.hi + 1) {
          w.hi = std::max(w.hi, touched[k].hi);
          ++k;
          continue;
        }
        break;
      }
      windows.push_back(std::move(w));
    }
    // On the line: the left slab's boxes and those starting here.
    for (std::size_t k = lo_begin; k < next_lo; ++k) cover.add(span[by_lo[k]].lo, span[by_lo[k]].hi, +1);
    for (Window& w : windows) free_runs(cover, w.lo, w.hi, w.line);
    // In the right slab: without those ending here (zero-width boxes start and end here).
    for (std::size_t k = hi_begin; k < next_hi; ++k) cover.add(span[by_hi[k]].lo, span[by_hi[k]].hi, -1);
    for (Window& w : windows) {
      free_runs(cover, w.lo, w.hi, w.right);
      for (Run& r : w.right) r.id = components.make();
      // Each free run of the line lies in one run of each slab: it joins them.
      std::size_t a = 0, b = 0;
      for (const Run& l : w.line) {
        while (a < w.left.size() && w.left[a].hi < l.lo) ++a;
        while (b < w.right.size() && w.right[b].hi < l.lo) ++b;
        if (a < w.left.size() && w.left[a].lo <= l.lo && b < w.right.size())
          components.join(w.left[a].id, w.right[b].id);
      }
      for (const Run& r : w.left) runs.erase(r.lo);
      for (const Run& r : w.right) runs.emplace(r.lo, r);
    }
    // Start or goal inside the slab right of this line (or on the first line).
    for (int k = 0; k < 2; ++k) {
      const double px = (*ends[k])[0];
      if ((x < px && px < xs[i + 1]) || (i == 0 && px == x))
        *found[k] = component_at(axis.of_point((*ends[k])[1]));
    }
  }
  if (start_component < 0 || goal_component < 0) return false;
  return components.find(static_cast<std::uint32_t>(start_component)) ==
         components.find(static_cast<std::uint32_t>(goal_component));
}

}  // namespace replan
