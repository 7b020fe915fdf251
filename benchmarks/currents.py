"""Current data: reading Copernicus-style files with auvplan.currents, and looking the current up,
beside what a user would otherwise write (xarray's own pointwise interpolation on the dataset).

Usage: python benchmarks/currents.py [--out benchmarks/results/currents.md]

Each file is a synthetic Copernicus Marine layout (uo/vo on time, depth, latitude, longitude) written
to NetCDF first; times are wall-clock seconds on this machine (median of 3 runs).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np
import xarray as xr

import auvplan as ap

SIZES = [  # (label, step in degrees, degrees square, depths, hours)
    ("1/12°, 3° x 3°, 10 depths, 24 h", 1 / 12, 3.0, 10, 24),
    ("1/36°, 3° x 3°, 20 depths, 24 h", 1 / 36, 3.0, 20, 24),
]
QUERIES = 200_000


def write(path: Path, step: float, span: float, n_depth: int, hours: int) -> None:
    lon = np.arange(-4.0 - span / 2, -4.0 + span / 2 + 1e-9, step)
    lat = np.arange(44.0 - span / 2, 44.0 + span / 2 + 1e-9, step)
    depth = np.geomspace(0.5, 500.0, n_depth)
    # Mesoscale eddies (half a degree across), weakening with depth and drifting in time.
    T, D, LAT, LON = np.meshgrid(np.arange(hours), depth, lat, lon, indexing="ij")
    phase = 2 * np.pi * (LON + 0.01 * T) / 0.5
    u = (0.4 * np.sin(phase) * np.cos(2 * np.pi * LAT / 0.5) * np.exp(-D / 200.0)).astype("float32")
    v = (-0.4 * np.cos(phase) * np.sin(2 * np.pi * LAT / 0.5) * np.exp(-D / 200.0)).astype("float32")
    u[..., -5:, -5:] = np.nan  # some land
    v[..., -5:, -5:] = np.nan
    time_axis = np.datetime64("2024-03-01") + np.arange(hours) * np.timedelta64(1, "h")
    xr.Dataset({"uo": (("time", "depth", "latitude", "longitude"), u, {"standard_name": "eastward_sea_water_velocity"}),
                "vo": (("time", "depth", "latitude", "longitude"), v, {"standard_name": "northward_sea_water_velocity"})},
               coords={"time": time_axis, "depth": depth, "latitude": lat, "longitude": lon}).to_netcdf(path)


def median_time(fn, repeat=3):
    out, times = None, []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "currents.md")
    args = parser.parse_args()
    rows = []
    origin = (44.0, -4.0)
    frame = ap.LocalFrame(*origin)
    with tempfile.TemporaryDirectory() as d:
        for k, (label, step, span, nd, hours) in enumerate(SIZES):
            path = Path(d) / f"cmems{k}.nc"
            write(path, step, span, nd, hours)
            mb = path.stat().st_size / 1e6
            t_read, field = median_time(lambda: ap.currents.from_dataset(path, origin=origin))
            def open_and_load():
                with xr.open_dataset(path) as f:
                    return f.load()

            t_open, ds = median_time(open_and_load)
            # Queries: random points inside the resampled grid, at random depths and times.
            rng = np.random.default_rng(1)
            x = rng.uniform(field.x[0], field.x[-1], QUERIES)
            y = rng.uniform(field.y[0], field.y[-1], QUERIES)
            z = rng.uniform(0.5, 500.0, QUERIES)
            t = rng.uniform(0.0, (hours - 1) * 3600.0, QUERIES)
            pts = np.column_stack([x, y, z])
            t_ap, got = median_time(lambda: field.velocity(pts, t))
            lon, lat = frame.to_lonlat(x, y)
            when = np.datetime64("2024-03-01") + (t * 1e9).astype("timedelta64[ns]")

            def xarray_lookup():
                sel = dict(longitude=xr.DataArray(lon, dims="p"), latitude=xr.DataArray(lat, dims="p"),
                           depth=xr.DataArray(z, dims="p"), time=xr.DataArray(when, dims="p"))
                return ds["uo"].interp(**sel).values, ds["vo"].interp(**sel).values

            t_xr, (xu, xv) = median_time(xarray_lookup)
            # The two answer the same question up to the resampling onto the metric grid and the
            # turn into the frame: compare speeds where both have water.
            both = np.isfinite(got[:, 0]) & np.isfinite(xu)
            diff = np.abs(np.hypot(got[both, 0], got[both, 1]) - np.hypot(xu[both], xv[both]))
            rows.append((label, mb, len(field.x) * len(field.y), t_read, t_open, t_ap, t_xr,
                         float(np.median(diff)), both.mean()))
    lines = ["# Current data", "",
             f"Produced by `python benchmarks/currents.py` (auvplan {ap.__version__}, xarray {xr.__version__}, "
             f"Python {platform.python_version()}, {platform.machine()}). Synthetic Copernicus-style files (eddies "
             f"half a degree across, weakening with depth, drifting; a land corner), origin {origin}; {QUERIES:,} lookups at random points, depths and times; "
             "median of 3 runs.", "",
             "| file | MB | grid points | `from_dataset` (s) | `xr.open_dataset().load()` (s) | "
             f"{QUERIES // 1000}k lookups, GridCurrentField (s) | {QUERIES // 1000}k lookups, xarray `.interp` (s) | "
             "speed-up | median speed difference (m/s) | both in water |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for label, mb, n, t_read, t_open, t_ap, t_xr, diff, both in rows:
        lines.append(f"| {label} | {mb:.1f} | {n:,} | {t_read:.2f} | {t_open:.2f} | {t_ap:.4f} | {t_xr:.3f} | "
                     f"{t_xr / t_ap:.0f}x | {diff:.1e} | {100 * both:.0f} % |")
    lines += ["", "`from_dataset` includes opening the file, projecting and resampling onto the metric grid. The "
              "speed differences are the resampling's: the metric grid's bilinear cells are not the lon/lat "
              "grid's; on a field linear in lon/lat they vanish (tests/python/test_currents.py).", ""]
    text = "\n".join(lines)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
