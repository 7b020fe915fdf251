#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "auvplan/error.hpp"
#include "auvplan/mission.hpp"
#include "convert.hpp"
#include "in_use.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;


void bind_mission(py::module_& m) {
    py::class_<MissionOptions>(m, "MissionOptions",
                               "How a mission is flown: the route and path planners' options, the edge cost model, "
                               "the re-routing policy (paper, reserve, robust) and its settings")
        .def(py::init<>())
        .def_readwrite("route", &MissionOptions::route, "The route planner's options (objective score_fill by default)")
        .def_readwrite("path", &MissionOptions::path, "The local path planner's options for every leg")
        .def_property(
            "edge_cost_model", [](const MissionOptions& o) { return to_string(o.edge_cost_model); },
            [](MissionOptions& o, const std::string& name) { o.edge_cost_model = cost_model_from_string(name); },
            "How the expected leg times t_ij are computed: 'physical' (straight legs through the field) or 'paper'")
        .def_property(
            "policy", [](const MissionOptions& o) { return to_string(o.policy); },
            [](MissionOptions& o, const std::string& name) { o.policy = reroute_policy_from_string(name); },
            "The re-routing policy: 'paper' (re-route when a leg ran late), 'reserve' or 'robust' (docs/mission.md)")
        .def_readwrite("reserve", &MissionOptions::reserve,
                       "reserve policy: seconds kept back from every plan's budget (default 300)")
        .def_readwrite("early_gain", &MissionOptions::early_gain,
                       "reserve policy: re-plan when legs came in early by at least this many seconds in total "
                       "(default 300)")
        .def_readwrite("forecast_margin", &MissionOptions::forecast_margin,
                       "reserve policy: expected times are scaled by 1 + forecast_margin (default 0.03)")
        .def_readwrite("learn_forecast_error", &MissionOptions::learn_forecast_error,
                       "reserve policy: also scale expected times by the flown / planned time of the legs so far "
                       "(never below 1; default true)")
        .def_readwrite("bias_prior_sd", &MissionOptions::bias_prior_sd,
                       "robust policy: prior standard deviation of the forecast's bias, the mission's mean "
                       "log(flown / planned) leg time (default 0.02)")
        .def_readwrite("leg_error_sd", &MissionOptions::leg_error_sd,
                       "robust policy without forecast members: prior standard deviation of a leg's log(flown / "
                       "planned) time about the bias, independent from leg to leg (default 0.06)")
        .def_readwrite("unresolved_sd", &MissionOptions::unresolved_sd,
                       "robust policy with forecast members: standard deviation of a leg's log time error the "
                       "members do not resolve, independent from leg to leg (default 0.01)")
        .def_readwrite("unresolved_seconds", &MissionOptions::unresolved_seconds,
                       "robust policy: standard deviation (s) of a part of each leg's time error not in proportion to "
                       "its time (the local path's shape at its ends), independent from leg to leg (default 2)")
        .def_readwrite("robust_sigmas", &MissionOptions::robust_sigmas,
                       "robust policy: the way home (the next leg, then the most robust path to the target) must fit "
                       "the remaining time at this many standard deviations of its predicted log time above the mean "
                       "(default 3)")
        .def_readwrite("robust_slack", &MissionOptions::robust_slack,
                       "robust policy: re-plan when the rest of the route at the learnt mean error leaves this many "
                       "seconds more or less than it was planned to leave (default 30)")
        .def_readwrite("charge_compute_time", &MissionOptions::charge_compute_time,
                       "Charge the planners' compute time against the battery (default false)")
        .def_readwrite("reroute_tolerance", &MissionOptions::reroute_tolerance,
                       "paper policy: a leg is late when it took more than t_ij plus this many seconds (default 1)");

    py::class_<LegRecord>(m, "LegRecord", "One flown leg")
        .def_readonly("from_node", &LegRecord::from, "The node the leg left")
        .def_readonly("to_node", &LegRecord::to, "The node the leg reached")
        .def_readonly("expected_time", &LegRecord::expected_time, "The edge's expected time t_ij (s)")
        .def_readonly("actual_time", &LegRecord::actual_time, "The leg's time as flown (s)")
        .def_readonly("planned_time", &LegRecord::planned_time, "The local path's time in the planning field (s)")
        .def_readonly("start_time", &LegRecord::start_time, "The mission time when the leg began (s)")
        .def_readonly("compute_time", &LegRecord::compute_time, "The local path planner's wall time (s)")
        .def_property_readonly("path_status", [](const LegRecord& l) { return to_string(l.path_status); },
                               "The local path's status ('feasible', ...)")
        .def_property_readonly("path", [](const LegRecord& l) { return to_numpy(l.path); },
                               "The flown path's samples, (n, 3) in m");

    py::class_<RerouteRecord>(m, "RerouteRecord", "One re-route: where, why, old and new route")
        .def_readonly("at_node", &RerouteRecord::at_node, "The node the vehicle re-planned at")
        .def_readonly("reason", &RerouteRecord::reason, "Why it re-planned")
        .def_readonly("old_route", &RerouteRecord::old_route, "The route it followed, from at_node on")
        .def_readonly("new_route", &RerouteRecord::new_route, "The new route, from at_node on")
        .def_readonly("remaining_time", &RerouteRecord::remaining_time, "The budget given to the re-plan (s)")
        .def_readonly("compute_time", &RerouteRecord::compute_time, "The re-plan's wall time (s)");

    py::class_<MissionReport>(m, "MissionReport",
                              "A flown mission: its status, the legs flown, the re-routes, the nodes visited, the "
                              "battery used and left, the compute times")
        .def_property_readonly("status", [](const MissionReport& r) { return to_string(r.status); },
                               "'completed', 'battery_exhausted', 'infeasible_start', 'in_progress' or 'aborted' (lost)")
        .def_readonly("message", &MissionReport::message, "Why the mission ended as it did, when not completed")
        .def_property_readonly("policy", [](const MissionReport& r) { return to_string(r.policy); },
                               "The re-routing policy flown")
        .def_readonly("legs", &MissionReport::legs, "The legs flown (LegRecord), in order")
        .def_readonly("reroutes", &MissionReport::reroutes, "The re-routes (RerouteRecord), in order")
        .def_readonly("visited", &MissionReport::visited, "The nodes in the order reached, start first")
        .def_readonly("first_route", &MissionReport::first_route, "The route planned at the start")
        .def_readonly("battery_time", &MissionReport::battery_time, "The battery time T_tau (s)")
        .def_readonly("route_time", &MissionReport::route_time, "The time flown, the legs' sum (s)")
        .def_readonly("remaining_time", &MissionReport::remaining_time,
                      "The battery left (s): battery_time - route_time (- compute_time when charged)")
        .def_readonly("route_compute_time", &MissionReport::route_compute_time,
                      "Route planning wall time, first plan and re-plans (s)")
        .def_readonly("path_compute_time", &MissionReport::path_compute_time, "Local path planning wall time (s)")
        .def_readonly("compute_time", &MissionReport::compute_time, "Both planners' wall time (s)")
        .def_readonly("mission_cost", &MissionReport::mission_cost, "Eq. 8 on the flown time plus the compute time")
        .def_readonly("score", &MissionReport::score, "The scores of the distinct nodes visited")
        .def_readonly("warnings", &MissionReport::warnings, "What the operator should know about the plan's inputs")
        .def_readonly("dropped_edges", &MissionReport::dropped_edges,
                      "The edge directions that cannot be flown (DroppedEdge), each with its reason");

    // One supervisor flies one mission from one thread at a time: its calls release the GIL, so a
    // second thread could otherwise change it mid-call (double free, a wrong mission). Each call
    // takes the supervisor for its duration and a concurrent call is refused with a clear error.
    py::class_<MissionSupervisor>(m, "MissionSupervisor",
                                  "Plans a route, plans and flies its legs, re-routes when a leg runs late. One "
                                  "thread at a time: a call while another thread is inside one raises AuvplanError.")
        .def(py::init([](const OperatingGraph& graph, const CurrentField& field, Vehicle vehicle,
                         py::object battery_time, py::object start, py::object target, MissionOptions options,
                         const std::vector<const CurrentField*>& forecast_members) {
                 const double battery = to_double(battery_time, "battery_time");
                 const int s = to_int(start, "start"), t = to_int(target, "target");
                 py::gil_scoped_release release;
                 return std::make_unique<MissionSupervisor>(graph, field, vehicle, battery, s, t, options,
                                                            forecast_members);
             }),
             py::arg("graph"), py::arg("field"), py::arg("vehicle"), py::arg("battery_time"), py::arg("start"),
             py::arg("target"), py::arg("options") = MissionOptions{},
             py::arg("forecast_members") = std::vector<const CurrentField*>{}, py::keep_alive<1, 2>(),
             py::keep_alive<1, 3>(),
             "forecast_members: the robust policy's ensemble (a list of CurrentField; read here only)")
        .def_property_readonly("n_forecast_members", [](const MissionSupervisor& s) {
            const InUse use(&s, "MissionSupervisor.n_forecast_members");
            return s.n_forecast_members();
        }, "How many forecast members the robust policy reads (0: none given, or another policy)")
        .def("done", [](const MissionSupervisor& s) {
            const InUse use(&s, "MissionSupervisor.done");
            return s.done();
        })
        .def_property_readonly("current_node", [](const MissionSupervisor& s) {
            const InUse use(&s, "MissionSupervisor.current_node");
            return s.current_node();
        }, "The node the vehicle is at")
        .def_property_readonly("planned_route", [](const MissionSupervisor& s) {
            const InUse use(&s, "MissionSupervisor.planned_route");
            return s.planned_route();
        }, "The route it follows from there on")
        .def("plan_next_leg", [](MissionSupervisor& s) {
            const InUse use(&s, "MissionSupervisor.plan_next_leg");
            py::gil_scoped_release release;
            return s.plan_next_leg();
        }, "The next leg's LocalPath (plan, then fly it and report_leg the measured time)")
        .def("report_leg", [](MissionSupervisor& s, py::object measured) {
            const double t = to_double(measured, "measured_time");
            const InUse use(&s, "MissionSupervisor.report_leg");
            py::gil_scoped_release release;
            s.report_leg(t);
        }, py::arg("measured_time"))
        .def("report", [](const MissionSupervisor& s) {
            const InUse use(&s, "MissionSupervisor.report");
            return s.report();
        })
        .def("run", [](MissionSupervisor& s, const CurrentField& truth) {
            const InUse use(&s, "MissionSupervisor.run");
            py::gil_scoped_release release;
            return s.run(truth);
        }, py::arg("truth"), "Fly the whole mission through `truth` (simulated)");
}
