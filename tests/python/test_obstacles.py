"""Obstacles as data: GeoJSON no-go zones, GEBCO-style bathymetry, and missions that keep out of
them, checked against the input geometry with a point-in-polygon test written here."""

import json
import math

import numpy as np
import pytest

import auvplan as ap


def inside(ring, pts):
    """Even-odd ray casting, independent of the library."""
    x, y = pts[:, 0], pts[:, 1]
    out = np.zeros(len(pts), bool)
    n = len(ring)
    for k in range(n):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % n]
        crosses = (y0 > y) != (y1 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xc = x0 + (y - y0) / (y1 - y0) * (x1 - x0)
        out ^= crosses & (x < xc)
    return out


def island(cx, cy, r, n=48):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


def test_zones_from_geojson_in_metres_and_degrees():
    ring = island(0.0, 0.0, 1000.0)
    doc = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "rock"},
         "geometry": {"type": "Polygon", "coordinates": [ring.tolist()]}},
        {"type": "Feature", "properties": {"name": "lane", "min_depth": 0, "max_depth": 15},
         "geometry": {"type": "MultiPolygon", "coordinates": [[island(5000, 0, 500).tolist()]]}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [0, 0]}}]}
    zones = ap.obstacles.zones_from_geojson(doc)
    assert [z.name for z in zones] == ["rock", "lane"] and zones[1].max_depth == 15.0
    obs = ap.Obstacles(zones)
    assert obs.blocked([[0, 0, 50], [5000, 0, 10]]).tolist() == [True, True]
    assert obs.blocked([[5000, 0, 30], [3000, 0, 5]]).tolist() == [False, False]
    assert "'lane'" in obs.reason([5000, 0, 10])
    frame = ap.LocalFrame(44.0, -4.0)
    lonlat = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [
            [[-4.01, 43.99], [-3.99, 43.99], [-3.99, 44.01], [-4.01, 44.01]]]}}]}
    z = ap.obstacles.zones_from_geojson(lonlat, frame)[0]
    assert np.abs(z.rings[0]).max() == pytest.approx(1112.0, rel=0.01)  # 0.01° of latitude in metres
    for bad, match in (({"type": "Point"}, "FeatureCollection"),
                       ({"type": "FeatureCollection", "features": []}, "no Polygon"),
                       ({"type": "FeatureCollection", "features": [{"geometry": {"type": "Polygon",
                                                                                  "coordinates": [[[0, 0], [1, 1]]]}}]},
                        "at least 3")):
        with pytest.raises(ValueError, match=match):
            ap.obstacles.zones_from_geojson(bad)


def test_gebco_style_bathymetry(tmp_path):
    xr = pytest.importorskip("xarray")
    lon = np.arange(-4.2, -3.79, 0.01)
    lat = np.arange(43.8, 44.21, 0.01)
    LON, LAT = np.meshgrid(lon, lat)
    elevation = -200.0 + 2000.0 * (LON + 4.0)  # deeper to the west; land east of -3.9
    xr.Dataset({"elevation": (("lat", "lon"), elevation, {"units": "m"})},
               coords={"lat": ("lat", lat, {"units": "degrees_north"}),
                       "lon": ("lon", lon, {"units": "degrees_east"})}).to_netcdf(tmp_path / "gebco.nc")
    frame = ap.LocalFrame(44.0, -4.0)
    b = ap.obstacles.bathymetry_from_dataset(tmp_path / "gebco.nc", frame)
    assert b.depth([[0.0, 0.0]])[0] == pytest.approx(200.0, rel=1e-3)
    obs = ap.Obstacles(bathymetry=b, min_altitude=10.0)
    assert not obs.blocked([[0.0, 0.0, 185.0]])[0] and obs.blocked([[0.0, 0.0, 195.0]])[0]
    x_land, _ = frame.to_xy(-3.85, 44.0)
    assert "land" in obs.reason([float(x_land), 0.0, 1.0])


def test_a_scenario_with_islands_never_flies_into_them(tmp_path):
    rings = [island(4000, 4500, 900), island(7000, 6500, 700)]
    (tmp_path / "islands.geojson").write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": f"island {k}"},
         "geometry": {"type": "Polygon", "coordinates": [r.tolist()]}} for k, r in enumerate(rings)]}))
    (tmp_path / "s.toml").write_text('[scenario]\nobstacles = "islands.geojson"\nseed = 3\n')
    s = ap.Scenario.load(tmp_path / "s.toml")
    field = s.truth_field()
    assert isinstance(field, ap.ObstructedField)
    report = ap.run_mission(s, seed=1, path_iterations=20)
    assert report.status in ("completed", "infeasible_start", "battery_exhausted"), report.message
    flown = [leg for leg in report.legs if np.isfinite(leg.actual_time)]
    for leg in flown:
        for ring in rings:
            assert not inside(ring, leg.path[:, :2]).any()
    # An edge whose straight line crosses an island gets the time of the way around: finite
    # (there is water round the island), and within what the way round the island takes with the
    # scenario's current (peak half the vehicle's speed) for or against the vehicle all along.
    across = ap.OperatingGraph([[2500.0, 4500.0, 10.0], [5500.0, 4500.0, 10.0]], [[0, 1]])
    t = ap.expected_edge_times(across, s.vehicle(), field=field)[0]
    speed = s.vehicle().speed
    round_island = 2 * math.sqrt(1500.0 ** 2 - 900.0 ** 2) + 900.0 * (math.pi - 2 * math.acos(900.0 / 1500.0))
    assert np.isfinite(t).all()
    assert (t > round_island / (1.5 * speed)).all() and (t < round_island / (0.5 * speed)).all()


def test_edges_that_cannot_be_flown_are_dropped_with_their_reason():
    # A lagoon: node 1 sits in the water inside a closed ring of land, node 2 on a rock; 0 and 3
    # are in open water, and the edge 0-3 is clear.
    lagoon = [island(5000, 5000, 1200), island(5000, 5000, 900)]  # a ring of land (even-odd)
    zones = [ap.NoGoZone(lagoon, name="atoll"), ap.NoGoZone([island(1500, 8000, 400)], name="rock")]
    field = ap.obstacles.obstruct(ap.UniformCurrentField(0.0, 0.0), zones)
    graph = ap.OperatingGraph([[1000.0, 1000.0, 10.0], [5000.0, 5000.0, 10.0], [1500.0, 8000.0, 10.0],
                               [9000.0, 1000.0, 10.0]], [[0, 1], [0, 2], [0, 3]])
    v = ap.Vehicle.paper()
    times = ap.expected_edge_times(graph, v, field=field)
    assert np.isfinite(times[2]).all() and not np.isfinite(times[:2]).any()
    dropped = ap.dropped_edges(graph, times, v, field=field)
    assert [(d.edge, d.from_node, d.to_node) for d in dropped] == [(0, 0, 1), (0, 1, 0), (1, 0, 2), (1, 2, 0)]
    assert "blocked" in dropped[0].reason and "atoll" in dropped[0].reason and "no way round" in dropped[0].reason
    assert "atoll" in dropped[1].reason
    for d in dropped[2:]:
        assert "node 2" in d.reason and "not in the water" in d.reason and "rock" in d.reason
    # The mission reports them, and never plans through them.
    report = ap.MissionSupervisor(graph, field, v, 10000.0, 0, 3).run(field)
    assert [(d.from_node, d.to_node) for d in report.dropped_edges] == [(0, 1), (1, 0), (0, 2), (2, 0)]
    assert any("4 of 6 edge directions cannot be flown" in w for w in report.warnings)
    assert 1 not in report.visited and 2 not in report.visited
