// replan._replan: the compiled part of the Python package `replan` (python/replan/__init__.py
// re-exports it with the pure-Python helpers). replan::Error becomes replan.Error, a ValueError
// with the CLI's message.
#include "bindings.hpp"
#include "common.hpp"
#include "replan/core/error.hpp"
#include "replan/incremental/records_json.hpp"

PYBIND11_MODULE(_replan, m) {
  m.doc() = "replan: real-time incremental motion planning (the compiled module; import replan)";
  pybind11::register_exception<replan::Error>(m, "Error", PyExc_ValueError);
  m.attr("Error").attr("__doc__") =
      "Bad input: a file, field, option or parameter that replan refuses. The message names it and the "
      "problem, as the command line's does. A subclass of ValueError.";
  m.attr("__version__") = replan::replan_version();
  replan::python::bind_solution(m);
  replan::python::bind_worlds(m);
  replan::python::bind_planning_2d(m);
  replan::python::bind_experiments(m);
  replan::python::bind_arm(m);
}
