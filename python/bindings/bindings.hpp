#pragma once
// One function per binding file; module.cpp calls them in order.
#include <pybind11/pybind11.h>

namespace replan::python {

void bind_worlds(pybind11::module_& m);
void bind_planning_2d(pybind11::module_& m);
void bind_experiments(pybind11::module_& m);
void bind_arm(pybind11::module_& m);

}  // namespace replan::python
