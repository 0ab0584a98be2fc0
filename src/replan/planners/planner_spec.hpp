#pragma once
// A planner as front ends see it: its name, the paper's name, a summary and every parameter
// with its default, range and meaning. The 2D catalog (catalog/planner_catalog.hpp) and the
// arm's (arm/arm_planners.hpp) both list planners this way.
#include <sstream>
#include <string>
#include <vector>

#include "replan/core/error.hpp"
#include "replan/planners/param_table.hpp"

namespace replan {

struct PlannerSpec {
  std::string name;          // command-line name, e.g. "rrt-connect-smoothed"
  std::string display_name;  // the paper's name, e.g. "RRT-Connect (smoothed)"
  std::string summary;
  std::vector<ParamSpec> params;
};

// Defaults overridden by `overrides`; throws replan::Error for an unknown parameter name or a
// value outside its range.
inline ParamValues resolve_params(const PlannerSpec& spec, const ParamValues& overrides) {
  ParamValues values;
  for (const auto& p : spec.params) values[p.name] = p.default_value;
  for (const auto& [name, value] : overrides) {
    const ParamSpec* found = nullptr;
    for (const auto& p : spec.params)
      if (p.name == name) found = &p;
    if (found == nullptr) {
      std::ostringstream known;
      for (const auto& p : spec.params) known << " " << p.name;
      throw Error("planner '" + spec.name + "': unknown parameter '" + name + "' (known:" +
                  known.str() + ")");
    }
    check_param_value(spec.name, *found, value);
    values[name] = value;
  }
  return values;
}

}  // namespace replan
