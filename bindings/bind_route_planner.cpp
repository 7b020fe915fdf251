#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/route_planner.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

namespace {
/// Node indices from a Python sequence of integers.
std::vector<int> to_nodes(py::handle obj, const std::string& name) {
    std::vector<int> out;
    if (obj.is_none()) return out;
    for (py::handle item : py::iter(obj)) out.push_back(to_int(item, name));
    return out;
}
}  // namespace

void bind_route_planner(py::module_& m) {
    py::class_<RouteRequest>(m, "RouteRequest", "A planning request: start, target, budget, edge times, re-planning state")
        .def(py::init<>())
        .def_readwrite("start", &RouteRequest::start, "The node the route leaves")
        .def_readwrite("target", &RouteRequest::target, "The node the route ends at (may be the start)")
        .def_readwrite("budget", &RouteRequest::budget, "The time the route must fit: T_tau or the remaining time (s)")
        .def_property(
            "edge_times", [](const RouteRequest& r) { return to_numpy(r.edge_times); },
            [](RouteRequest& r, py::object v) { r.edge_times = to_matrix(v, "edge_times", 2); },
            "(m, 2) expected times t_ij of every edge, each direction (s)")
        .def_readwrite("removed_edges", &RouteRequest::removed_edges,
                       "Edge indices that may not be used (already flown)")
        .def_readwrite("collected", &RouteRequest::collected, "Nodes whose scores were already collected");

    py::class_<RoutePlannerOptions>(m, "RoutePlannerOptions",
                                    "How a route is planned: the solver, the objective, the optimiser settings, the "
                                    "local search effort (memetic iterations, rounds, kicks, restarts) and the threads")
        .def(py::init<>())
        .def_readwrite("solver", &RoutePlannerOptions::solver,
                       "'foa+ls' (default), 'foa' or 'nlopt:<ALGORITHM>' (solver_names('route'))")
        .def_property(
            "objective", [](const RoutePlannerOptions& o) { return to_string(o.objective); },
            [](RoutePlannerOptions& o, const std::string& name) { o.objective = route_objective_from_string(name); },
            "'score' (the most node score), 'score_fill' (then the battery filled) or 'time_fit' (eq. 8)")
        .def_readwrite("settings", &RoutePlannerOptions::settings,
                       "The optimisers' settings (seed, FOA population, time limit, ...)")
        .def_readwrite("memetic_iterations", &RoutePlannerOptions::memetic_iterations,
                       "'foa+ls': FOA generations, each decoded route improved")
        .def_readwrite("local_search_rounds", &RoutePlannerOptions::local_search_rounds,
                       "'foa+ls': local search passes per decoded route")
        .def_readwrite("kicks", &RoutePlannerOptions::kicks,
                       "'foa+ls': iterated local search kicks, shared by the chains")
        .def_readwrite("restarts", &RoutePlannerOptions::restarts,
                       "'foa+ls': further chains, each from the fastest route through a node drawn by the seed")
        .def_readwrite("threads", &RoutePlannerOptions::threads, "Workers that run the chains, one core each");

    py::class_<RouteProgress>(m, "RouteProgress", "The best route so far at a moment of the search")
        .def_readonly("seconds", &RouteProgress::seconds, "since the call began")
        .def_readonly("score", &RouteProgress::score, "the route's score")
        .def_readonly("time", &RouteProgress::time, "the route's time T_R (s)")
        .def("__repr__", [](const RouteProgress& p) {
            return "RouteProgress(seconds=" + std::to_string(p.seconds) + ", score=" + std::to_string(p.score) +
                   ", time=" + std::to_string(p.time) + ")";
        });

    py::class_<Route>(m, "Route", "A planned route: a walk from start to target within the budget")
        .def_property_readonly("status", [](const Route& r) { return to_string(r.status); },
                               "'feasible' or 'infeasible'")
        .def_readonly("message", &Route::message, "Why no route was found, when infeasible")
        .def_readonly("nodes", &Route::nodes, "The walk, start first and target last")
        .def_property_readonly("expected_leg_times", [](const Route& r) { return doubles(r.expected_leg_times); },
                               "Each step's expected time t_ij (s)")
        .def_readonly("time", &Route::time, "The route's expected time T_R (s)")
        .def_readonly("score", &Route::score, "The scores of the distinct nodes on the route")
        .def_readonly("budget", &Route::budget, "The budget it was planned for (s)")
        .def_readonly("cost", &Route::cost, "The objective's cost (-score, or eq. 8 for time_fit)")
        .def_readonly("shortest_time", &Route::shortest_time, "The fastest start -> target time (s)")
        .def_readonly("solver", &Route::solver, "The solver that planned it")
        .def_property_readonly("solver_status", [](const Route& r) { return to_string(r.solver_status); },
                               "The optimiser's status")
        .def_readonly("evaluations", &Route::evaluations, "Objective evaluations by the optimiser")
        .def_readonly("seed", &Route::seed, "The seed it was planned with")
        .def_readonly("wall_time", &Route::wall_time, "The whole call's wall time (s)")
        .def_readonly("log", &Route::log, "The optimiser's per-iteration log")
        .def_readonly("progress", &Route::progress, "each better route found, in order: the convergence")
        .def("__repr__", [](const Route& r) {
            return "Route(status='" + to_string(r.status) + "', nodes=" + std::to_string(r.nodes.size()) +
                   ", time=" + std::to_string(r.time) + ", score=" + std::to_string(r.score) + ")";
        });

    m.def(
        "_plan_route",
        [](const OperatingGraph& graph, RouteRequest request, RoutePlannerOptions options) {
            py::gil_scoped_release release;
            return plan_route(graph, request, options);
        },
        py::arg("graph"), py::arg("request"), py::arg("options"));

    m.def(
        "expected_edge_times",
        [](const OperatingGraph& graph, Vehicle vehicle, const std::string& cost_model,
           std::shared_ptr<CurrentField> field, py::object delays) {
            const Eigen::VectorXd d = delays.is_none() ? Eigen::VectorXd() : to_vector(delays, "delays");
            const CostModel model = cost_model_from_string(cost_model);
            Eigen::MatrixX2d times;
            {
                py::gil_scoped_release release;
                times = expected_edge_times(graph, vehicle, model, field.get(), d);
            }
            return to_numpy(times);
        },
        py::arg("graph"), py::arg("vehicle"), py::kw_only(), py::arg("cost_model") = "physical",
        py::arg("field") = nullptr, py::arg("delays") = py::none(),
        "(m, 2) expected edge times t_ij: column 0 along edges[k], column 1 back (inf: the current wins)");

    py::class_<DroppedEdge>(m, "DroppedEdge", "An edge direction that cannot be flown, and why.")
        .def_readonly("edge", &DroppedEdge::edge, "index into graph.edges")
        .def_readonly("from_node", &DroppedEdge::from_node, "The node the direction leaves")
        .def_readonly("to_node", &DroppedEdge::to_node, "The node it reaches")
        .def_readonly("reason", &DroppedEdge::reason, "Why it cannot be flown")
        .def("__repr__", [](const DroppedEdge& d) {
            return "DroppedEdge(edge=" + std::to_string(d.edge) + ", " + std::to_string(d.from_node) + " -> " +
                   std::to_string(d.to_node) + ": " + d.reason + ")";
        });

    m.def(
        "dropped_edges",
        [](const OperatingGraph& graph, py::object edge_times, Vehicle vehicle, std::shared_ptr<CurrentField> field) {
            const Eigen::MatrixX2d times = to_matrix(edge_times, "edge_times", 2);
            py::gil_scoped_release release;
            return dropped_edges(graph, times, vehicle, field.get());
        },
        py::arg("graph"), py::arg("edge_times"), py::arg("vehicle"), py::kw_only(), py::arg("field") = nullptr,
        "The infinite directions of edge_times (from expected_edge_times), each with its reason: an end out of "
        "the water, land or an obstacle across the straight line with no way round, or a current the vehicle "
        "cannot beat.");

    m.def(
        "check_route",
        [](const OperatingGraph& graph, py::object nodes, RouteRequest request) {
            return check_route(graph, request, to_nodes(nodes, "nodes"));
        },
        py::arg("graph"), py::arg("nodes"), py::arg("request"),
        "'' when the walk is a valid route for the request, else why not");
    m.def("route_time_fit_cost", &route_time_fit_cost, py::arg("route_time"), py::arg("battery_time"),
          "The paper's eq. 8: |T_R - T_tau| * max(0, T_R / T_tau)");
}
