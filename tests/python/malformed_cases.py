"""The malformed inputs of docs/malformed_inputs.md, one case per row: (id, what, how to make it,
what it gets). `gets` is a pattern of the ValueError's message, or a function that checks a
returned result for the inputs that are answered rather than refused."""

from pathlib import Path

import numpy as np

import auvplan as ap
import auvplan.experiment  # noqa: F401 - M72 calls ap.experiment.batch

V = ap.Vehicle.paper()


def _graph():
    return ap.OperatingGraph.random(10, seed=1)


def _toml(tmp, text, name="s.toml"):
    p = Path(tmp) / name
    p.write_text(text) if isinstance(text, str) else p.write_bytes(text)
    return ap.Scenario.load(p)


def _nc(tmp, ds, name="d.nc"):
    p = Path(tmp) / name
    ds.to_netcdf(p)
    return ap.currents.from_dataset(p)


def _xr():
    import xarray

    return xarray


def _plain(u_dims=("y", "x"), v_dims=("y", "x"), x=(0.0, 1.0), y=(0.0, 1.0), xattrs=None):
    xr = _xr()
    return xr.Dataset({"u": (u_dims, np.zeros((2, 2))), "v": (v_dims, np.zeros((2, 2)))},
                      coords={"x": ("x", np.array(x), xattrs or {}), "y": ("y", np.array(y))})


def _unreachable(leg):
    assert leg.status == "unreachable" and leg.travel_time == float("inf") and leg.message


def _infeasible(route):
    assert route.status == "infeasible" and route.nodes == [] and route.message


CASES = [
    # -- Python API -----------------------------------------------------------------------------
    ("M01", "a NaN in a node position", lambda t: ap.OperatingGraph([[0, 0, 0], [np.nan, 0, 0]], [[0, 1]]),
     "positions"),
    ("M02", "node positions of the wrong shape (n, 2)", lambda t: ap.OperatingGraph(np.zeros((3, 2)), [[0, 1]]),
     "positions"),
    ("M03", "an empty graph", lambda t: ap.OperatingGraph(np.zeros((0, 3)), np.zeros((0, 2), int)), "positions"),
    ("M04", "an edge to a node that does not exist", lambda t: ap.OperatingGraph(np.eye(3), [[0, 5]]), "edges"),
    ("M05", "an unknown target node", lambda t: ap.plan_route(_graph(), 0, 99, 7200.0, V), "target"),
    ("M06", "a negative budget", lambda t: ap.plan_route(_graph(), 0, 9, -5.0, V), "budget"),
    ("M07", "an infinite budget", lambda t: ap.plan_route(_graph(), 0, 9, float("inf"), V), "budget"),
    ("M08", "a NaN battery time", lambda t: ap.MissionSupervisor(_graph(), ap.UniformCurrentField(0, 0), V,
                                                                 float("nan"), 0, 9), "battery_time"),
    ("M09", "a negative vortex radius", lambda t: ap.LambVortexField(np.zeros((1, 2)), [-1.0], [1.0]), "radii"),
    ("M10", "a non-increasing grid axis",
     lambda t: ap.GridCurrentField([0, 2, 1], [0, 1], np.zeros((2, 3)), np.zeros((2, 3))), r"x\[2\]"),
    ("M11", "an infinite current value",
     lambda t: ap.GridCurrentField([0, 1], [0, 1], np.full((2, 2), np.inf), np.zeros((2, 2))), r"u\[0,0\]"),
    ("M12", "current arrays of different shapes",
     lambda t: ap.GridCurrentField([0, 1], [0, 1], np.zeros((2, 2)), np.zeros((3, 2))), "v.shape"),
    ("M13", "a current faster than the vehicle everywhere (answered: the leg is unreachable)",
     lambda t: ap.plan_local_path([0, 0, 0], [3000, 0, 0], ap.UniformCurrentField(-5.0, 0.0), V, iterations=5),
     _unreachable),
    ("M14", "a current faster than the vehicle everywhere, for a route (answered: infeasible)",
     lambda t: ap.plan_route(_graph(), 0, 9, 7200.0, V, field=ap.UniformCurrentField(-9.0, -9.0)), _infeasible),
    ("M15", "an unknown solver name", lambda t: ap.plan_local_path([0, 0, 0], [100, 0, 0],
                                                                  ap.UniformCurrentField(0, 0), V, solver="magic"),
     "solver"),
    ("M16", "an unknown NLopt algorithm", lambda t: ap.plan_route(_graph(), 0, 9, 7200.0, V, solver="nlopt:XX"),
     "solver"),
    ("M17", "a population of zero", lambda t: ap.plan_local_path([0, 0, 0], [100, 0, 0], ap.UniformCurrentField(0, 0),
                                                                V, population=0), "population"),
    ("M18", "an unknown option", lambda t: ap.plan_route(_graph(), 0, 9, 7200.0, V, warp=1), "warp"),
    ("M19", "a negative seed", lambda t: ap.plan_route(_graph(), 0, 9, 7200.0, V, seed=-1), "seed"),
    ("M20", "a vehicle speed of zero", lambda t: ap.Vehicle(speed=0.0), "speed"),
    ("M21", "a leg that starts where it ends", lambda t: ap.plan_local_path([5, 5, 0], [5, 5, 0],
                                                                          ap.UniformCurrentField(0, 0), V), "goal"),
    ("M22", "a negative measured leg time", lambda t: _negative_leg(), "measured_time"),
    ("M23", "optimiser bounds with lower > upper", lambda t: ap.minimize("sphere", [[1.0, -1.0]]), "bounds"),
    ("M24", "a NaN in a path to evaluate", lambda t: ap.evaluate_path(np.array([[0, 0, 0], [np.nan, 1, 0.0]]),
                                                                     ap.UniformCurrentField(0, 0), V), "points"),
    # -- the TOML scenario -----------------------------------------------------------------------
    ("M25", "a file that is not TOML", lambda t: _toml(t, "[scenario\nseed = 1"), "not valid TOML"),
    ("M26", "no [scenario] table", lambda t: _toml(t, "seed = 1\n"), r"\[scenario\]"),
    ("M27", "an unknown key", lambda t: _toml(t, "[scenario]\nspeed = 3\n"), "unknown setting"),
    ("M28", "a value of the wrong type", lambda t: _toml(t, '[scenario]\nn_nodes = "forty"\n'), "n_nodes"),
    ("M29", "a NaN battery time", lambda t: _toml(t, "[scenario]\nbattery_time = nan\n"), "battery_time"),
    ("M30", "a negative vortex radius", lambda t: _toml(t, "[scenario]\nradius_min = -5.0\n"), "radius_min"),
    ("M31", "a graph too large for the machine", lambda t: _toml(t, "[scenario]\nn_nodes = 100000000000\n"),
     "n_nodes"),
    ("M32", "an unknown policy", lambda t: _toml(t, '[scenario]\npolicy = "lazy"\n'), "policy"),
    ("M33", "a file that is not UTF-8", lambda t: _toml(t, b"[scenario]\nseed = \xff\n"), "not UTF-8"),
    ("M34", "a scenario file that does not exist", lambda t: ap.Scenario.load(Path(t) / "none.toml"), "no such file"),
    ("M35", "a waypoints file that does not exist",
     lambda t: _toml(t, '[scenario]\nwaypoints = "none.csv"\n').graph(), "no such file"),
    ("M36", "an origin that is not lat, lon", lambda t: _toml(t, '[scenario]\norigin = "north"\n'), "origin"),
    # -- the data loaders ------------------------------------------------------------------------
    ("M37", "a corrupt NetCDF file",
     lambda t: (Path(t) / "bad.nc").write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 64) and
     ap.currents.from_dataset(Path(t) / "bad.nc"), "not a readable"),
    ("M38", "data without velocity variables",
     lambda t: ap.currents.from_dataset(_xr().Dataset({"temp": (("y", "x"), np.zeros((2, 2)))})), "no u velocity"),
    ("M39", "an axis that repeats a value", lambda t: ap.currents.from_dataset(_plain(x=(0.0, 0.0))), "repeats"),
    ("M40", "latitudes beyond ±90", lambda t: _nc(t, _latitudes()), "beyond"),
    ("M41", "an axis in unknown units", lambda t: ap.currents.from_dataset(_plain(xattrs={"units": "furlongs"})),
     "units"),
    ("M42", "u and v on different grids",
     lambda t: ap.currents.from_dataset(_plain(v_dims=("y", "w"))), "share a grid"),
    ("M43", "CSV current points all on one line",
     lambda t: ap.currents.from_points(np.column_stack([np.arange(5.0), np.arange(5.0), np.zeros(5), np.zeros(5)]),
                                       resolution=1.0), "span"),
    ("M44", "a waypoints CSV without positions",
     lambda t: (Path(t) / "w.csv").write_text("a,b\n1,2\n") and ap.waypoints.from_csv(Path(t) / "w.csv"),
     "needs columns"),
    ("M45", "a GeoJSON that is not a FeatureCollection",
     lambda t: ap.waypoints.from_geojson({"type": "Point", "coordinates": [0, 0]}), "FeatureCollection"),
    ("M46", "an origin for data in metres with no geographic reference",
     lambda t: ap.currents.from_dataset(_plain(), origin=(44.0, -4.0)), "no geographic reference"),
    ("M47", "a window outside the data", lambda t: ap.currents.from_dataset(_lonlat(), bbox=(50, 10, 51, 11)),
     "no data inside"),
    ("M48", "an unknown out-of-domain policy",
     lambda t: ap.currents.from_dataset(_lonlat(), out_of_domain="wrap"), "out_of_domain"),
    ("M49", "an unknown components convention",
     lambda t: ap.currents.from_dataset(_lonlat(), components="polar"), "components"),
    ("M50", "a grid file of another grid", lambda t: ap.currents.from_dataset(_lonlat(), grid=_other_grid(t)),
     "the data's own grid"),
    ("M51", "a time origin that is not a date of the data's calendar",
     lambda t: ap.currents.from_dataset(_cftime(t), time_origin="1990-02-30"), "time_origin"),
    ("M52", "an unknown currents_out_of_domain in a scenario",
     lambda t: _toml(t, '[scenario]\ncurrents_out_of_domain = "wrap"\n'), "currents_out_of_domain"),
    ("M53", "a node count past the C++ int (no wrap-around)", lambda t: ap.OperatingGraph.random(2**32 + 5),
     r"n_nodes = 4294967301: must be an integer in \[-2147483648, 2147483647\]"),
    ("M54", "a route node past the C++ int",
     lambda t: ap.check_route(_graph(), [2**32, 9], 0, 9, 1e6, V), r"nodes = 4294967296: must be an integer in"),
    ("M55", "a mission start past the C++ int",
     lambda t: ap.MissionSupervisor(_graph(), ap.UniformCurrentField(0, 0), V, 7200.0, 2**32, 9),
     r"start = 4294967296: must be an integer in"),
    ("M56", "bounds whose width overflows (+-1.7e308)",
     lambda t: ap.minimize(lambda x: float(x @ x), [[-1.7e308, 1.7e308]] * 2), "with a finite width upper - lower"),
    ("M57", "a NaN initial point",
     lambda t: ap.minimize(lambda x: float(x @ x), [[-1, 1]] * 2, solver="nlopt:LN_BOBYQA",
                           initial_point=[float("nan")] * 2), r"initial_point\[0\] = nan: must be finite"),
    ("M58", "a scenario naming a file outside its folder",
     lambda t: _toml(t, '[scenario]\nwaypoints = "../../etc/passwd"\n').graph(),
     r"waypoints = '../../etc/passwd': outside the scenario's folder"),
    ("M59", "`auvplan mission --out` naming a file", lambda t: _mission_into_a_file(t),
     lambda result: _exit_status(2, "is a file")(result)),
    ("M60", "a graph too large for memory", lambda t: ap.OperatingGraph.random(10**7),
     r"n_nodes = 10000000: must lie in \[2, 1000000\]"),
    ("M61", "a spline of a million control points",
     lambda t: ap.plan_local_path([0, 0, 10], [1000, 0, 10], ap.UniformCurrentField(0, 0), V, control_points=10**6),
     r"control_points = 1000000: must lie in \[1, 1000\]"),
    ("M62", "a lattice of a million cells a side",
     lambda t: ap.reference_path([0, 0, 10], [1000, 0, 10], ap.UniformCurrentField(0, 0), 2.0, grid_cells=10**6),
     r"grid_cells = 1000000: must lie in \[4, 4096\]"),
    ("M63", "a population of a billion", lambda t: ap.minimize(lambda x: 0.0, [[0, 1]], population=10**9),
     r"population = 1000000000: must lie in \[2, 100000\]"),
    ("M64", "a waypoints CSV row shorter than its header",
     lambda t: (Path(t) / "w.csv").write_text("name,x,y\na,0,0\nb,100\n") and ap.waypoints.from_csv(Path(t) / "w.csv"),
     r"row 2 has no 'y' value \(fewer fields than the header\)"),
    ("M65", "a GeoJSON property of the wrong type (the error names the type, not the value)",
     lambda t: ap.waypoints.from_geojson(_points({"score": ["secret"]})),
     r"features\[0\].properties.score: must be a number, not an array$"),
    ("M66", "GeoJSON properties that are not an object", lambda t: ap.waypoints.from_geojson(_points("high")),
     r"features\[0\].properties: must be an object, not str"),
    ("M67", "a number past the largest double (an int of 400 digits)",
     lambda t: ap.plan_route(_graph(), 0, 9, 10**400, V), r"budget = 10{59}\.\.\.: must be a number$"),
    ("M68", "a scenario number past the largest double",
     lambda t: _toml(t, "[scenario]\nbattery_time = 1" + "0" * 400 + "\n"), r"scenario.battery_time = .*: must be a number"),
    ("M69", "TOML nested 100 000 deep", lambda t: _toml(t, "[scenario]\nseed = " + "[" * 10**5 + "]" * 10**5 + "\n"),
     "nested too deeply"),
    ("M70", "JSON nested 100 000 deep",
     lambda t: (Path(t) / "w.json").write_text("[" * 10**5 + "]" * 10**5) and ap.waypoints.from_geojson(Path(t) / "w.json"),
     "nested too deeply"),
    ("M71", "current data with a time axis of length 0",
     lambda t: ap.currents.from_dataset(_xr().Dataset(
         {"u": (("time", "y", "x"), np.zeros((0, 2, 2))), "v": (("time", "y", "x"), np.zeros((0, 2, 2)))},
         coords={"time": ("time", np.zeros(0)), "x": [0.0, 1.0], "y": [0.0, 1.0]})),
     r"'u' has no values along 'time' \(the axis has length 0\)"),
    ("M72", "a Dask scheduler address that no scheduler answers",
     lambda t: ap.experiment.batch(ap.Scenario(n_nodes=10), 1, Path(t) / "b", scheduler="nonsense"),
     "scheduler = 'nonsense': no Dask scheduler answers there"),
    ("M73", "a robust policy setting out of range in a scenario",
     lambda t: _toml(t, "[scenario]\npolicy = \"robust\"\nrobust_sigmas = -1.0\n"),
     r"robust_sigmas = -1.0: must be non-negative and finite"),
    ("M74", "a policy switch that is not true or false",
     lambda t: _toml(t, "[scenario]\nlearn_forecast_error = 1\n"),
     r"scenario.learn_forecast_error = 1: must be true or false"),
    ("M75", "a planner option the scenario's [planners] table does not know",
     lambda t: _toml(t, "[scenario]\n[planners]\nroute_kiks = 3\n"),
     r"route_kiks = 3: not an option of the scenario's \[planners\]"),
    ("M76", "a table a scenario does not have (a typo of [planners])",
     lambda t: _toml(t, "[scenario]\n[planner]\nroute_kicks = 3\n"),
     r"scenario: unknown table \[planner\]; known: \[scenario\], \[planners\], \[\[vehicle\]\]"),
    ("M77", "a fleet vehicle's setting the [[vehicle]] table does not know",
     lambda t: _toml(t, "[scenario]\n[[vehicle]]\nstart = 0\nbatery_time = 100.0\n"),
     r"vehicle\[0\].batery_time: unknown setting; known: start, target, battery_time"),
    ("M78", "a fleet vehicle whose start is not a node of the graph",
     lambda t: _toml(t, "[scenario]\n[[vehicle]]\nstart = 400\n"),
     r"vehicle\[0\].start = 400: unknown node \(the graph has 40\)"),
    ("M79", "a fleet vehicle lost at a negative time",
     lambda t: _toml(t, "[scenario]\n[[vehicle]]\nlost_at = -5.0\n"),
     r"vehicle\[0\].lost_at = -5.0: must be non-negative and finite"),
    ("M80", "a fleet without vehicles handed to plan_fleet",
     lambda t: ap.plan_fleet(_graph(), []), r"vehicles = \[\]: a fleet needs at least one vehicle"),
]


def _points(properties):
    point = lambda lon: {"type": "Feature", "geometry": {"type": "Point", "coordinates": [lon, 0.0]},
                         "properties": properties}
    return {"type": "FeatureCollection", "features": [point(0.0), point(0.01)]}


def _lonlat():
    xr = _xr()
    z = np.zeros((3, 3))
    return xr.Dataset({"uo": (("lat", "lon"), z), "vo": (("lat", "lon"), z)},
                      coords={"lat": ("lat", [0.0, 0.1, 0.2], {"units": "degrees_north"}),
                              "lon": ("lon", [0.0, 0.1, 0.2], {"units": "degrees_east"})})


def _other_grid(tmp):
    p = Path(tmp) / "grid.nc"
    _xr().Dataset({"mask": (("lat", "lon"), np.ones((4, 4)))}).to_netcdf(p)
    return p


def _cftime(tmp):
    xr = _xr()
    z = np.zeros((2, 3, 3))
    p = Path(tmp) / "c.nc"
    xr.Dataset({"uo": (("time", "lat", "lon"), z), "vo": (("time", "lat", "lon"), z)},
               coords={"time": ("time", [0.0, 1.0], {"units": "days since 1990-01-01", "calendar": "noleap"}),
                       "lat": ("lat", [0.0, 0.1, 0.2], {"units": "degrees_north"}),
                       "lon": ("lon", [0.0, 0.1, 0.2], {"units": "degrees_east"})}).to_netcdf(p)
    return p


def _mission_into_a_file(tmp):
    import contextlib
    import io

    from auvplan.cli import main

    target = Path(tmp) / "taken"
    target.write_text("precious")
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        status = main(["mission", "--out", str(target)])
    return status, err.getvalue(), target.read_text()


def _exit_status(want, text):
    """An answer check: the CLI exits with `want`, says `text`, and the file is untouched."""
    def check(result):
        status, err, kept = result
        assert status == want and text in err and kept == "precious", result
    return check


def _negative_leg():
    m = ap.MissionSupervisor(_graph(), ap.UniformCurrentField(0, 0), V, 7200.0, 0, 9)
    m.plan_next_leg()
    m.report_leg(-1.0)


def _latitudes():
    xr = _xr()
    return xr.Dataset({"uo": (("lat", "lon"), np.zeros((2, 2))), "vo": (("lat", "lon"), np.zeros((2, 2)))},
                      coords={"lat": ("lat", [80.0, 100.0], {"units": "degrees_north"}),
                              "lon": ("lon", [0.0, 1.0], {"units": "degrees_east"})})
