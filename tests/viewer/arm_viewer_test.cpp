// The arm-trace viewer page (replan::viewer_html) and `replan arm view`: the trace embedded so
// that no trace text can end its script element, the title escaped, the page self-contained,
// the command's errors naming the file and the field. (The page running in a browser is checked
// by tests/viewer/viewer_headless_chromium.py.)
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "replan/core/error.hpp"
#include "replan/viewer/trace_check.hpp"
#include "replan/viewer/trace_json.hpp"
#include "replan/viewer/viewer_page.hpp"

namespace {

using nlohmann::json;
using testing_cli::run_cli;
using testing_cli::run_cli_stderr;
using testing_cli::scratch_dir;

const std::string kTraceOpen = "<script type=\"application/json\" id=\"replan-trace\">";

// A valid two-sphere, two-frame trace.
json tiny_trace() {
  return json::parse(R"({"format": "replan-arm-trace", "version": 1, "scenario": "tiny",
    "robot": {"sphere_radii": [0.1, 0.05], "sphere_links": [0, 1], "link_names": ["a", "b"]},
    "static_obstacles": [], "obstacles": [],
    "frames": [{"t": 0.0, "spheres": [0,0,0.1, 0,0,0.3], "obstacles": [], "status": "moving", "plan_ee": []},
               {"t": 0.02, "spheres": [0,0,0.1, 0,0.1,0.3], "obstacles": [], "status": "reached", "plan_ee": []}]})");
}

std::string embedded_trace(const std::string& page) {
  const auto begin = page.find(kTraceOpen);
  EXPECT_NE(begin, std::string::npos);
  const auto start = begin + kTraceOpen.size();
  const auto end = page.find("</script>", start);
  EXPECT_NE(end, std::string::npos);
  return page.substr(start, end - start);
}

// Whether some tag opened by `open` (e.g. "<script") has `attribute` (" src") before its '>',
// ignoring case. (No std::regex: g++ 12 warns falsely inside it under the sanitizers.)
bool some_tag_has(std::string page, const std::string& open, const std::string& attribute) {
  for (char& c : page) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (auto at = page.find(open); at != std::string::npos; at = page.find(open, at + 1)) {
    const std::string tag = page.substr(at, page.find('>', at) - at);
    for (auto a = tag.find(attribute); a != std::string::npos; a = tag.find(attribute, a + 1)) {
      const auto next = tag.find_first_not_of(" \t\n", a + attribute.size());
      if (next != std::string::npos && tag[next] == '=') return true;
    }
  }
  return false;
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ArmViewer, WithoutTheViewerSaysHowToGetIt) {
  if (replan::viewer_available()) GTEST_SKIP() << "built with the viewer";
  try {
    (void)replan::viewer_html("{}", "t");
    FAIL() << "expected replan::Error";
  } catch (const replan::Error& e) {
    EXPECT_NE(std::string(e.what()).find("built without the viewer"), std::string::npos) << e.what();
  }
}

TEST(ArmViewer, TraceCannotBreakOutOfItsScriptElement) {
  if (!replan::viewer_available()) GTEST_SKIP() << "replan was built without the viewer (needs npm)";
  json trace = tiny_trace();
  trace["scenario"] = "</script><script>alert(1)</script><!-- </SCRIPT >";
  const std::string page = replan::viewer_html(trace.dump(), "t");
  const std::string embedded = embedded_trace(page);
  EXPECT_EQ(embedded.find('<'), std::string::npos) << "every '<' of the trace is escaped";
  EXPECT_EQ(json::parse(embedded), trace) << "the escaped text is the same JSON";
  EXPECT_EQ(page.find("alert(1)</script>"), std::string::npos);
  // Exactly one embedded trace, and the page ends as a page.
  EXPECT_EQ(page.find(kTraceOpen, page.find(kTraceOpen) + 1), std::string::npos);
  EXPECT_NE(page.rfind("</html>"), std::string::npos);
  EXPECT_GT(page.rfind("</html>"), page.size() - 20);
}

TEST(ArmViewer, TitleIsEscaped) {
  if (!replan::viewer_available()) GTEST_SKIP() << "replan was built without the viewer (needs npm)";
  const std::string page = replan::viewer_html(tiny_trace().dump(), "a<b>&\"c'</title>");
  EXPECT_NE(page.find("<title>a&lt;b&gt;&amp;&quot;c&#39;&lt;/title&gt;</title>"), std::string::npos);
}

TEST(ArmViewer, PageIsSelfContained) {
  if (!replan::viewer_available()) GTEST_SKIP() << "replan was built without the viewer (needs npm)";
  const std::string page = replan::viewer_html(tiny_trace().dump(), "t");
  EXPECT_GT(page.size(), 100000u) << "three.js is inlined";
  EXPECT_NE(page.find("id=\"viewer-errors\""), std::string::npos);
  // No external script, stylesheet or module: nothing is fetched.
  ASSERT_TRUE(some_tag_has("<p><SCRIPT type=x SRC = 'a.js'>", "<script", " src"));  // the check works
  EXPECT_FALSE(some_tag_has(page, "<script", " src"));
  EXPECT_FALSE(some_tag_has(page, "<link", " href"));
  EXPECT_EQ(page.find("type=\"module\""), std::string::npos);
}

TEST(ArmViewer, ValidateNamesFileAndField) {
  auto message = [](const json& t) {
    try {
      replan::validate_arm_trace(t, "x.json");
    } catch (const replan::Error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message(tiny_trace()), "(no error)");
  json t = tiny_trace();
  t["format"] = "replan-trace";
  EXPECT_NE(message(t).find("x.json: field 'format'"), std::string::npos) << message(t);
  t = tiny_trace();
  t.erase("frames");
  EXPECT_NE(message(t).find("x.json: field 'frames'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["frames"] = json::array();
  EXPECT_NE(message(t).find("field 'frames': empty"), std::string::npos) << message(t);
  t = tiny_trace();
  t["frames"][1]["spheres"].erase(0);
  EXPECT_NE(message(t).find("field 'frames[1].spheres'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["frames"][1]["t"] = -1.0;
  EXPECT_NE(message(t).find("field 'frames[1].t'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["version"] = 2;
  EXPECT_NE(message(t).find("field 'version'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["robot"].erase("sphere_radii");
  EXPECT_NE(message(t).find("field 'robot.sphere_radii'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["robot"]["sphere_links"] = json::array({0});
  EXPECT_NE(message(t).find("field 'robot.sphere_links'"), std::string::npos) << message(t);
  // What the page draws of obstacles: shapes, and one 12-number pose per obstacle and frame.
  t = tiny_trace();
  t["obstacles"] = json::parse(R"([{"name": "b", "shape": "box", "half_extents": [0.1, 0.1, 0.1]}])");
  EXPECT_NE(message(t).find("field 'frames[0].obstacles'"), std::string::npos) << message(t);
  for (auto& f : t["frames"]) f["obstacles"] = json::parse("[[0,0,0, 1,0,0, 0,1,0, 0,0,1]]");
  EXPECT_EQ(message(t), "(no error)");
  t["frames"][1]["obstacles"][0].erase(11);
  EXPECT_NE(message(t).find("field 'frames[1].obstacles[0]'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["obstacles"] = json::parse(R"([{"name": "c", "shape": "cone", "radius": 0.1}])");
  EXPECT_NE(message(t).find("field 'obstacles[0].shape'"), std::string::npos) << message(t);
  t["obstacles"] = json::parse(R"([{"name": "c", "shape": "cylinder", "radius": 0.1}])");
  EXPECT_NE(message(t).find("field 'obstacles[0].half_height'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["static_obstacles"] =
      json::parse(R"([{"shape": "box", "half_extents": [1, 1, 0.02], "centre": [0, 0]}])");
  EXPECT_NE(message(t).find("field 'static_obstacles[0].centre'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["frames"][0]["plan_ee"] = json::parse("[[0, 0]]");
  EXPECT_NE(message(t).find("field 'frames[0].plan_ee[0]'"), std::string::npos) << message(t);
  t = tiny_trace();
  t["frames"][0]["cloud"] = json::parse("[0, 0, 0, 1]");
  EXPECT_NE(message(t).find("field 'frames[0].cloud'"), std::string::npos) << message(t);
  t["frames"][0]["cloud"] = json::parse("[0, 0, \"x\"]");
  EXPECT_NE(message(t).find("field 'frames[0].cloud[2]'"), std::string::npos) << message(t);
}

// The fixture the headless browser test uses is a valid trace.
TEST(ArmViewer, SmallTraceFixtureIsValid) {
  const std::string file = std::string(REPLAN_SOURCE_DIR) + "/tests/data/arm_trace_small.json";
  std::ifstream in(file);
  ASSERT_TRUE(in) << file;
  EXPECT_NO_THROW(replan::validate_arm_trace(json::parse(in), file));
}

TEST(ArmViewerCli, WritesThePage) {
  if (!replan::viewer_available()) GTEST_SKIP() << "replan was built without the viewer (needs npm)";
  const auto dir = scratch_dir();
  write(dir / "trace.json", tiny_trace().dump());
  const auto page = dir / "page.html";
  const auto r = run_cli("arm view '" + (dir / "trace.json").string() + "' --out '" + page.string() + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string text = slurp(page);
  EXPECT_EQ(json::parse(embedded_trace(text)), tiny_trace());
  EXPECT_NE(text.find("<title>replan arm trace: tiny</title>"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ArmViewerCli, ErrorsNameFileAndFieldAndExit2) {
  const auto dir = scratch_dir();
  const auto out = dir / "page.html";
  auto view = [&](const std::string& name, const std::string& text) {
    write(dir / name, text);
    return run_cli_stderr("arm view '" + (dir / name).string() + "' --out '" + out.string() + "'");
  };
  if (!replan::viewer_available()) {
    const auto r = view("ok.json", tiny_trace().dump());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("built without the viewer"), std::string::npos) << r.out;
    std::filesystem::remove_all(dir);
    return;
  }
  json t = tiny_trace();
  t["format"] = "something-else";
  auto r = view("bad_format.json", t.dump());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("bad_format.json: field 'format'"), std::string::npos) << r.out;
  t = tiny_trace();
  t.erase("frames");
  r = view("no_frames.json", t.dump());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("no_frames.json: field 'frames'"), std::string::npos) << r.out;
  r = view("broken.json", "{\"format\": ");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("broken.json: not valid JSON"), std::string::npos) << r.out;
  r = run_cli_stderr("arm view '" + (dir / "missing.json").string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("missing.json"), std::string::npos) << r.out;
  r = run_cli_stderr("arm view '" + (dir / "bad_format.json").string() + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--out"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out)) << "no page is written on an error";
  std::filesystem::remove_all(dir);
}

// The recorded parameters come from the replanning parameter table: every field, as its type.
TEST(ArmTraceJson, ParamsRecordEveryReplanningParameter) {
  replan::ArmReplanningParams p;
  p.record_cloud = true;
  p.control_period = 0.03;
  const json j = replan::arm_params_json(p);
  for (const replan::ParamSpec& spec : replan::replanning_param_specs()) {
    ASSERT_TRUE(j.contains(spec.name)) << spec.name;
    if (spec.type == replan::ParamType::boolean) {
      EXPECT_TRUE(j[spec.name].is_boolean()) << spec.name;
    }
  }
  EXPECT_EQ(j["record_cloud"], true);
  EXPECT_DOUBLE_EQ(j["control_period"].get<double>(), 0.03);
  EXPECT_EQ(j["planner"], p.planner);
}

}  // namespace
