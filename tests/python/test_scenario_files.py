"""A scenario on real data: waypoints and currents files named in the TOML, flown from the CLI."""

import json

import numpy as np
import pytest

pytest.importorskip("xarray")

import auvplan as ap  # noqa: E402
from auvplan.cli import main  # noqa: E402
from test_currents import copernicus  # noqa: E402

WAYPOINTS = """name,lat,lon,depth,score
A,43.80,-4.30,10,1
B,43.90,-4.20,10,1
C,43.85,-4.05,10,2
D,44.05,-3.95,10,1
E,44.15,-3.85,10,1
F,44.25,-3.70,10,1
"""


@pytest.fixture
def scenario_dir(tmp_path):
    copernicus(tmp_path)  # writes cmems.nc
    (tmp_path / "wp.csv").write_text(WAYPOINTS)
    (tmp_path / "mission.toml").write_text(
        '[scenario]\nwaypoints = "wp.csv"\ncurrents = "cmems.nc"\norigin = "44.0, -4.0"\nstart = "A"\n'
        'target = "F"\nbattery_time = 43200.0\nk_nearest = 3\n')
    return tmp_path


def test_a_scenario_on_files_flies(scenario_dir):
    s = ap.Scenario.load(scenario_dir / "mission.toml")
    graph = s.graph()
    assert graph.n_nodes == 6 and graph.is_connected()
    assert s.endpoints(graph) == (0, 5)
    assert s.frame().lat == 44.0 and s.frame().lon == -4.0
    field = s.truth_field()
    # Read through the mission's window: the waypoints' depths (all 10 m) are one level of the file's
    # three; with currents_window = "all" the whole file.
    assert isinstance(field, ap.CurvilinearCurrentField) and list(field.z) == [10.0]
    s.currents_window = "all"
    assert len(s.truth_field().z) == 3
    s.currents_window = "auto"
    report = ap.run_mission(s, seed=1, path_iterations=15)
    assert report.status == "completed", report.message
    assert report.visited[0] == 0 and report.visited[-1] == 5
    assert ap.Scenario.from_toml(s.to_toml()) == s


def test_the_cli_writes_geojson_for_geographic_scenarios(scenario_dir, capsys):
    out = scenario_dir / "out"
    assert main(["mission", str(scenario_dir / "mission.toml"), "--out", str(out)]) == 0
    report = json.loads((out / "report.json").read_text())
    geo = json.loads((out / "mission.geojson").read_text())
    assert geo["properties"]["status"] == report["status"] == "completed"
    lon = [c[0] for f in geo["features"] if f["properties"]["kind"] == "leg" for c in f["geometry"]["coordinates"]]
    assert -4.4 < min(lon) and max(lon) < -3.6
    assert main(["mission", str(scenario_dir / "mission.toml"), "--out", str(out)]) == 2  # no silent overwrite
    assert "exists" in capsys.readouterr().err


def test_waypoints_are_shown_by_name_with_one_numbering_and_units(scenario_dir, capsys):
    import csv

    out = scenario_dir / "named"
    assert main(["mission", str(scenario_dir / "mission.toml"), "--out", str(out)]) == 0
    table = capsys.readouterr().out.splitlines()
    assert table[0].split()[:3] == ["leg", "from", "to"]
    assert table[1].split()[:3] == ["1", "A", table[1].split()[2]] and table[1].split()[2] in "BCDEF"
    report = json.loads((out / "report.json").read_text())
    names = "ABCDEF"
    assert report["visited_names"] == [names[v] for v in report["visited"]]
    assert report["visited_names"][0] == "A" and report["visited_names"][-1] == "F"
    with (out / "legs.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["leg", "from_node", "from_name", "to_node", "to_name", "start_time_s", "expected_time_s",
                             "actual_time_s", "planned_time_s", "compute_time_s", "path_status"]
    assert [int(r["leg"]) for r in rows] == list(range(1, len(report["legs"]) + 1))  # from 1, as the table
    assert [r["from_name"] for r in rows] == [names[leg["from"]] for leg in report["legs"]]
    assert rows[-1]["to_name"] == "F"
    geo = json.loads((out / "mission.geojson").read_text())
    legs = [f["properties"] for f in geo["features"] if f["properties"]["kind"] == "leg"]
    assert [g["leg"] for g in legs] == [int(r["leg"]) for r in rows]
    assert [g["to_name"] for g in legs] == [r["to_name"] for r in rows]
    visits = [f["properties"]["name"] for f in geo["features"] if f["properties"]["kind"] == "visit"]
    assert visits == report["visited_names"]


@pytest.mark.parametrize("line, match", [
    ('waypoints = "nowhere.csv"', "no such file"),
    ('currents = "nowhere.nc"', "no such file"),
    ('origin = "north"', "origin"),
    ('origin = "95, 0"', "latitude"),
    ('start = "Z"', "no such waypoint"),
])
def test_bad_file_settings(scenario_dir, line, match):
    text = (scenario_dir / "mission.toml").read_text()
    key = line.split(" =")[0]
    text = "\n".join(line if ln.startswith(key + " =") else ln for ln in text.splitlines()) + "\n"
    (scenario_dir / "bad.toml").write_text(text)
    with pytest.raises(ValueError, match=match):
        s = ap.Scenario.load(scenario_dir / "bad.toml")
        ap.run_mission(s, path_iterations=5)


def test_a_currents_file_takes_the_gridded_forecast_error(scenario_dir):
    # With a currents file forecast_error is the gridded model's (test_scenario.py flies it on
    # the shipped HYCOM file); its settings are checked when the file is read.
    s = ap.Scenario.from_toml('[scenario]\ncurrents = "x.nc"\nforecast_error = 0.1\nforecast_displacement = 2000.0\n')
    assert s.forecast_error == 0.1 and s.forecast_displacement == 2000.0
    with pytest.raises(ValueError, match="waypoints"):
        ap.Scenario.from_toml('[scenario]\nstart = "A"\n')


@pytest.mark.parametrize("lons", [(179.9, -179.9), (359.9, 0.1), (179.9, 180.1)])
def test_waypoints_across_the_date_line_or_greenwich_are_where_they_are(tmp_path, lons):
    # 0.2 degrees of longitude at the equator: 22.26 km, not half a world.
    p = tmp_path / "w.csv"
    p.write_text(f"name,lat,lon,depth\nA,0.0,{lons[0]},5\nB,0.0,{lons[1]},5\n")
    w = ap.waypoints.from_csv(p, k_nearest=1)
    xy = w.graph.positions[:, :2]
    assert np.linalg.norm(xy[1] - xy[0]) == pytest.approx(22263.9, rel=1e-3)
    assert abs(w.frame.lon) < 0.2 or abs(abs(w.frame.lon) - 180.0) < 0.2
    assert ap.frame.centre([179.9, -179.9], [0.0, 0.0])[1] == pytest.approx(-180.0, abs=1e-9)
