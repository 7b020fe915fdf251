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
        .def_readwrite("x_min", &MapBounds::x_min)
        .def_readwrite("x_max", &MapBounds::x_max)
        .def_readwrite("y_min", &MapBounds::y_min)
        .def_readwrite("y_max", &MapBounds::y_max)
        .def_readwrite("z_min", &MapBounds::z_min)
        .def_readwrite("z_max", &MapBounds::z_max);

    py::class_<LocalPathProblemOptions>(m, "LocalPathProblemOptions",
                                        "How one leg is posed: B-spline control points and degree, samples, the search "
                                        "box margins, the map bounds and the path cost")
        .def(py::init<>())
        .def_readwrite("control_points", &LocalPathProblemOptions::control_points)
        .def_readwrite("degree", &LocalPathProblemOptions::degree)
        .def_readwrite("samples", &LocalPathProblemOptions::samples)
        .def_readwrite("along_margin", &LocalPathProblemOptions::along_margin)
        .def_readwrite("cross_margin", &LocalPathProblemOptions::cross_margin)
        .def_readwrite("depth_margin", &LocalPathProblemOptions::depth_margin)
        .def_readwrite("map", &LocalPathProblemOptions::map)
        .def_readwrite("cost", &LocalPathProblemOptions::cost);

    py::class_<LocalPathProblem>(m, "LocalPathProblem",
                                 "One leg's control-point problem (leg frame), for use with any optimiser")
        .def(py::init([](py::object start, py::object goal, const CurrentField& field, Vehicle vehicle,
                         LocalPathProblemOptions options) {
                 return LocalPathProblem(to_vector(start, "start", 3), to_vector(goal, "goal", 3), field, vehicle,
                                         options);
             }),
             py::arg("start"), py::arg("goal"), py::arg("field"), py::arg("vehicle"),
             py::arg("options") = LocalPathProblemOptions{}, py::keep_alive<1, 4>())
        .def_property_readonly("dimension", &LocalPathProblem::dimension)
        .def_property_readonly("bounds",
                               [](const LocalPathProblem& p) {
                                   Eigen::MatrixXd b(p.dimension(), 2);
                                   b.col(0) = p.lower_bounds();
                                   b.col(1) = p.upper_bounds();
                                   return to_numpy(b);
                               }, "(dimension, 2) rows (lower, upper)")
        .def_property_readonly("leg_length", &LocalPathProblem::leg_length)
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
        .def_readwrite("solver", &LocalPathOptions::solver)
        .def_readwrite("settings", &LocalPathOptions::settings)
        .def_readwrite("problem", &LocalPathOptions::problem)
        .def_readwrite("reference_seed", &LocalPathOptions::reference_seed)
        .def_readwrite("reference", &LocalPathOptions::reference)
        .def_readwrite("polish", &LocalPathOptions::polish)
        .def_readwrite("polish_evaluations", &LocalPathOptions::polish_evaluations)
        .def_readwrite("spread_candidates", &LocalPathOptions::spread_candidates)
        .def_property(
            "initial_path", [](const LocalPathOptions& o) { return to_numpy(o.initial_path); },
            [](LocalPathOptions& o, py::object v) {
                o.initial_path = v.is_none() ? Eigen::MatrixX3d(0, 3) : Eigen::MatrixX3d(to_matrix(v, "initial_path", 3));
            })
        .def_readwrite("output_samples", &LocalPathOptions::output_samples);

    py::class_<LocalPathLog>(m, "LocalPathLog",
                             "Per-iteration search log: population cost spread and the best path's violations")
        .def_property_readonly("iteration", [](const LocalPathLog& l) { return integers(l.iteration); })
        .def_property_readonly("evaluations", [](const LocalPathLog& l) { return integers(l.evaluations); })
        .def_property_readonly("best", [](const LocalPathLog& l) { return doubles(l.best); })
        .def_property_readonly("mean", [](const LocalPathLog& l) { return doubles(l.mean); })
        .def_property_readonly("q25", [](const LocalPathLog& l) { return doubles(l.q25); })
        .def_property_readonly("median", [](const LocalPathLog& l) { return doubles(l.median); })
        .def_property_readonly("q75", [](const LocalPathLog& l) { return doubles(l.q75); })
        .def_property_readonly("worst", [](const LocalPathLog& l) { return doubles(l.worst); })
        .def_property_readonly("travel_time", [](const LocalPathLog& l) { return doubles(l.travel_time); })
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
        .def_readonly("message", &LocalPath::message)
        .def_property_readonly("points", [](const LocalPath& p) { return to_numpy(p.points); })
        .def_property_readonly("control_points", [](const LocalPath& p) { return to_numpy(p.control_points); })
        .def_property_readonly("x", [](const LocalPath& p) { return to_numpy_vector(p.x); })
        .def_readonly("travel_time", &LocalPath::travel_time)
        .def_readonly("cost", &LocalPath::cost)
        .def_readonly("length", &LocalPath::length)
        .def_property_readonly("violations", [](const LocalPath& p) { return violations_dict(p.violations); })
        .def_property_readonly("violation", [](const LocalPath& p) { return p.violations.total(); },
                               "sum of the constraint violations (0 when within every limit)")
        .def_readonly("feasible", &LocalPath::feasible)
        .def_readonly("states", &LocalPath::states)
        .def_readonly("straight_time", &LocalPath::straight_time)
        .def_readonly("reference_time", &LocalPath::reference_time)
        .def_readonly("solver", &LocalPath::solver)
        .def_property_readonly("solver_status", [](const LocalPath& p) { return to_string(p.solver_status); })
        .def_readonly("evaluations", &LocalPath::evaluations)
        .def_readonly("seed", &LocalPath::seed)
        .def_readonly("wall_time", &LocalPath::wall_time)
        .def_readonly("log", &LocalPath::log)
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
