#include "replan/environments/builtin_worlds.hpp"

#include <algorithm>

#include "replan/core/error.hpp"
#include "replan/core/random.hpp"
#include "replan/environments/free_space.hpp"

namespace replan {

namespace {

// An obstacle-free world in the default bounds.
World empty_world(const char* name, const Vec2& start, const Vec2& goal, double sensor_range) {
  World w;
  w.name = name;
  w.start = start;
  w.goal = goal;
  w.sensor_range = sensor_range;
  return w;
}

}  // namespace

World random_rectangles(std::uint64_t seed, const RandomRectanglesParams& p) {
  World w = empty_world("random-rectangles", p.start, p.goal, p.sensor_range);
  w.seed = seed;
  Rng rng(seed);
  std::vector<Box2> boxes;
  for (int draw = 0; draw < p.max_draws; ++draw) {
    boxes.clear();
    for (int k = 0; k < p.count; ++k) {
      const Vec2 size{rng.uniform(p.min_side, p.max_side), rng.uniform(p.min_side, p.max_side)};
      const Vec2 lo{rng.uniform(w.bounds.lo[0], w.bounds.hi[0] - size[0]),
                    rng.uniform(w.bounds.lo[1], w.bounds.hi[1] - size[1])};
      boxes.push_back({lo, lo + size});
    }
    if (path_exists(w.bounds, boxes, w.start, w.goal)) {
      for (const auto& b : boxes) w.obstacles.push_back({b, {}});
      return w;
    }
  }
  throw Error("random-rectangles: no valid world after " + std::to_string(p.max_draws) + " draws for seed " +
              std::to_string(seed));
}

World wall_gap(const WallGapParams& p) {
  World w = empty_world("wall-gap", p.start, p.goal, p.sensor_range);
  const double hx = p.wall_thickness / 2, hg = p.gap_width / 2;
  w.obstacles.push_back({{{-hx, w.bounds.lo[1]}, {hx, -hg}}, {}});
  w.obstacles.push_back({{{-hx, hg}, {hx, w.bounds.hi[1]}}, {}});
  return w;
}

World double_enclosure(const DoubleEnclosureParams& p) {
  World w = empty_world("double-enclosure", p.start, p.goal, p.sensor_range);
  const double h = p.outer_width / 2, t = p.wall_thickness;
  // An enclosure around c: top and bottom walls, and the closed side facing the other one.
  auto enclosure = [&](const Vec2& c, bool closed_side_right) {
    w.obstacles.push_back({{{c[0] - h, c[1] + h - t}, {c[0] + h, c[1] + h}}, {}});
    w.obstacles.push_back({{{c[0] - h, c[1] - h}, {c[0] + h, c[1] - h + t}}, {}});
    const double x0 = closed_side_right ? c[0] + h - t : c[0] - h;
    w.obstacles.push_back({{{x0, c[1] - h + t}, {x0 + t, c[1] + h - t}}, {}});
  };
  enclosure(p.start, p.start[0] < p.goal[0]);
  enclosure(p.goal, p.goal[0] < p.start[0]);
  return w;
}

const std::vector<std::string>& builtin_world_names() {
  static const std::vector<std::string> names{"wall-gap", "double-enclosure", "random-rectangles"};
  return names;
}

bool is_builtin_world(const std::string& name) {
  const auto& n = builtin_world_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

World make_builtin_world(const std::string& name, std::uint64_t world_seed) {
  if (name == "wall-gap") return wall_gap();
  if (name == "double-enclosure") return double_enclosure();
  if (name == "random-rectangles") return random_rectangles(world_seed);
  throw Error("unknown world '" + name + "'");
}

}  // namespace replan
