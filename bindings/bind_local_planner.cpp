#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/local_planner.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

void bind_local_planner(py::module_& m) {
    py::class_<MapBounds>(m, "MapBounds", "An axis-aligned box the path must stay in (m); inf: no limit")
        .def(py::init<>())
        .def_readwrite("x_min", &MapBounds::x_min, "The box's west edge (m; -inf: no limit)")
        .def_readwrite("x_max", &MapBounds::x_max, "The box's east edge (m; inf: no limit)")
        .def_readwrite("y_min", &MapBounds::y_min, "The box's south edge (m; -inf: no limit)")
        .def_readwrite("y_max", &MapBounds::y_max, "The box's north edge (m; inf: no limit)")
        .def_readwrite("z_min", &MapBounds::z_min, "The shallowest depth allowed (m)")
        .def_readwrite("z_max", &MapBounds::z_max, "The deepest depth allowed (m)");

    py::class_<LocalPathProblemOptions>(m, "LocalPathProblemOptions",
                                        "How one leg is posed: B-spline control points and degree, samples, the search "
                                        "box margins, the map bounds and the path cost")
        .def(py::init<>())
        .def_readwrite("control_points", &LocalPathProblemOptions::control_points,
                       "Interior control points (the decision variables); the two end points are fixed")
        .def_readwrite("degree", &LocalPathProblemOptions::degree, "The B-spline's degree")
        .def_readwrite("samples", &LocalPathProblemOptions::samples,
                       "Spline samples at which each candidate is evaluated")
        .def_readwrite("along_margin", &LocalPathProblemOptions::along_margin,
                       "Search window along the track: [-along_margin L, (1 + along_margin) L], L the leg length")
        .def_readwrite("cross_margin", &LocalPathProblemOptions::cross_margin,
                       "Search window across the track: [-cross_margin L, cross_margin L]")
        .def_readwrite("depth_margin", &LocalPathProblemOptions::depth_margin,
                       "Depth window beyond the end points' depths (m; 0: depth steps evenly from start to goal)")
        .def_readwrite("map", &LocalPathProblemOptions::map, "The map box the path stays in (MapBounds)")
        .def_readwrite("cost", &LocalPathProblemOptions::cost,
                       "The cost model, penalty weights and start time (PathCostOptions)");

    py::class_<LocalPathProblem>(m, "LocalPathProblem",
                                 "One leg's control-point problem (leg frame), for use with any optimiser")
        .def(py::init([](py::object start, py::object goal, const CurrentField& field, Vehicle vehicle,
                         LocalPathProblemOptions options) {
                 return LocalPathProblem(to_vector(start, "start", 3), to_vector(goal, "goal", 3), field, vehicle,
                                         options);
             }),
             py::arg("start"), py::arg("goal"), py::arg("field"), py::arg("vehicle"),
             py::arg("options") = LocalPathProblemOptions{}, py::keep_alive<1, 4>())
        .def_property_readonly("dimension", &LocalPathProblem::dimension, "The number of decision variables")
        .def_property_readonly("bounds",
                               [](const LocalPathProblem& p) {
                                   Eigen::MatrixXd b(p.dimension(), 2);
                                   b.col(0) = p.lower_bounds();
                                   b.col(1) = p.upper_bounds();
                                   return to_numpy(b);
                               }, "(dimension, 2) rows (lower, upper)")
        .def_property_readonly("leg_length", &LocalPathProblem::leg_length, "The leg's horizontal length (m)")
        .def("evaluate",
             [](const LocalPathProblem& p, py::object x) {
                 const Eigen::VectorXd v = to_vector(x, "x", p.dimension());
                 py::gil_scoped_release release;
                 return p.evaluate_cost(v);
             }, py::arg("x"), "PathCost of the candidate x at the problem's samples")
        .def("control_points",
             [](const LocalPathProblem& p, py::object x) {
                 return to_numpy(p.control_points(to_vector(x, "x", p.dimension())));
             }, py::arg("x"))
        .def("path",
             [](const LocalPathProblem& p, py::object x, py::object m) {
                 const int samples = to_int(m, "m");
                 if (samples < 2) bad("m", m, "must be at least 2");
                 return to_numpy(p.path(to_vector(x, "x", p.dimension()), samples));
             }, py::arg("x"), py::arg("m") = 201, "The path of x at m points evenly spaced in arc length")
        .def("straight", [](const LocalPathProblem& p) { return to_numpy_vector(p.straight()); })
        .def("fit", [](const LocalPathProblem& p, py::object poly) {
            return to_numpy_vector(p.fit(to_matrix(poly, "polyline", 3)));
        }, py::arg("polyline"));

    py::class_<LocalPathOptions>(m, "LocalPathOptions",
                                 "How one leg is planned: the problem, the solver and its settings, the reference "
                                 "stage, the polish and the output sampling")
        .def(py::init<>())
        .def_readwrite("solver", &LocalPathOptions::solver,
                       "'foa' (the paper's) or 'nlopt:<ALGORITHM>' (solver_names('local_path'))")
        .def_readwrite("settings", &LocalPathOptions::settings,
                       "The solvers' settings (the FOA at 100 iterations by default)")
        .def_readwrite("problem", &LocalPathOptions::problem, "How the leg is posed (LocalPathProblemOptions)")
        .def_readwrite("reference_seed", &LocalPathOptions::reference_seed,
                       "Put a fitted lattice reference path into the initial population")
        .def_readwrite("reference", &LocalPathOptions::reference,
                       "The lattice of the reference seed (ReferencePlannerOptions)")
        .def_readwrite("polish", &LocalPathOptions::polish,
                       "A local solver run from the best point ('nlopt:LN_...'; '' for none)")
        .def_readwrite("polish_evaluations", &LocalPathOptions::polish_evaluations, "The polish's evaluation budget")
        .def_readwrite("spread_candidates", &LocalPathOptions::spread_candidates,
                       "Cross-track bulges of the straight leg in the initial population")
        .def_property(
            "initial_path", [](const LocalPathOptions& o) { return to_numpy(o.initial_path); },
            [](LocalPathOptions& o, py::object v) {
                o.initial_path = v.is_none() ? Eigen::MatrixX3d(0, 3) : Eigen::MatrixX3d(to_matrix(v, "initial_path", 3));
            }, "Warm start: a previous path (m, 3) fitted into the initial population")
        .def_readwrite("output_samples", &LocalPathOptions::output_samples,
                       "Points of the returned path, evenly spaced in arc length");

    py::class_<LocalPathLog>(m, "LocalPathLog",
                             "Per-iteration search log: population cost spread and the best path's violations")
        .def_property_readonly("iteration", [](const LocalPathLog& l) { return integers(l.iteration); },
                               "Iteration numbers")
        .def_property_readonly("evaluations", [](const LocalPathLog& l) { return integers(l.evaluations); },
                               "Cumulative evaluations at each iteration")
        .def_property_readonly("best", [](const LocalPathLog& l) { return doubles(l.best); },
                               "The best cost so far (s)")
        .def_property_readonly("mean", [](const LocalPathLog& l) { return doubles(l.mean); },
                               "The population's mean cost (s)")
        .def_property_readonly("q25", [](const LocalPathLog& l) { return doubles(l.q25); },
                               "The population's 25th percentile cost (s)")
        .def_property_readonly("median", [](const LocalPathLog& l) { return doubles(l.median); },
                               "The population's median cost (s)")
        .def_property_readonly("q75", [](const LocalPathLog& l) { return doubles(l.q75); },
                               "The population's 75th percentile cost (s)")
        .def_property_readonly("worst", [](const LocalPathLog& l) { return doubles(l.worst); },
                               "The population's worst cost (s)")
        .def_property_readonly("travel_time", [](const LocalPathLog& l) { return doubles(l.travel_time); },
                               "The best path's travel time (s)")
        .def_property_readonly("violations",
                               [](const LocalPathLog& l) {
                                   py::dict d;
                                   d["surge"] = doubles(l.surge);
                                   d["sway"] = doubles(l.sway);
                                   d["pitch"] = doubles(l.pitch);
                                   d["yaw_rate"] = doubles(l.yaw_rate);
                                   d["crab"] = doubles(l.crab);
                                   d["current"] = doubles(l.current);
                                   return d;
                               }, "constraint name -> the best path's violation at each iteration")
        .def("__len__", &LocalPathLog::size);

    py::class_<LocalPath>(m, "LocalPath", "One leg's planned path")
        .def_property_readonly("status", [](const LocalPath& p) { return to_string(p.status); },
                               "'feasible', 'limits_violated' or 'unreachable'")
        .def_readonly("message", &LocalPath::message, "Why, when not feasible")
        .def_property_readonly("points", [](const LocalPath& p) { return to_numpy(p.points); },
                               "The path's samples, (output_samples, 3) in m")
        .def_property_readonly("control_points", [](const LocalPath& p) { return to_numpy(p.control_points); },
                               "All control points, end points included, (n, 3) in m")
        .def_property_readonly("x", [](const LocalPath& p) { return to_numpy_vector(p.x); }, "The best decision vector")
        .def_readonly("travel_time", &LocalPath::travel_time, "The path's time through the field (s)")
        .def_readonly("cost", &LocalPath::cost, "The path's cost: time plus weighted violations (s)")
        .def_readonly("length", &LocalPath::length, "The path's length (m)")
        .def_property_readonly("violations", [](const LocalPath& p) { return violations_dict(p.violations); },
                               "Each constraint's violation by the path")
        .def_property_readonly("violation", [](const LocalPath& p) { return p.violations.total(); },
                               "sum of the constraint violations (0 when within every limit)")
        .def_readonly("feasible", &LocalPath::feasible, "True when the path violates no constraint")
        .def_readonly("states", &LocalPath::states, "The per-sample states of the path (PathStates)")
        .def_readonly("straight_time", &LocalPath::straight_time,
                      "The straight leg's time on the same samples (s; inf: unreachable)")
        .def_readonly("reference_time", &LocalPath::reference_time, "The lattice path's time (s; NaN: not searched)")
        .def_readonly("solver", &LocalPath::solver, "The solver that shaped it")
        .def_property_readonly("solver_status", [](const LocalPath& p) { return to_string(p.solver_status); },
                               "The solver's status")
        .def_readonly("evaluations", &LocalPath::evaluations, "Cost evaluations")
        .def_readonly("seed", &LocalPath::seed, "The seed used")
        .def_readonly("wall_time", &LocalPath::wall_time, "Wall time (s)")
        .def_readonly("log", &LocalPath::log, "The search's per-iteration log (LocalPathLog)")
        .def("__repr__", [](const LocalPath& p) {
            return "LocalPath(status='" + to_string(p.status) + "', travel_time=" + std::to_string(p.travel_time) +
                   ", cost=" + std::to_string(p.cost) + ", solver='" + p.solver + "')";
        });

    m.def(
        "_plan_local_path",
        [](py::object start, py::object goal, const CurrentField& field, Vehicle vehicle,
           LocalPathOptions options) {
            const Eigen::Vector3d a = to_vector(start, "start", 3), b = to_vector(goal, "goal", 3);
            py::gil_scoped_release release;
            return plan_local_path(a, b, field, vehicle, options);
        },
        py::arg("start"), py::arg("goal"), py::arg("field"), py::arg("vehicle"), py::arg("options"));
}
