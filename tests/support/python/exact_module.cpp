// replan_exact: the tests' independent exact 2D checker (support/exact_checker.hpp) for the
// Python tests, so a path that the Python module returns is re-checked by code that shares
// nothing with the planners' checker. Test-only; never installed.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <vector>

#include "exact_checker.hpp"

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

namespace {

exact::Polyline polyline(const Array& a) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw py::value_error("path: expected an (n, 2) array");
  exact::Polyline p;
  for (py::ssize_t i = 0; i < a.shape(0); ++i) p.push_back({a.at(i, 0), a.at(i, 1)});
  return p;
}

std::vector<replan::Box2> boxes(const Array& a, py::ssize_t cols) {
  if (a.ndim() != 2 || a.shape(1) != cols)
    throw py::value_error("boxes: expected (k, " + std::to_string(cols) + ")");
  std::vector<replan::Box2> out;
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    out.push_back({{a.at(i, 0), a.at(i, 1)}, {a.at(i, 2), a.at(i, 3)}});
  return out;
}

}  // namespace

PYBIND11_MODULE(replan_exact, m) {
  m.def(
      "path_hits_boxes",
      [](const Array& path, const Array& rects) {
        return exact::path_hits_boxes(polyline(path), boxes(rects, 4));
      },
      "Does the (n, 2) polyline meet any closed box of the (k, 4) array [lo_x, lo_y, hi_x, hi_y]?");
  m.def(
      "path_hits_sensed",
      [](const Array& path, const Array& pieces) {
        const exact::Polyline p = polyline(path);
        const std::vector<replan::Box2> rects = boxes(pieces, 7);
        for (py::ssize_t i = 0; i < pieces.shape(0); ++i) {
          const replan::Box2& r = rects[static_cast<std::size_t>(i)];
          const double radius = pieces.at(i, 6);
          const bool hit = std::isinf(radius)
                               ? exact::path_hits_boxes(p, {r})
                               : exact::path_hits_sensed(
                                     p, {r}, {replan::Disc{{pieces.at(i, 4), pieces.at(i, 5)}, radius}});
          if (hit) return true;
        }
        return false;
      },
      "Does the polyline meet any sensed piece (rect ∩ disc) of a SensedView.pieces array (k, 7)?");
}
