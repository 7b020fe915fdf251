#include <pybind11/pybind11.h>

#include "auvplan/units.hpp"

namespace py = pybind11;

void bind_units(py::module_& m) {
    auto u = m.def_submodule("units", "Knots and degrees to SI and back (1 kn = 1852/3600 m/s)");
    using namespace auvplan::units;
    u.attr("KNOT") = kKnot;
    u.def("knots_to_mps", &knots_to_mps, py::arg("knots"));
    u.def("mps_to_knots", &mps_to_knots, py::arg("mps"));
    u.def("deg_to_rad", &deg_to_rad, py::arg("deg"));
    u.def("rad_to_deg", &rad_to_deg, py::arg("rad"));
}
