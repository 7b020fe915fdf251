#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/zermelo.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

void bind_zermelo(py::module_& m) {
    py::class_<LinearShearField, CurrentField, std::shared_ptr<LinearShearField>>(m, "LinearShearField",
                                                                                 "u = rate * y, v = 0")
        .def(py::init([](py::object rate) { return std::make_shared<LinearShearField>(to_double(rate, "rate")); }),
             py::arg("rate"))
        .def_property_readonly("rate", &LinearShearField::rate, "The shear rate: u = rate * y (1/s)");
    py::class_<BrysonHoField, CurrentField, std::shared_ptr<BrysonHoField>>(
        m, "BrysonHoField", "Bryson & Ho's swirl: c = (y w, -x w), w = exp(-x^2 - y^2 + 0.25)")
        .def(py::init<>());

    py::class_<ZermeloCase>(m, "ZermeloCase", "A leg with a known minimum time")
        .def_readonly("name", &ZermeloCase::name, "The case's name")
        .def_property_readonly("start", [](const ZermeloCase& c) { return to_numpy_vector(c.start); },
                               "The start point (m)")
        .def_property_readonly("goal", [](const ZermeloCase& c) { return to_numpy_vector(c.goal); },
                               "The goal point (m)")
        .def_property_readonly("field", [](const ZermeloCase& c) { return std::const_pointer_cast<CurrentField>(c.field); }, "The current field")
        .def_readonly("speed", &ZermeloCase::speed, "The vehicle's speed (m/s)")
        .def_readonly("optimum", &ZermeloCase::optimum, "The known minimum time (s)")
        .def_readonly("trap", &ZermeloCase::trap, "A known local optimum that traps solvers (s; 0: none)")
        .def("__repr__", [](const ZermeloCase& c) {
            return "ZermeloCase('" + c.name + "', optimum=" + std::to_string(c.optimum) + ")";
        });
    m.def("zermelo_cases", &zermelo_cases, "The Zermelo problems with known optima the planners are tested on");
}
