#pragma once
// The three built-in worlds of Sabbadini et al., in X = [-1, 1]^2. Every number that defines
// them is a named default here and in docs/worlds-and-sensing.md.
#include <cstdint>
#include <string>
#include <vector>

#include "replan/environments/world.hpp"

namespace replan {

struct RandomRectanglesParams {
  int count = 20;         // rectangles per world
  double min_side = 0.1;  // side lengths uniform in [min_side, max_side] per axis
  double max_side = 0.2;
  Vec2 start{-0.1, -0.1};
  Vec2 goal{0.4, 0.4};
  double sensor_range = 0.1;
  int max_draws = 100000;  // give up (error) after this many rejected draws
};

struct WallGapParams {
  double wall_thickness = 0.05;  // wall occupies |x| <= thickness / 2, full height of X
  double gap_width = 0.04;       // one gap, centred at y = 0
  Vec2 start{-0.15, 0.1};        // the start-goal line meets the wall 0.08 above the gap
  Vec2 goal{0.15, 0.1};
  double sensor_range = 0.075;
};

struct DoubleEnclosureParams {
  double outer_width = 0.25;  // each enclosure is an outer_width square
  double wall_thickness = 0.025;
  Vec2 start{-0.2, 0.0};  // centre of the left enclosure (open on its left side)
  Vec2 goal{0.2, 0.0};    // centre of the right enclosure (open on its right side)
  double sensor_range = 0.05;
};

// Draws rectangles placed uniformly inside X until start and goal are free and joined by a
// collision-free path (decided exactly). The world is identified by its seed.
World random_rectangles(std::uint64_t seed, const RandomRectanglesParams& p = {});
World wall_gap(const WallGapParams& p = {});
World double_enclosure(const DoubleEnclosureParams& p = {});

// Names accepted by make_builtin_world.
const std::vector<std::string>& builtin_world_names();
bool is_builtin_world(const std::string& name);
// A built-in world by name; world_seed is used by random-rectangles only.
World make_builtin_world(const std::string& name, std::uint64_t world_seed);

}  // namespace replan
