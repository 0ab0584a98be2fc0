#pragma once
// A 2D research world: bounds, axis-aligned rectangular obstacles (optionally moving at
// constant velocity), a start, a goal and the robot's sensor range.
#include <limits>
#include <string>
#include <vector>

#include "replan/geometry/box.hpp"

namespace replan {

struct Obstacle {
  Box2 box;         // position at time 0
  Vec2 velocity{};  // constant velocity (units per second of robot time); zero = static

  bool is_static() const { return velocity[0] == 0.0 && velocity[1] == 0.0; }
  Box2 at(double time) const { return is_static() ? box : box.translated(velocity * time); }
};

struct World {
  std::string name;
  Box2 bounds{{-1.0, -1.0}, {1.0, 1.0}};
  std::vector<Obstacle> obstacles;
  Vec2 start{};
  Vec2 goal{};
  double sensor_range = 0.1;
  std::uint64_t seed = 0;  // generator seed for generated worlds (0 for fixed ones)

  bool is_static() const {
    for (const auto& o : obstacles)
      if (!o.is_static()) return false;
    return true;
  }
  // Obstacle boxes at a given time.
  std::vector<Box2> boxes_at(double time) const {
    std::vector<Box2> out;
    out.reserve(obstacles.size());
    for (const auto& o : obstacles) out.push_back(o.at(time));
    return out;
  }
};

}  // namespace replan
