// Worlds (built-in, files, numpy arrays), the sensed view and the exact-optimum oracle.
#include <cmath>

#include "bindings.hpp"
#include "common.hpp"
#include "replan/environments/builtin_worlds.hpp"
#include "replan/environments/world_file.hpp"
#include "replan/oracle/oracle.hpp"

namespace replan::python {

namespace {

Array rectangles_array(const World& w, double time) {
  Array out({static_cast<py::ssize_t>(w.obstacles.size()), static_cast<py::ssize_t>(4)});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    const Box2 b = w.obstacles[i].at(time);
    d[4 * i] = b.lo[0];
    d[4 * i + 1] = b.lo[1];
    d[4 * i + 2] = b.hi[0];
    d[4 * i + 3] = b.hi[1];
  }
  return out;
}

Box2 bounds_of(const py::handle& obj) {
  Array a = to_array(obj, "bounds");
  if (a.size() != 4 || !(a.ndim() == 1 || (a.ndim() == 2 && a.shape(0) == 2)))
    throw py::value_error(
        "argument 'bounds': expected ((lo_x, lo_y), (hi_x, hi_y)) or (lo_x, lo_y, hi_x, hi_y)");
  const double* d = a.data();
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(d[i])) throw py::value_error("argument 'bounds': every value must be finite");
  if (!(d[0] < d[2] && d[1] < d[3]))
    throw py::value_error("argument 'bounds': lo must be below hi on both axes, got ((" +
                          std::to_string(d[0]) + ", " + std::to_string(d[1]) + "), (" + std::to_string(d[2]) +
                          ", " + std::to_string(d[3]) + "))");
  return {{d[0], d[1]}, {d[2], d[3]}};
}

World world_from_arrays(const py::handle& rectangles, const py::handle& start, const py::handle& goal,
                        double sensor_range, const py::handle& bounds, const std::string& name,
                        const py::handle& velocities) {
  World w;
  w.name = name;
  w.bounds = bounds_of(bounds);
  w.start = point<2>(start, "start");
  w.goal = point<2>(goal, "goal");
  w.sensor_range = sensor_range;
  Array r = rows(rectangles, "rectangles", 4);
  const double* d = r.data();
  std::optional<Array> v;
  if (!velocities.is_none()) {
    v = rows(velocities, "velocities", 2);
    if (v->shape(0) != r.shape(0))
      throw py::value_error("argument 'velocities': expected one row per rectangle (" +
                            std::to_string(r.shape(0)) + "), got " + std::to_string(v->shape(0)));
  }
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    Obstacle o;
    o.box = {{d[4 * i], d[4 * i + 1]}, {d[4 * i + 2], d[4 * i + 3]}};
    if (v) o.velocity = {v->data()[2 * i], v->data()[2 * i + 1]};
    w.obstacles.push_back(o);
  }
  validate_world(w, "world from arrays");
  return w;
}

py::object oracle_result(const OracleResult& r) {
  py::dict d;
  d["status"] = std::string(to_string(r.status));
  d["lower"] = r.lower;
  d["upper"] = r.upper;
  d["path"] = path_array<2>(r.path);
  d["refinements"] = r.refinements;
  d["relative_gap"] = r.relative_gap();
  d["reachable"] = r.reachable();
  return py::module_::import("types").attr("SimpleNamespace")(**d);
}

OracleOptions oracle_options(double tolerance, double clearance, int max_refinements) {
  OracleOptions o;
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
    throw py::value_error("argument 'tolerance': must be a finite number > 0");
  if (!(clearance > 0.0) || !std::isfinite(clearance))
    throw py::value_error("argument 'clearance': must be a finite number > 0");
  if (max_refinements < 0) throw py::value_error("argument 'max_refinements': must be >= 0");
  o.tolerance = tolerance;
  o.clearance = clearance;
  o.max_refinements = max_refinements;
  return o;
}

}  // namespace

void bind_worlds(py::module_& m) {
  py::class_<World>(m, "World", R"(A 2D research world: bounds, axis-aligned rectangles (optionally moving at
constant velocity), a start, a goal and the robot's sensor range. Lengths in world units.)")
      .def_static(
          "builtin",
          [](const std::string& name, std::uint64_t seed) { return make_builtin_world(name, seed); },
          py::arg("name"), py::arg("seed") = 1,
          "A built-in world by name (builtin_world_names()); `seed` picks the random-rectangles world.")
      .def_static(
          "from_file", [](const py::handle& path) { return load_world_file(path_text(path, "path")); },
          py::arg("path"), "A world file (TOML; docs/worlds-and-sensing.md).")
      .def_static("from_toml", &parse_world_toml, py::arg("text"), py::arg("source") = "<string>",
                  "A world from world-file TOML text; `source` names it in error messages.")
      .def_static("from_arrays", &world_from_arrays, py::arg("rectangles"), py::arg("start"), py::arg("goal"),
                  py::arg("sensor_range"),
                  py::arg("bounds") = py::make_tuple(py::make_tuple(-1.0, -1.0), py::make_tuple(1.0, 1.0)),
                  py::arg("name") = "array-world", py::arg("velocities") = py::none(),
                  R"(A world from numpy arrays: rectangles (n, 4) as [lo_x, lo_y, hi_x, hi_y], start and
goal (2,), sensor_range, bounds ((lo_x, lo_y), (hi_x, hi_y)) and optional velocities (n, 2) in
units per second. Checked like a world file (ValueError naming the field).)")
      .def("to_toml", &world_to_toml, "The world as world-file TOML (World.from_toml reads it back).")
      .def_readonly("name", &World::name)
      .def_property_readonly(
          "bounds",
          [](const World& w) {
            Array a({2, 2});
            double* d = a.mutable_data();
            d[0] = w.bounds.lo[0], d[1] = w.bounds.lo[1], d[2] = w.bounds.hi[0], d[3] = w.bounds.hi[1];
            return a;
          },
          "((lo_x, lo_y), (hi_x, hi_y)) as a (2, 2) array.")
      .def_property_readonly("start", [](const World& w) { return vec_array<2>(w.start); })
      .def_property_readonly("goal", [](const World& w) { return vec_array<2>(w.goal); })
      .def_readonly("sensor_range", &World::sensor_range)
      .def_readonly("seed", &World::seed, "The generator seed of a generated world (0 for fixed ones).")
      .def_property_readonly(
          "rectangles", [](const World& w) { return rectangles_array(w, 0.0); },
          "The rectangles at time 0, (n, 4): [lo_x, lo_y, hi_x, hi_y].")
      .def_property_readonly("velocities",
                             [](const World& w) {
                               Path<2> v;
                               for (const auto& o : w.obstacles) v.push_back(o.velocity);
                               return path_array<2>(v);
                             })
      .def("rectangles_at", &rectangles_array, py::arg("time"),
           "The rectangles at robot time `time` (s), (n, 4).")
      .def_property_readonly("is_static", &World::is_static)
      .def("__repr__", [](const World& w) {
        return "<replan.World '" + w.name + "': " + std::to_string(w.obstacles.size()) + " rectangles>";
      });
  m.def("builtin_world_names", &builtin_world_names, "The names World.builtin accepts.");

  py::class_<SensedView>(m, "SensedView", R"(What the robot knows: the obstacles intersected with the union of
its sensed discs. Unsensed space is free, everything outside the bounds invalid, obstacles closed.
Every check is the exact one the planners use.)")
      .def(py::init([](const py::handle& bounds) { return SensedView(bounds_of(bounds)); }),
           py::arg("bounds") = py::make_tuple(py::make_tuple(-1.0, -1.0), py::make_tuple(1.0, 1.0)))
      .def_static(
          "of_world", [](const World& w) { return SensedView(w.bounds); }, py::arg("world"),
          "An empty view with the world's bounds.")
      .def_static("full_knowledge", &full_knowledge_view, py::arg("world"),
                  "Every rectangle of the world known whole (at time 0).")
      .def("clear", &SensedView::clear)
      .def(
          "sense",
          [](SensedView& v, const World& w, const py::handle& centre, double radius, double time) {
            if (!(radius >= 0.0) || !std::isfinite(radius))
              throw py::value_error("argument 'radius': must be a finite number >= 0");
            v.sense(w.boxes_at(time), Disc{point<2>(centre, "centre"), radius});
          },
          py::arg("world"), py::arg("centre"), py::arg("radius"), py::arg("time") = 0.0,
          "Senses the world's rectangles (where they are at `time`) within the disc (centre, radius).")
      .def(
          "add",
          [](SensedView& v, const py::handle& rect, const py::handle& centre, double radius) {
            const std::vector<double> r = values(rect, "rect", 4);
            if (!(radius >= 0.0)) throw py::value_error("argument 'radius': must be >= 0");
            v.add({{r[0], r[1]}, {r[2], r[3]}}, Disc{point<2>(centre, "centre"), radius});
          },
          py::arg("rect"), py::arg("centre"), py::arg("radius"),
          "Adds rect ∩ disc: rect as [lo_x, lo_y, hi_x, hi_y] (radius inf: the whole rectangle).")
      .def_property_readonly("piece_count", &SensedView::piece_count)
      .def_property_readonly(
          "pieces",
          [](const SensedView& v) {
            Array a({static_cast<py::ssize_t>(v.piece_count()), static_cast<py::ssize_t>(7)});
            double* d = a.mutable_data();
            for (std::size_t i = 0; i < v.piece_count(); ++i) {
              const SensedView::Piece p = v.piece(i);
              const double row[7] = {p.rect.lo[0],
                                     p.rect.lo[1],
                                     p.rect.hi[0],
                                     p.rect.hi[1],
                                     p.disc.center[0],
                                     p.disc.center[1],
                                     p.whole ? INFINITY : p.disc.radius};
              std::copy(row, row + 7, d + 7 * i);
            }
            return a;
          },
          "Known pieces (k, 7): rect [lo_x, lo_y, hi_x, hi_y], disc centre, disc radius (inf: whole).")
      .def(
          "state_valid",
          [](const SensedView& v, const py::handle& p) { return v.state_valid(point<2>(p, "p")); },
          py::arg("p"))
      .def(
          "motion_valid",
          [](const SensedView& v, const py::handle& a, const py::handle& b) {
            return v.motion_valid(point<2>(a, "a"), point<2>(b, "b"));
          },
          py::arg("a"), py::arg("b"))
      .def(
          "states_valid",
          [](const SensedView& v, const py::handle& points) {
            Array a = rows(points, "points", 2);
            std::vector<char> out(static_cast<std::size_t>(a.shape(0)));
            {
              py::gil_scoped_release release;
              const double* d = a.data();
              for (std::size_t i = 0; i < out.size(); ++i) out[i] = v.state_valid({d[2 * i], d[2 * i + 1]});
            }
            return bool_array(out);
          },
          py::arg("points"), "Validity of each row of an (n, 2) array, as a bool array.")
      .def(
          "motions_valid",
          [](const SensedView& v, const py::handle& from, const py::handle& to) {
            Array a = rows(from, "a", 2), b = rows(to, "b", 2);
            if (a.shape(0) != b.shape(0))
              throw py::value_error("arguments 'a' and 'b': expected the same number of rows");
            std::vector<char> out(static_cast<std::size_t>(a.shape(0)));
            {
              py::gil_scoped_release release;
              const double *p = a.data(), *q = b.data();
              for (std::size_t i = 0; i < out.size(); ++i)
                out[i] = v.motion_valid({p[2 * i], p[2 * i + 1]}, {q[2 * i], q[2 * i + 1]});
            }
            return bool_array(out);
          },
          py::arg("a"), py::arg("b"), "Validity of each segment a[i] -> b[i] of two (n, 2) arrays.")
      .def(
          "path_valid",
          [](const SensedView& v, const py::handle& path) {
            Array a = rows(path, "path", 2);
            py::gil_scoped_release release;
            const double* d = a.data();
            if (a.shape(0) == 0) return false;
            if (!v.state_valid({d[0], d[1]})) return false;
            for (py::ssize_t i = 1; i < a.shape(0); ++i)
              if (!v.motion_valid({d[2 * i - 2], d[2 * i - 1]}, {d[2 * i], d[2 * i + 1]})) return false;
            return true;
          },
          py::arg("path"), "True when every segment of an (n, 2) polyline is valid (an empty path is not).")
      .def("__repr__", [](const SensedView& v) {
        return "<replan.SensedView: " + std::to_string(v.piece_count()) + " pieces>";
      });

  m.def(
      "optimal_query_cost",
      [](const SensedView& view, const py::handle& start, const py::handle& goal, double tolerance,
         double clearance, int max_refinements) {
        const Vec2 s = point<2>(start, "start"), g = point<2>(goal, "goal");
        const OracleOptions o = oracle_options(tolerance, clearance, max_refinements);
        OracleResult r;
        {
          py::gil_scoped_release release;
          r = optimal_query_cost(view, s, g, o);
        }
        return oracle_result(r);
      },
      py::arg("view"), py::arg("start"), py::arg("goal"), py::arg("tolerance") = 1e-4,
      py::arg("clearance") = 1e-9, py::arg("max_refinements") = 16,
      R"(The exact optimum of one query in a sensed view: a namespace with status, lower and upper
bounds on the optimal cost, the upper-bound path (n, 2), refinements and relative_gap.)");
  m.def(
      "optimal_world_cost",
      [](const World& world, double tolerance, double clearance, int max_refinements) {
        const OracleOptions o = oracle_options(tolerance, clearance, max_refinements);
        OracleResult r;
        {
          py::gil_scoped_release release;
          r = optimal_world_cost(world, o);
        }
        return oracle_result(r);
      },
      py::arg("world"), py::arg("tolerance") = 1e-4, py::arg("clearance") = 1e-9,
      py::arg("max_refinements") = 16,
      "The full-knowledge optimum of a world (start to goal among all its rectangles at time 0).");
}

}  // namespace replan::python
