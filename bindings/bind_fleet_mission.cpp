#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/fleet_mission.hpp"
#include "convert.hpp"
#include "in_use.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

void bind_fleet_mission(py::module_& m) {
    py::class_<FleetVehicle>(m, "FleetVehicle", "One vehicle of a fleet: the vehicle, its battery, start, target and "
                                                "mission options (its policy and planners)")
        .def(py::init<>())
        .def_readwrite("vehicle", &FleetVehicle::vehicle, "The Vehicle (its speed and limits)")
        .def_readwrite("battery_time", &FleetVehicle::battery_time, "Its battery time (s)")
        .def_readwrite("start", &FleetVehicle::start, "The node it starts at")
        .def_readwrite("target", &FleetVehicle::target, "The node it must reach")
        .def_readwrite("options", &FleetVehicle::options, "Its MissionOptions (policy, planners)");

    py::class_<VehicleLoss>(m, "VehicleLoss", "A vehicle lost (or aborting) at a mission time")
        .def(py::init([](int vehicle, double time) { return VehicleLoss{vehicle, time}; }), py::arg("vehicle"),
             py::arg("time"))
        .def_readwrite("vehicle", &VehicleLoss::vehicle, "The vehicle's index in the fleet")
        .def_readwrite("time", &VehicleLoss::time, "Mission time (s): lost on the leg it flies then");

    py::class_<FleetMissionOptions>(m, "FleetMissionOptions",
                                    "How a fleet flies: the first allocation's planner, whether offered nodes are "
                                    "re-allocated, and the loss events of a simulated run")
        .def(py::init<>())
        .def_readwrite("planner", &FleetMissionOptions::planner, "The FleetPlannerOptions of the first allocation")
        .def_readwrite("reallocate", &FleetMissionOptions::reallocate,
                       "Offered nodes are re-planned for by the others at their next arrivals (false: left unserved)")
        .def_readwrite("losses", &FleetMissionOptions::losses, "run()'s loss events (VehicleLoss)");

    py::class_<ReallocationRecord>(m, "ReallocationRecord",
                                   "A vehicle that re-planned at a node for nodes the fleet offered or collected")
        .def_readonly("vehicle", &ReallocationRecord::vehicle, "The vehicle that re-planned")
        .def_readonly("at_node", &ReallocationRecord::at_node, "The node it was at")
        .def_readonly("time", &ReallocationRecord::time, "Its mission time (s)")
        .def_readonly("reason", &ReallocationRecord::reason, "Why it re-planned")
        .def_readonly("taken", &ReallocationRecord::taken, "The offered nodes its new route serves");

    py::class_<FleetReport>(m, "FleetReport", "A flown fleet mission: each vehicle's MissionReport, the first "
                                              "allocation, the re-allocations, the losses and who collected what")
        .def_readonly("vehicles", &FleetReport::vehicles, "One MissionReport per vehicle, in order")
        .def_readonly("first_plan", &FleetReport::first_plan, "The first allocation (FleetPlan)")
        .def_readonly("reallocations", &FleetReport::reallocations, "The re-allocations (ReallocationRecord)")
        .def_property_readonly("lost", [](const FleetReport& r) { return std::vector<bool>(r.lost.begin(), r.lost.end()); },
                               "Per vehicle: lost or aborted")
        .def_readonly("collector", &FleetReport::collector, "Per node: the vehicle that collected it, -1 none")
        .def_readonly("score", &FleetReport::score, "The collected nodes' scores, each once");

    py::class_<FleetSupervisor>(m, "FleetSupervisor",
                                "Flies a fleet in one clock: the first allocation from plan_fleet, then each vehicle "
                                "its own MissionSupervisor; at a node a vehicle learns what the others offered or "
                                "collected and re-plans. One thread at a time.")
        .def(py::init([](const OperatingGraph& graph, const CurrentField& field, std::vector<FleetVehicle> vehicles,
                         FleetMissionOptions options, const std::vector<const CurrentField*>& forecast_members) {
                 py::gil_scoped_release release;
                 return std::make_unique<FleetSupervisor>(graph, field, std::move(vehicles), std::move(options),
                                                          forecast_members);
             }),
             py::arg("graph"), py::arg("field"), py::arg("vehicles"), py::arg("options") = FleetMissionOptions{},
             py::arg("forecast_members") = std::vector<const CurrentField*>{}, py::keep_alive<1, 2>(),
             py::keep_alive<1, 3>(),
             "forecast_members: read by the vehicles under the robust policy (a list of CurrentField; read here only)")
        .def_property_readonly("size", &FleetSupervisor::size, "The number of vehicles")
        .def("done", [](const FleetSupervisor& s, py::object vehicle) {
            const InUse use(&s, "FleetSupervisor.done");
            return vehicle.is_none() ? s.done() : s.done(to_int(vehicle, "vehicle"));
        }, py::arg("vehicle") = py::none(), "Whether the fleet (or one vehicle) is done")
        .def("next_vehicle", [](const FleetSupervisor& s) {
            const InUse use(&s, "FleetSupervisor.next_vehicle");
            return s.next_vehicle();
        }, "The vehicle still flying whose mission clock is least (-1 when done)")
        .def("plan_next_leg", [](FleetSupervisor& s, py::object vehicle) {
            const int k = to_int(vehicle, "vehicle");
            const InUse use(&s, "FleetSupervisor.plan_next_leg");
            py::gil_scoped_release release;
            return s.plan_next_leg(k);
        }, py::arg("vehicle"), "The vehicle's next leg (LocalPath)")
        .def("report_leg", [](FleetSupervisor& s, py::object vehicle, py::object measured) {
            const int k = to_int(vehicle, "vehicle");
            const double t = to_double(measured, "measured_time");
            const InUse use(&s, "FleetSupervisor.report_leg");
            py::gil_scoped_release release;
            s.report_leg(k, t);
        }, py::arg("vehicle"), py::arg("measured_time"), "The vehicle arrived after measured_time s")
        .def("lose", [](FleetSupervisor& s, py::object vehicle, const std::string& reason) {
            const int k = to_int(vehicle, "vehicle");
            const InUse use(&s, "FleetSupervisor.lose");
            s.lose(k, reason);
        }, py::arg("vehicle"), py::arg("reason") = "lost", "The vehicle is lost: its nodes are offered to the others")
        .def("current_node", [](const FleetSupervisor& s, py::object vehicle) {
            const int k = to_int(vehicle, "vehicle");
            const InUse use(&s, "FleetSupervisor.current_node");
            return s.mission(k).current_node();
        }, py::arg("vehicle"), "The node the vehicle is at")
        .def("clock", [](const FleetSupervisor& s, py::object vehicle) {
            const int k = to_int(vehicle, "vehicle");
            const InUse use(&s, "FleetSupervisor.clock");
            return s.mission(k).clock();
        }, py::arg("vehicle"), "The vehicle's mission time flown (s)")
        .def("report", [](const FleetSupervisor& s) {
            const InUse use(&s, "FleetSupervisor.report");
            return s.report();
        }, "The fleet report so far")
        .def("run", [](FleetSupervisor& s, const CurrentField& truth) {
            const InUse use(&s, "FleetSupervisor.run");
            py::gil_scoped_release release;
            return s.run(truth);
        }, py::arg("truth"), "Fly the whole fleet mission through `truth` (simulated)");
}
