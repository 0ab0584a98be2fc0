#pragma once
// What every binding file shares: numpy arrays in (checked for shape, converted to float64)
// and out (owning copies), and parameter dicts to ParamValues. A bad shape or a value that is
// not a number becomes a ValueError naming the argument, before any C++ runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "replan/geometry/vec.hpp"
#include "replan/planners/param_table.hpp"
#include "replan/planners/planner_spec.hpp"
#include "replan/planners/problem.hpp"

namespace replan::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// `obj` as a C-contiguous float64 array; ValueError naming `what` when it is not numeric.
Array to_array(const py::handle& obj, const char* what);
// An (n, cols) array (cols > 0) or, with cols < 0, (n, any); a 1-D array of `cols` values is
// taken as one row when one_row_ok. Every value must be finite unless any_values (for callers
// that answer "invalid" for a non-finite row themselves).
Array rows(const py::handle& obj, const char* what, int cols, bool one_row_ok = false,
           bool any_values = false);
// A file-system path given as str or os.PathLike (pathlib.Path), as a string.
std::string path_text(const py::handle& obj, const char* what);
// A fresh bool array of the flags.
py::array_t<bool> bool_array(const std::vector<char>& flags);

// A vector of exactly `n` values (n < 0: any length).
std::vector<double> values(const py::handle& obj, const char* what, int n = -1);

template <int D>
Vec<D> point(const py::handle& obj, const char* what) {
  const std::vector<double> v = values(obj, what, D);
  Vec<D> p{};
  for (int i = 0; i < D; ++i) p[i] = v[static_cast<std::size_t>(i)];
  return p;
}

// A fresh (n, D) float64 array holding the points.
template <int D>
Array path_array(const std::vector<Vec<D>>& path) {
  Array out({static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(D)});
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < path.size(); ++i)
    for (int j = 0; j < D; ++j) data[i * D + static_cast<std::size_t>(j)] = path[i][j];
  return out;
}
template <int D>
Array vec_array(const Vec<D>& v) {
  Array out(static_cast<py::ssize_t>(D));
  for (int j = 0; j < D; ++j) out.mutable_data()[j] = v[j];
  return out;
}

Array vector_array(const std::vector<double>& v);
// Improvements as a (k, 2) array of (seconds since solve() began, cost).
Array improvements_array(const std::vector<Improvement>& improvements);

// What Planner.solve and ArmPlanner.solve return (replan.Solution): plain fields, so a call
// costs one object and two arrays; extra attributes may be set on it (plan() adds `checker`).
struct Solution {
  std::string status;
  bool solved = false;
  py::object path;    // (n, D) float64
  double cost = 0.0;  // path length; inf when not solved
  std::uint64_t iterations = 0;
  py::object improvements;  // (k, 2): seconds since the solve began, cost
  double seconds = 0.0;     // wall time of the solve
  double uncounted_seconds = 0.0, setup_seconds = 0.0;
};

template <int D>
Solution solution(const PlanResult<D>& r, double seconds) {
  Solution s;
  s.status = std::string(to_string(r.status));
  s.solved = r.solved();
  s.path = path_array<D>(r.path);
  s.cost = r.solved() ? r.cost : std::numeric_limits<double>::infinity();
  s.iterations = r.iterations;
  s.improvements = improvements_array(r.improvements);
  s.seconds = seconds;
  s.uncounted_seconds = r.uncounted_seconds;
  s.setup_seconds = r.setup_seconds;
  return s;
}
void bind_solution(py::module_& m);

// A {name: number or bool} dict as parameter values (the catalog checks names and ranges).
ParamValues param_values(const py::handle& dict, const char* what);
py::dict param_dict(const ParamValues& values);
py::dict spec_dict(const PlannerSpec& spec);

}  // namespace replan::python
