"""Fleet missions from Python: [[vehicle]] scenario tables (round trip and errors), run_fleet_mission
(a lost vehicle, re-allocation against none, no vehicle run out in seeded missions), the step-by-step
FleetSupervisor, auvplan fleet and fleet batches."""

import json

import numpy as np
import pytest

import auvplan as ap
from auvplan.cli import main
from auvplan.fleet_mission import fleet_report_to_dict


def _fleet_scenario(seed=0, lost=True):
    s = ap.Scenario.paper(seed)
    s.n_nodes = 50
    s.forecast_error = 0.2
    s.policy = "robust"
    p = s.graph().positions[:, :2]

    def nearest(x, y):
        return int(np.argmin(np.hypot(p[:, 0] - x, p[:, 1] - y)))

    # From three corners to the north-east one (the scenario's target).
    s.vehicles = [dict(start=nearest(0, 0)), dict(start=nearest(0, 10000), battery_time=6000.0),
                  dict(start=nearest(10000, 0), speed_knots=5.0, battery_time=6600.0)]
    if lost:
        s.vehicles[1]["lost_at"] = 2000.0
    return s


def test_vehicle_tables_round_trip_through_toml():
    s = _fleet_scenario()
    s.vehicles[2]["policy"] = "paper"
    s.fleet_reallocate = False
    back = ap.Scenario.from_toml(s.to_toml())
    assert back == s
    assert "[[vehicle]]" in s.to_toml()


@pytest.mark.parametrize("table, message", [
    ("[[vehicle]]\nspeed = 3.0\n", "vehicle[0].speed: unknown setting"),
    ("[[vehicle]]\npolicy = 'fast'\n", "vehicle[0].policy = 'fast'"),
    ("[[vehicle]]\nstart = 'harbour'\n", "a waypoint name needs waypoints"),
    ("[[vehicle]]\nbattery_time = 0\n", "vehicle[0].battery_time = 0: must be positive"),
    ("[[vehicle]]\nstart = true\n", "vehicle[0].start = True"),
    ("[vehicle]\nstart = 1\n", "vehicle: must be tables of vehicles"),
])
def test_bad_vehicle_tables_are_named(table, message):
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        ap.Scenario.from_toml("[scenario]\n" + table)


def test_a_lost_vehicle_is_reported_and_its_nodes_offered():
    s = _fleet_scenario(seed=2)
    r = ap.run_fleet_mission(s, seed=2)
    assert r.lost == [False, True, False]
    assert r.vehicles[1].status == "aborted" and "lost at t = 2000" in r.vehicles[1].message
    assert r.vehicles[1].route_time <= 2000.0 + 1e-6 or r.vehicles[1].legs[-1].start_time <= 2000.0
    collected = [v for v, c in enumerate(r.collector) if c >= 0]
    assert r.score == pytest.approx(sum(s.graph().scores[collected]))
    data = fleet_report_to_dict(r, names=s.node_names())
    assert data["vehicles"][1]["lost"] and data["status"] == "completed", [m.message for m in r.vehicles]
    json.dumps(data)  # JSON-ready


def test_seeded_fleet_missions_run_no_vehicle_out_and_reallocation_serves_more():
    # A few seeded missions with a wrong forecast and a lost vehicle (a statistical check, not a
    # timing one): no vehicle runs out; re-allocation never collects less in total.
    gained = 0.0
    for seed in range(4):
        s = _fleet_scenario(seed)
        with_r = ap.run_fleet_mission(s, seed=seed)
        without = ap.run_fleet_mission(s, seed=seed, reallocate=False)
        for r in (with_r, without):
            assert not any(m.status == "battery_exhausted" for m in r.vehicles), [m.message for m in r.vehicles]
        gained += with_r.score - without.score
    assert gained > 0


def test_the_step_by_step_supervisor_flies_the_fleet():
    s = _fleet_scenario(seed=1, lost=False)
    graph = s.graph()
    truth = s.truth_field()
    from auvplan.fleet_mission import fleet_vehicles

    vehicles = fleet_vehicles(s, graph, 1, {})
    fleet = ap.FleetSupervisor(graph, truth, vehicles)
    assert fleet.size == 3 and not fleet.done()
    fleet.lose(2, "recovered early")
    legs = 0
    while not fleet.done():
        k = fleet.next_vehicle()
        path = fleet.plan_next_leg(k)
        fleet.report_leg(k, ap.evaluate_path(path.points, truth, vehicles[k].vehicle).travel_time)
        legs += 1
    r = fleet.report()
    assert legs == len(r.vehicles[0].legs) + len(r.vehicles[1].legs)
    assert r.lost == [False, False, True] and r.vehicles[2].message == "recovered early"
    assert fleet.next_vehicle() == -1
    with pytest.raises(ValueError, match="vehicle"):
        fleet.report_leg(7, 10.0)


def test_run_fleet_mission_needs_vehicles():
    with pytest.raises(ValueError, match="needs \\[\\[vehicle\\]\\] tables"):
        ap.run_fleet_mission(ap.Scenario.paper(0))


def test_the_fleet_command_prints_a_table_per_vehicle_and_writes_its_files(tmp_path, capsys):
    s = _fleet_scenario(seed=2)
    path = tmp_path / "fleet.toml"
    s.save(path)
    out = tmp_path / "out"
    assert main(["fleet", str(path), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "vehicle 0: completed" in text and "vehicle 1: aborted (lost)" in text and "fleet: completed" in text
    data = json.loads((out / "report.json").read_text())
    assert [v["vehicle"] for v in data["vehicles"]] == [0, 1, 2]
    assert (out / "legs_0.csv").read_text().startswith("leg,")
    assert main(["fleet", str(path), "--out", str(out)]) == 2  # files exist: not overwritten
    single = tmp_path / "single.toml"
    ap.Scenario.paper(0).save(single)
    assert main(["fleet", str(single)]) == 2
    assert "no [[vehicle]] tables" in capsys.readouterr().err


def test_a_batch_flies_fleet_scenarios(tmp_path):
    from auvplan.experiment import batch

    data = batch(_fleet_scenario(seed=5), 2, tmp_path / "b", progress=False)
    assert len(data["missions"]) == 2
    line = json.loads((tmp_path / "b" / "missions.jsonl").read_text().splitlines()[0])
    assert "vehicles" in line["report"] and line["status"] in ("completed", "battery_exhausted")


def test_the_fleet_figures_draw_each_vehicle_and_the_reallocations(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from auvplan import plots

    s = _fleet_scenario(seed=2)
    r = ap.run_fleet_mission(s, seed=2)
    fig = plots.plot_fleet(s.graph(), r, names=s.node_names(), save=str(tmp_path / "fleet.png"))
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert "vehicle 1 (lost)" in labels and "vehicle 0 (completed)" in labels and "lost here" in labels
    assert ("re-allocated here" in labels) == bool(r.reallocations)
    assert (tmp_path / "fleet.png").stat().st_size > 10_000
    fig = plots.plot_fleet_battery(r, save=str(tmp_path / "battery.png"))
    lines = [line for line in fig.axes[0].get_lines() if line.get_label().startswith("vehicle")]
    assert len(lines) == 3
    for line, m in zip(lines, r.vehicles):  # from the full battery down to what is left
        y = line.get_ydata()
        assert y[0] == m.battery_time and y[-1] == pytest.approx(m.battery_time - m.route_time)
