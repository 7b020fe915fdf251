"""Reading current data: a known analytic field written in each layout users bring (Copernicus,
HYCOM, ROMS, a plain metric grid, a CSV of points) must come back to float32 precision."""

import math

import numpy as np
import pytest

xr = pytest.importorskip("xarray")
pyproj = pytest.importorskip("pyproj")

import auvplan as ap  # noqa: E402

ORIGIN = (44.0, -4.0)  # lat, lon
DAY = 86400.0


def east_north(lon, lat, depth=0.0, t=0.0):
    """An analytic current, linear in lon, lat, depth and time (so that any linear interpolation of
    it is exact): (u east, v north) in m/s."""
    u = 0.1 + 0.05 * (lon - ORIGIN[1]) + 0.02 * (lat - ORIGIN[0]) + 0.001 * depth + 0.01 * t / DAY
    v = -0.05 + 0.03 * (lon - ORIGIN[1]) - 0.04 * (lat - ORIGIN[0]) - 0.0005 * depth
    return u, v


def in_frame(lon, lat, u, v):
    return in_frame_about(ORIGIN, lon, lat, u, v)


def in_frame_about(origin, lon, lat, u, v):
    """The frame's components of (u east, v north) at (lon, lat), found independently of the loader:
    a short geodesic step along the current (pyproj.Geod), both ends projected."""
    crs = pyproj.CRS.from_proj4(f"+proj=aeqd +lat_0={origin[0]} +lon_0={origin[1]} +datum=WGS84 +units=m")
    fwd = pyproj.Transformer.from_crs("EPSG:4326", crs, always_xy=True)
    speed = np.hypot(u, v)
    dt = 1.0  # a 1 s step: well below the field's scale
    lon2, lat2, _ = pyproj.Geod(ellps="WGS84").fwd(lon, lat, np.degrees(np.arctan2(u, v)), speed * dt)
    x1, y1 = fwd.transform(lon, lat)
    x2, y2 = fwd.transform(lon2, lat2)
    return (np.asarray(x2) - x1) / dt, (np.asarray(y2) - y1) / dt


def lonlat_of(x, y):
    crs = pyproj.CRS.from_proj4(f"+proj=aeqd +lat_0={ORIGIN[0]} +lon_0={ORIGIN[1]} +datum=WGS84 +units=m")
    inv = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    return inv.transform(x, y)


def axes(field, n=41):
    """A regular field's axes, or a 41 x 41 lattice over a native grid's bounding box."""
    if isinstance(field, ap.GridCurrentField):
        return field.x, field.y
    return (np.linspace(field.px.min(), field.px.max(), n), np.linspace(field.py.min(), field.py.max(), n))


def nodes(field, depth=0.0):
    gx, gy = np.meshgrid(*axes(field))
    return np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, depth)])


def copernicus(tmp_path, land=True):
    lon = np.arange(-5.0, -2.99, 0.1)
    lat = np.arange(43.0, 45.01, 0.1)
    depth = np.array([0.494, 10.0, 50.0])
    time = np.array(["2024-03-01", "2024-03-02"], dtype="datetime64[ns]")
    T, D, LAT, LON = np.meshgrid(np.arange(2) * DAY, depth, lat, lon, indexing="ij")
    u, v = east_north(LON, LAT, D, T)
    if land:
        u[:, :, -4:, -4:] = np.nan  # a corner of land, NaN in every layer
        v[:, :, -4:, -4:] = np.nan
    ds = xr.Dataset(
        {"uo": (("time", "depth", "latitude", "longitude"), u.astype("float32"),
                {"standard_name": "eastward_sea_water_velocity", "units": "m s-1"}),
         "vo": (("time", "depth", "latitude", "longitude"), v.astype("float32"),
                {"standard_name": "northward_sea_water_velocity", "units": "m s-1"})},
        coords={"time": time, "depth": ("depth", depth, {"positive": "down", "units": "m"}),
                "latitude": ("latitude", lat, {"units": "degrees_north", "standard_name": "latitude"}),
                "longitude": ("longitude", lon, {"units": "degrees_east", "standard_name": "longitude"})})
    path = tmp_path / "cmems.nc"
    ds.to_netcdf(path)
    return path


def test_copernicus_layout_reads_back_the_field(tmp_path):
    field = ap.currents.from_dataset(copernicus(tmp_path), origin=ORIGIN)
    np.testing.assert_allclose(field.z, [0.494, 10.0, 50.0])
    np.testing.assert_allclose(field.t, [0.0, DAY])
    for depth, t in ((0.494, 0.0), (10.0, DAY), (30.0, 0.5 * DAY)):
        p = nodes(field, depth)
        got = field.sample(p, t)
        lon, lat = lonlat_of(p[:, 0], p[:, 1])
        ue, vn = east_north(np.asarray(lon), np.asarray(lat), depth, t)
        ex, ey = in_frame(np.asarray(lon), np.asarray(lat), ue, vn)
        water = np.isfinite(got[:, 0])
        assert water.mean() > 0.8
        # Cells with a land corner take their current from the wet corners only; elsewhere the
        # field is the data's bilinear interpolation.
        open_water = water & ~((np.asarray(lon) > -5.0 + 0.1 * 16) & (np.asarray(lat) > 43.0 + 0.1 * 16))
        np.testing.assert_allclose(got[open_water, 0], ex[open_water], rtol=1e-4, atol=5e-6)
        np.testing.assert_allclose(got[open_water, 1], ey[open_water], rtol=1e-4, atol=5e-6)
        # The land corner's own cells (nearest node on land) are land; a point is never land
        # inside a cell whose corners are all wet.
        lon_a, lat_a = np.asarray(lon), np.asarray(lat)
        assert np.all(np.isnan(got[(lon_a > -5.0 + 0.1 * 16.5 + 1e-3) & (lat_a > 43.0 + 0.1 * 16.5 + 1e-3), 0]))
        in_data = (lon_a > -5.0 + 1e-3) & (lon_a < -3.0 - 1e-3) & (lat_a > 43.0 + 1e-3) & (lat_a < 45.0 - 1e-3)
        assert np.all(water[in_data & ((lon_a < -5.0 + 0.1 * 16 - 1e-3) | (lat_a < 43.0 + 0.1 * 16 - 1e-3))])
        # The land corner is NaN, not still water, and no leg into it can be flown.
        assert np.all(np.isnan(got[~water, 0]))
    land = nodes(field)[np.isnan(field.sample(nodes(field), 0.0)[:, 0])]
    corner = land[np.argmax(land[:, 0] + land[:, 1])]  # deep in the land, the north-east corner
    assert ap.straight_leg_time([0.0, 0.0, 0.0], corner, field, 2.8) == math.inf


def test_the_planners_avoid_land(tmp_path):
    field = ap.currents.from_dataset(copernicus(tmp_path), origin=ORIGIN)
    # A leg from the south-west to the north-east corner region's edge: the straight leg crosses
    # land, the planned path goes round it (or says it cannot).
    xs, ys = axes(field)
    start = [xs[2], ys[-6], 5.0]
    goal = [xs[-6], ys[-2], 5.0]
    leg = ap.plan_local_path(start, goal, field, ap.Vehicle.paper(), seed=1)
    assert leg.status in ("feasible", "limits_violated", "unreachable")
    if leg.status != "unreachable":
        assert np.all(np.isfinite(field.sample(leg.points, 0.0)))


def hycom_field(lon, lat, depth):
    """Linear in lon, lat and depth, with every value on the 0.25° grid a whole number of the
    packing's 0.001 m/s: packing loses nothing, so the file must read back to float32 precision."""
    return (0.1 + 0.02 * lon + 0.008 * (lat - 44.0) + 0.001 * depth,
            -0.05 + 0.012 * lon - 0.004 * (lat - 44.0))


def test_hycom_packed_shorts_and_the_longitude_wrap(tmp_path):
    # A subset across Greenwich from a 0..360 grid comes as 0..1.5 then 358..359.75.
    lon = np.concatenate([np.arange(0.0, 1.51, 0.25), np.arange(358.0, 359.76, 0.25)])
    lat = np.arange(43.0, 45.01, 0.25)
    depth = np.array([0.0, 20.0])
    signed = np.where(lon > 180, lon - 360, lon)
    D, LAT, LON = np.meshgrid(depth, lat, signed, indexing="ij")
    u, v = hycom_field(LON, LAT, D)
    u[:, 0, 0] = np.nan  # missing: written as the fill value
    ds = xr.Dataset({"water_u": (("depth", "lat", "lon"), u), "water_v": (("depth", "lat", "lon"), v)},
                    coords={"depth": depth, "lat": ("lat", lat, {"units": "degrees_north"}),
                            "lon": ("lon", lon, {"units": "degrees_east"})})
    for name in ("water_u", "water_v"):
        ds[name].encoding = {"dtype": "int16", "scale_factor": 0.001, "_FillValue": -30000}
    path = tmp_path / "hycom.nc"
    ds.to_netcdf(path)
    raw = xr.open_dataset(path, mask_and_scale=False)
    assert raw["water_u"].dtype == np.int16  # really packed
    field = ap.currents.from_dataset(path, origin=(44.0, 0.0))
    for d in (0.0, 20.0, 7.5):
        p = nodes(field, d)
        got = field.sample(p, 0.0)
        crs = pyproj.CRS.from_proj4("+proj=aeqd +lat_0=44 +lon_0=0 +datum=WGS84 +units=m")
        lon_q, lat_q = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True).transform(p[:, 0], p[:, 1])
        lon_q, lat_q = np.asarray(lon_q), np.asarray(lat_q)
        assert np.min(lon_q) < -1.5 and np.max(lon_q) > 1.0  # both sides of Greenwich, one piece
        water = np.isfinite(got[:, 0])
        assert 0.9 < water.mean() < 1.0  # where a fill value was, the field is NaN, not zero
        ex, ey = in_frame_about((44.0, 0.0), lon_q, lat_q, *hycom_field(lon_q, lat_q, d))
        # The cells beside the missing node take their current from their wet corners only.
        open_water = water & ~((np.abs(lon_q) < 0.25) & (lat_q < 43.25))
        np.testing.assert_allclose(got[open_water, 0], ex[open_water], rtol=1e-4, atol=5e-6)
        np.testing.assert_allclose(got[open_water, 1], ey[open_water], rtol=1e-4, atol=5e-6)


def roms(tmp_path, angle_deg=30.0):
    a = math.radians(angle_deg)
    nxi, neta, h = 14, 10, 500.0
    xi, eta = np.meshgrid(np.arange(nxi) * h, np.arange(neta) * h)  # ρ-points in the grid's frame
    rot = lambda s, n: (1000.0 + s * math.cos(a) - n * math.sin(a), 2000.0 + s * math.sin(a) + n * math.cos(a))
    x_rho, y_rho = rot(xi, eta)
    # u at (η, ξ + ½), v at (η + ½, ξ) in the grid's frame.
    xu, yu = rot(xi[:, :-1] + h / 2, eta[:, :-1])
    xv, yv = rot(xi[:-1, :], eta[:-1, :] + h / 2)
    ue, vn = metric_field(xu, yu)
    u_xi = ue * math.cos(a) + vn * math.sin(a)
    ve, vnv = metric_field(xv, yv)
    v_eta = -ve * math.sin(a) + vnv * math.cos(a)
    ds = xr.Dataset(
        {"u": (("ocean_time", "eta_u", "xi_u"), np.stack([u_xi, u_xi]).astype("float32")),
         "v": (("ocean_time", "eta_v", "xi_v"), np.stack([v_eta, v_eta]).astype("float32")),
         "angle": (("eta_rho", "xi_rho"), np.full(x_rho.shape, a), {"units": "radians"}),
         "x_rho": (("eta_rho", "xi_rho"), x_rho), "y_rho": (("eta_rho", "xi_rho"), y_rho)},
        coords={"ocean_time": ("ocean_time", [0.0, 3600.0], {"units": "seconds since 2020-01-01"})})
    path = tmp_path / "roms.nc"
    ds.to_netcdf(path)
    return path


def metric_field(x, y):
    return 0.2 + 1e-5 * x - 2e-5 * y, -0.1 + 3e-5 * x + 1e-5 * y


@pytest.mark.parametrize("angle", [30.0, 0.0, -50.0])
def test_roms_c_grid_is_averaged_and_rotated(tmp_path, angle):
    field = ap.currents.from_dataset(roms(tmp_path, angle))
    np.testing.assert_allclose(field.t, [0.0, 3600.0])
    p = nodes(field)
    got = field.sample(p, 1800.0)
    inside = np.isfinite(got[:, 0])
    assert inside.sum() > 20
    ex, ey = metric_field(p[inside, 0], p[inside, 1])
    np.testing.assert_allclose(got[inside, 0], ex, rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(got[inside, 1], ey, rtol=1e-5, atol=1e-6)
    if angle:  # a rotated grid leaves corners of its bounding box without data: NaN, forbidden
        assert not inside.all()


def test_plain_metric_grid_in_km_and_m(tmp_path):
    x = np.linspace(0.0, 20.0, 21)
    y = np.linspace(0.0, 10.0, 11)
    X, Y = np.meshgrid(x * 1000, y * 1000)
    u, v = metric_field(X, Y)
    ds = xr.Dataset({"u": (("y", "x"), u.astype("float32")), "v": (("y", "x"), v.astype("float32"))},
                    coords={"x": ("x", x, {"units": "km"}), "y": ("y", y, {"units": "km"})})
    field = ap.currents.from_dataset(ds)
    np.testing.assert_allclose(field.x, x * 1000)
    q = np.array([[1234.0, 5678.0, 0.0], [19999.0, 1.0, 0.0]])
    np.testing.assert_allclose(field.sample(q), np.column_stack(metric_field(q[:, 0], q[:, 1])), rtol=1e-5,
                               atol=1e-6)


def test_csv_points_are_interpolated_onto_a_grid(tmp_path):
    rng = np.random.default_rng(3)
    pts = rng.uniform(0.0, 5000.0, size=(200, 2))
    pts = np.vstack([pts, [[0, 0], [5000, 0], [0, 5000], [5000, 5000]]])
    u, v = metric_field(pts[:, 0], pts[:, 1])
    path = tmp_path / "points.csv"
    np.savetxt(path, np.column_stack([u, pts[:, 1], pts[:, 0], v]), delimiter=",", header="u,y,x,v", comments="")
    field = ap.currents.from_points(path, resolution=250.0)
    assert field.x[0] == pytest.approx(0.0) and field.x[-1] == pytest.approx(5000.0)
    p = nodes(field)
    got = field.sample(p)
    assert np.isfinite(got).all()  # the corners are in the data, so the hull is the box
    ex, ey = metric_field(p[:, 0], p[:, 1])
    np.testing.assert_allclose(got[:, 0], ex, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(got[:, 1], ey, rtol=1e-9, atol=1e-12)


def test_a_mission_on_copernicus_style_data(tmp_path):
    field = ap.currents.from_dataset(copernicus(tmp_path, land=False), origin=ORIGIN)
    frame = ap.LocalFrame(*ORIGIN)
    lon = np.array([-4.3, -4.2, -4.05, -3.95, -3.85, -3.7])
    lat = np.array([43.8, 43.9, 43.85, 44.05, 44.15, 44.25])
    x, y = frame.to_xy(lon, lat)
    positions = np.column_stack([x, y, np.full(6, 10.0)])
    graph = ap.OperatingGraph(positions, [[0, 1], [1, 2], [1, 3], [2, 3], [3, 4], [4, 5], [2, 4], [3, 5]])
    o = ap.MissionOptions()
    o.path.settings.foa.iterations = 15
    report = ap.MissionSupervisor(graph, field, ap.Vehicle.paper(), 12 * 3600.0, 0, 5, o).run(field)
    assert report.status == "completed", report.message
    assert report.visited[-1] == 5


@pytest.mark.parametrize("make, match", [
    (lambda p: ap.currents.from_dataset(p / "missing.nc"), "no such file"),
    (lambda p: ap.currents.from_dataset((p / "bad.nc").write_bytes(b"\x89HDF\r\n\x1a\n" + b"x" * 40) and p / "bad.nc"),
     "not a readable"),
    (lambda p: ap.currents.from_dataset(xr.Dataset({"temp": (("y", "x"), np.zeros((2, 2)))})), "no u velocity"),
    (lambda p: ap.currents.from_dataset(xr.Dataset({"u": (("y", "x"), np.zeros((2, 2))),
                                                    "v": (("y", "x"), np.zeros((2, 2)))}), u="uu"), "uu"),
    (lambda p: ap.currents.from_dataset(xr.Dataset({"u": (("a", "b"), np.zeros((2, 2))),
                                                    "v": (("a", "b"), np.zeros((2, 2)))})), "needs longitude and latitude"),
    (lambda p: ap.currents.from_dataset(xr.Dataset({"u": (("y", "x"), np.zeros((2, 2))),
                                                    "v": (("y", "x"), np.zeros((2, 2)))},
                                                   coords={"x": [0.0, 0.0], "y": [0.0, 1.0]})), "repeats"),
    (lambda p: ap.currents.from_dataset(xr.Dataset({"u": (("y", "x"), np.zeros((2, 2))),
                                                    "v": (("y", "x"), np.full((2, 2), np.inf))},
                                                   coords={"x": [0.0, 1.0], "y": [0.0, 1.0]})), "v"),
    (lambda p: ap.currents.from_dataset(p), "no such file"),
    (lambda p: ap.currents.from_dataset(42), "xarray.Dataset"),
    (lambda p: ap.currents.from_points(np.zeros((2, 4)), resolution=10.0), "at least 3"),
    (lambda p: ap.currents.from_points(np.zeros((5, 3)), resolution=10.0), "table.shape"),
    (lambda p: ap.currents.from_points(np.eye(4) * 100, resolution=-1.0), "resolution"),
    (lambda p: ap.LocalFrame(95.0, 0.0), "latitude"),
])
def test_bad_data_gets_a_clear_error(tmp_path, make, match):
    with pytest.raises(ValueError, match=match):
        make(tmp_path)


@pytest.mark.parametrize("vtransform", [1, 2])
def test_roms_s_levels_become_depths(tmp_path, vtransform):
    # A sloping bottom (h = 40 m + 0.01 x) and stretched s-levels (Vtransform 2): the current changes
    # by 0.002 m/s per metre of depth, so reading it at a depth must give that depth's value.
    nxi, neta, hstep, ns = 12, 8, 500.0, 12
    xi, eta = np.meshgrid(np.arange(nxi) * hstep, np.arange(neta) * hstep)
    h_rho = 40.0 + 0.01 * xi
    s_rho = (np.arange(ns) - ns + 0.5) / ns  # -1 .. 0, cell centres
    cs_r = -(np.sinh(3 * -s_rho) / np.sinh(3.0))  # stretched towards the surface, -1 .. 0, monotone
    hc = 5.0

    def depth_at(h, k):  # zeta = 0
        if vtransform == 1:
            return -(hc * s_rho[k] + (h - hc) * cs_r[k])
        return -h * (hc * s_rho[k] + h * cs_r[k]) / (hc + h)

    def east(x, y, d):
        return 0.1 + 1e-5 * x + 0.002 * d

    def north(x, y, d):
        return -0.05 + 2e-5 * y - 0.001 * d

    u = np.empty((ns, neta, nxi - 1))
    v = np.empty((ns, neta - 1, nxi))
    for k in range(ns):  # the staggered points' own depths (h is linear, so averages are exact)
        xu = xi[:, :-1] + hstep / 2
        u[k] = east(xu, eta[:, :-1], depth_at(40.0 + 0.01 * xu, k))
        v[k] = north(xi[:-1], eta[:-1] + hstep / 2, depth_at(h_rho[:-1], k))
    ds = xr.Dataset(
        {"u": (("s_rho", "eta_u", "xi_u"), u), "v": (("s_rho", "eta_v", "xi_v"), v),
         "h": (("eta_rho", "xi_rho"), h_rho), "Cs_r": (("s_rho",), cs_r), "hc": ((), hc), "Vtransform": ((), vtransform),
         "x_rho": (("eta_rho", "xi_rho"), xi), "y_rho": (("eta_rho", "xi_rho"), eta)},
        coords={"s_rho": s_rho})
    field = ap.currents.from_dataset(ds, depths=[0.0, 10.0, 25.0, 60.0])
    np.testing.assert_array_equal(field.z, [0.0, 10.0, 25.0, 60.0])
    for depth in (10.0, 17.5, 25.0):
        p = nodes(field, depth)
        got = field.sample(p)
        ok = np.isfinite(got[:, 0])
        assert ok.sum() > 30
        # Exact but for the staggering: a level's depth is not linear in h, so the mean of two
        # u-points' values sits a few 0.1 mm off the ρ-point's depth (< 1e-6 m/s here).
        np.testing.assert_allclose(got[ok, 0], east(p[ok, 0], p[ok, 1], depth), rtol=0, atol=2e-6)
        np.testing.assert_allclose(got[ok, 1], north(p[ok, 0], p[ok, 1], depth), rtol=0, atol=2e-6)
    # 60 m is below the bottom where h < 60 m (x < 2 000 m): no water there.
    deep = field.sample(nodes(field, 60.0))
    assert np.isnan(deep[nodes(field)[:, 0] < 1500.0, 0]).all()
    # Without h and the rest, the levels cannot become depths: a clear error, or one level.
    bare = ds.drop_vars(["h", "Cs_r", "hc", "Vtransform"])
    with pytest.raises(ValueError, match="s_level"):
        ap.currents.from_dataset(bare)
    top = ap.currents.from_dataset(bare, s_level=-1)
    assert len(top.z) == 1


def test_packed_values_in_a_dataset_opened_raw(tmp_path):
    # The same HYCOM-style packing, handed over as a Dataset opened without decoding.
    x = np.array([0.0, 1000.0, 2000.0])
    y = np.array([0.0, 1000.0])
    raw = np.array([[100, 200, -30000], [300, 400, 500]], np.int16)
    attrs = {"scale_factor": 0.001, "add_offset": 0.0, "_FillValue": np.int16(-30000)}
    ds = xr.Dataset({"water_u": (("y", "x"), raw, attrs), "water_v": (("y", "x"), raw, attrs)},
                    coords={"x": x, "y": y})
    field = ap.currents.from_dataset(ds)
    np.testing.assert_allclose(field.sample([[0.0, 0.0, 0.0]])[0], [0.1, 0.1])
    assert np.isnan(field.sample([[2000.0, 0.0, 0.0]])[0, 0])
    with pytest.raises(ValueError, match="coordinate values"):
        ap.currents.from_dataset(xr.Dataset({"u": (("y", "x"), np.zeros((2, 2))), "v": (("y", "x"), np.zeros((2, 2)))}))


def _grid(nx=81, ny=61, land=False):
    x = np.linspace(0.0, 40000.0, nx)
    y = np.linspace(0.0, 30000.0, ny)
    X, Y = np.meshgrid(x, y)
    u, v = 0.3 * np.sin(Y / 5000.0), 0.2 * np.cos(X / 7000.0)
    if land:
        u[:, :5] = v[:, :5] = np.nan
    return ap.GridCurrentField(x, y, u, v)


def test_perturbed_field_is_a_seeded_correlated_divergence_free_error():
    field = _grid(land=True)
    a = ap.currents.perturbed(field, 0.1, 5000.0, seed=1)
    again = ap.currents.perturbed(field, 0.1, 5000.0, seed=1)
    other = ap.currents.perturbed(field, 0.1, 5000.0, seed=2)
    rng = np.random.default_rng(0)
    pts = np.column_stack([rng.uniform(3000, 38000, 2000), rng.uniform(1000, 29000, 2000), np.zeros(2000)])
    base = field.velocity(pts)
    d = a.velocity(pts) - base
    np.testing.assert_array_equal(d, again.velocity(pts) - base)  # seeded
    assert not np.allclose(d, other.velocity(pts) - base)
    rms = np.sqrt(np.mean(np.sum(d ** 2, axis=1)))
    assert 0.07 < rms < 0.13  # the amplitude asked for
    # Divergence-free (up to the grid's interpolation): du/dx + dv/dy small against each term.
    h = 1.0
    q = pts[:200]
    dx = (a.velocity(q + [h, 0, 0]) - field.velocity(q + [h, 0, 0]) - a.velocity(q - [h, 0, 0])
          + field.velocity(q - [h, 0, 0])) / (2 * h)
    dy = (a.velocity(q + [0, h, 0]) - field.velocity(q + [0, h, 0]) - a.velocity(q - [0, h, 0])
          + field.velocity(q - [0, h, 0])) / (2 * h)
    assert np.median(np.abs(dx[:, 0] + dy[:, 1])) < 0.2 * np.median(np.abs(dx[:, 0]))
    # Correlated over the correlation length: close points err alike, far ones independently.
    def corr(offset):
        p2 = pts + [offset, 0.0, 0.0]
        keep = p2[:, 0] < 39000
        e1, e2 = d[keep, 0], (a.velocity(p2[keep]) - field.velocity(p2[keep]))[:, 0]
        return np.corrcoef(e1, e2)[0, 1]
    assert corr(1000.0) > 0.8 and abs(corr(20000.0)) < 0.4
    # Land stays land; moved features keep land where it was.
    moved = ap.currents.perturbed(field, 0.0, 5000.0, displacement=3000.0, seed=4)
    on_land = np.array([[500.0, 15000.0, 0.0]])
    assert np.all(np.isnan(a.velocity(on_land))) and np.all(np.isnan(moved.velocity(on_land)))
    assert not np.allclose(moved.velocity(pts), base)  # displaced, no added current
    for kwargs, match in (({"amplitude": -0.1, "correlation_length": 1.0}, "amplitude"),
                          ({"amplitude": 0.1, "correlation_length": 0.0}, "correlation_length"),
                          ({"amplitude": 0.1, "correlation_length": 1.0, "displacement": math.inf}, "displacement")):
        with pytest.raises(ValueError, match=match):
            ap.currents.perturbed(field, **kwargs)
    with pytest.raises(ValueError, match="GridCurrentField"):
        ap.currents.perturbed(ap.UniformCurrentField(0.1, 0.0), 0.1, 1000.0)


def test_ensemble_members_are_read_one_by_one():
    x = np.linspace(0, 20000, 21)
    y = np.linspace(0, 10000, 11)
    u = np.stack([np.full((11, 21), 0.1 * k) for k in range(3)])
    ds = xr.Dataset({"u": (("realization", "y", "x"), u), "v": (("realization", "y", "x"), np.zeros_like(u))},
                    coords={"x": ("x", x, {"units": "m"}), "y": ("y", y, {"units": "m"})})
    members = ap.currents.ensemble_members(ds)
    at = np.array([[5000.0, 5000.0, 0.0]])
    assert [round(float(m.velocity(at)[0, 0]), 6) for m in members] == [0.0, 0.1, 0.2]
    assert float(ap.currents.from_dataset(ds, member=2).velocity(at)[0, 0]) == pytest.approx(0.2)
    with pytest.raises(ValueError, match="3 ensemble members"):
        ap.currents.from_dataset(ds)  # never averaged or read as another axis
    with pytest.raises(ValueError, match="member = 3"):
        ap.currents.from_dataset(ds, member=3)
    with pytest.raises(ValueError, match="no ensemble members"):
        ap.currents.from_dataset(ds.isel(realization=0), member=0)
    with pytest.raises(ValueError, match="no ensemble members"):
        ap.currents.ensemble_members(ds.isel(realization=0))
    # Members are what the robust policy reads.
    graph = ap.OperatingGraph(np.array([[1000.0, 5000.0, 0.0], [10000.0, 5000.0, 0.0], [19000.0, 5000.0, 0.0]]),
                              np.array([[0, 1], [1, 2]]))
    o = ap.MissionOptions()
    o.policy = "robust"
    sup = ap.MissionSupervisor(graph, members[1], ap.Vehicle.paper(), 20000.0, 0, 2, o, forecast_members=members)
    assert sup.n_forecast_members == 3
