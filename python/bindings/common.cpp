#include "common.hpp"

#include <cmath>
#include <sstream>

#include "replan/planners/planner_spec.hpp"

namespace replan::python {

namespace {

std::string shape_text(const py::array& a) {
  std::ostringstream ss;
  ss << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) ss << (i ? ", " : "") << a.shape(i);
  ss << (a.ndim() == 1 ? ",)" : ")");
  return ss.str();
}

}  // namespace

Array to_array(const py::handle& obj, const char* what) {
  if (obj.is_none())
    throw py::value_error(std::string("argument '") + what + "': expected an array, got None");
  // Strings and bytes would convert to arrays of characters: refuse them by name.
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
    throw py::value_error(std::string("argument '") + what + "': expected numbers, got a string");
  Array a = Array::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string("argument '") + what +
                          "': expected an array of numbers (float64), got " +
                          std::string(py::str(py::type::of(obj).attr("__name__"))));
  }
  return a;
}

Array rows(const py::handle& obj, const char* what, int cols, bool one_row_ok, bool any_values) {
  Array a = to_array(obj, what);
  if (one_row_ok && a.ndim() == 1 && cols > 0 && a.shape(0) == cols)
    a = a.reshape({static_cast<py::ssize_t>(1), static_cast<py::ssize_t>(cols)});
  const bool ok = a.ndim() == 2 && (cols < 0 || a.shape(1) == cols);
  if (!ok) {
    const std::string want = cols < 0 ? "(n, k)" : "(n, " + std::to_string(cols) + ")";
    throw py::value_error(std::string("argument '") + what + "': expected an " + want +
                          " array of float64, got shape " + shape_text(a));
  }
  if (any_values) return a;
  const double* d = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(d[i]))
      throw py::value_error(std::string("argument '") + what + "': row " +
                            std::to_string(a.shape(1) > 0 ? i / a.shape(1) : 0) + " is not finite");
  return a;
}

std::vector<double> values(const py::handle& obj, const char* what, int n) {
  Array a = to_array(obj, what);
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n)) {
    const std::string want = n < 0 ? "a 1-D array" : std::to_string(n) + " values";
    throw py::value_error(std::string("argument '") + what + "': expected " + want + ", got shape " +
                          shape_text(a));
  }
  std::vector<double> v(a.data(), a.data() + a.shape(0));
  for (double x : v)
    if (!std::isfinite(x))
      throw py::value_error(std::string("argument '") + what + "': every value must be finite");
  return v;
}

std::string path_text(const py::handle& obj, const char* what) {
  if (py::isinstance<py::str>(obj)) return obj.cast<std::string>();
  try {
    const py::object p = py::module_::import("os").attr("fspath")(obj);
    if (py::isinstance<py::str>(p)) return p.cast<std::string>();
  } catch (const py::error_already_set&) {
  }
  throw py::value_error(std::string("argument '") + what + "': expected a path (str or os.PathLike), got " +
                        std::string(py::str(py::type::of(obj).attr("__name__"))));
}

py::array_t<bool> bool_array(const std::vector<char>& flags) {
  py::array_t<bool> out(static_cast<py::ssize_t>(flags.size()));
  bool* d = out.mutable_data();
  for (std::size_t i = 0; i < flags.size(); ++i) d[i] = flags[i] != 0;
  return out;
}

Array vector_array(const std::vector<double>& v) {
  Array out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

Array improvements_array(const std::vector<Improvement>& improvements) {
  Array out({static_cast<py::ssize_t>(improvements.size()), static_cast<py::ssize_t>(2)});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < improvements.size(); ++i) {
    d[2 * i] = improvements[i].time;
    d[2 * i + 1] = improvements[i].cost;
  }
  return out;
}

ParamValues param_values(const py::handle& dict, const char* what) {
  ParamValues out;
  if (dict.is_none()) return out;
  if (!py::isinstance<py::dict>(dict))
    throw py::value_error(std::string("argument '") + what + "': expected a dict of parameter values");
  for (auto [key, value] : py::reinterpret_borrow<py::dict>(dict)) {
    const std::string name = py::str(key);
    const auto bad = [&] {
      return py::value_error(std::string("argument '") + what + "': parameter '" + name +
                             "' must be a number or a bool, got " +
                             std::string(py::str(py::type::of(value).attr("__name__"))));
    };
    if (py::isinstance<py::bool_>(value)) {
      out[name] = ParamValue(value.cast<bool>());
    } else if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value)) {
      throw bad();
    } else {
      PyObject* f = PyNumber_Float(value.ptr());  // floats, ints, numpy scalars
      if (f == nullptr) {
        PyErr_Clear();
        throw bad();
      }
      out[name] = ParamValue(py::reinterpret_steal<py::float_>(f).cast<double>());
    }
  }
  return out;
}

py::dict param_dict(const ParamValues& values) {
  py::dict d;
  for (const auto& [name, v] : values) {
    switch (v.type()) {
      case ParamType::boolean:
        d[py::str(name)] = v.boolean();
        break;
      case ParamType::integer:
        d[py::str(name)] = v.integer();
        break;
      case ParamType::real:
        d[py::str(name)] = v.real();
        break;
    }
  }
  return d;
}

py::dict spec_dict(const PlannerSpec& spec) {
  py::list params;
  for (const ParamSpec& p : spec.params) {
    py::dict d;
    d["name"] = p.name;
    d["type"] = p.type == ParamType::real ? "real" : p.type == ParamType::integer ? "integer" : "bool";
    d["default"] = p.default_value;
    d["min"] = p.min_value;
    d["max"] = p.max_value;
    d["doc"] = p.doc;
    params.append(d);
  }
  py::dict out;
  out["name"] = spec.name;
  out["display_name"] = spec.display_name;
  out["summary"] = spec.summary;
  out["params"] = params;
  return out;
}

void bind_solution(py::module_& m) {
  py::class_<Solution>(m, "Solution", py::dynamic_attr(), R"(A planner's answer to one query: status (solved,
timeout, iteration_cap, invalid_start, invalid_goal, ...), solved, path (n, D) float64 from start
to goal, cost (its length; inf when not solved), iterations (samples drawn), improvements (k, 2)
of (seconds since the solve began, cost) for anytime planners, seconds (the solve's wall time),
uncounted_seconds and setup_seconds (see PlanResult in planners/problem.hpp).)")
      .def_readwrite("status", &Solution::status)
      .def_readwrite("solved", &Solution::solved)
      .def_readwrite("path", &Solution::path)
      .def_readwrite("cost", &Solution::cost)
      .def_readwrite("iterations", &Solution::iterations)
      .def_readwrite("improvements", &Solution::improvements)
      .def_readwrite("seconds", &Solution::seconds)
      .def_readwrite("uncounted_seconds", &Solution::uncounted_seconds)
      .def_readwrite("setup_seconds", &Solution::setup_seconds)
      .def("__repr__", [](const Solution& s) {
        return "<replan.Solution " + s.status + " cost=" + std::to_string(s.cost) +
               " iterations=" + std::to_string(s.iterations) + ">";
      });
}

}  // namespace replan::python
