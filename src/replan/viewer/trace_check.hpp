#pragma once
// The arm-trace format's checker: what `replan arm view` accepts before it builds the page.
#include <string>

#include <nlohmann/json.hpp>

namespace replan {

// Checks everything the page draws of an arm trace (format "replan-arm-trace", version 1 when
// given; see viewer/trace_json.hpp): robot.sphere_radii (and sphere_links), the
// static and moving obstacles' shapes, a non-empty frames array whose times ascend, with 3
// numbers per robot sphere, one 12-number pose per moving obstacle, plan_ee points and the
// optional cloud. The same checks as the page's (viewer/src/trace.js), in trace_check.cpp.
// Throws replan::Error naming `file` and the field.
void validate_arm_trace(const nlohmann::json& trace, const std::string& file);

}  // namespace replan
