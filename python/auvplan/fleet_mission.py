"""ap.run_fleet_mission: a scenario's fleet ([[vehicle]] tables) flown in one clock, and its report
as JSON-ready data."""

from __future__ import annotations

from typing import Any, Dict, Optional, Sequence

from . import _core, _options
from .report import node_name, report_to_dict
from .scenario import Scenario, mission_options, with_members_option


def _node(scenario: Scenario, graph: _core.OperatingGraph, value: Any, name: str) -> int:
    if isinstance(value, str):
        try:
            return scenario._waypoints().index(value)
        except ValueError as e:
            raise ValueError(f"{name}: {e}") from None
    if not 0 <= value < graph.n_nodes:
        raise ValueError(f"{name} = {value}: unknown node (the graph has {graph.n_nodes})")
    return int(value)


def fleet_vehicles(scenario: Scenario, graph: _core.OperatingGraph, seed: int, options: Dict[str, Any]) -> list:
    """The scenario's [[vehicle]] tables as FleetVehicle objects: each with the scenario's settings
    unless its table says otherwise, the planners' options (scenario [planners], then `options`)."""
    start, target = scenario.endpoints(graph)
    vehicles = []
    for k, entry in enumerate(scenario.vehicles):
        v = _core.FleetVehicle()
        speed = entry.get("speed_knots", scenario.speed_knots)
        p = scenario.vehicle()
        v.vehicle = _core.Vehicle(speed=speed * 1852.0 / 3600.0, surge_max=p.surge_max, sway_max=p.sway_max,
                                  pitch_max=p.pitch_max, yaw_rate_max=p.yaw_rate_max, crab_angle_max=p.crab_angle_max)
        v.battery_time = float(entry.get("battery_time", scenario.battery_time))
        v.start = _node(scenario, graph, entry.get("start", start), f"vehicle[{k}].start")
        v.target = _node(scenario, graph, entry.get("target", target), f"vehicle[{k}].target")
        o = mission_options(scenario, seed, {**scenario.planners, **options}, "run_fleet_mission")
        o.policy = entry.get("policy", o.policy)
        v.options = o
        vehicles.append(v)
    return vehicles


def run_fleet_mission(scenario: Scenario, seed: int = 0, reallocate: Optional[bool] = None,
                      **options: Any) -> _core.FleetReport:
    """Fly the scenario's fleet (its [[vehicle]] tables) in one clock: the first allocation by
    plan_fleet in the forecast field, each vehicle then supervised by its own policy, flown through
    the truth; a vehicle's lost_at is a loss event. At the nodes they arrive at, vehicles learn what
    the others offered or collected and re-plan (reallocate, default the scenario's
    fleet_reallocate). seed and options as for run_mission (the planners' seed, policy settings,
    route_* and path_* options)."""
    seed = _options.seed_value(seed)
    scenario.validate()
    if not scenario.vehicles:
        raise ValueError("scenario.vehicles = []: a fleet scenario needs [[vehicle]] tables (run_mission flies one)")
    if reallocate is not None and not isinstance(reallocate, bool):
        raise ValueError(f"reallocate = {_options.shown(reallocate)}: must be True or False")
    scenario, options = with_members_option(scenario, options)
    graph = scenario.graph()
    truth = scenario.truth_field()
    forecast = scenario.forecast_field(seed) if scenario.forecast_error > 0 else truth
    vehicles = fleet_vehicles(scenario, graph, seed, options)
    robust = any(v.options.policy == "robust" for v in vehicles)
    members = scenario.forecast_ensemble(seed) if robust else []
    o = _core.FleetMissionOptions()
    o.planner.seed = seed
    o.reallocate = scenario.fleet_reallocate if reallocate is None else reallocate
    o.losses = [_core.VehicleLoss(k, float(e["lost_at"])) for k, e in enumerate(scenario.vehicles) if "lost_at" in e]
    return _core.FleetSupervisor(graph, forecast, vehicles, o, forecast_members=members).run(truth)


def fleet_report_to_dict(report: _core.FleetReport, names: Optional[Sequence[str]] = None) -> Dict[str, Any]:
    """The fleet report as JSON-ready data: the fleet's score and status, each vehicle's report
    (as report_to_dict), the re-allocations and who collected what."""
    reallocations = []
    for r in report.reallocations:
        item = {"vehicle": r.vehicle, "at_node": r.at_node, "time": r.time, "reason": r.reason, "taken": list(r.taken)}
        if names is not None:
            item["at_name"] = node_name(names, r.at_node)
            item["taken_names"] = [node_name(names, v) for v in r.taken]
        reallocations.append(item)
    vehicles = []
    for k, (m, lost) in enumerate(zip(report.vehicles, report.lost)):
        data = report_to_dict(m, names=names)
        data["vehicle"] = k
        data["lost"] = bool(lost)
        vehicles.append(data)
    return {
        "status": fleet_status(report),
        "score": report.score,
        "first_plan_score": report.first_plan.score,
        "collected": [v for v, c in enumerate(report.collector) if c >= 0],
        "collector": list(report.collector),
        "vehicles": vehicles,
        "reallocations": reallocations,
    }


def fleet_status(report: _core.FleetReport) -> str:
    """'battery_exhausted' when a vehicle ran out; 'infeasible_start' when none could set out;
    else 'completed' (every vehicle that set out and was not lost reached its target)."""
    statuses = [m.status for m in report.vehicles]
    if "battery_exhausted" in statuses:
        return "battery_exhausted"
    if all(s == "infeasible_start" for s in statuses):
        return "infeasible_start"
    for m, lost in zip(report.vehicles, report.lost):
        if not lost and m.status not in ("completed", "infeasible_start"):
            return m.status
    return "completed"
