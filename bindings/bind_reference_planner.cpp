#include <pybind11/pybind11.h>

#include "auvplan/reference_planner.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

void bind_reference_planner(py::module_& m) {
    py::class_<ReferencePath>(m, "ReferencePath", "A near time-optimal leg from the lattice reference planner")
        .def_readonly("reachable", &ReferencePath::reachable, "True when the lattice found a path")
        .def_readonly("message", &ReferencePath::message, "Why, when not reachable")
        .def_property_readonly("points", [](const ReferencePath& r) { return to_numpy(r.points); },
                               "The path's vertices, (n, 3) in m")
        .def_readonly("travel_time", &ReferencePath::travel_time, "The path's time (s)")
        .def_readonly("lattice_nodes", &ReferencePath::lattice_nodes, "Lattice nodes searched")
        .def("__repr__", [](const ReferencePath& r) {
            return "ReferencePath(reachable=" + std::string(r.reachable ? "True" : "False") +
                   ", travel_time=" + std::to_string(r.travel_time) + ", points=" + std::to_string(r.points.rows()) + ")";
        });

    py::class_<ReferencePlannerOptions>(m, "ReferencePlannerOptions",
                                        "The lattice reference planner's grid, stencil, window, start time, sampling, "
                                        "relaxation sweeps and clearance")
        .def(py::init<>())
        .def_readwrite("grid_cells", &ReferencePlannerOptions::grid_cells,
                       "Lattice cells along the longer side of the window")
        .def_readwrite("stencil_radius", &ReferencePlannerOptions::stencil_radius,
                       "Move stencil radius (2: 16 headings, 3: 32, 4: 48, 5: 80)")
        .def_readwrite("window_margin", &ReferencePlannerOptions::window_margin,
                       "The window grows the start-goal box by this times the leg length on every side")
        .def_readwrite("start_time", &ReferencePlannerOptions::start_time,
                       "Time at the start (s): where a time-varying field is read")
        .def_readwrite("samples_per_move", &ReferencePlannerOptions::samples_per_move,
                       "Segments per lattice move at which the current is read")
        .def_readwrite("relax_sweeps", &ReferencePlannerOptions::relax_sweeps,
                       "Sweeps of the off-lattice relaxation of the path's vertices")
        .def_readwrite("clearance", &ReferencePlannerOptions::clearance,
                       "How far the path keeps from obstacles and land (m; 0: none)");

    const ReferencePlannerOptions d;
    m.def(
        "reference_path",
        [](py::object start, py::object goal, const CurrentField& field, py::object speed, py::object grid_cells,
           py::object stencil_radius, py::object window_margin, py::object start_time, py::object samples_per_move,
           py::object relax_sweeps, py::object clearance) {
            const Eigen::Vector3d a = to_vector(start, "start", 3), b = to_vector(goal, "goal", 3);
            const double v = to_double(speed, "speed");
            ReferencePlannerOptions o;
            o.grid_cells = to_int(grid_cells, "grid_cells");
            o.stencil_radius = to_int(stencil_radius, "stencil_radius");
            o.window_margin = to_double(window_margin, "window_margin");
            o.start_time = to_double(start_time, "start_time");
            o.samples_per_move = to_int(samples_per_move, "samples_per_move");
            o.relax_sweeps = to_int(relax_sweeps, "relax_sweeps");
            o.clearance = to_double(clearance, "clearance");
            py::gil_scoped_release release;
            return plan_reference_path(a, b, field, v, o);
        },
        py::arg("start"), py::arg("goal"), py::arg("field"), py::arg("speed"), py::kw_only(),
        py::arg("grid_cells") = d.grid_cells, py::arg("stencil_radius") = d.stencil_radius,
        py::arg("window_margin") = d.window_margin, py::arg("start_time") = d.start_time,
        py::arg("samples_per_move") = d.samples_per_move, py::arg("relax_sweeps") = d.relax_sweeps,
        py::arg("clearance") = d.clearance,
        "Near time-optimal leg start -> goal (physical model) by lattice Dijkstra, shortcuts and relaxation");
}
