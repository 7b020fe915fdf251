"""Real model layouts: ROMS with land masks and packed-zero land, CROCO naming with a grid file, a
polar-stereographic grid with a CF grid_mapping, a noleap calendar, MOM names, and the three real
NOAA files, each checked against an interpolation of the raw data written here, independently of
the reader."""

import math
from pathlib import Path

import numpy as np
import pytest

xr = pytest.importorskip("xarray")
pyproj = pytest.importorskip("pyproj")

import auvplan as ap  # noqa: E402
from auvplan.frame import LocalFrame  # noqa: E402

DATA = Path(__file__).resolve().parents[2] / "data" / "ocean"


def relative_errors(got, ref):
    """Per point, the larger component error over the local speed (floored at 1 cm/s)."""
    speed = np.maximum(np.hypot(ref[:, 0], ref[:, 1]), 0.01)
    return np.max(np.abs(got - ref), axis=1) / speed


def roms_dataset(packed_zero_land=True):
    """A 20 x 16 ρ-grid at 40°N, rotated 40° from east, 2 km cells; land: a block of ρ-cells.
    u, v uniform 0.3, -0.1 m/s along ξ, η in the water; land stored as raw 0 of a packing with an
    add_offset (it unpacks to a 'current' of 0.34 m/s unless the masks are read)."""
    ny, nx, h, a = 16, 20, 2000.0, math.radians(40.0)
    frame = LocalFrame(40.0, -70.0)
    j, i = np.mgrid[0:ny, 0:nx].astype(float)
    xr_, yr_ = h * (i * math.cos(a) - j * math.sin(a)), h * (i * math.sin(a) + j * math.cos(a))
    lon, lat = frame.to_lonlat(xr_ - xr_.mean(), yr_ - yr_.mean())
    mask = np.ones((ny, nx))
    mask[5:11, 8:12] = 0.0
    mask_u = mask[:, :-1] * mask[:, 1:]
    mask_v = mask[:-1, :] * mask[1:, :]
    u = np.where(mask_u == 1, 0.3, 0.0)
    v = np.where(mask_v == 1, -0.1, 0.0)
    ds = xr.Dataset(
        {"u": (("ocean_time", "eta_u", "xi_u"), u[None]), "v": (("ocean_time", "eta_v", "xi_v"), v[None]),
         "mask_rho": (("eta_rho", "xi_rho"), mask), "mask_u": (("eta_u", "xi_u"), mask_u),
         "mask_v": (("eta_v", "xi_v"), mask_v), "angle": (("eta_rho", "xi_rho"), np.full((ny, nx), a)),
         "lon_rho": (("eta_rho", "xi_rho"), lon), "lat_rho": (("eta_rho", "xi_rho"), lat)},
        coords={"ocean_time": np.array(["2024-01-01"], dtype="datetime64[ns]")})
    if packed_zero_land:  # written as the raw shorts, land as raw 0
        for name, m in (("u", mask_u), ("v", mask_v)):
            raw = np.where(m == 1, np.rint((ds[name].values - 0.34) / 0.001), 0).astype("int16")
            ds[name] = (ds[name].dims, raw, {"scale_factor": 0.001, "add_offset": 0.34})
    return ds, mask


def test_roms_masks_and_packed_zero_land(tmp_path):
    ds, mask = roms_dataset()
    path = tmp_path / "roms.nc"
    ds.to_netcdf(path)
    raw = xr.open_dataset(path)
    assert float(raw["u"].values[0, 7, 9]) == pytest.approx(0.34, abs=1e-3)  # land really reads as a current
    field = ap.currents.from_dataset(path)
    assert isinstance(field, ap.CurvilinearCurrentField)
    # At every interior ρ-point: NaN exactly where mask_rho is 0 (the field keeps the interior).
    pts = np.column_stack([field.px.ravel(), field.py.ravel()])
    got = field.sample(pts)
    land = mask[1:-1, 1:-1].ravel() == 0
    assert np.all(np.isnan(got[land, 0])) and np.all(np.isfinite(got[~land, 0]))
    # Open water: (0.3, -0.1) along (ξ, η), 40° from east, turned into the frame.
    interior = np.ones_like(mask, bool)
    interior[4:12, 7:13] = False  # cells next to the land average a wall's zero
    open_pts = interior[1:-1, 1:-1].ravel() & ~land
    a = math.radians(40.0)
    ue, vn = 0.3 * math.cos(a) + 0.1 * math.sin(a), 0.3 * math.sin(a) - 0.1 * math.cos(a)
    assert np.allclose(np.hypot(got[open_pts, 0], got[open_pts, 1]), math.hypot(ue, vn), rtol=1e-3)
    # A leg across the land cannot be flown straight; the planned leg, if any, stays on water.
    c = np.argwhere(mask[1:-1, 1:-1] == 0)
    jm, im = c.mean(axis=0).astype(int)
    start = [field.px[jm, im - 6], field.py[jm, im - 6], 5.0]
    goal = [field.px[jm, im + 6], field.py[jm, im + 6], 5.0]
    assert ap.straight_leg_time(start, goal, field, 2.8) == math.inf
    leg = ap.plan_local_path(start, goal, field, ap.Vehicle.paper(), seed=1)
    if leg.status == "feasible":
        assert np_on_land(leg.points, field, mask) == 0
    else:
        assert "crosses land or has no data at" in leg.message


def np_on_land(points, field, mask):
    """Samples whose nearest native ρ-point (in grid-index space) is land, from the native mask."""
    gp = field.grid_position(points)
    assert np.all(np.isfinite(gp))
    i, j = np.rint(gp[:, 0]).astype(int) + 1, np.rint(gp[:, 1]).astype(int) + 1  # +1: interior offset
    return int(np.sum(mask[j, i] == 0))


def test_a_mission_on_a_masked_coast_never_touches_land(tmp_path):
    ds, mask = roms_dataset(packed_zero_land=False)
    field = ap.currents.from_dataset(ds, out_of_domain="clamp")
    # Waypoints on the water around the land block, joined to their nearest neighbours.
    wet = np.argwhere(mask[1:-1, 1:-1] == 1)
    rng = np.random.default_rng(2)
    pick = wet[rng.choice(len(wet), 14, replace=False)]
    pos = np.column_stack([field.px[pick[:, 0], pick[:, 1]], field.py[pick[:, 0], pick[:, 1]], np.full(14, 5.0)])
    d = np.hypot(*(pos[:, None, :2] - pos[None, :, :2]).transpose(2, 0, 1))
    edges = sorted({tuple(sorted((a, int(b)))) for a in range(14) for b in np.argsort(d[a])[1:5]})
    graph = ap.OperatingGraph(pos, np.array(edges))
    times = ap.expected_edge_times(graph, ap.Vehicle.paper(), field=field)
    sup = ap.MissionSupervisor(graph, field, ap.Vehicle.paper(), 20000.0, 0, 13)
    report = sup.run(field)
    for leg in report.legs:
        if np.isfinite(leg.actual_time):
            assert np_on_land(leg.path, field, mask) == 0
    # Edges whose straight line crosses land get the time of the way round (water connects every
    # waypoint here): finite, and longer than the straight line in this current would take.
    crossing = [k for k, (a, b) in enumerate(edges)
                if np_on_land(np.linspace(pos[a], pos[b], 200), field, mask) > 0]
    speed = ap.Vehicle.paper().speed
    assert crossing
    for k in crossing:
        a, b = edges[k]
        assert np.isfinite(times[k]).all()
        assert (times[k] > np.linalg.norm(pos[b] - pos[a]) / (speed + 0.35)).all()


def test_croco_names_with_a_grid_file(tmp_path):
    ds, mask = roms_dataset(packed_zero_land=False)
    # CROCO: u on (eta_rho, xi_u), v on (eta_v, xi_rho); the grid in its own file; land stored as 0.
    his = xr.Dataset({"u": (("time", "eta_rho", "xi_u"), ds["u"].values),
                      "v": (("time", "eta_v", "xi_rho"), ds["v"].values)},
                     coords={"time": ("time", [0.0], {"units": "seconds since 2000-01-01"})})
    grd = xr.Dataset({n: (("eta_rho", "xi_rho"), ds[n].values) for n in ("mask_rho", "angle", "lon_rho", "lat_rho")})
    his.to_netcdf(tmp_path / "croco_his.nc")
    grd.to_netcdf(tmp_path / "croco_grd.nc")
    with pytest.raises(ValueError, match="grid"):
        ap.currents.from_dataset(tmp_path / "croco_his.nc")
    field = ap.currents.from_dataset(tmp_path / "croco_his.nc", grid=tmp_path / "croco_grd.nc")
    got = field.sample(np.column_stack([field.px.ravel(), field.py.ravel()]))
    land = mask[1:-1, 1:-1].ravel() == 0
    assert np.all(np.isnan(got[land, 0])) and np.all(np.isfinite(got[~land, 0]))


def test_polar_stereographic_grid_mapping(tmp_path):
    # x/y in km on a north polar stereographic plane (CF attributes), 2-D lat/lon absent: the CRS
    # places the nodes; grid-relative u, v (sea_water_x/y_velocity) are turned to east/north.
    gm = {"grid_mapping_name": "polar_stereographic", "straight_vertical_longitude_from_pole": -45.0,
          "latitude_of_projection_origin": 90.0, "standard_parallel": 70.0, "false_easting": 0.0,
          "false_northing": 0.0, "semi_major_axis": 6378137.0, "inverse_flattening": 298.257223563}
    x = np.arange(-600.0, 601.0, 25.0)
    y = np.arange(-1400.0, -199.0, 25.0)
    gx, gy = np.meshgrid(x, y)
    ux, vy = 0.2 + 0.0 * gx, 0.1 + 0.0 * gx  # uniform along the grid's axes
    ds = xr.Dataset({"u": (("y", "x"), ux, {"standard_name": "sea_water_x_velocity", "grid_mapping": "crs"}),
                     "v": (("y", "x"), vy, {"standard_name": "sea_water_y_velocity", "grid_mapping": "crs"}),
                     "crs": ((), 0, gm)},
                    coords={"x": ("x", x, {"units": "km", "standard_name": "projection_x_coordinate"}),
                            "y": ("y", y, {"units": "km", "standard_name": "projection_y_coordinate"})})
    origin = (78.0, -20.0)
    field = ap.currents.from_dataset(ds, origin=origin)
    crs = pyproj.CRS.from_cf(gm)
    to_geo = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    frame = LocalFrame(*origin)
    # Independent reference at random points: a 1 s step along the grid-relative current in the
    # projected plane, mapped to lon/lat and into the frame.
    rng = np.random.default_rng(1)
    qx, qy = rng.uniform(-550e3, 550e3, 400), rng.uniform(-1350e3, -250e3, 400)
    lon0, lat0 = to_geo.transform(qx, qy)
    lon1, lat1 = to_geo.transform(qx + 0.2 * 100.0, qy + 0.1 * 100.0)
    # The grid's scale factor: the step's true length over its plane length.
    geod = pyproj.Geod(ellps="WGS84")
    _, _, true = geod.inv(lon0, lat0, lon1, lat1)
    fx0, fy0 = frame.to_xy(lon0, lat0)
    fx1, fy1 = frame.to_xy(lon1, lat1)
    direction = np.column_stack([fx1 - fx0, fy1 - fy0])
    direction /= np.linalg.norm(direction, axis=1)[:, None]
    ref = direction * math.hypot(0.2, 0.1)  # the components are speeds along the grid axes
    got = field.sample(np.column_stack([fx0, fy0]))
    err = relative_errors(got, ref)
    assert np.median(err) < 0.01 and np.percentile(err, 99) < 0.05
    assert np.all(np.isfinite(true))
    with pytest.raises(ValueError, match="origin"):
        ap.currents.from_dataset(ds.drop_vars("crs").assign(
            u=ds.u.assign_attrs(grid_mapping=""), v=ds.v.assign_attrs(grid_mapping="")), origin=origin)


@pytest.mark.parametrize("calendar", ["noleap", "365_day", "360_day", "julian", "gregorian"])
def test_cftime_calendars(tmp_path, calendar):
    t = np.array([0.0, 24.0, 48.0])
    ds = xr.Dataset({"u": (("time", "yu_ocean", "xu_ocean"), np.stack([np.full((3, 4), k) for k in (0.1, 0.2, 0.3)])),
                     "v": (("time", "yu_ocean", "xu_ocean"), np.zeros((3, 3, 4)))},
                    coords={"time": ("time", t, {"units": "hours since 1990-02-28 00:00:00", "calendar": calendar}),
                            "yu_ocean": ("yu_ocean", [10.0, 10.1, 10.2], {"units": "degrees_N"}),
                            "xu_ocean": ("xu_ocean", [20.0, 20.1, 20.2, 20.3], {"units": "degrees_E"})})
    path = tmp_path / "mom.nc"
    ds.to_netcdf(path)
    field = ap.currents.from_dataset(path)
    np.testing.assert_allclose(field.t, [0.0, 86400.0, 172800.0])
    centre = [[np.mean(field.px), np.mean(field.py)]]
    assert field.sample(centre, t=43200.0)[0] == pytest.approx([0.15, 0.0], abs=1e-6)
    with pytest.raises(ap.DomainError, match="times"):
        field.velocity(centre, t=1e6)


def test_mission_past_the_data_is_refused_or_reported():
    x = np.linspace(0, 5000, 6)
    u = np.zeros((2, 6, 6))
    strict = ap.GridCurrentField(x, x, u, u, [0.0, 3600.0], out_of_domain="error")
    graph = ap.OperatingGraph([[500, 500, 5], [2500, 2500, 5], [4500, 4500, 5]], [[0, 1], [1, 2], [0, 2]])
    with pytest.raises(ap.DomainError, match="data cover t in"):
        ap.MissionSupervisor(graph, strict, ap.Vehicle.paper(), 7200.0, 0, 2)
    clamp = ap.GridCurrentField(x, x, u, u, [0.0, 1000.0], out_of_domain="clamp")
    report = ap.MissionSupervisor(graph, clamp, ap.Vehicle.paper(), 7200.0, 0, 2).run(clamp)
    assert report.status == "completed" and any("data end at t = 1000" in w for w in report.warnings)


def test_a_leg_that_would_end_after_the_data_runs_the_battery_out():
    # Data and battery end at t = 3600 s; the current turns against the leg 1 -> 2 over the hour.
    # A late first leg (2 300 s) still leaves the leg's expected 1 133 s, but flown from t = 2 300 s
    # into the rising current its best path runs past the data's end: the battery runs out on it
    # (an ordinary outcome, reported), where the planner alone raises DomainError.
    x = np.linspace(0, 5000, 6)
    u = np.zeros((2, 6, 6))
    u[1] = -1.5
    strict = ap.GridCurrentField(x, x, u, u, [0.0, 3600.0], out_of_domain="error")
    graph = ap.OperatingGraph([[500, 500, 5], [2500, 2500, 5], [4500, 4500, 5]], [[0, 1], [1, 2], [0, 2]])
    s = ap.MissionSupervisor(graph, strict, ap.Vehicle.paper(), 3600.0, 0, 2, ap.MissionOptions())
    assert s.planned_route == [0, 1, 2]
    s.plan_next_leg()
    s.report_leg(2300.0)
    assert not s.done() and s.planned_route == [1, 2]
    path = s.plan_next_leg()
    assert path.status == "unreachable" and path.travel_time == np.inf
    assert "would end after the battery" in path.message and "data cover t in [0, 3600]" in path.message
    s.report_leg(np.inf)
    report = s.report()
    assert report.status == "battery_exhausted" and "1 -> 2 could not be flown" in report.message
    with pytest.raises(ap.DomainError, match="runs past the current data's times"):
        ap.plan_local_path([2500, 2500, 5], [4500, 4500, 5], strict, ap.Vehicle.paper(), start_time=2300.0)
    # The same flown through a truth whose current is against the legs from the start (-1 m/s each
    # way): the first leg takes about 2 400 s, the second one's path runs past the data.
    w = np.zeros((2, 6, 6))
    w[0], w[1] = -1.0, -1.5
    truth = ap.GridCurrentField(x, x, w, w, [0.0, 3600.0], out_of_domain="error")
    vehicle = ap.FleetVehicle()
    vehicle.vehicle, vehicle.battery_time, vehicle.start, vehicle.target = ap.Vehicle.paper(), 3600.0, 0, 2
    for report in (ap.MissionSupervisor(graph, strict, ap.Vehicle.paper(), 3600.0, 0, 2).run(truth),
                   ap.FleetSupervisor(graph, strict, [vehicle]).run(truth).vehicles[0]):
        assert report.status == "battery_exhausted" and "would end after the battery" in report.message
        assert [leg.to_node for leg in report.legs] == [1, 2] and report.legs[1].actual_time == np.inf


@pytest.mark.parametrize("name", ["WCOFS_subset.nc", "gridded_current.nc", "wa_RTOFS_global.nc"])
def test_real_files_agree_with_a_direct_interpolation(name):
    path = DATA / name
    if not path.is_file():
        pytest.skip(f"{path} not shipped")
    ds = xr.open_dataset(path)
    rng = np.random.default_rng(0)
    field = ap.currents.from_dataset(path)
    if "u_sur" in ds:  # ROMS: faces to ρ-points (walls 0), turned by angle, bilinear in each cell
        lon, lat = ds.lon_rho.values[1:-1, 1:-1], ds.lat_rho.values[1:-1, 1:-1]
        frame = LocalFrame(0.5 * (lat.min() + lat.max()), 0.5 * (lon.min() + lon.max()))
        k = 2
        u = np.nan_to_num(ds.u_sur.values[k]) * ds.mask_u.values
        v = np.nan_to_num(ds.v_sur.values[k]) * ds.mask_v.values
        ur, vr = 0.5 * (u[1:-1, :-1] + u[1:-1, 1:]), 0.5 * (v[:-1, 1:-1] + v[1:, 1:-1])
        a = ds.angle.values[1:-1, 1:-1]
        ue, vn = ur * np.cos(a) - vr * np.sin(a), ur * np.sin(a) + vr * np.cos(a)
        wet = ds.mask_rho.values[1:-1, 1:-1] == 1
        px, py = frame.to_xy(lon, lat)
        e, n = frame.axes(lon, lat)
        fu, fv = ue * e[..., 0] + vn * n[..., 0], ue * e[..., 1] + vn * n[..., 1]
        m = 5000
        i, j = rng.integers(0, px.shape[1] - 1, m), rng.integers(0, px.shape[0] - 1, m)
        fa, fb = rng.uniform(0, 1, m), rng.uniform(0, 1, m)

        def bil(A):
            return (1 - fa) * (1 - fb) * A[j, i] + fa * (1 - fb) * A[j, i + 1] + (1 - fa) * fb * A[j + 1, i] + \
                fa * fb * A[j + 1, i + 1]
        keep = wet[j, i] & wet[j, i + 1] & wet[j + 1, i] & wet[j + 1, i + 1]
        pts, ref = np.column_stack([bil(px), bil(py)]), np.column_stack([bil(fu), bil(fv)])
        t = float((ds.ocean_time.values[k] - ds.ocean_time.values[0]) / np.timedelta64(1, "s"))
    else:  # a regular lon/lat grid: bilinear in lon/lat, east/north turned into the frame at the point
        lon, lat = ds.lon.values.astype(float), ds.lat.values.astype(float)
        frame = LocalFrame(0.5 * (lat.min() + lat.max()), 0.5 * (lon.min() + lon.max()))
        k = 5
        U, V = ds.water_u.values[k].astype(float), ds.water_v.values[k].astype(float)
        m = 5000
        qlon, qlat = rng.uniform(lon.min(), lon.max(), m), rng.uniform(lat.min(), lat.max(), m)
        ci = np.clip(np.searchsorted(lon, qlon) - 1, 0, len(lon) - 2)
        cj = np.clip(np.searchsorted(lat, qlat) - 1, 0, len(lat) - 2)
        fa = (qlon - lon[ci]) / (lon[ci + 1] - lon[ci])
        fb = (qlat - lat[cj]) / (lat[cj + 1] - lat[cj])

        def bil(A):
            return (1 - fa) * (1 - fb) * A[cj, ci] + fa * (1 - fb) * A[cj, ci + 1] + (1 - fa) * fb * A[cj + 1, ci] + \
                fa * fb * A[cj + 1, ci + 1]
        ru, rv = bil(U), bil(V)
        keep = np.isfinite(ru) & np.isfinite(rv)
        e, n = frame.axes(qlon, qlat)
        ref = np.column_stack([ru * e[:, 0] + rv * n[:, 0], ru * e[:, 1] + rv * n[:, 1]])
        pts = np.column_stack(frame.to_xy(qlon, qlat))
        t = float((ds.time.values[k] - ds.time.values[0]) / np.timedelta64(1, "s"))
    got = field.sample(pts, t=t)
    assert keep.sum() > 1000
    assert np.all(np.isfinite(got[keep]))  # a point in a cell with four wet corners is never land
    err = relative_errors(got[keep], ref[keep])
    assert np.median(err) <= 0.01 and np.percentile(err, 99) <= 0.05


def test_cf_flag_mask_and_a_nemo_style_curvilinear_grid():
    # NEMO-like: dims (y, x) without coordinates, 2-D nav_lon/nav_lat, grid-relative vozocrtx /
    # vomecrty on a grid turned 30° from east, a CF flag mask beside them (0 land, 1 sea).
    ny, nx, a = 12, 15, math.radians(30.0)
    frame = LocalFrame(60.0, 5.0)
    j, i = np.mgrid[0:ny, 0:nx].astype(float)
    x, y = 3000.0 * (i * math.cos(a) - j * math.sin(a)), 3000.0 * (i * math.sin(a) + j * math.cos(a))
    lon, lat = frame.to_lonlat(x - x.mean(), y - y.mean())
    flags = np.ones((ny, nx), np.int8)
    flags[4:8, 6:9] = 0
    ds = xr.Dataset({"vozocrtx": (("y", "x"), np.full((ny, nx), 0.2), {"standard_name": "sea_water_x_velocity"}),
                     "vomecrty": (("y", "x"), np.zeros((ny, nx)), {"standard_name": "sea_water_y_velocity"}),
                     "landsea": (("y", "x"), flags, {"flag_values": np.array([0, 1], np.int8),
                                                     "flag_meanings": "land sea"})},
                    coords={"nav_lon": (("y", "x"), lon), "nav_lat": (("y", "x"), lat)})
    field = ap.currents.from_dataset(ds, origin=(60.0, 5.0))
    got = field.sample(np.column_stack([field.px.ravel(), field.py.ravel()]))
    land = flags.ravel() == 0
    assert np.all(np.isnan(got[land, 0])) and np.all(np.isfinite(got[~land, 0]))
    # 0.2 m/s along the grid's ξ axis: 30° from east, in the frame within the meridian convergence.
    far = ~land & (np.abs(field.px.ravel()) < 15000) & (np.abs(field.py.ravel()) < 15000)
    angles = np.degrees(np.arctan2(got[far, 1], got[far, 0]))
    assert np.allclose(angles, 30.0, atol=0.5) and np.allclose(np.hypot(got[far, 0], got[far, 1]), 0.2, rtol=1e-3)


def test_rotated_pole_grid():
    # CF rotated_latitude_longitude: rlon/rlat in degrees of the rotated sphere, placed by the CRS.
    gm = {"grid_mapping_name": "rotated_latitude_longitude", "grid_north_pole_latitude": 40.0,
          "grid_north_pole_longitude": -170.0}
    rlon, rlat = np.arange(-2.0, 2.01, 0.1), np.arange(-1.5, 1.51, 0.1)
    ds = xr.Dataset({"uo": (("rlat", "rlon"), np.full((rlat.size, rlon.size), 0.25),
                            {"standard_name": "eastward_sea_water_velocity", "grid_mapping": "rotated_pole"}),
                     "vo": (("rlat", "rlon"), np.zeros((rlat.size, rlon.size)),
                            {"standard_name": "northward_sea_water_velocity", "grid_mapping": "rotated_pole"}),
                     "rotated_pole": ((), 0, gm)},
                    coords={"rlon": ("rlon", rlon, {"standard_name": "grid_longitude", "units": "degrees"}),
                            "rlat": ("rlat", rlat, {"standard_name": "grid_latitude", "units": "degrees"})})
    crs = pyproj.CRS.from_cf(gm)
    lon_c, lat_c = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True).transform(0.0, 0.0)
    field = ap.currents.from_dataset(ds, origin=(lat_c, lon_c))
    # The rotated grid's centre is the frame's origin, and there the current is 0.25 m/s east.
    assert field.sample([[0.0, 0.0]])[0] == pytest.approx([0.25, 0.0], abs=1e-4)
    assert np.hypot(field.px, field.py).min() < 6000.0


def test_mom_names_depths_and_named_true_positions():
    # MOM: u on (time, st_ocean, yu_ocean, xu_ocean) with nominal 1-D axes, and the true positions
    # in 2-D geolon_c/geolat_c named by the variable's coordinates attribute (a tripolar grid's way).
    x, y = np.arange(0.0, 2.01, 0.25), np.arange(60.0, 61.01, 0.25)
    glon, glat = np.meshgrid(x + 10.0, y)  # true positions: 10° east of the nominal ones
    u = np.broadcast_to(np.array([0.1, 0.3])[:, None, None], (2, y.size, x.size))[None]
    ds = xr.Dataset({"u": (("time", "st_ocean", "yu_ocean", "xu_ocean"), u,
                           {"standard_name": "sea_water_x_velocity", "coordinates": "geolon_c geolat_c"}),
                     "v": (("time", "st_ocean", "yu_ocean", "xu_ocean"), 0 * u,
                           {"standard_name": "sea_water_y_velocity", "coordinates": "geolon_c geolat_c"}),
                     "geolon_c": (("yu_ocean", "xu_ocean"), glon, {"units": "degrees_E"}),
                     "geolat_c": (("yu_ocean", "xu_ocean"), glat, {"units": "degrees_N"})},
                    coords={"time": ("time", [0.0], {"units": "days since 1990-01-01", "calendar": "noleap"}),
                            "st_ocean": ("st_ocean", [5.0, 25.0], {"units": "meters", "positive": "down"}),
                            "xu_ocean": ("xu_ocean", x, {"units": "degrees_E"}),
                            "yu_ocean": ("yu_ocean", y, {"units": "degrees_N"})})
    field = ap.currents.from_dataset(ds, origin=(60.5, 11.0))
    np.testing.assert_allclose(field.z, [5.0, 25.0])
    assert field.sample([[0.0, 0.0, 15.0]])[0] == pytest.approx([0.2, 0.0], abs=2e-3)  # placed at the true positions


def test_roms_wet_dry_mask_makes_a_drying_bank_land_at_its_times():
    ds, mask = roms_dataset(packed_zero_land=False)
    ds = xr.concat([ds, ds.assign_coords(ocean_time=ds.ocean_time + np.timedelta64(1, "h"))], "ocean_time",
                   data_vars="minimal", coords="minimal", compat="override")
    wd = np.ones((2,) + mask.shape)
    wd[1, 2:4, 2:4] = 0.0  # a bank that dries in the second hour
    ds["wetdry_mask_rho"] = (("ocean_time", "eta_rho", "xi_rho"), wd)
    field = ap.currents.from_dataset(ds)
    bank = [[field.px[2, 2], field.py[2, 2]]]  # interior index 2 = ρ-point 3
    assert np.isfinite(field.sample(bank, t=0.0)).all()
    assert np.isnan(field.sample(bank, t=3600.0)).all()


def test_a_window_reads_only_what_the_mission_needs(tmp_path):
    lon, lat = np.arange(-10.0, 0.01, 0.1), np.arange(40.0, 50.01, 0.1)
    depth = np.array([0.5, 10.0, 50.0, 200.0, 1000.0])
    time_axis = np.datetime64("2024-01-01") + np.arange(48) * np.timedelta64(1, "h")
    shape = (time_axis.size, depth.size, lat.size, lon.size)
    ds = xr.Dataset({"uo": (("time", "depth", "latitude", "longitude"), np.full(shape, 0.1, "float32")),
                     "vo": (("time", "depth", "latitude", "longitude"), np.zeros(shape, "float32"))},
                    coords={"time": time_axis, "depth": depth, "latitude": lat, "longitude": lon})
    path = tmp_path / "big.nc"
    ds.to_netcdf(path)
    field = ap.currents.from_dataset(path, bbox=(-5.05, 44.95, -3.99, 46.01), time_range=(3600.0, 5 * 3600.0),
                                     depth_range=(5.0, 20.0))
    # Nodes inside the box plus two on each side; the times and levels that bracket the ranges.
    assert field.px.shape == (11 + 4, 11 + 4)
    np.testing.assert_allclose(field.t, np.arange(1, 6) * 3600.0)
    np.testing.assert_allclose(field.z, [0.5, 10.0, 50.0])
    with pytest.raises(ValueError, match="bbox"):
        ap.currents.from_dataset(path, bbox=(20.0, 10.0, 21.0, 11.0))
    with pytest.raises(ValueError, match="bbox"):
        ap.currents.from_dataset(path, bbox=(1.0, 2.0))
