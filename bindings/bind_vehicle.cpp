#include <pybind11/pybind11.h>

#include "auvplan/vehicle.hpp"
#include "convert.hpp"

namespace py = pybind11;
using auvplan::Vehicle;
using namespace auvplan::glue;

void bind_vehicle(py::module_& m) {
    const Vehicle d;
    py::class_<Vehicle>(m, "Vehicle", "AUV speed (m/s) and kinematic limits (SI; inf = no limit)")
        .def(py::init([](py::object speed, py::object surge_max, py::object sway_max, py::object pitch_max,
                         py::object yaw_rate_max, py::object crab_angle_max) {
                 Vehicle v;
                 v.speed = to_double(speed, "speed");
                 v.surge_max = to_double(surge_max, "surge_max");
                 v.sway_max = to_double(sway_max, "sway_max");
                 v.pitch_max = to_double(pitch_max, "pitch_max");
                 v.yaw_rate_max = to_double(yaw_rate_max, "yaw_rate_max");
                 v.crab_angle_max = to_double(crab_angle_max, "crab_angle_max");
                 v.validate();
                 return v;
             }),
             py::arg("speed") = d.speed, py::arg("surge_max") = d.surge_max, py::arg("sway_max") = d.sway_max,
             py::arg("pitch_max") = d.pitch_max, py::arg("yaw_rate_max") = d.yaw_rate_max,
             py::arg("crab_angle_max") = d.crab_angle_max)
        .def_static("paper", &Vehicle::paper, "5.5 kn, surge 5.25 kn, sway ±0.97 kn, pitch 20°, yaw rate ±17 °/s")
        .def_static("unconstrained", [](py::object speed) { return Vehicle::unconstrained(to_double(speed, "speed")); },
                    py::arg("speed"), "A vehicle with the given speed and no limits")
        .def_readonly("speed", &Vehicle::speed, "Speed through the water (m/s)")
        .def_readonly("surge_max", &Vehicle::surge_max, "Largest surge speed (m/s)")
        .def_readonly("sway_max", &Vehicle::sway_max, "Largest sway speed (m/s)")
        .def_readonly("pitch_max", &Vehicle::pitch_max, "Largest pitch (rad)")
        .def_readonly("yaw_rate_max", &Vehicle::yaw_rate_max, "Largest yaw rate (rad/s)")
        .def_readonly("crab_angle_max", &Vehicle::crab_angle_max, "Largest crab angle (rad)")
        .def("__repr__", [](const Vehicle& v) {
            return "Vehicle(speed=" + std::to_string(v.speed) + ", surge_max=" + std::to_string(v.surge_max) +
                   ", sway_max=" + std::to_string(v.sway_max) + ", pitch_max=" + std::to_string(v.pitch_max) +
                   ", yaw_rate_max=" + std::to_string(v.yaw_rate_max) +
                   ", crab_angle_max=" + std::to_string(v.crab_angle_max) + ")";
        });
}
