// `replan arm view TRACE.json --out PAGE.html [--title TEXT]`: writes the self-contained viewer
// page (src/replan/viewer/viewer_page.hpp) for an arm trace; open it in any browser, offline.
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replan/cli/args.hpp"
#include "replan/cli/commands.hpp"
#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/json_parse.hpp"
#include "replan/viewer/trace_check.hpp"
#include "replan/viewer/viewer_page.hpp"

namespace replan::cli {
namespace {

const char* kArmViewHelp =
    "usage: replan arm view TRACE.json --out PAGE.html [--title TEXT]\n\n"
    "Writes one self-contained HTML page that replays an arm trace (replan arm demo --trace) in\n"
    "3D: the robot's collision spheres, the table and the moving obstacles, the planned path of\n"
    "the end effector, the cloud (toggle), a time slider, play/pause and speed. The page needs no\n"
    "network and no other file.\n\n"
    "options:\n"
    "  --out FILE     the page to write (required)\n"
    "  --title TEXT   the page's title (default: scenario, planner and seed of the trace)\n";

std::string default_title(const nlohmann::json& trace) {
  std::string title = "replan arm trace";
  auto text = [&](const char* key) -> std::string {
    const auto it = trace.find(key);
    if (it == trace.end()) return "";
    return it->is_string() ? it->get<std::string>() : it->dump();
  };
  if (const auto s = text("scenario"); !s.empty()) title += ": " + s;
  if (const auto p = text("planner"); !p.empty()) title += ", " + p;
  if (const auto s = text("seed"); !s.empty()) title += ", seed " + s;
  return title;
}

}  // namespace

int arm_view_command(const std::vector<std::string>& argv) {
  Args a("arm view", argv, {"out", "title"}, {"help"});
  if (a.has("help")) {
    std::cout << kArmViewHelp;
    return 0;
  }
  if (a.positional().size() != 1)
    throw Error("arm view: expects exactly one TRACE.json (see 'replan arm view --help')");
  const std::string file = a.positional()[0];
  const std::string out = a.require("out");
  if (!viewer_available())  // before reading: the page cannot be made anyway
    (void)viewer_html("", "");
  // One line naming the file, the line and the field of any JSON error (1e999, depth, syntax).
  const nlohmann::json trace =
      detail::parse_json(read_file(file), printable(file, 1000) + ": not valid JSON");
  validate_arm_trace(trace, file);
  const std::string title = a.get("title").value_or(default_title(trace));
  write_file_atomically(
      out, viewer_html(trace.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), title));
  std::cout << "wrote " << out << " (" << trace.at("frames").size() << " frames)\n";
  return 0;
}

}  // namespace replan::cli
