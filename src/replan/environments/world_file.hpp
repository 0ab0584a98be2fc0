#pragma once
// Worlds as TOML files. Format (every key but `rectangles`, `name` and `velocity` required):
//
//   name = "my-world"
//   bounds = { lo = [-1.0, -1.0], hi = [1.0, 1.0] }
//   start = [-0.1, -0.1]
//   goal = [0.4, 0.4]
//   sensor_range = 0.1
//   [[rectangles]]                # one table per axis-aligned rectangle
//   lo = [0.0, 0.0]
//   hi = [0.1, 0.2]
//   velocity = [0.0, 0.0]         # optional, units per second of robot time
//
// Loading validates everything and throws replan::Error naming the file, the field and the
// problem: unknown keys, wrong types, empty rectangles, start or goal outside the bounds or
// inside an obstacle, and a goal that no collision-free path reaches.
#include <string>

#include "replan/environments/world.hpp"

namespace replan {

World load_world_file(const std::string& path);
World parse_world_toml(const std::string& text, const std::string& source_name);
std::string world_to_toml(const World& world);

// Checks a world's consistency (used for files and generated worlds alike). Errors read
// "<context>: field '<field>': <problem>", e.g. context "world file 'my.toml'".
void validate_world(const World& world, const std::string& context);

}  // namespace replan
