#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "auvplan/bathymetry.hpp"
#include "auvplan/obstacles.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

namespace {
Eigen::Vector3d point3(py::handle obj, const std::string& name) {
    const Eigen::VectorXd v = to_vector(obj, name, 3);
    return {v(0), v(1), v(2)};
}
}  // namespace

void bind_obstacles(py::module_& m) {
    py::class_<Bathymetry, std::shared_ptr<Bathymetry>>(
        m, "Bathymetry",
        "The seabed: Bathymetry(x, y, depth) with increasing axes x (nx,), y (ny,) or node positions x, y (ny, nx) "
        "in metres of the local frame, and depth (ny, nx) in m, positive down (land negative, NaN no data); "
        "bilinear in each cell")
        .def(py::init([](py::object x, py::object y, py::object depth) {
                 const Eigen::MatrixXd d = to_matrix(depth, "depth", -1);
                 auto np = py::module_::import("numpy");
                 if (np.attr("ndim")(x).cast<int>() == 1)
                     return std::make_shared<Bathymetry>(Bathymetry::regular(to_vector(x, "x"), to_vector(y, "y"), d));
                 return std::make_shared<Bathymetry>(to_matrix(x, "x", -1), to_matrix(y, "y", -1), d);
             }),
             py::arg("x"), py::arg("y"), py::arg("depth"))
        .def(
            "depth",
            [](const Bathymetry& b, py::handle given) -> py::object {
                const Eigen::MatrixXd p = to_matrix(as_batch(given), "points", 2, 3);
                Eigen::VectorXd out(p.rows());
                for (Eigen::Index k = 0; k < p.rows(); ++k) out(k) = b.depth(p(k, 0), p(k, 1));
                if (one_point(given)) return py::float_(out(0));
                return to_numpy_vector(out);
            },
            py::arg("points"), "Seabed depth (m, positive down) at points (m,2|3); NaN where unknown; a single point "
                               "(x, y[, z]) gives one depth")
        .def_property_readonly("resolution", &Bathymetry::resolution, "The grid spacing (m)")
        .def_property_readonly("px", [](const Bathymetry& b) { return to_numpy(b.px()); }, "The grid's x axis (m east)")
        .def_property_readonly("py", [](const Bathymetry& b) { return to_numpy(b.py()); },
                               "The grid's y axis (m north)")
        .def_property_readonly("depths", [](const Bathymetry& b) { return to_numpy(b.depths()); }, "The seabed depth at each grid point, (ny, nx) in m, positive down (land: negative; NaN: no data)");

    py::class_<NoGoZone>(m, "NoGoZone",
                         "A forbidden polygon area: rings (each (n,2) in metres; outer boundaries and holes, even-odd), "
                         "between min_depth and max_depth (m, positive down; the whole water column by default)")
        .def(py::init([](py::list rings, double min_depth, double max_depth, const std::string& name) {
                 NoGoZone z;
                 for (std::size_t k = 0; k < rings.size(); ++k)
                     z.rings.push_back(to_matrix(rings[k], "rings[" + std::to_string(k) + "]", 2));
                 z.min_depth = min_depth;
                 z.max_depth = max_depth;
                 z.name = name;
                 return z;
             }),
             py::arg("rings"), py::kw_only(), py::arg("min_depth") = -std::numeric_limits<double>::infinity(),
             py::arg("max_depth") = std::numeric_limits<double>::infinity(), py::arg("name") = "")
        .def_property_readonly("rings",
                               [](const NoGoZone& z) {
                                   py::list out;
                                   for (const auto& r : z.rings) out.append(to_numpy(r));
                                   return out;
                               }, "The polygon's rings (filled by the even-odd rule), each (k, 2) in m")
        .def_readonly("min_depth", &NoGoZone::min_depth, "The zone forbids depths from here (m; 0: from the surface)")
        .def_readonly("max_depth", &NoGoZone::max_depth, "... to here (m; inf: to the seabed)")
        .def_readonly("name", &NoGoZone::name, "The zone's name")
        .def("__repr__", [](const NoGoZone& z) {
            return "NoGoZone(name='" + z.name + "', rings=" + std::to_string(z.rings.size()) + ", depths " +
                   std::to_string(z.min_depth) + " .. " + std::to_string(z.max_depth) + " m)";
        });

    py::class_<Obstacles, std::shared_ptr<Obstacles>>(
        m, "Obstacles",
        "Where the vehicle may not go: zones (NoGoZone list), the seabed (Bathymetry) with min_altitude above it "
        "(m), and max_depth (m)")
        .def(py::init([](std::vector<NoGoZone> zones, std::shared_ptr<Bathymetry> seabed, double min_altitude,
                         double max_depth) {
                 return std::make_shared<Obstacles>(std::move(zones), std::move(seabed), min_altitude, max_depth);
             }),
             py::arg("zones") = std::vector<NoGoZone>{}, py::kw_only(), py::arg("bathymetry") = nullptr,
             py::arg("min_altitude") = 0.0, py::arg("max_depth") = std::numeric_limits<double>::infinity())
        .def(
            "blocked",
            [](const Obstacles& o, py::handle given) -> py::object {
                const Eigen::MatrixXd p = to_matrix(as_batch(given), "points", 3);
                std::vector<bool> out(static_cast<std::size_t>(p.rows()));
                for (Eigen::Index k = 0; k < p.rows(); ++k) out[static_cast<std::size_t>(k)] = o.blocked(p.row(k).transpose());
                if (one_point(given)) return py::bool_(out[0]);
                return py::array_t<bool>(py::cast(out));
            },
            py::arg("points"), "Per point (m,3): True where it is forbidden; a single point (3,) gives one answer")
        .def(
            "reason", [](const Obstacles& o, py::handle point) { return o.reason(point3(point, "point")); },
            py::arg("point"), "Why the point (3,) is forbidden, '' when it is not")
        .def(
            "segment_blocked",
            [](const Obstacles& o, py::handle a, py::handle b) { return o.segment_blocked(point3(a, "a"), point3(b, "b")); },
            py::arg("a"), py::arg("b"), "True when some point of the straight segment a -> b (3,) is forbidden")
        .def_property_readonly("zones", &Obstacles::zones, "The no-go zones (NoGoZone)")
        .def_property_readonly("bathymetry", &Obstacles::seabed, "The seabed (Bathymetry), or None")
        .def_property_readonly("min_altitude", &Obstacles::min_altitude, "The least height above the seabed (m)")
        .def_property_readonly("max_depth", &Obstacles::max_depth, "The deepest operating depth (m; 0: no limit)");

    py::class_<ObstructedField, CurrentField, std::shared_ptr<ObstructedField>>(
        m, "ObstructedField",
        "A current field with obstacles: ObstructedField(field, obstacles); the current where the vehicle may "
        "go, NaN (forbidden to the planners) where it may not; straight segments checked exactly")
        .def(py::init([](std::shared_ptr<CurrentField> field, std::shared_ptr<Obstacles> obstacles) {
                 return std::make_shared<ObstructedField>(std::move(field), std::move(obstacles));
             }),
             py::arg("field"), py::arg("obstacles"))
        .def_property_readonly("field", [](const ObstructedField& f) { return std::const_pointer_cast<CurrentField>(f.field()); }, "The current field inside the water")
        .def_property_readonly("obstacles",
                               [](const ObstructedField& f) { return std::const_pointer_cast<Obstacles>(f.obstacles()); }, "The obstacles (Obstacles)");
}
