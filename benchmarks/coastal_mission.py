"""A coastal mission, end to end through a scenario file: real HYCOM currents off the Washington
coast (data/ocean/gridded_current.nc, land where the model has none), the survey waypoints of
data/ocean/wa_waypoints.csv, a GEBCO-style bathymetry with a minimum altitude, and no-go zones (a
marine reserve over the whole water column and a shipping lane near the surface). Prints the leg
table and the checks, and draws the paper's Fig. 2 for it (land, zones, the flown legs over the
current) beside the seabed profile of every leg.

The bathymetry is made here (no real one ships with the project, and this machine cannot fetch
GEBCO): a shelf deepening offshore from the model's own coast (15 m + 3 m per km, at most 2 500 m)
with a bank rising to 6 m below the surface across the leg from B to D. It is written as a GEBCO-style
NetCDF (`lat`, `lon`, `elevation` in m, positive up) and read back by the scenario like real data.

Usage: python benchmarks/coastal_mission.py [--out benchmarks/results]
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr

import auvplan as ap
from auvplan import plots

DATA = Path(__file__).resolve().parents[1] / "data" / "ocean"


def shelf(path: Path) -> None:
    """The made-up GEBCO-style bathymetry over the current file's box."""
    current = xr.open_dataset(DATA / "gridded_current.nc")
    lon = np.linspace(float(current.lon.min()), float(current.lon.max()), 241)
    lat = np.linspace(float(current.lat.min()), float(current.lat.max()), 241)
    land = np.isnan(current.water_u.isel(time=0).values)
    # The coast per latitude row: the westernmost land cell of the model.
    clon = current.lon.values
    coast = np.array([clon[row].min() if row.any() else clon.max() for row in land])
    coast_at = np.interp(lat, current.lat.values, coast)
    LON, LAT = np.meshgrid(lon, lat)
    km = (coast_at[:, None] - LON) * 111.32 * np.cos(np.radians(LAT))
    depth = np.clip(15.0 + 3.0 * km, -50.0, 2500.0)
    # A bank across the leg from B to D, rising to 6 m below the surface.
    bank = np.exp(-(((LON + 125.125) / 0.05) ** 2 + ((LAT - 47.65) / 0.035) ** 2))
    depth = depth - (depth - 6.0) * bank * (km > 0)
    xr.Dataset({"elevation": (("lat", "lon"), -depth.astype("float32"), {"units": "m", "positive": "up"})},
               coords={"lat": lat, "lon": lon}).to_netcdf(path)


def zones(path: Path) -> None:
    """A marine reserve (all depths) and a shipping lane (0-15 m) as GeoJSON polygons in degrees."""
    reserve = [[-125.38, 47.20], [-125.22, 47.20], [-125.22, 47.30], [-125.38, 47.30], [-125.38, 47.20]]
    lane = [[-125.20, 48.20], [-124.85, 48.20], [-124.85, 48.26], [-125.20, 48.26], [-125.20, 48.20]]
    path.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "marine reserve"},
         "geometry": {"type": "Polygon", "coordinates": [reserve]}},
        {"type": "Feature", "properties": {"name": "shipping lane", "max_depth": 15.0},
         "geometry": {"type": "Polygon", "coordinates": [lane]}}]}))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        shelf(folder / "shelf.nc")
        zones(folder / "zones.geojson")
        (folder / "coastal.toml").write_text(
            "[scenario]\n"
            f'waypoints = "{DATA / "wa_waypoints.csv"}"\n'
            f'currents = "{DATA / "gridded_current.nc"}"\n'
            'start = "A"\ntarget = "H"\nbattery_time = 90000.0\n'
            'obstacles = "zones.geojson"\nbathymetry = "shelf.nc"\nmin_altitude = 10.0\nmax_depth = 200.0\n')
        scenario = ap.Scenario.load(folder / "coastal.toml", allow_outside=True)  # the shipped data
        report = ap.run_mission(scenario, seed=0)
        truth = scenario.truth_field()
        names = scenario._waypoints().names
    table = ap.report.legs_table(report)
    obstacles = truth.obstacles
    flown = [leg for leg in report.legs if np.isfinite(leg.actual_time)]
    inside = sum(int(obstacles.blocked(leg.path).sum()) for leg in flown)
    altitude = min(float(np.min(obstacles.bathymetry.depth(leg.path[:, :2]) - leg.path[:, 2])) for leg in flown)
    checks = (f"flown samples in a zone, below the minimum altitude or too deep: {inside}; lowest altitude above "
              f"the seabed: {altitude:.1f} m (minimum {obstacles.min_altitude:g} m)")
    print(table, checks, sep="\n")

    plt = plots._pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(15, 6.5), gridspec_kw={"width_ratios": [1, 1.3]})
    labels = [f"leg {k + 1}: {names[leg.from_node]} -> {names[leg.to_node]}" for k, leg in enumerate(flown)]
    pos = scenario.graph().positions
    pad = 15000.0
    extent = (pos[:, 0].min() - pad, pos[:, 0].max() + pad, pos[:, 1].min() - pad, pos[:, 1].max() + pad)
    plots.plot_field(truth, [leg.path for leg in flown], extent=extent, labels=labels, ax=left)
    left.set_title(f"Coastal mission (HYCOM currents off Washington, t = 0): {report.status}")
    plots.plot_seabed_profiles([leg.path for leg in flown], truth, labels=labels, ax=right)
    fig.tight_layout()
    args.out.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out / "coastal_mission.png", dpi=110)
    (args.out / "coastal_mission.md").write_text(
        "# A coastal mission\n\nProduced by `python benchmarks/coastal_mission.py` (auvplan "
        f"{ap.__version__}): real HYCOM currents off Washington, waypoints A-H, a made-up GEBCO-style shelf with a "
        "bank (minimum altitude 10 m), a marine reserve and a shipping lane (0-15 m); see the program's docstring."
        f"\n\n```\n{table}\n{checks}\n```\n\n![the mission and the seabed under each leg](coastal_mission.png)\n")
    print(f"written: {args.out / 'coastal_mission.png'}, {args.out / 'coastal_mission.md'}")


if __name__ == "__main__":
    main()
