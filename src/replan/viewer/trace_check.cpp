// validate_arm_trace (trace_check.hpp): the same checks as the page's checkTrace
// (viewer/src/trace.js), so that `replan arm view` refuses, with the file and the field, every
// trace the page would refuse, instead of writing a page that only shows an error.
#include <cmath>
#include <cstddef>
#include <string>

#include "replan/core/error.hpp"
#include "replan/viewer/trace_check.hpp"

namespace replan {
namespace {

using nlohmann::json;

class TraceCheck {
 public:
  explicit TraceCheck(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(file_ + ": field '" + field + "': " + problem);
  }

  // An array of finite numbers; of `length` entries unless length < 0.
  const json& numbers(const json& v, const std::string& field, long length = -1) const {
    if (!v.is_array()) fail(field, "expected an array of numbers");
    if (length >= 0 && v.size() != static_cast<std::size_t>(length))
      fail(field, std::to_string(v.size()) + " numbers, expected " + std::to_string(length));
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
        fail(field + "[" + std::to_string(i) + "]", "not a finite number");
    return v;
  }

  void positive(const json& o, const char* key, const std::string& field) const {
    const auto it = o.find(key);
    if (it == o.end() || !it->is_number() || !(it->get<double>() > 0.0))
      fail(field + "." + key, "missing or not a positive number");
  }

  void shape(const json& o, const std::string& field) const {
    if (!o.is_object()) fail(field, "expected an object");
    const auto s = o.find("shape");
    const std::string name = s != o.end() && s->is_string() ? s->get<std::string>() : "";
    if (name == "box") {
      numbers(o.contains("half_extents") ? o.at("half_extents") : json(), field + ".half_extents", 3);
    } else if (name == "sphere") {
      positive(o, "radius", field);
    } else if (name == "cylinder") {
      positive(o, "radius", field);
      positive(o, "half_height", field);
    } else {
      fail(field + ".shape", "expected \"box\", \"sphere\" or \"cylinder\"" +
                                 (s == o.end() ? std::string(", missing") : ", got " + s->dump()));
    }
  }

  // Arrays the viewer can leave out; a present one must be an array.
  static const json& optional_array(const json& o, const char* key) {
    static const json empty = json::array();
    const auto it = o.find(key);
    return it == o.end() ? empty : *it;
  }

 private:
  std::string file_;
};

void check_frame(const TraceCheck& c, const json& f, const std::string& name, std::size_t spheres,
                 std::size_t obstacles) {
  c.numbers(f.contains("spheres") ? f.at("spheres") : json(), name + ".spheres",
            static_cast<long>(3 * spheres));
  const json& poses = TraceCheck::optional_array(f, "obstacles");
  if (!poses.is_array() || poses.size() != obstacles)
    c.fail(name + ".obstacles", "expected one pose per obstacle (" + std::to_string(obstacles) + ")");
  for (std::size_t j = 0; j < poses.size(); ++j)  // centre, then the rotation row by row
    c.numbers(poses[j], name + ".obstacles[" + std::to_string(j) + "]", 12);
  const json& plan = TraceCheck::optional_array(f, "plan_ee");
  if (!plan.is_array()) c.fail(name + ".plan_ee", "expected an array of points");
  for (std::size_t j = 0; j < plan.size(); ++j)
    c.numbers(plan[j], name + ".plan_ee[" + std::to_string(j) + "]", 3);
  if (f.contains("cloud") && c.numbers(f.at("cloud"), name + ".cloud").size() % 3 != 0)
    c.fail(name + ".cloud", "expected x, y, z per point (a multiple of 3 numbers)");
}

}  // namespace

void validate_arm_trace(const json& trace, const std::string& file) {
  const TraceCheck c(file);
  if (!trace.is_object()) throw Error(file + ": expected a JSON object (a replan arm trace)");
  const auto format = trace.find("format");
  if (format == trace.end() || !format->is_string() || *format != "replan-arm-trace")
    c.fail("format", "expected \"replan-arm-trace\"" +
                         (format == trace.end() ? std::string(", missing") : ", got " + format->dump()));
  const auto version = trace.find("version");
  if (version != trace.end() && *version != 1)
    c.fail("version", "this viewer reads version 1, got " + version->dump());
  const auto robot = trace.find("robot");
  if (robot == trace.end() || !robot->is_object()) c.fail("robot", "missing or not an object");
  const std::size_t spheres =
      c.numbers(robot->contains("sphere_radii") ? robot->at("sphere_radii") : json(), "robot.sphere_radii")
          .size();
  if (robot->contains("sphere_links"))
    c.numbers(robot->at("sphere_links"), "robot.sphere_links", static_cast<long>(spheres));

  const json& statics = TraceCheck::optional_array(trace, "static_obstacles");
  if (!statics.is_array()) c.fail("static_obstacles", "expected an array");
  for (std::size_t i = 0; i < statics.size(); ++i) {
    const std::string name = "static_obstacles[" + std::to_string(i) + "]";
    c.shape(statics[i], name);
    c.numbers(statics[i].value("centre", json()), name + ".centre", 3);
    c.numbers(statics[i].value("rotation", json()), name + ".rotation", 9);
  }
  const json& moving = TraceCheck::optional_array(trace, "obstacles");
  if (!moving.is_array()) c.fail("obstacles", "expected an array");
  for (std::size_t i = 0; i < moving.size(); ++i) c.shape(moving[i], "obstacles[" + std::to_string(i) + "]");

  const auto frames = trace.find("frames");
  if (frames == trace.end() || !frames->is_array()) c.fail("frames", "missing or not an array");
  if (frames->empty()) c.fail("frames", "empty: nothing to show");
  double last_t = 0.0;
  for (std::size_t k = 0; k < frames->size(); ++k) {
    const json& f = (*frames)[k];
    const std::string name = "frames[" + std::to_string(k) + "]";
    if (!f.is_object() || !f.contains("t") || !f.at("t").is_number() ||
        !std::isfinite(f.at("t").get<double>()))
      c.fail(name + ".t", "missing or not a finite number");
    const double t = f.at("t").get<double>();
    if (k > 0 && !(t >= last_t))
      c.fail(name + ".t",
             "times must ascend (" + std::to_string(t) + " after " + std::to_string(last_t) + ")");
    last_t = t;
    check_frame(c, f, name, spheres, moving.size());
  }
}

}  // namespace replan
