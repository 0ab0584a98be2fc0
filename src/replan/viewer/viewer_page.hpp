#pragma once
// The arm-trace viewer: one self-contained HTML page (three.js and the viewer bundled at build
// time, see viewer/ and cmake/viewer.cmake) that replays a trace written by `replan arm demo
// --trace` in 3D. The page is compiled into the library, so nothing is read at run time and the
// page works offline.
#include <string>

namespace replan {

// True when replan was built with the viewer (REPLAN_WITH_VIEWER, needs node and npm).
bool viewer_available();

// The whole page: the viewer with `trace_json` embedded as
// <script type="application/json" id="replan-trace">. Every '<' of the trace is written as the
// JSON escape \u003c (a '<' can only appear inside a JSON string), so no trace can end the
// script element early; `title` is HTML-escaped. Throws replan::Error when replan was built
// without the viewer.
std::string viewer_html(const std::string& trace_json, const std::string& title);

}  // namespace replan
