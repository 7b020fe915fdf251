// The private extension module auvplan._core; python/auvplan re-exports it.
#include <pybind11/pybind11.h>

#include "auvplan/version.hpp"

namespace py = pybind11;

void bind_error(py::module_& m);
void bind_units(py::module_& m);
void bind_vehicle(py::module_& m);
void bind_current(py::module_& m);
void bind_obstacles(py::module_& m);
void bind_graph(py::module_& m);
void bind_bspline(py::module_& m);
void bind_kinematics(py::module_& m);
void bind_optimizer(py::module_& m);
void bind_reference_planner(py::module_& m);
void bind_local_planner(py::module_& m);
void bind_route_planner(py::module_& m);
void bind_fleet_planner(py::module_& m);
void bind_mission(py::module_& m);
void bind_fleet_mission(py::module_& m);
void bind_zermelo(py::module_& m);

PYBIND11_MODULE(_core, m) {
    m.doc() = "auvplan C++ core (private; use the auvplan package)";
    m.attr("__version__") = auvplan::kVersion;
    bind_error(m);
    bind_units(m);
    bind_vehicle(m);
    bind_current(m);
    bind_obstacles(m);
    bind_graph(m);
    bind_bspline(m);
    bind_kinematics(m);
    bind_optimizer(m);
    bind_reference_planner(m);
    bind_local_planner(m);
    bind_route_planner(m);
    bind_fleet_planner(m);
    bind_mission(m);
    bind_fleet_mission(m);
    bind_zermelo(m);
}
