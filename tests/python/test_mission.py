import pytest

import auvplan as ap


def quick_options():
    o = ap.MissionOptions()
    o.policy = "paper"  # the paper's rule (the default is robust; its tests set it)
    o.path.settings.foa.iterations = 15
    o.path.polish_evaluations = 100
    return o


@pytest.fixture(scope="module")
def scenario():
    graph = ap.OperatingGraph.random(40, seed=0)
    field = ap.LambVortexField.random(11, seed=4, peak_speed_ratio=0.5)
    return graph, field, ap.Vehicle.paper()


def test_simulated_mission_completes(scenario):
    graph, field, vehicle = scenario
    report = ap.MissionSupervisor(graph, field, vehicle, 7200.0, 0, 39, quick_options()).run(field)
    assert report.status == "completed" and report.policy == "paper"
    assert report.visited[0] == 0 and report.visited[-1] == 39
    assert report.remaining_time >= 0.0
    assert report.route_time == pytest.approx(sum(leg.actual_time for leg in report.legs))
    tolerance = quick_options().reroute_tolerance  # seconds: a leg late by less changes no plan
    overruns = [leg for leg in report.legs if leg.actual_time > leg.expected_time + tolerance and leg.to_node != 39]
    assert len(report.reroutes) == len(overruns)


def test_vehicle_software_drives_it_leg_by_leg(scenario):
    graph, field, vehicle = scenario
    supervisor = ap.MissionSupervisor(graph, field, vehicle, 7200.0, 0, 39, quick_options())
    first = list(supervisor.planned_route)
    leg = supervisor.plan_next_leg()
    supervisor.report_leg(leg.travel_time * 1.5)  # slower than the plan
    report = supervisor.report()
    assert report.reroutes and report.reroutes[0].at_node == first[1]
    assert supervisor.planned_route[0] == first[1]
    with pytest.raises(ap.AuvplanError, match="plan_next_leg"):
        supervisor.report_leg(10.0)
    with pytest.raises(ValueError, match="measured_time"):
        supervisor.plan_next_leg()
        supervisor.report_leg(-1.0)


def test_bad_mission_input(scenario):
    graph, field, vehicle = scenario
    with pytest.raises(ValueError, match="target"):
        ap.MissionSupervisor(graph, field, vehicle, 7200.0, 0, 99)
    with pytest.raises(ValueError, match="battery_time"):
        ap.MissionSupervisor(graph, field, vehicle, float("nan"), 0, 39)
    o = ap.MissionOptions()
    with pytest.raises(ValueError, match="policy"):
        o.policy = "lazy"
    tiny = ap.MissionSupervisor(graph, field, vehicle, 5.0, 0, 39)
    assert tiny.done() and tiny.report().status == "infeasible_start"
