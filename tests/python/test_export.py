"""Results out (GeoJSON, CSV, JSON) and waypoints in (CSV, GeoJSON)."""

import csv
import io
import json

import numpy as np
import pytest

pytest.importorskip("pyproj")

import auvplan as ap  # noqa: E402
from auvplan.report import report_to_dict  # noqa: E402

FRAME_ORIGIN = (36.5, -122.0)  # Monterey Bay


@pytest.fixture(scope="module")
def mission():
    graph = ap.OperatingGraph.random(15, (8000.0, 8000.0, 60.0), seed=2)
    field = ap.LambVortexField.random(5, [8000.0, 8000.0], seed=3, peak_speed_ratio=0.4)
    o = ap.MissionOptions()
    o.path.settings.foa.iterations = 10
    o.path.polish_evaluations = 50
    report = ap.MissionSupervisor(graph, field, ap.Vehicle.paper(), 5000.0, 0, 14, o).run(field)
    assert report.legs
    return graph, report, ap.LocalFrame(*FRAME_ORIGIN)


def test_report_as_geojson_round_trips_to_the_frame(mission, tmp_path):
    graph, report, frame = mission
    data = ap.export.report_to_geojson(graph, report, frame, path=tmp_path / "m.geojson")
    assert json.loads((tmp_path / "m.geojson").read_text()) == data
    assert data["type"] == "FeatureCollection" and data["properties"]["status"] == report.status
    legs = [f for f in data["features"] if f["properties"]["kind"] == "leg"]
    assert len(legs) == len(report.legs)
    for feature, leg in zip(legs, report.legs):
        c = np.array(feature["geometry"]["coordinates"])
        x, y = frame.to_xy(c[:, 0], c[:, 1])
        np.testing.assert_allclose(np.column_stack([x, y, -c[:, 2]]), leg.path, atol=1e-6)
        assert feature["properties"]["from"] == leg.from_node and feature["properties"]["to"] == leg.to_node
        assert abs(c[:, 1] - FRAME_ORIGIN[0]).max() < 0.2  # near the origin, lat/lon not swapped
    routes = [f for f in data["features"] if f["properties"]["kind"] == "planned_route"]
    assert len(routes) == 1 + len(report.reroutes)
    visits = [f["properties"]["node"] for f in data["features"] if f["properties"]["kind"] == "visit"]
    assert visits == list(report.visited)
    with pytest.raises(ValueError, match="overwrite"):
        ap.export.report_to_geojson(graph, report, frame, path=tmp_path / "m.geojson")
    with pytest.raises(ValueError, match="frame"):
        ap.export.report_to_geojson(graph, report, None)


def test_legs_route_and_report_as_csv_and_json(mission, tmp_path):
    graph, report, frame = mission
    rows = list(csv.DictReader(io.StringIO(ap.export.legs_to_csv(report, path=tmp_path / "legs.csv"))))
    assert len(rows) == len(report.legs)
    for row, leg in zip(rows, report.legs):
        assert float(row["actual_time_s"]) == leg.actual_time and int(row["to_node"]) == leg.to_node  # exact floats
    text = ap.export.route_to_csv(graph, report.first_route, frame=frame)
    stops = list(csv.DictReader(io.StringIO(text)))
    assert [int(s["node"]) for s in stops] == list(report.first_route)
    lon, lat = frame.to_lonlat(graph.positions[report.first_route[0], 0], graph.positions[report.first_route[0], 1])
    assert float(stops[0]["lon_deg"]) == pytest.approx(float(lon), abs=1e-12)
    assert json.loads(ap.export.report_to_json(report)) == json.loads(json.dumps(report_to_dict(report, paths=True)))
    with pytest.raises(ValueError, match="nodes"):
        ap.export.route_to_csv(graph, [0, 99])


def test_route_geojson_reads_back_as_waypoints(mission, tmp_path):
    graph, report, frame = mission
    route = ap.plan_route(graph, 0, 14, 5000.0, ap.Vehicle.paper())
    data = ap.export.route_to_geojson(graph, route, frame)
    stops = [f for f in data["features"] if f["properties"]["kind"] == "stop"]
    assert [f["properties"]["node"] for f in stops] == route.nodes
    # The stops as waypoints (no edges given: joined to their nearest), in the same frame.
    unique = {f["properties"]["node"]: f for f in stops}
    back = ap.waypoints.from_geojson({"type": "FeatureCollection", "features": list(unique.values())},
                                     origin=FRAME_ORIGIN)
    np.testing.assert_allclose(back.graph.positions, graph.positions[list(unique)], atol=1e-6)
    assert back.graph.is_connected()


def test_waypoints_from_csv_in_metres_and_degrees(tmp_path):
    (tmp_path / "m.csv").write_text("name,x,y,depth,score\nA,0,0,10,1\nB,1000,0,20,2\nC,1000,1000,5,3\nD,0,900,5,1\n")
    wp = ap.waypoints.from_csv(tmp_path / "m.csv", k_nearest=1, edges=[("A", "B"), ("B", "C"), ("C", "D"), (3, 0)])
    assert wp.frame is None and wp.names == ["A", "B", "C", "D"]
    np.testing.assert_array_equal(wp.graph.positions[1], [1000, 0, 20])
    np.testing.assert_array_equal(wp.graph.scores, [1, 2, 3, 1])
    assert wp.graph.n_edges == 4 and wp.graph.has_edge(wp.index("D"), wp.index("A"))
    joined = ap.waypoints.from_csv(tmp_path / "m.csv", k_nearest=1)
    assert joined.graph.is_connected()
    (tmp_path / "g.csv").write_text("lat,lon\n36.5,-122.0\n36.51,-122.0\n36.5,-121.99\n")
    g = ap.waypoints.from_csv(tmp_path / "g.csv", origin=FRAME_ORIGIN)
    np.testing.assert_allclose(g.graph.positions[0], [0, 0, 0], atol=1e-6)
    assert g.graph.positions[1, 1] == pytest.approx(1110.0, rel=2e-3)  # 0.01 degree of latitude
    assert g.graph.positions[2, 0] == pytest.approx(894.0, rel=3e-3)   # 0.01 degree of longitude at 36.5 N


def test_geojson_edges_are_the_lines():
    pts = [[-122.0, 36.5], [-121.99, 36.5], [-121.99, 36.51]]
    features = [{"type": "Feature", "geometry": {"type": "Point", "coordinates": c + [-15.0]},
                 "properties": {"name": n, "score": 2}} for c, n in zip(pts, "PQR")]
    features += [{"type": "Feature", "geometry": {"type": "LineString", "coordinates": [pts[0], pts[1]]}},
                 {"type": "Feature", "geometry": {"type": "LineString", "coordinates": [pts[1], pts[2]]}}]
    wp = ap.waypoints.from_geojson({"type": "FeatureCollection", "features": features})
    assert wp.graph.n_edges == 2 and wp.graph.has_edge(0, 1) and not wp.graph.has_edge(0, 2)
    np.testing.assert_allclose(wp.graph.positions[:, 2], 15.0)
    assert wp.index("R") == 2


@pytest.mark.parametrize("text, match", [
    ("a,b\n1,2\n", "needs columns"),
    ("x,y\n1,2\n", "at least 2"),
    ("x,y\n1,2\n3,oops\n", "not a number"),
    ("x,y\n1,2\n3,nan\n", "finite"),
    ("name,x,y\nA,1,2\nA,3,4\n", "repeat"),
    ("lat,lon\n95,0\n1,1\n", "within"),
    ("x,y\n", "no waypoints"),
])
def test_bad_waypoint_files(tmp_path, text, match):
    (tmp_path / "w.csv").write_text(text)
    with pytest.raises(ValueError, match=match):
        ap.waypoints.from_csv(tmp_path / "w.csv")


def test_bad_waypoint_edges_and_geojson(tmp_path):
    (tmp_path / "w.csv").write_text("x,y\n0,0\n10,0\n")
    with pytest.raises(ValueError, match="no such waypoint"):
        ap.waypoints.from_csv(tmp_path / "w.csv", edges=[("0", "7")])
    with pytest.raises(ValueError, match="k_nearest"):
        ap.waypoints.from_csv(tmp_path / "w.csv", k_nearest=0)
    with pytest.raises(ValueError, match="FeatureCollection"):
        ap.waypoints.from_geojson({"type": "Feature"})
    with pytest.raises(ValueError, match="no Point"):
        ap.waypoints.from_geojson({"type": "FeatureCollection", "features": []})
    off = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0.0, 0.0]}},
        {"type": "Feature", "geometry": {"type": "Point", "coordinates": [0.01, 0.0]}},
        {"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[0.0, 0.0], [0.5, 0.0]]}}]}
    with pytest.raises(ValueError, match="no waypoint"):
        ap.waypoints.from_geojson(off)
    (tmp_path / "x.geojson").write_bytes(b"\xff\xfe{")
    with pytest.raises(ValueError, match="not JSON"):
        ap.waypoints.from_geojson(tmp_path / "x.geojson")
