#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/fleet_planner.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

void bind_fleet_planner(py::module_& m) {
    py::class_<FleetRequest>(m, "FleetRequest", "A fleet planning request: one RouteRequest per vehicle, and the "
                                                "nodes the fleet has already collected")
        .def(py::init<>())
        .def_readwrite("vehicles", &FleetRequest::vehicles,
                       "One RouteRequest per vehicle: its start, target, battery time and edge times")
        .def_readwrite("collected", &FleetRequest::collected, "Nodes whose scores the fleet has already collected");

    py::class_<FleetPlannerOptions>(m, "FleetPlannerOptions",
                                    "How a fleet is planned: the objective, the iterated local search's effort "
                                    "(kicks, restarts, patience), the time limit and the seed")
        .def(py::init<>())
        .def_property(
            "objective", [](const FleetPlannerOptions& o) { return to_string(o.objective); },
            [](FleetPlannerOptions& o, const std::string& name) { o.objective = route_objective_from_string(name); },
            "'score' (the most node score; ties to the shorter routes) or 'score_fill' (then the batteries filled)")
        .def_readwrite("kicks", &FleetPlannerOptions::kicks,
                       "Iterated local search kicks, shared by the chains (-1: 1 000 per chain)")
        .def_readwrite("restarts", &FleetPlannerOptions::restarts,
                       "Further chains, each building the routes in its own vehicle order and greed (-1: 17 on "
                       "graphs whose vehicles reach at most 120 nodes, else 5)")
        .def_readwrite("patience", &FleetPlannerOptions::patience,
                       "A chain stops after max(patience, the fleet's route nodes) kicks without a better fleet")
        .def_readwrite("time_limit", &FleetPlannerOptions::time_limit,
                       "Bounds the whole call's wall time (s; inf: none); the best fleet so far is returned")
        .def_readwrite("seed", &FleetPlannerOptions::seed, "The search's seed");

    py::class_<FleetPlan>(m, "FleetPlan", "The planned routes of a fleet, one per vehicle")
        .def_readonly("routes", &FleetPlan::routes,
                      "One Route per vehicle, in request order; a route's score is what is credited to it")
        .def_readonly("score", &FleetPlan::score, "The distinct nodes' scores over all routes")
        .def_readonly("owner", &FleetPlan::owner, "For every node the vehicle credited with its score, -1 none")
        .def_readonly("seed", &FleetPlan::seed, "The seed it was planned with")
        .def_readonly("wall_time", &FleetPlan::wall_time, "The whole call's wall time (s)")
        .def_readonly("progress", &FleetPlan::progress,
                      "Each better fleet found, in order (time: the routes' times summed)");

    m.def(
        "_plan_fleet",
        [](const OperatingGraph& graph, FleetRequest request, FleetPlannerOptions options) {
            py::gil_scoped_release release;
            return plan_fleet(graph, request, options);
        },
        py::arg("graph"), py::arg("request"), py::arg("options"));
    m.def(
        "_check_fleet",
        [](const OperatingGraph& graph, const std::vector<std::vector<int>>& routes, const FleetRequest& request) {
            return check_fleet(graph, request, routes);
        },
        py::arg("graph"), py::arg("routes"), py::arg("request"));
}
