// The arm: robots from URDF/SRDF, environments of primitives, MoveIt scenes and point clouds,
// the SIMD checker (single, batched, motions), the arm planners, simplification, the
// MotionBenchMaker loader and the replanning demo. The GIL is released around every check and
// plan; a Checker is read-only while checking, so threads may share one. The checker and the
// planners work for every joint count of REPLAN_ARM_DIMS (collision/arm_dims.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <type_traits>

#include "bindings.hpp"
#include "common.hpp"
#include "replan/arm/arm_planners.hpp"
#include "replan/arm/replanning.hpp"
#include "replan/benchmarks/motion_request.hpp"
#include "replan/collision/cloud_scene.hpp"
#include "replan/collision/scene_yaml.hpp"
#include "replan/planners/simplifier.hpp"
#include "replan/robots/fr3_model.hpp"

namespace replan::python {

namespace {

// ---- an arm planner by name, for any compiled joint count ---------------------------------------
// Python's ArmPlanner: a name and its parameters, checked when it is made, and one
// ArmPlanner<D> per joint count D it has solved for, made at its first solve of that count and
// kept (the planners keep nothing between queries, so reusing one only saves its set-up).
struct PyArmPlanner {
  std::string name;
  ParamValues overrides;
  ParamValues params;                           // every parameter: the defaults with the overrides
  std::mutex busy;                              // one solve at a time: threads sharing one planner take turns
  std::map<int, std::shared_ptr<void>> by_dof;  // D -> ArmPlanner<D>; only with `busy` held

  PyArmPlanner(const PlannerSpec& spec, const ParamValues& values)
      : name(spec.name), overrides(values), params(resolve_params(spec, values)) {}
  PyArmPlanner(const std::string& n, const ParamValues& values) : PyArmPlanner(find_arm_planner(n), values) {}

  // The planner for D joints, made the first time; the caller holds `busy`.
  template <int D>
  ArmPlanner<D>& planner() {
    std::shared_ptr<void>& slot = by_dof[D];
    if (!slot) slot = std::shared_ptr<ArmPlanner<D>>(make_arm_planner<D>(name, overrides));
    return *static_cast<ArmPlanner<D>*>(slot.get());
  }
};

// ---- the checker, for any compiled joint count --------------------------------------------------
// Python's Checker: an ArmChecker<D> behind a small virtual interface, implemented once per D of
// REPLAN_ARM_DIMS. One virtual call per Python call: it converts the arguments, releases the GIL
// and runs the loops on the concrete ArmChecker<D>. ArmPlanner.solve and simplify reach the
// concrete checker through with_checker (a switch on dof()).
class PyChecker {
 public:
  virtual ~PyChecker() = default;
  virtual int dof() const = 0;
  virtual std::string kernel() const = 0;
  virtual bool in_limits(const py::handle& q) const = 0;
  virtual bool validate(const py::handle& q) const = 0;
  virtual bool validate_motion(const py::handle& a, const py::handle& b) const = 0;
  virtual bool validate_path(const py::handle& path) const = 0;
  virtual py::array_t<bool> validate_batch(const py::handle& qs) const = 0;
  // Benchmarks: states_free over the rows timed in C++, seconds per call.
  virtual std::vector<double> validate_batch_seconds(const py::handle& qs, int repeats) const = 0;
};

std::string shape_of(const Array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

py::value_error joint_count_error(const char* what, const std::string& robot, int dof,
                                  const std::string& want, const Array& got) {
  return py::value_error(std::string("argument '") + what + "': robot '" + robot + "' has " +
                         std::to_string(dof) + " joints, so " + want + "; got shape " + shape_of(got));
}

// One configuration of D joint values (a length other than D: a ValueError naming the joint count).
template <int D>
Vec<D> config(const py::handle& obj, const char* what, const std::string& robot) {
  const Array a = to_array(obj, what);
  if (a.ndim() == 1 && a.shape(0) != D)
    throw joint_count_error(what, robot, D, "it takes " + std::to_string(D) + " joint values", a);
  return point<D>(a, what);
}

// An (n, D) array of configurations (or, with one_row_ok, one row of D values); rows of another
// length: a ValueError naming the joint count.
template <int D>
Array config_rows(const py::handle& obj, const char* what, const std::string& robot, bool one_row_ok = false,
                  bool any_values = false) {
  const Array a = to_array(obj, what);
  if ((a.ndim() == 2 && a.shape(1) != D) || (one_row_ok && a.ndim() == 1 && a.shape(0) != D))
    throw joint_count_error(what, robot, D, "an (n, " + std::to_string(D) + ") array of joint values", a);
  return rows(a, what, D, one_row_ok, any_values);
}

template <int D>
Path<D> path_of(const py::handle& obj, const std::string& robot) {
  Array a = config_rows<D>(obj, "path", robot);
  Path<D> p(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int j = 0; j < D; ++j) p[i][j] = a.data()[i * D + static_cast<std::size_t>(j)];
  return p;
}

template <int D>
class PyCheckerOf final : public PyChecker {
 public:
  static constexpr int kDim = D;

  PyCheckerOf(const RobotModel& robot, const Scene& scene, const ArmCheckerParams& p,
              const std::string& kernel)
      : robot_name(robot.name), checker(robot, scene, p) {
    if (!kernel.empty()) checker.use_kernel(kernel);
  }

  const std::string robot_name;
  ArmChecker<D> checker;

  int dof() const override { return D; }
  std::string kernel() const override { return std::string(checker.kernel().name); }
  bool in_limits(const py::handle& q) const override {
    return checker.in_limits(config<D>(q, "q", robot_name));
  }
  bool validate(const py::handle& q) const override {
    return checker.state_valid(config<D>(q, "q", robot_name));
  }

  bool validate_motion(const py::handle& a, const py::handle& b) const override {
    const Vec<D> qa = config<D>(a, "a", robot_name), qb = config<D>(b, "b", robot_name);
    py::gil_scoped_release release;
    return checker.motion_valid(qa, qb);
  }

  bool validate_path(const py::handle& path) const override {
    const Path<D> p = path_of<D>(path, robot_name);
    py::gil_scoped_release release;
    if (p.empty() || !checker.state_valid(p.front())) return false;
    for (std::size_t i = 1; i < p.size(); ++i)
      if (!checker.motion_valid(p[i - 1], p[i])) return false;
    return true;
  }

  py::array_t<bool> validate_batch(const py::handle& qs) const override {
    Array a = config_rows<D>(qs, "Q", robot_name, true, true);
    const std::size_t n = static_cast<std::size_t>(a.shape(0));
    py::array_t<bool> out(static_cast<py::ssize_t>(n));
    bool* free = out.mutable_data();
    {
      py::gil_scoped_release release;
      const double* q = a.data();
      checker.states_free(q, n, free);
      // Within the limits, branch-free; NaN and inf fail the comparisons, so a row that is not
      // finite is never valid.
      const double* lo = checker.robot().lower.data();
      const double* hi = checker.robot().upper.data();
      for (std::size_t i = 0; i < n; ++i) {
        bool in = true;
        for (std::size_t j = 0; j < D; ++j) in &= (q[i * D + j] >= lo[j]) & (q[i * D + j] <= hi[j]);
        free[i] = free[i] & in;
      }
    }
    return out;
  }

  std::vector<double> validate_batch_seconds(const py::handle& qs, int repeats) const override {
    Array a = config_rows<D>(qs, "Q", robot_name);
    const std::size_t n = static_cast<std::size_t>(a.shape(0));
    std::vector<char> buffer(n);
    std::vector<double> times;
    py::gil_scoped_release release;
    bool* free = reinterpret_cast<bool*>(buffer.data());
    for (int i = 0; i < repeats; ++i) {
      const Stopwatch watch;
      checker.states_free(a.data(), n, free);
      times.push_back(watch.seconds());
    }
    return times;
  }
};

// f(PyCheckerOf<D>&) for the checker's D: what the planners and simplify need the concrete
// ArmChecker<D> for. Every branch returns the same type.
template <class F>
decltype(auto) with_checker(const PyChecker& c, F&& f) {
  return dispatch_arm_dim(c.dof(), "the checker's robot", [&](auto d) -> decltype(auto) {
    return f(static_cast<const PyCheckerOf<decltype(d)::value>&>(c));
  });
}

Vec3 vec3(const py::handle& obj, const char* what) { return point<3>(obj, what); }

// One member of every element, e.g. the lower limit of every joint.
template <class T, class M>
std::vector<M> field_of(const std::vector<T>& items, M T::*member) {
  std::vector<M> out;
  out.reserve(items.size());
  for (const T& item : items) out.push_back(item.*member);
  return out;
}

double non_negative(double v, const char* what) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw py::value_error(std::string("argument '") + what + "': must be a finite number >= 0");
  return v;
}

// A rotation from a 3x3 matrix (columns: the body axes in the world) or a quaternion (x, y, z, w).
Mat3 rotation_of(const py::handle& obj, const char* what) {
  Mat3 r;  // identity
  if (obj.is_none()) return r;
  Array a = to_array(obj, what);
  if (a.ndim() == 1 && a.shape(0) == 4) {
    double x = a.data()[0], y = a.data()[1], z = a.data()[2], w = a.data()[3];
    const double n = std::sqrt(x * x + y * y + z * z + w * w);
    if (!(n > 0.0) || !std::isfinite(n))
      throw py::value_error(std::string("argument '") + what +
                            "': a quaternion (x, y, z, w) of non-zero norm");
    x /= n, y /= n, z /= n, w /= n;
    const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
    return r;
  }
  if (a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = a.data()[3 * i + j];
    return r;
  }
  throw py::value_error(std::string("argument '") + what +
                        "': expected a (3, 3) rotation matrix or a quaternion (x, y, z, w)");
}

ArmCheckerParams checker_params(double resolution, double padding, double motion_padding,
                                double cloud_padding, bool self_collision) {
  ArmCheckerParams p = arm_planning_checker_params();
  p.resolution = resolution;
  p.padding = padding;
  p.motion_padding = motion_padding;
  p.cloud_padding = cloud_padding;
  p.self_collision = self_collision;
  return p;
}

std::unique_ptr<PyChecker> make_checker(const RobotModel& robot, const Scene& scene,
                                        const ArmCheckerParams& p, const std::string& kernel) {
  if (!arm_dim_compiled(robot.dof()))
    throw py::value_error("robot '" + robot.name + "' has " + std::to_string(robot.dof()) +
                          " movable joints; the checker and planners are compiled for " +
                          compiled_arm_dims() + " (REPLAN_ARM_DIMS in collision/arm_dims.hpp)");
  return dispatch_arm_dim(robot.dof(), "robot '" + robot.name + "'",
                          [&](auto d) -> std::unique_ptr<PyChecker> {
                            return std::make_unique<PyCheckerOf<decltype(d)::value>>(robot, scene, p, kernel);
                          });
}

py::dict summary_dict(const ArmRunResult& r) {
  py::dict d;
  d["reached_goal"] = r.reached_goal;
  d["time_to_goal"] = r.time_to_goal;
  d["stopped_time"] = r.stopped_time;
  d["path_length"] = r.path_length;
  d["cycles"] = r.cycles;
  d["failed_plans"] = r.failed_plans;
  d["evasions"] = r.evasions;
  d["overruns"] = r.overruns;
  d["planning_p50"] = r.planning_p50;
  d["planning_p99"] = r.planning_p99;
  d["cycle_p50"] = r.cycle_p50;
  d["cycle_p99"] = r.cycle_p99;
  d["cycle_max"] = r.cycle_max;
  d["capt_p50"] = r.capt_p50;
  d["filter_p50"] = r.filter_p50;
  d["points_p50"] = r.points_p50;
  d["audit_collisions"] = r.audit.collisions;
  d["audit_min_clearance"] = r.audit.min_clearance;
  d["audit_samples"] = r.audit.samples;
  d["first_collision"] = r.audit.first_collision;
  d["sensor_padding"] = r.sensor_padding;
  d["speed_padding"] = r.speed_padding;
  return d;
}

py::dict cycle_arrays(const ArmRunResult& r) {
  std::vector<double> t, filter, capt, plan, cycle, cost, points;
  py::list status;
  for (const ArmCycle& c : r.cycle_log) {
    t.push_back(c.t);
    filter.push_back(c.filter_seconds);
    capt.push_back(c.capt_seconds);
    plan.push_back(c.plan_seconds);
    cycle.push_back(c.cycle_seconds);
    cost.push_back(c.plan_cost);
    points.push_back(static_cast<double>(c.points));
    status.append(!c.planned ? "not_planned" : c.evaded ? "evaded" : std::string(to_string(c.status)));
  }
  py::dict d;
  d["t"] = vector_array(t);
  d["filter_seconds"] = vector_array(filter);
  d["capt_seconds"] = vector_array(capt);
  d["plan_seconds"] = vector_array(plan);
  d["cycle_seconds"] = vector_array(cycle);
  d["plan_cost"] = vector_array(cost);
  d["points"] = vector_array(points);
  d["status"] = status;
  return d;
}

}  // namespace

void bind_arm(py::module_& m) {
  py::class_<RobotModel>(m, "Robot",
                         R"(A serial robot made of collision spheres, from a spherized URDF (and an
SRDF for the allowed self-collision pairs). Lengths in metres, joint values in rad (or m).)")
      .def_static(
          "from_urdf",
          [](const py::handle& urdf, const py::handle& srdf, const std::string& group,
             const std::map<std::string, double>& held) {
            return make_robot_model(load_robot_description(path_text(urdf, "urdf"),
                                                           srdf.is_none() ? "" : path_text(srdf, "srdf")),
                                    group, held);
          },
          py::arg("urdf"), py::arg("srdf") = "", py::arg("group") = "",
          py::arg("held") = std::map<std::string, double>{},
          "A robot from a URDF file and optionally an SRDF file, planning the SRDF group `group` (''\n"
          "= every movable joint) with its other joints held at `held` (joint name -> value; default 0\n"
          "clamped into the limits). Load-time warnings are in `warnings`.")
      .def_static(
          "from_urdf_text",
          [](const std::string& urdf, const std::string& srdf, const std::string& source,
             const std::string& group, const std::map<std::string, double>& held) {
            if (group.empty() && held.empty()) {  // the strict parser: an SRDF naming unknown links fails
              RobotModel r = parse_urdf(urdf, source);
              if (!srdf.empty()) apply_srdf_text(r, srdf, source + " (srdf)");
              return r;
            }
            return make_robot_model(parse_robot_description(urdf, source, srdf, source + " (srdf)"), group,
                                    held);
          },
          py::arg("urdf"), py::arg("srdf") = "", py::arg("source") = "<string>", py::arg("group") = "",
          py::arg("held") = std::map<std::string, double>{})
      .def_readonly("warnings", &RobotModel::warnings)
      .def_readonly("group", &RobotModel::group)
      .def_static("fr3", &builtin_fr3, "replan's built-in Franka Research 3 model (7 joints).")
      .def_readonly("name", &RobotModel::name)
      .def_property_readonly("dof", &RobotModel::dof)
      .def_property_readonly("joint_names",
                             [](const RobotModel& r) { return field_of(r.joints, &RobotJoint::name); })
      .def_property_readonly(
          "lower", [](const RobotModel& r) { return vector_array(field_of(r.joints, &RobotJoint::lower)); })
      .def_property_readonly(
          "upper", [](const RobotModel& r) { return vector_array(field_of(r.joints, &RobotJoint::upper)); })
      .def_property_readonly(
          "velocity_limits",
          [](const RobotModel& r) { return vector_array(field_of(r.joints, &RobotJoint::velocity)); },
          "The URDF's velocity limits, rad/s or m/s (0: not given).")
      .def_property_readonly("link_names",
                             [](const RobotModel& r) { return field_of(r.links, &RobotLink::name); })
      .def_property_readonly(
          "sphere_radii",
          [](const RobotModel& r) { return vector_array(field_of(r.spheres, &RobotSphere::radius)); })
      .def_property_readonly("sphere_links",
                             [](const RobotModel& r) {
                               std::vector<std::string> n;
                               for (const auto& s : r.spheres)
                                 n.push_back(r.links[static_cast<std::size_t>(s.link)].name);
                               return n;
                             })
      .def(
          "sphere_centres",
          [](const RobotModel& r, const py::handle& q) {
            const std::vector<double> v = values(q, "q", r.dof());
            std::vector<Vec3> c(r.spheres.size());
            r.sphere_centres(v.data(), c.data());
            return path_array<3>(c);
          },
          py::arg("q"), "Forward kinematics: the world centre of every collision sphere, (s, 3).")
      .def("__repr__", [](const RobotModel& r) {
        return "<replan.Robot '" + r.name + "': " + std::to_string(r.dof()) + " joints, " +
               std::to_string(r.spheres.size()) + " spheres>";
      });

  py::class_<Scene>(m, "Environment", R"(Obstacles for the arm, in the robot's base frame: spheres, capsules,
cylinders and oriented boxes, and a point cloud (points of radius point_radius). Obstacles are
closed: touching is a collision.)")
      .def(py::init<>())
      .def_static(
          "from_moveit", [](const py::handle& path) { return load_moveit_scene(path_text(path, "path")); },
          py::arg("path"),
          "A MoveIt planning-scene YAML file (as in MotionBenchMaker): boxes, cylinders, spheres.")
      .def_static("from_moveit_text", &parse_moveit_scene, py::arg("yaml"), py::arg("source") = "<string>")
      .def(
          "add_sphere",
          [](Scene& s, const py::handle& centre, double radius) {
            s.spheres.push_back({vec3(centre, "centre"), non_negative(radius, "radius")});
          },
          py::arg("centre"), py::arg("radius"))
      .def(
          "add_capsule",
          [](Scene& s, const py::handle& a, const py::handle& b, double radius) {
            s.capsules.push_back({vec3(a, "a"), vec3(b, "b"), non_negative(radius, "radius")});
          },
          py::arg("a"), py::arg("b"), py::arg("radius"), "Every point within `radius` of the segment a-b.")
      .def(
          "add_cylinder",
          [](Scene& s, const py::handle& centre, double radius, double height, const py::handle& rotation) {
            CylinderObstacle c;
            c.centre = vec3(centre, "centre");
            c.radius = non_negative(radius, "radius");
            c.half_height = 0.5 * non_negative(height, "height");
            const Mat3 r = rotation_of(rotation, "rotation");
            c.axis = {r(0, 2), r(1, 2), r(2, 2)};
            s.cylinders.push_back(c);
          },
          py::arg("centre"), py::arg("radius"), py::arg("height"), py::arg("rotation") = py::none(),
          "A solid cylinder along its local z axis (rotation: 3x3 matrix or quaternion x, y, z, w).")
      .def(
          "add_box",
          [](Scene& s, const py::handle& centre, const py::handle& size, const py::handle& rotation) {
            BoxObstacle b;
            b.centre = vec3(centre, "centre");
            const Vec3 full = vec3(size, "size");
            for (int i = 0; i < 3; ++i) b.half_extents[i] = 0.5 * non_negative(full[i], "size");
            b.rotation = rotation_of(rotation, "rotation");
            s.boxes.push_back(b);
          },
          py::arg("centre"), py::arg("size"), py::arg("rotation") = py::none(),
          "An oriented box of full side lengths `size` (rotation: 3x3 matrix or quaternion x, y, z, w).")
      .def(
          "set_points",
          [](Scene& s, const py::handle& points, double radius) {
            Array a = rows(points, "points", 3);
            const double* d = a.data();
            std::vector<Vec3> p(static_cast<std::size_t>(a.shape(0)));
            for (std::size_t i = 0; i < p.size(); ++i) {
              p[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
              if (!std::isfinite(d[3 * i]) || !std::isfinite(d[3 * i + 1]) || !std::isfinite(d[3 * i + 2]))
                throw py::value_error("argument 'points': row " + std::to_string(i) + " is not finite");
            }
            s.points = std::move(p);
            s.point_radius = non_negative(radius, "radius");
          },
          py::arg("points"), py::arg("radius") = 0.0,
          R"(The point cloud, an (n, 3) array (replacing any earlier one); each point is a ball of
`radius`. A Checker answers for it with a CAPT, exactly for every robot sphere radius in its
range: "free" means no point is within the sphere's radius (plus paddings) of its centre.)")
      .def_property_readonly("points", [](const Scene& s) { return path_array<3>(s.points); })
      .def_readonly("point_radius", &Scene::point_radius)
      .def_property_readonly("primitive_count", &Scene::primitive_count)
      .def(
          "sphere_collides",
          [](const Scene& s, const py::handle& centre, double radius) {
            return sphere_collides(vec3(centre, "centre"), non_negative(radius, "radius"), s);
          },
          py::arg("centre"), py::arg("radius"), "Exact, brute force: does the sphere touch anything?")
      .def(
          "as_point_cloud",
          [](const Scene& s, double spacing, double filter_spacing, double fill_radius) {
            CloudSceneParams p;
            p.spacing = spacing;
            p.filter_spacing = filter_spacing;
            p.fill_radius = fill_radius;
            CloudScene c;
            {
              py::gil_scoped_release release;
              c = make_cloud_scene(s, p);
            }
            return py::make_tuple(c.scene, c.padding);
          },
          py::arg("spacing") = 0.02, py::arg("filter_spacing") = 0.0, py::arg("fill_radius") = 0.0,
          R"(The primitives' surfaces covered by points: (cloud Environment, padding). A Checker with
cloud_padding = padding that finds a configuration free of the cloud finds it free of the primitives.)")
      .def("__repr__", [](const Scene& s) {
        return "<replan.Environment: " + std::to_string(s.primitive_count()) + " primitives, " +
               std::to_string(s.points.size()) + " points>";
      });

  py::class_<PyChecker>(m, "Checker", R"(The arm's SIMD collision checker for a robot in an environment, for
any joint count the arm pipeline is compiled for (2 to 14): configurations are arrays of `dof`
joint values. resolution: motion checks per unit of joint-space distance; padding: metres added
to every robot sphere against obstacles; motion_padding: more for motions only; cloud_padding:
more against the point cloud only. Read-only while checking: threads may share one.)")
      .def(py::init([](const RobotModel& robot, const Scene& env, double resolution, double padding,
                       double motion_padding, double cloud_padding, bool self_collision,
                       const std::string& kernel) {
             return make_checker(
                 robot, env,
                 checker_params(resolution, padding, motion_padding, cloud_padding, self_collision), kernel);
           }),
           py::arg("robot"), py::arg("env"), py::arg("resolution") = 32.0, py::arg("padding") = 0.0,
           py::arg("motion_padding") = 0.004, py::arg("cloud_padding") = 0.0,
           py::arg("self_collision") = true, py::arg("kernel") = "")
      .def_property_readonly(
          "kernel", &PyChecker::kernel,
          "The SIMD kernel in use (REPLAN_SIMD chooses; default the widest this CPU runs).")
      .def_property_readonly("dof", &PyChecker::dof,
                             "The robot's joint count: the length of a configuration.")
      .def("in_limits", &PyChecker::in_limits, py::arg("q"))
      .def("validate", &PyChecker::validate, py::arg("q"),
           "True when q (dof values) is within the joint limits and free of collision.")
      .def("validate_motion", &PyChecker::validate_motion, py::arg("a"), py::arg("b"),
           "True when the straight joint-space motion a -> b is valid.")
      .def("validate_path", &PyChecker::validate_path, py::arg("path"),
           "True when every motion of an (n, dof) path is valid (an empty path is not).")
      .def(
          "validate_batch", &PyChecker::validate_batch, py::arg("Q"),
          "validate() of every row of an (n, dof) array, checked a SIMD block at a time (a non-finite row is "
          "invalid).")
      .def("__repr__", [](const PyChecker& c) {
        return "<replan.Checker: " + std::to_string(c.dof()) + " joints, kernel " + c.kernel() + ">";
      });

  py::class_<PyArmPlanner>(m, "ArmPlanner", R"(An arm planner by name (arm_planner_names()) with parameter
overrides; the same templates as in 2D with the arm's defaults. Each object is independent and
plans for a checker of any joint count.)")
      .def(py::init([](const std::string& name, const py::handle& params) {
             return std::make_unique<PyArmPlanner>(name, param_values(params, "params"));
           }),
           py::arg("name"), py::arg("params") = py::none())
      .def_readonly("name", &PyArmPlanner::name)
      .def_property_readonly("params", [](const PyArmPlanner& p) { return param_dict(p.params); })
      .def(
          "solve",
          [](PyArmPlanner& p, const PyChecker& checker, const py::handle& start, const py::handle& goal,
             double budget, std::uint64_t seed) {
            return with_checker(checker, [&](const auto& c) {
              constexpr int D = std::decay_t<decltype(c)>::kDim;
              const Vec<D> s = config<D>(start, "start", c.robot_name),
                           g = config<D>(goal, "goal", c.robot_name);
              if (!(budget > 0.0)) throw py::value_error("argument 'budget': must be > 0 seconds");
              PlanResult<D> r;
              double seconds = 0.0;
              {
                py::gil_scoped_release release;
                const std::lock_guard<std::mutex> lock(p.busy);
                ArmPlanner<D>& planner = p.planner<D>();
                Problem<D> problem = arm_problem(c.checker, std::vector<double>(s.x.begin(), s.x.end()),
                                                 std::vector<double>(g.x.begin(), g.x.end()));
                Rng rng(seed);
                const Stopwatch watch;
                r = planner.solve(problem, c.checker, Deadline::in(budget), rng);
                seconds = watch.seconds();
              }
              return solution<D>(r, seconds);
            });
          },
          py::arg("checker"), py::arg("start"), py::arg("goal"), py::arg("budget") = 1.0, py::arg("seed") = 0,
          R"(Plans from start to goal (checker.dof values each, within the joint limits). Returns a
Solution: path (n, dof) float64, cost its joint-space length (rad).)")
      .def(
          "_cpp_solve_seconds",
          [](PyArmPlanner& p, const PyChecker& checker, const py::handle& start, const py::handle& goal,
             double budget, std::uint64_t seed, int repeats, bool fresh_planner) {
            return with_checker(checker, [&](const auto& c) {
              constexpr int D = std::decay_t<decltype(c)>::kDim;
              const Vec<D> s = config<D>(start, "start", c.robot_name),
                           g = config<D>(goal, "goal", c.robot_name);
              std::vector<double> times;
              py::gil_scoped_release release;
              const std::lock_guard<std::mutex> lock(p.busy);
              for (int i = 0; i < repeats; ++i) {
                // What the Python call does, minus Python: the problem, a fresh generator, solve.
                const Stopwatch watch;
                Problem<D> problem = arm_problem(c.checker, std::vector<double>(s.x.begin(), s.x.end()),
                                                 std::vector<double>(g.x.begin(), g.x.end()));
                Rng rng(seed);
                // plan() makes a planner per call: so does the C++ side of that comparison.
                std::unique_ptr<ArmPlanner<D>> fresh =
                    fresh_planner ? make_arm_planner<D>(p.name, p.params) : nullptr;
                ArmPlanner<D>& planner = fresh ? *fresh : p.planner<D>();
                PlanResult<D> r = planner.solve(problem, c.checker, Deadline::in(budget), rng);
                times.push_back(watch.seconds());
              }
              return times;
            });
          },
          py::arg("checker"), py::arg("start"), py::arg("goal"), py::arg("budget"), py::arg("seed"),
          py::arg("repeats"), py::arg("fresh_planner") = false,
          "Benchmarks only: the same solve timed in a C++ loop, seconds per call (fresh_planner: a planner "
          "made per call).")
      .def("__repr__", [](const PyArmPlanner& p) { return "<replan.ArmPlanner '" + p.name + "'>"; });

  m.def(
      "_cpp_validate_batch_seconds",
      [](const PyChecker& c, const py::handle& qs, int repeats) {
        return c.validate_batch_seconds(qs, repeats);
      },
      py::arg("checker"), py::arg("Q"), py::arg("repeats"),
      "Benchmarks only: states_free over the array timed in C++, seconds per call.");

  m.def("arm_planner_names", [] {
    std::vector<std::string> names;
    for (const auto& s : arm_planner_catalog()) names.push_back(s.name);
    return names;
  });
  m.def(
      "arm_planner_info", [](const std::string& name) { return spec_dict(find_arm_planner(name)); },
      py::arg("name"));

  m.def(
      "simplify",
      [](const PyChecker& checker, const py::handle& path, int smoothing_passes, double cut_fraction,
         double budget) {
        return with_checker(checker, [&](const auto& c) {
          constexpr int D = std::decay_t<decltype(c)>::kDim;
          Path<D> p = path_of<D>(path, c.robot_name);
          if (smoothing_passes < 0 || smoothing_passes > 64)
            throw py::value_error("argument 'smoothing_passes': must be in [0, 64]");
          if (!(cut_fraction > 0.0 && cut_fraction <= 0.5))
            throw py::value_error("argument 'cut_fraction': must be in (0, 0.5]");
          if (!(budget > 0.0)) throw py::value_error("argument 'budget': must be > 0 seconds");
          {
            py::gil_scoped_release release;
            Path<D> scratch;
            simplify_path(p, c.checker, SimplifierParams{smoothing_passes, cut_fraction},
                          Deadline::in(budget), scratch);
          }
          return path_array<D>(p);
        });
      },
      py::arg("checker"), py::arg("path"), py::arg("smoothing_passes") = 0, py::arg("cut_fraction") = 0.25,
      py::arg("budget") = 1.0,
      R"(Shortcuts a valid (n, dof) path to a fixed point, then cuts corners (smoothing_passes); every new
motion is checked, so a valid path stays valid and never gets longer.)");

  m.def(
      "load_motion_request",
      [](const py::handle& path, const RobotModel& robot) {
        const MotionRequest r = load_motion_request(path_text(path, "path"), robot);
        return py::make_tuple(vector_array(r.start), vector_array(r.goal));
      },
      py::arg("path"), py::arg("robot"),
      "A MoveIt motion-plan request YAML: (start, goal) joint values in the robot's joint order.");
  m.def(
      "list_mbm_problems",
      [](const py::handle& dir) {
        py::list out;
        for (const MbmProblemFiles& f : list_mbm_problems(path_text(dir, "dir"))) {
          py::dict d;
          d["family"] = f.family;
          d["id"] = f.id;
          d["request_file"] = f.request_file;
          d["scene_file"] = f.scene_file;
          out.append(d);
        }
        return out;
      },
      py::arg("dir"),
      "The MotionBenchMaker problems under a directory: dicts of family, id, request_file, scene_file.");

  m.def("arm_scenario_names", &builtin_scenario_names, "The built-in arm replanning scenarios.");
  m.def("replanning_param_names", &replanning_param_names);
  m.def(
      "arm_replanning",
      [](const py::handle& scenario, const py::object& robot, std::uint64_t seed, const std::string& planner,
         const py::handle& planner_params, const py::dict& params) {
        const RobotModel model = robot.is_none() ? builtin_fr3() : robot.cast<RobotModel>();
        ArmReplanningParams p;
        p.planner = planner;
        p.planner_params = param_values(planner_params, "planner_params");
        for (auto [key, value] : params) {
          const std::string name = py::str(key);
          double v = 0.0;
          try {
            v = value.cast<double>();
          } catch (const py::cast_error&) {
            throw py::value_error("arm_replanning: parameter '" + name + "' must be a number or a bool");
          }
          set_replanning_param(p, name, v, "arm_replanning");
        }
        const ArmScenario sc = vary_scenario(load_scenario(path_text(scenario, "scenario")), seed);
        ArmRunResult r;
        {
          py::gil_scoped_release release;
          r = run_arm_replanning(model, sc, p, seed);
        }
        py::dict d;
        d["scenario"] = r.scenario;
        d["planner"] = r.planner;
        d["seed"] = r.seed;
        d["summary"] = summary_dict(r);
        d["cycles"] = cycle_arrays(r);
        const int dof = model.dof();
        Array executed({static_cast<py::ssize_t>(r.executed.size()), static_cast<py::ssize_t>(dof + 1)});
        for (std::size_t i = 0; i < r.executed.size(); ++i) {
          executed.mutable_data()[i * static_cast<std::size_t>(dof + 1)] = r.executed[i].t;
          std::copy(r.executed[i].q.begin(), r.executed[i].q.end(),
                    executed.mutable_data() + i * static_cast<std::size_t>(dof + 1) + 1);
        }
        d["executed"] = executed;
        return py::module_::import("types").attr("SimpleNamespace")(**d);
      },
      py::arg("scenario") = "box-crossing", py::arg("robot") = py::none(), py::arg("seed") = 1,
      py::arg("planner") = "aorrtc", py::arg("planner_params") = py::none(), py::arg("params") = py::dict(),
      R"(Replanning from scratch around moving obstacles at control rate (the arm demo): a built-in
scenario or a scenario YAML, varied by `seed`, on the FR3 or `robot`. params: replanning parameters
by name (replanning_param_names()). Returns a namespace: summary (dict), cycles (dict of arrays),
executed (k, 1 + dof) rows of (t, q).)");
}

}  // namespace replan::python
