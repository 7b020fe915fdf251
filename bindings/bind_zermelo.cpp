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
        .def_property_readonly("rate", &LinearShearField::rate);
    py::class_<BrysonHoField, CurrentField, std::shared_ptr<BrysonHoField>>(
        m, "BrysonHoField", "Bryson & Ho's swirl: c = (y w, -x w), w = exp(-x^2 - y^2 + 0.25)")
        .def(py::init<>());

    py::class_<ZermeloCase>(m, "ZermeloCase", "A leg with a known minimum time")
        .def_readonly("name", &ZermeloCase::name)
        .def_property_readonly("start", [](const ZermeloCase& c) { return to_numpy_vector(c.start); })
        .def_property_readonly("goal", [](const ZermeloCase& c) { return to_numpy_vector(c.goal); })
        .def_property_readonly("field", [](const ZermeloCase& c) { return std::const_pointer_cast<CurrentField>(c.field); })
        .def_readonly("speed", &ZermeloCase::speed)
        .def_readonly("optimum", &ZermeloCase::optimum)
        .def_readonly("trap", &ZermeloCase::trap)
        .def("__repr__", [](const ZermeloCase& c) {
            return "ZermeloCase('" + c.name + "', optimum=" + std::to_string(c.optimum) + ")";
        });
    m.def("zermelo_cases", &zermelo_cases, "The Zermelo problems with known optima the planners are tested on");
}
