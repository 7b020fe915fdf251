#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/bspline.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

namespace {
/// u scalar -> (3,), u array (m,) -> (m,3).
py::object at_parameters(py::handle u, const std::function<Eigen::Vector3d(double)>& f) {
    auto np = py::module_::import("numpy");
    if (np.attr("ndim")(u).cast<int>() == 0) return to_numpy_vector(f(to_double(u, "u")));
    const Eigen::VectorXd us = to_vector(u, "u");
    Eigen::MatrixX3d out(us.size(), 3);
    for (Eigen::Index i = 0; i < us.size(); ++i) out.row(i) = f(us(i)).transpose();
    return to_numpy(out);
}
}  // namespace

void bind_bspline(py::module_& m) {
    py::class_<BSpline>(m, "BSpline", "Clamped 3D B-spline C(u), u in [0, 1]; ends exactly at the end control points")
        .def(py::init([](py::object control_points, py::object degree) {
                 const Eigen::MatrixXd c = to_matrix(control_points, "control_points", 3);
                 return BSpline(c, to_int(degree, "degree"));
             }),
             py::arg("control_points"), py::arg("degree") = 3)
        .def_property_readonly("degree", &BSpline::degree, "The polynomial degree (3: cubic)")
        .def_property_readonly("control_points", [](const BSpline& s) { return to_numpy(s.control_points()); },
                               "The control points, (n, 3) in m; the curve starts and ends at the first and last")
        .def_property_readonly("knots", &BSpline::knots, "The clamped knot vector on [0, 1]")
        .def("evaluate", [](const BSpline& s, py::object u) { return at_parameters(u, [&](double x) { return s.evaluate(x); }); },
             py::arg("u"), "C(u): (3,) for a scalar u, (m,3) for an array")
        .def("derivative",
             [](const BSpline& s, py::object u, py::object order) {
                 const int k = to_int(order, "order");
                 return at_parameters(u, [&](double x) { return s.derivative(x, k); });
             },
             py::arg("u"), py::arg("order") = 1)
        .def("sample", [](const BSpline& s, py::object m_) { return to_numpy(s.sample(to_int(m_, "m"))); },
             py::arg("m"), "m points at evenly spaced parameters")
        .def("sample_arc_length",
             [](const BSpline& s, py::object m_) { return to_numpy(s.sample_arc_length(to_int(m_, "m"))); },
             py::arg("m"), "m points evenly spaced in arc length")
        .def("length", [](const BSpline& s, py::object u) { return s.length(to_double(u, "u")); }, py::arg("u") = 1.0,
             "Arc length from 0 to u");
}
