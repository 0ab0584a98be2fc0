#include "replan/environments/world_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "replan/core/atomic_file.hpp"
#include "replan/core/error.hpp"
#include "replan/core/internal/toml_parse.hpp"
#include "replan/environments/free_space.hpp"

namespace replan {

namespace {

struct Reader {
  std::string source;

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error("world file '" + printable(source, 1000) + "': field '" + printable(field) + "': " + problem);
  }

  double number(const toml::node* n, const std::string& field) const {
    if (n == nullptr) fail(field, "missing");
    if (auto v = n->value<double>()) {
      if (!std::isfinite(*v)) fail(field, "must be a finite number");
      return *v;
    }
    fail(field, "must be a number");
  }

  Vec2 point(const toml::node* n, const std::string& field) const {
    if (n == nullptr) fail(field, "missing");
    const toml::array* a = n->as_array();
    if (a == nullptr || a->size() != 2) fail(field, "must be an array of two numbers [x, y]");
    return {number(a->get(0), field + "[0]"), number(a->get(1), field + "[1]")};
  }

  void only_keys(const toml::table& t, const std::set<std::string>& allowed, const std::string& where) const {
    for (const auto& [k, v] : t) {
      (void)v;
      if (!allowed.count(std::string(k.str())))
        fail(where.empty() ? std::string(k.str()) : where + "." + std::string(k.str()), "unknown key");
    }
  }

  Box2 box(const toml::node* n, const std::string& field, const std::set<std::string>& keys) const {
    if (n == nullptr) fail(field, "missing");
    const toml::table* t = n->as_table();
    if (t == nullptr) fail(field, "must be a table with 'lo' and 'hi'");
    only_keys(*t, keys, field);
    Box2 b{point(t->get("lo"), field + ".lo"), point(t->get("hi"), field + ".hi")};
    if (!(b.lo[0] < b.hi[0] && b.lo[1] < b.hi[1]))
      fail(field, "'hi' must exceed 'lo' on both axes (empty or inverted rectangle)");
    return b;
  }
};

// The shortest decimal that reads back as exactly v.
std::string fmt(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep TOML floats floats
  return s;
}
// A TOML basic string: quotes, backslashes and control characters escaped.
std::string quoted(const std::string& text) {
  std::string s = "\"";
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      s += '\\';
      s += ch;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      s += buf;
    } else {
      s += ch;
    }
  }
  return s + "\"";
}

// A number for an error message: "1e+154", "0.5", "nan".
std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string fmt(const Vec2& p) {
  std::string s = "[";  // appended piecewise: g++ 12 warns falsely on a + chain here
  s.append(fmt(p[0])).append(", ").append(fmt(p[1])).append("]");
  return s;
}

}  // namespace

void validate_world(const World& w, const std::string& context) {
  auto fail = [&](const std::string& field, const std::string& problem) {
    throw Error(context + ": field '" + printable(field) + "': " + problem);
  };
  auto coordinate = [&](double v, const std::string& field) {
    if (!(std::abs(v) <= kWorldMaxCoordinate))  // also NaN
      fail(field, "must be in [-" + fmt_g(kWorldMaxCoordinate) + ", " + fmt_g(kWorldMaxCoordinate) +
                      "] (got " + fmt_g(v) + "): the scale of a world's coordinates");
  };
  auto point = [&](const Vec2& p, const std::string& field) {
    coordinate(p[0], field + "[0]");
    coordinate(p[1], field + "[1]");
  };
  // A rectangle's corners, and its extent of at least kWorldMinExtent on both axes.
  auto box = [&](const Box2& b, const std::string& field) {
    point(b.lo, field + ".lo");
    point(b.hi, field + ".hi");
    if (!(b.lo[0] < b.hi[0] && b.lo[1] < b.hi[1]))
      fail(field, "'hi' must exceed 'lo' on both axes (empty or inverted rectangle)");
    for (int a = 0; a < 2; ++a)
      if (!(b.hi[a] - b.lo[a] >= kWorldMinExtent))
        fail(field, "must extend at least " + fmt_g(kWorldMinExtent) + " on axis " + std::to_string(a) +
                        " (got " + fmt_g(b.hi[a] - b.lo[a]) + "): the scale of a world's lengths");
  };
  box(w.bounds, "bounds");
  if (!(w.sensor_range >= kWorldMinSensorRange && w.sensor_range <= kWorldMaxSensorRange))
    fail("sensor_range", "must be a positive number in [" + fmt_g(kWorldMinSensorRange) + ", " +
                             fmt_g(kWorldMaxSensorRange) + "] (got " + fmt_g(w.sensor_range) + ")");
  point(w.start, "start");
  point(w.goal, "goal");
  if (!w.bounds.contains(w.start)) fail("start", "outside the bounds");
  if (!w.bounds.contains(w.goal)) fail("goal", "outside the bounds");
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const std::string f = "rectangles[" + std::to_string(i) + "]";
    const Obstacle& o = w.obstacles[i];
    box(o.box, f);
    for (int a = 0; a < 2; ++a)
      if (!(std::abs(o.velocity[a]) <= kWorldMaxSpeed))
        fail(f + ".velocity[" + std::to_string(a) + "]", "must be in [-" + fmt_g(kWorldMaxSpeed) + ", " +
                                                             fmt_g(kWorldMaxSpeed) + "] (got " +
                                                             fmt_g(o.velocity[a]) + ")");
    if (o.box.contains(w.start)) fail("start", "inside " + f + " (obstacles are closed)");
    if (o.box.contains(w.goal)) fail("goal", "inside " + f + " (obstacles are closed)");
  }
  if (!path_exists(w.bounds, w.boxes_at(0.0), w.start, w.goal))
    fail("goal", "unreachable: no collision-free path joins start and goal");
}

World parse_world_toml(const std::string& text, const std::string& source) {
  Reader r{source};
  const toml::table root = detail::parse_toml(text, source, "world file");
  r.only_keys(root, {"name", "bounds", "start", "goal", "sensor_range", "rectangles"}, "");
  World w;
  w.name = std::filesystem::path(source).stem().string();
  if (const toml::node* n = root.get("name")) {
    if (!n->is_string()) r.fail("name", "must be a string");
    w.name = n->value<std::string>().value();
  }
  w.bounds = r.box(root.get("bounds"), "bounds", {"lo", "hi"});
  w.start = r.point(root.get("start"), "start");
  w.goal = r.point(root.get("goal"), "goal");
  w.sensor_range = r.number(root.get("sensor_range"), "sensor_range");
  if (const toml::node* n = root.get("rectangles")) {
    const toml::array* a = n->as_array();
    if (a == nullptr) r.fail("rectangles", "must be an array of tables ([[rectangles]])");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const std::string f = "rectangles[" + std::to_string(i) + "]";
      Obstacle o{r.box(a->get(i), f, {"lo", "hi", "velocity"}), {}};
      if (const toml::node* v = a->get(i)->as_table()->get("velocity"))
        o.velocity = r.point(v, f + ".velocity");
      w.obstacles.push_back(o);
    }
  }
  validate_world(w, "world file '" + printable(source, 1000) + "'");
  return w;
}

World load_world_file(const std::string& path) { return parse_world_toml(read_file(path), path); }

std::string world_to_toml(const World& w) {
  std::ostringstream s;
  s << "# replan world file (see README: World files)\n";
  s << "name = " << quoted(w.name) << "\n";
  s << "bounds = { lo = " << fmt(w.bounds.lo) << ", hi = " << fmt(w.bounds.hi) << " }\n";
  s << "start = " << fmt(w.start) << "\n";
  s << "goal = " << fmt(w.goal) << "\n";
  s << "sensor_range = " << fmt(w.sensor_range) << "\n";
  for (const auto& o : w.obstacles) {
    s << "\n[[rectangles]]\nlo = " << fmt(o.box.lo) << "\nhi = " << fmt(o.box.hi) << "\n";
    if (!o.is_static()) s << "velocity = " << fmt(o.velocity) << "\n";
  }
  return s.str();
}

}  // namespace replan
