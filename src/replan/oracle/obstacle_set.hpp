#pragma once
// The obstacles of one bound (inner or outer) as the union of their convex polygons and of the
// frame outside the bounds, computed with Boost.Geometry. The union matters: two obstacles
// that share an edge (touching rectangles, a rectangle on the bounds' edge, two pieces of one
// rectangle) leave no passage between them, but a path along the shared edge would touch
// neither polygon's interior. After the union the shared edge is interior.
//
// A region is one polygon of the union: its first ring is the outer boundary, the others are
// holes. Rings are stored flat (vertices ring after ring, no repeated closing vertex); the
// obstacle's interior is on the left of every ring (outer rings counter-clockwise, holes
// clockwise). A pinch is a point where the union's boundary touches itself (two rectangles
// meeting at a corner only): no path may pass through it.
#include <cstdint>
#include <memory>
#include <vector>

#include "replan/geometry/box.hpp"
#include "replan/oracle/piece_polygons.hpp"

namespace replan::oracle {

struct ObstacleSet {
  struct Ring {
    std::uint32_t begin, end;  // vertex range in pts
    Box2 box;
  };
  struct Region {
    std::uint32_t ring_begin, ring_end;  // ring range; the first is the outer boundary
    Box2 box;
  };
  std::vector<Vec2> pts;
  std::vector<Ring> rings;
  std::vector<Region> regions;
  std::vector<Vec2> pinches;
  // False when Boost.Geometry rejected some group's union and its polygons were kept as they
  // are (still a correct obstacle set; only shared edges may then look passable).
  bool merged = true;
  double boundary_tolerance = 0.0;  // a point this close to a ring counts as on the boundary

  void clear();
  // +1 in the open interior of region r, 0 within boundary_tolerance of its boundary, -1 out.
  int classify(std::size_t r, const Vec2& p) const;
  // True when p lies in the open interior of region r (points within boundary_tolerance of
  // its boundary do not).
  bool in_interior(std::size_t r, const Vec2& p) const;
  // True when p lies in region r or within boundary_tolerance of it.
  bool touches(std::size_t r, const Vec2& p) const;
};

// Builds the union of `polygons` (convex, counter-clockwise) and of the frame around `bounds`,
// every union from scratch.
void build_obstacle_set(const std::vector<Polygon>& polygons, const Box2& bounds, ObstacleSet& out);

// The same obstacle set, reusing the unions of earlier builds. Within a query the refinement
// rounds change only a few polygons, and between the queries of a run the known pieces only
// grow (new pieces come last), so most groups of overlapping polygons start with the same
// polygons as a group of an earlier build. Each group is unioned in the same order as from
// scratch (its polygons by index, the frame last), and the union of its longest remembered
// prefix is taken from the cache: the result is identical to build_obstacle_set's, bit for
// bit. Unions not used for a while are dropped, so memory stays bounded over many queries.
class ObstacleSetBuilder {
 public:
  ObstacleSetBuilder();
  ~ObstacleSetBuilder();
  ObstacleSetBuilder(ObstacleSetBuilder&&) noexcept;
  ObstacleSetBuilder& operator=(ObstacleSetBuilder&&) noexcept;

  void build(const std::vector<Polygon>& polygons, const Box2& bounds, ObstacleSet& out);
  void clear();                // forgets every remembered union
  std::size_t cached() const;  // remembered unions

  struct Cache;  // defined in obstacle_set.cpp

 private:
  std::unique_ptr<Cache> cache_;
};

}  // namespace replan::oracle
