#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/kinematics.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

void bind_kinematics(py::module_& m) {
    py::class_<PathStates>(m, "PathStates", "Per-sample state along a path (arrays, SI)")
        .def_property_readonly("time", [](const PathStates& s) { return to_numpy_vector(s.time); },
                               "Time at each sample since the leg began (s)")
        .def_property_readonly("position", [](const PathStates& s) { return to_numpy(s.position); },
                               "Each sample's position, (n, 3) in m")
        .def_property_readonly("yaw", [](const PathStates& s) { return to_numpy_vector(s.yaw); },
                               "Heading at each sample (rad)")
        .def_property_readonly("pitch", [](const PathStates& s) { return to_numpy_vector(s.pitch); },
                               "Pitch at each sample (rad)")
        .def_property_readonly("yaw_rate", [](const PathStates& s) { return to_numpy_vector(s.yaw_rate); },
                               "Yaw rate at each sample (rad/s)")
        .def_property_readonly("ground_velocity", [](const PathStates& s) { return to_numpy(s.ground_velocity); },
                               "Velocity over ground at each sample, (n, 3) in m/s")
        .def_property_readonly("water_velocity", [](const PathStates& s) { return to_numpy(s.water_velocity); },
                               "Velocity through the water at each sample, (n, 3) in m/s")
        .def_property_readonly("current", [](const PathStates& s) { return to_numpy(s.current); },
                               "The current at each sample, (n, 2) in m/s");

    py::class_<PathCost>(m, "PathCost", "Time, length, cost and violations of a path")
        .def_readonly("travel_time", &PathCost::travel_time,
                      "The path's time T_p (s; inf: the current cannot be beaten somewhere)")
        .def_readonly("length", &PathCost::length, "The path's length (m)")
        .def_readonly("cost", &PathCost::cost, "The cost: travel time plus the weighted violations (s)")
        .def_readonly("feasible", &PathCost::feasible, "True when no constraint is violated")
        .def_property_readonly("violations", [](const PathCost& e) { return violations_dict(e.violations); },
                               "Each constraint's violation (surge, sway, pitch, yaw_rate, crab, current)")
        .def_property_readonly("no_data_at", [](const PathCost& e) { return to_numpy_vector(Eigen::VectorXd(e.no_data_at)); },
                               "The first point (3,) where the path has no water or no data; NaN when none")
        .def_readonly("no_data_time", &PathCost::no_data_time, "When the path reaches no_data_at (s); NaN when never")
        .def("__repr__", [](const PathCost& e) {
            return "PathCost(travel_time=" + std::to_string(e.travel_time) + ", length=" + std::to_string(e.length) +
                   ", cost=" + std::to_string(e.cost) + ", feasible=" + (e.feasible ? "True" : "False") + ")";
        });

    py::class_<PathEvaluation, PathCost>(m, "PathEvaluation", "A path's PathCost with its per-sample states")
        .def_readonly("states", &PathEvaluation::states, "The per-sample states (PathStates)")
        .def("__repr__", [](const PathEvaluation& e) {
            return "PathEvaluation(travel_time=" + std::to_string(e.travel_time) + ", length=" +
                   std::to_string(e.length) + ", cost=" + std::to_string(e.cost) +
                   ", feasible=" + (e.feasible ? "True" : "False") + ")";
        });

    py::class_<PathCostOptions>(m, "PathCostOptions", "Cost model, penalty weights and start time of a path cost")
        .def(py::init<>())
        .def_property(
            "cost_model", [](const PathCostOptions& o) { return to_string(o.model); },
            [](PathCostOptions& o, const std::string& name) { o.model = cost_model_from_string(name); }, "'physical' or 'paper' (docs/model.md)")
        .def_readwrite("start_time", &PathCostOptions::start_time,
                       "Mission time at the path's start (s): where a time-varying field is read")
        .def_readwrite("weight_surge", &PathCostOptions::weight_surge, "Penalty weight of the surge speed violation")
        .def_readwrite("weight_sway", &PathCostOptions::weight_sway, "Penalty weight of the sway speed violation")
        .def_readwrite("weight_pitch", &PathCostOptions::weight_pitch, "Penalty weight of the pitch violation")
        .def_readwrite("weight_yaw_rate", &PathCostOptions::weight_yaw_rate, "Penalty weight of the yaw rate violation")
        .def_readwrite("weight_crab", &PathCostOptions::weight_crab, "Penalty weight of the crab angle violation")
        .def_readwrite("weight_current", &PathCostOptions::weight_current,
                       "Penalty weight of the current shortfall (a current the vehicle cannot beat)");

    const PathCostOptions d;
    m.def(
        "evaluate_path",
        [](py::object points, const CurrentField& field, Vehicle vehicle, const std::string& cost_model,
           py::object start_time, py::object weight_surge, py::object weight_sway, py::object weight_pitch,
           py::object weight_yaw_rate, py::object weight_crab, py::object weight_current) {
            const Eigen::MatrixX3d p = to_matrix(points, "points", 3);
            PathCostOptions o;
            o.model = cost_model_from_string(cost_model);
            o.start_time = to_double(start_time, "start_time");
            o.weight_surge = to_double(weight_surge, "weight_surge");
            o.weight_sway = to_double(weight_sway, "weight_sway");
            o.weight_pitch = to_double(weight_pitch, "weight_pitch");
            o.weight_yaw_rate = to_double(weight_yaw_rate, "weight_yaw_rate");
            o.weight_crab = to_double(weight_crab, "weight_crab");
            o.weight_current = to_double(weight_current, "weight_current");
            py::gil_scoped_release release;
            return evaluate_path(p, field, vehicle, o);
        },
        py::arg("points"), py::arg("field"), py::arg("vehicle"), py::kw_only(), py::arg("cost_model") = "physical",
        py::arg("start_time") = 0.0, py::arg("weight_surge") = d.weight_surge, py::arg("weight_sway") = d.weight_sway,
        py::arg("weight_pitch") = d.weight_pitch, py::arg("weight_yaw_rate") = d.weight_yaw_rate,
        py::arg("weight_crab") = d.weight_crab, py::arg("weight_current") = d.weight_current,
        "Time, length, violations, feasibility, cost C_℘ and per-sample states of a sampled path (m,3)");

    m.def(
        "straight_leg_time",
        [](py::object a, py::object b, const CurrentField& field, py::object speed, py::object start_time,
           py::object samples) {
            const Eigen::Vector3d pa = to_vector(a, "a", 3), pb = to_vector(b, "b", 3);
            const double v = to_double(speed, "speed"), t0 = to_double(start_time, "start_time");
            const int n = to_int(samples, "samples");
            if (!(v > 0.0)) bad("speed", speed, "must be positive");
            py::gil_scoped_release release;
            return straight_leg_time(pa, pb, field, v, t0, n);
        },
        py::arg("a"), py::arg("b"), py::arg("field"), py::arg("speed"), py::kw_only(), py::arg("start_time") = 0.0,
        py::arg("samples") = 32, "Physical-model time of the straight leg a -> b (inf when unreachable)");
}
