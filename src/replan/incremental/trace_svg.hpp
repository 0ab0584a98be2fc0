#pragma once
// A picture of one run, as SVG: the true obstacles (light), what was sensed (discs), the
// planned paths of every query (thin) and the global path the robot followed (thick).
#include <string>

#include "replan/environments/world.hpp"
#include "replan/incremental/simulation.hpp"

namespace replan {

std::string run_to_svg(const World& world, const RunRecord& run, const std::string& title);

}  // namespace replan
