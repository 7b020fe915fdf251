"""Current data: reading each common layout with auvplan.currents and looking the current up,
beside what a user would otherwise write (xarray's own pointwise .interp on the dataset, or scipy's
Delaunay interpolation for a curvilinear grid, which xarray cannot interpolate), and a lazy window
of a file larger than memory should need.

Usage: python benchmarks/currents.py [--out benchmarks/results/currents.md] [--big-gb 2.0]

Accuracy is against a direct interpolation of the raw data written here (bilinear in the data's own
cells: lon/lat for regular grids, the projection plane for projected ones, the cell for ROMS), turned
to east/north and into the frame at the point: per point the larger component error over the local
speed (floored at 1 cm/s). Times are wall-clock seconds on this machine (median of 3 runs); peak
memory is the reading process's own high-water mark of resident memory (VmHWM; each read runs in a
fresh process).
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr

import auvplan as ap
from auvplan.frame import LocalFrame

QUERIES = 200_000
REAL = Path(__file__).resolve().parents[1] / "data" / "ocean"


def eddies(lon, lat):
    """Half-degree eddies (m/s), east/north."""
    u = 0.4 * np.sin(2 * np.pi * lon / 0.5) * np.cos(2 * np.pi * lat / 0.5)
    v = -0.4 * np.cos(2 * np.pi * lon / 0.5) * np.sin(2 * np.pi * lat / 0.5)
    return u, v


def write_copernicus(path: Path) -> None:
    lon = np.arange(-5.5, -2.5 + 1e-9, 1 / 36)
    lat = np.arange(42.5, 45.5 + 1e-9, 1 / 36)
    depth = np.geomspace(0.5, 500.0, 10)
    LAT, LON = np.meshgrid(lat, lon, indexing="ij")
    u0, v0 = eddies(LON, LAT)
    u = np.broadcast_to(u0, (6, 10) + u0.shape).astype("float32").copy()
    v = np.broadcast_to(v0, (6, 10) + v0.shape).astype("float32").copy()
    u[..., -20:, -20:] = np.nan  # a coast
    v[..., -20:, -20:] = np.nan
    t = np.datetime64("2024-03-01") + np.arange(6) * np.timedelta64(1, "h")
    xr.Dataset({"uo": (("time", "depth", "latitude", "longitude"), u, {"standard_name": "eastward_sea_water_velocity"}),
                "vo": (("time", "depth", "latitude", "longitude"), v, {"standard_name": "northward_sea_water_velocity"})},
               coords={"time": t, "depth": depth, "latitude": lat, "longitude": lon}).to_netcdf(path)


def write_roms(path: Path) -> None:
    ny, nx, h, a = 150, 200, 1500.0, math.radians(40.0)
    frame = LocalFrame(44.0, -4.0)
    j, i = np.mgrid[0:ny, 0:nx].astype(float)
    x, y = h * (i * math.cos(a) - j * math.sin(a)), h * (i * math.sin(a) + j * math.cos(a))
    lon, lat = frame.to_lonlat(x - x.mean(), y - y.mean())
    mask = np.ones((ny, nx))
    mask[60:90, 80:120] = 0.0  # an island
    ue, vn = eddies(lon, lat)
    uxi, veta = ue * math.cos(a) + vn * math.sin(a), -ue * math.sin(a) + vn * math.cos(a)  # grid-relative
    u = 0.5 * (uxi[:, :-1] + uxi[:, 1:]) * mask[:, :-1] * mask[:, 1:]
    v = 0.5 * (veta[:-1] + veta[1:]) * mask[:-1] * mask[1:]
    xr.Dataset({"u": (("ocean_time", "eta_u", "xi_u"), np.stack([u] * 4)),
                "v": (("ocean_time", "eta_v", "xi_v"), np.stack([v] * 4)),
                "mask_rho": (("eta_rho", "xi_rho"), mask), "mask_u": (("eta_u", "xi_u"), mask[:, :-1] * mask[:, 1:]),
                "mask_v": (("eta_v", "xi_v"), mask[:-1] * mask[1:]), "angle": (("eta_rho", "xi_rho"), np.full(mask.shape, a)),
                "lon_rho": (("eta_rho", "xi_rho"), lon), "lat_rho": (("eta_rho", "xi_rho"), lat)},
               coords={"ocean_time": np.datetime64("2024-03-01") + np.arange(4) * np.timedelta64(1, "h")}
               ).to_netcdf(path)


POLAR = {"grid_mapping_name": "polar_stereographic", "straight_vertical_longitude_from_pole": -45.0,
         "latitude_of_projection_origin": 90.0, "standard_parallel": 70.0, "false_easting": 0.0,
         "false_northing": 0.0, "semi_major_axis": 6378137.0, "inverse_flattening": 298.257223563}


def write_polar(path: Path) -> None:
    x = np.arange(-600.0, 601.0, 5.0)
    y = np.arange(-1400.0, -199.0, 5.0)
    gx, gy = np.meshgrid(x, y)
    u = 0.3 * np.sin(2 * np.pi * gx / 100.0) * np.cos(2 * np.pi * gy / 100.0)
    v = -0.3 * np.cos(2 * np.pi * gx / 100.0) * np.sin(2 * np.pi * gy / 100.0)
    xr.Dataset({"u": (("y", "x"), u, {"standard_name": "sea_water_x_velocity", "grid_mapping": "crs"}),
                "v": (("y", "x"), v, {"standard_name": "sea_water_y_velocity", "grid_mapping": "crs"}),
                "crs": ((), 0, POLAR)},
               coords={"x": ("x", x, {"units": "km", "standard_name": "projection_x_coordinate"}),
                       "y": ("y", y, {"units": "km", "standard_name": "projection_y_coordinate"})}).to_netcdf(path)


def write_big(path: Path, gigabytes: float) -> dict:
    """A Copernicus-style file of about `gigabytes` GB (float32, written a time step at a time)."""
    import netCDF4

    lon = np.arange(-20.0, 0.0, 1 / 36)
    lat = np.arange(35.0, 55.0, 1 / 36)
    depth = np.geomspace(0.5, 1000.0, 20)
    per_step = 2 * 4 * lon.size * lat.size * depth.size
    steps = max(2, int(math.ceil(gigabytes * 1e9 / per_step)))
    LAT, LON = np.meshgrid(lat, lon, indexing="ij")
    u0, v0 = (a.astype("float32") for a in eddies(LON, LAT))
    with netCDF4.Dataset(path, "w") as nc:
        for name, size in (("time", steps), ("depth", depth.size), ("latitude", lat.size), ("longitude", lon.size)):
            nc.createDimension(name, size)
        nc.createVariable("time", "f8", ("time",)).setncatts({"units": "hours since 2024-03-01", "calendar": "standard"})
        nc["time"][:] = np.arange(steps)
        for name, values, units in (("depth", depth, "m"), ("latitude", lat, "degrees_north"),
                                    ("longitude", lon, "degrees_east")):
            nc.createVariable(name, "f8", (name,)).units = units
            nc[name][:] = values
        for name, base, sn in (("uo", u0, "eastward_sea_water_velocity"), ("vo", v0, "northward_sea_water_velocity")):
            var = nc.createVariable(name, "f4", ("time", "depth", "latitude", "longitude"),
                                    chunksizes=(1, 1, lat.size, lon.size))
            var.standard_name = sn
            for k in range(steps):
                var[k] = np.broadcast_to(base * (1.0 + 0.01 * k), (depth.size,) + base.shape)
    return {"steps": steps, "nodes": lon.size * lat.size, "depths": depth.size}


# The child's own high-water mark (VmHWM: getrusage's ru_maxrss can carry the parent's over exec).
READ_AND_REPORT = """
import json, sys, time
def hwm_mb():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
t0 = time.perf_counter()
import auvplan as ap, xarray, dask.array, netCDF4, pyproj
baseline = hwm_mb()
kw = json.loads(sys.argv[2])
field = ap.currents.from_dataset(sys.argv[1], **kw)
elapsed = time.perf_counter() - t0
print(json.dumps({"seconds": elapsed, "baseline_mb": baseline, "peak_mb": hwm_mb()}))
"""


def read_in_child(path: Path, **kw) -> dict:
    out = subprocess.run([sys.executable, "-c", READ_AND_REPORT, str(path), json.dumps(kw)], check=True,
                         capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def median_time(fn, repeat=3):
    out, times = None, []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def errors(got, ref):
    keep = np.isfinite(ref).all(axis=1)
    speed = np.maximum(np.hypot(ref[keep, 0], ref[keep, 1]), 0.01)
    e = np.max(np.abs(got[keep] - ref[keep]), axis=1) / speed
    return float(np.nanmedian(e)), float(np.nanpercentile(e, 99)), float(np.mean(np.isfinite(e)))


def regular_case(path: Path, u_name: str, v_name: str, lon_name: str, lat_name: str, tk: int, time_name: str):
    """A regular lon/lat file: reference bilinear in lon/lat; xarray .interp at the same points."""
    ds = xr.open_dataset(path)
    lon, lat = ds[lon_name].values.astype(float), ds[lat_name].values.astype(float)
    frame = LocalFrame(0.5 * (lat.min() + lat.max()), 0.5 * (lon.min() + lon.max()))
    rng = np.random.default_rng(0)
    qlon, qlat = rng.uniform(lon.min(), lon.max(), QUERIES), rng.uniform(lat.min(), lat.max(), QUERIES)
    sel = {time_name: tk} if time_name else {}
    if "depth" in ds[u_name].dims:
        sel["depth"] = 0
    U, V = ds[u_name].isel(sel), ds[v_name].isel(sel)
    xl, yl = xr.DataArray(qlon, dims="p"), xr.DataArray(qlat, dims="p")
    t_interp, ru = median_time(lambda: U.interp({lon_name: xl, lat_name: yl}).values)
    rv = V.interp({lon_name: xl, lat_name: yl}).values
    e, n = frame.axes(qlon, qlat)
    ref = np.column_stack([ru * e[:, 0] + rv * n[:, 0], ru * e[:, 1] + rv * n[:, 1]])
    pts = np.column_stack(frame.to_xy(qlon, qlat))
    t = float((ds[time_name].values[tk] - ds[time_name].values[0]) / np.timedelta64(1, "s")) if time_name else 0.0
    if "depth" in ds[u_name].dims:
        pts = np.column_stack([pts, np.full(QUERIES, float(ds.depth.values[0]))])
    return pts, ref, t, t_interp, "xarray `.interp` (lon/lat)"


def roms_case(path: Path, u_name: str, v_name: str, tk: int):
    """ROMS: faces to ρ-points (walls 0), turned by angle; reference bilinear in each cell; beside
    it scipy's Delaunay interpolation over the ρ-points (xarray has none for curvilinear grids)."""
    from scipy.interpolate import LinearNDInterpolator

    ds = xr.open_dataset(path)
    lon, lat = ds.lon_rho.values[1:-1, 1:-1], ds.lat_rho.values[1:-1, 1:-1]
    frame = LocalFrame(0.5 * (lat.min() + lat.max()), 0.5 * (lon.min() + lon.max()))
    u = np.nan_to_num(ds[u_name].values[tk]) * ds.mask_u.values
    v = np.nan_to_num(ds[v_name].values[tk]) * ds.mask_v.values
    ur, vr = 0.5 * (u[1:-1, :-1] + u[1:-1, 1:]), 0.5 * (v[:-1, 1:-1] + v[1:, 1:-1])
    a = ds.angle.values[1:-1, 1:-1]
    ue, vn = ur * np.cos(a) - vr * np.sin(a), ur * np.sin(a) + vr * np.cos(a)
    wet = ds.mask_rho.values[1:-1, 1:-1] == 1
    px, py = frame.to_xy(lon, lat)
    e, n = frame.axes(lon, lat)
    fu, fv = ue * e[..., 0] + vn * n[..., 0], ue * e[..., 1] + vn * n[..., 1]
    rng = np.random.default_rng(0)
    i, j = rng.integers(0, px.shape[1] - 1, QUERIES), rng.integers(0, px.shape[0] - 1, QUERIES)
    fa, fb = rng.uniform(0, 1, QUERIES), rng.uniform(0, 1, QUERIES)

    def bil(A):
        return (1 - fa) * (1 - fb) * A[j, i] + fa * (1 - fb) * A[j, i + 1] + (1 - fa) * fb * A[j + 1, i] + \
            fa * fb * A[j + 1, i + 1]
    keep = wet[j, i] & wet[j, i + 1] & wet[j + 1, i] & wet[j + 1, i + 1]
    pts = np.column_stack([bil(px), bil(py)])
    ref = np.where(keep[:, None], np.column_stack([bil(fu), bil(fv)]), np.nan)
    interp = LinearNDInterpolator(np.column_stack([px[wet], py[wet]]), np.column_stack([fu[wet], fv[wet]]))
    t_interp, _ = median_time(lambda: interp(pts[:, 0], pts[:, 1]), repeat=1)
    t = float((ds.ocean_time.values[tk] - ds.ocean_time.values[0]) / np.timedelta64(1, "s"))
    return pts, ref, t, t_interp, "scipy Delaunay (ρ-points)"


def polar_case(path: Path):
    """Projected x/y: reference bilinear in the plane, grid-relative components turned by the
    direction of the grid's x axis in the frame; xarray .interp on x/y in the plane."""
    import pyproj

    ds = xr.open_dataset(path)
    crs = pyproj.CRS.from_cf(POLAR)
    to_geo = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    x, y = ds.x.values * 1000.0, ds.y.values * 1000.0
    lon_c, lat_c = to_geo.transform(0.5 * (x.min() + x.max()), 0.5 * (y.min() + y.max()))
    gx, gy = np.meshgrid(x, y)
    glon, glat = to_geo.transform(gx, gy)
    frame = LocalFrame(0.5 * (np.min(glat) + np.max(glat)), 0.5 * (np.min(glon) + np.max(glon)))
    rng = np.random.default_rng(0)
    qx, qy = rng.uniform(x.min(), x.max(), QUERIES), rng.uniform(y.min(), y.max(), QUERIES)
    xq, yq = xr.DataArray(qx / 1000.0, dims="p"), xr.DataArray(qy / 1000.0, dims="p")
    t_interp, ru = median_time(lambda: ds.u.interp(x=xq, y=yq).values)
    rv = ds.v.interp(x=xq, y=yq).values
    lon0, lat0 = to_geo.transform(qx, qy)
    lon1, lat1 = to_geo.transform(qx + 100.0, qy)  # the grid's x axis, 100 m on
    fx0, fy0 = frame.to_xy(lon0, lat0)
    fx1, fy1 = frame.to_xy(lon1, lat1)
    ex = np.column_stack([fx1 - fx0, fy1 - fy0])
    ex /= np.linalg.norm(ex, axis=1)[:, None]
    ey = np.column_stack([-ex[:, 1], ex[:, 0]])  # a conformal projection: y is x turned by 90°
    ref = ru[:, None] * ex + rv[:, None] * ey
    return np.column_stack([fx0, fy0]), ref, 0.0, t_interp, "xarray `.interp` (plane x/y)"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "currents.md")
    parser.add_argument("--big-gb", type=float, default=2.0, help="size of the lazy-window file (GB)")
    args = parser.parse_args()
    rows, notes = [], []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        cases = []
        write_copernicus(tmp / "cmems.nc")
        cases.append(("Copernicus-style lon/lat 1/36°, 10 depths, 6 h, a coast", tmp / "cmems.nc",
                      lambda p: regular_case(p, "uo", "vo", "longitude", "latitude", 2, "time")))
        write_roms(tmp / "roms.nc")
        cases.append(("ROMS C-grid 200 x 150, rotated 40°, masks, an island", tmp / "roms.nc",
                      lambda p: roms_case(p, "u", "v", 1)))
        write_polar(tmp / "polar.nc")
        cases.append(("polar stereographic x/y (km) 241 x 241, grid_mapping", tmp / "polar.nc", polar_case))
        for name, label in (("gridded_current.nc", "real: HYCOM GOFS, Washington coast"),
                            ("wa_RTOFS_global.nc", "real: RTOFS global subset"),
                            ("WCOFS_subset.nc", "real: NOAA WCOFS (ROMS), masks")):
            if (REAL / name).is_file():
                reader = (lambda p: roms_case(p, "u_sur", "v_sur", 2)) if name.startswith("WCOFS") else \
                    (lambda p: regular_case(p, "water_u", "water_v", "lon", "lat", 5, "time"))
                cases.append((label, REAL / name, reader))
            else:
                notes.append(f"{name}: not in data/ocean, skipped")
        for label, path, case in cases:
            read = read_in_child(path)
            t_read, field = median_time(lambda: ap.currents.from_dataset(path))
            pts, ref, t, t_other, other = case(path)
            t_look, got = median_time(lambda: field.sample(pts, t=t))
            med, p99, wet = errors(got, ref)
            nodes = field.px.size if hasattr(field, "px") else field.x.size * field.y.size
            rows.append(f"| {label} | {path.stat().st_size / 1e6:.1f} | {nodes:,} | {t_read:.2f} | {read['peak_mb']:.0f} "
                        f"| {t_look:.3f} | {t_other:.3f} ({other}) | {t_other / t_look:.0f}x | {100 * med:.3f} % "
                        f"| {100 * p99:.2f} % | {100 * wet:.1f} % |")
            print(rows[-1], flush=True)
        big = tmp / "big.nc"
        t0 = time.perf_counter()
        info = write_big(big, args.big_gb)
        t_write = time.perf_counter() - t0
        window = dict(bbox=[-11.0, 44.0, -9.0, 46.0], time_range=[0.0, 12 * 3600.0], depth_range=[0.0, 50.0])
        lazy = read_in_child(big, **window)
        big_row = (f"| {big.stat().st_size / 1e9:.2f} GB: {info['nodes']:,} nodes x {info['depths']} depths x "
                   f"{info['steps']} hours (written in {t_write:.0f} s) | bbox 2° x 2°, 12 h, 0-50 m "
                   f"| {lazy['seconds']:.2f} | {lazy['peak_mb']:.0f} |")
        print(big_row, flush=True)
    text = [
        "# Current data", "",
        f"Produced by `python benchmarks/currents.py` (auvplan {ap.__version__}, xarray {xr.__version__}, Python "
        f"{platform.python_version()}, {platform.machine()}). Each layout is read by `ap.currents.from_dataset` "
        "onto the data's own grid; 200,000 lookups at random points of the data (one time, the top level); "
        "median of 3 runs; peak memory of a fresh process that reads the file.", "",
        "| layout | MB | nodes | `from_dataset` (s) | peak RSS (MB) | 200k lookups, auvplan (s) | 200k lookups, "
        "the usual tool (s) | speed-up | median error | 99th pct error | wet cells read as water |",
        "|---|---|---|---|---|---|---|---|---|---|---|", *rows, "",
        "Errors are against a direct interpolation of the raw data written in the benchmark (bilinear in the "
        "data's own cells, components turned to east/north and into the frame at the point), per point the "
        "larger component error over the local speed (floored at 1 cm/s), over points whose cell has four wet "
        "corners (the last column: the share of those points the field reads as water; the rest are land or coast and not compared). The goal is a "
        "median ≤ 1 % and a 99th percentile ≤ 5 %. For ROMS the usual tool is scipy's Delaunay "
        "interpolation over the ρ-points (xarray cannot interpolate a curvilinear grid); its triangles are "
        "not the grid's cells, so it is a different interpolant, not the reference.", "",
        "## A window of a file larger than memory should need", "",
        "| file | window | `from_dataset` with the window (s) | peak RSS (MB) |", "|---|---|---|---|", big_row, "",
        f"A process that only imports auvplan, xarray, Dask, netCDF4 and pyproj peaks at {lazy['baseline_mb']:.0f} MB: "
        "most of every peak above is that.", "",
        "The file is opened lazily (xarray with Dask chunks): only the nodes in the box (plus two), the "
        "times bracketing the span and the levels bracketing the depths are read.", *notes,
    ]
    args.out.write_text("\n".join(text) + "\n")
    print(f"written: {args.out}")


if __name__ == "__main__":
    main()
