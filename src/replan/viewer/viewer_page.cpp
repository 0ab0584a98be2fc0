#include "replan/viewer/viewer_page.hpp"

#include <cstddef>
#include <string_view>

#include "replan/core/error.hpp"

#ifdef REPLAN_HAVE_VIEWER
// Defined in the source viewer/build.cjs generates (cmake/viewer.cmake): the page split at its
// title and trace, each segment a null-terminated list of chunks.
namespace replan::viewer_generated {
extern const char* const* const page_segments[3];
extern const std::size_t bundle_bytes;
}  // namespace replan::viewer_generated
#endif

namespace replan {
namespace {

#ifdef REPLAN_HAVE_VIEWER
void append_segment(std::string& out, int k) {
  for (const char* const* chunk = viewer_generated::page_segments[k]; *chunk != nullptr; ++chunk)
    out += *chunk;
}

void append_html_escaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
}

// JSON text safe inside <script>: '<' only occurs in JSON strings, where \u003c means the same.
void append_script_safe_json(std::string& out, std::string_view json) {
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
}
#endif  // only the page needs these

}  // namespace

bool viewer_available() {
#ifdef REPLAN_HAVE_VIEWER
  return true;
#else
  return false;
#endif
}

std::string viewer_html(const std::string& trace_json, const std::string& title) {
#ifdef REPLAN_HAVE_VIEWER
  std::string out;
  out.reserve(viewer_generated::bundle_bytes + trace_json.size() + title.size() + 8192);
  append_segment(out, 0);
  append_html_escaped(out, title);
  append_segment(out, 1);
  append_script_safe_json(out, trace_json);
  append_segment(out, 2);
  return out;
#else
  (void)trace_json;
  (void)title;
  throw Error(
      "replan was built without the viewer (it needs node and npm, which scripts/install-deps.sh "
      "installs): reconfigure with -DREPLAN_WITH_VIEWER=AUTO or ON and rebuild");
#endif
}

}  // namespace replan
