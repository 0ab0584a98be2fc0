#pragma once
// The arm-trace viewer: one self-contained HTML page (three.js and the viewer bundled at build
// time, see viewer/ and cmake/viewer.cmake) that replays a trace written by `replan arm demo
// --trace` in 3D. The page is compiled into the library, so nothing is read at run time and the
// page works offline.
#include <string>

#include <nlohmann/json.hpp>

namespace replan {

// True when replan was built with the viewer (REPLAN_WITH_VIEWER, needs node and npm).
bool viewer_available();

// The whole page: the viewer with `trace_json` embedded as
// <script type="application/json" id="replan-trace">. Every '<' of the trace is written as the
// JSON escape \u003c (a '<' can only appear inside a JSON string), so no trace can end the
// script element early; `title` is HTML-escaped. Throws replan::Error when replan was built
// without the viewer.
std::string viewer_html(const std::string& trace_json, const std::string& title);

// Checks everything the page draws of an arm trace (format "replan-arm-trace", version 1 when
// given; see src/replan/arm/arm_trace_json.hpp): robot.sphere_radii (and sphere_links), the
// static and moving obstacles' shapes, a non-empty frames array whose times ascend, with 3
// numbers per robot sphere, one 12-number pose per moving obstacle, plan_ee points and the
// optional cloud. The same checks as the page's (viewer/src/trace.js), in viewer_trace_check.cpp.
// Throws replan::Error naming `file` and the field.
void validate_arm_trace(const nlohmann::json& trace, const std::string& file);

}  // namespace replan
