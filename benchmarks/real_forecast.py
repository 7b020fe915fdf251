"""The forecast-error study of benchmarks/missions.py on real currents: HYCOM surface currents off the
Washington coast (data/ocean/gridded_current.nc) as the truth, the forecast that file perturbed by
the gridded forecast-error model (auvplan.currents.perturbed through Scenario.forecast_error).

Usage: python benchmarks/real_forecast.py [--missions 200] [--workers 2] [--sigmas 2.5,3,3.5]
                                          [--out benchmarks/results/missions_real.md]

Mission k: WAYPOINTS waypoints drawn at sea (seed k) in a box off the coast, joined to their 4
nearest, start and target the waypoints nearest the box's south-west and north-east corners, a
BATTERY_H h battery, 5.5 knots, score_fill routes; every policy flies the same missions.
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import auvplan as ap
from missions import policies, tradeoff_figure

HERE = Path(__file__).resolve().parent
DATA = HERE.parent / "data" / "ocean" / "gridded_current.nc"
WAYPOINTS = 15
BATTERY_H = 12.0
BOX = (47.2, 47.9, -125.7, -124.8)  # lat min, lat max, lon min, lon max: open water off the coast
FORECAST = {"forecast_error": 0.5, "forecast_correlation_length": 20000.0, "forecast_displacement": 5000.0,
            "currents_resolution": 2000.0}


def sea_cells():
    """The data's grid and its cells at sea: wet in every step, with their eight neighbours (so that
    no waypoint sits on the coast's edge cells)."""
    import xarray as xr

    with xr.open_dataset(DATA) as d:
        wet = np.isfinite(d["water_u"].values).all(axis=0) & np.isfinite(d["water_v"].values).all(axis=0)
        lat, lon = d["lat"].values, d["lon"].values
    sea = wet.copy()
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            shifted = np.zeros_like(wet)
            shifted[max(di, 0):wet.shape[0] + min(di, 0), max(dj, 0):wet.shape[1] + min(dj, 0)] = \
                wet[max(-di, 0):wet.shape[0] + min(-di, 0), max(-dj, 0):wet.shape[1] + min(-dj, 0)]
            sea &= shifted
    return lat, lon, sea


def waypoints_csv(seed: int, folder: Path, cells) -> Path:
    lat, lon, sea = cells
    rng = np.random.default_rng(seed)
    rows = []
    while len(rows) < WAYPOINTS:
        la, lo = rng.uniform(BOX[0], BOX[1]), rng.uniform(BOX[2], BOX[3])
        if sea[int(np.argmin(abs(lat - la))), int(np.argmin(abs(lon - lo)))]:
            rows.append(f"W{len(rows)},{la:.5f},{lo:.5f},5,1\n")
    path = folder / f"waypoints_{seed}.csv"
    path.write_text("name,lat,lon,depth,score\n" + "".join(rows))
    return path


def scenario(seed: int, folder: Path, cells) -> ap.Scenario:
    return ap.Scenario(waypoints=str(waypoints_csv(seed, folder, cells)), currents=str(DATA),
                       battery_time=BATTERY_H * 3600.0, seed=seed, **FORECAST)


def _mission(job):
    seed, folder, options = job
    r = ap.run_mission(scenario(seed, Path(folder), sea_cells()), seed=seed, **options)
    return r.status, r.route_time / r.battery_time


def study(n: int, workers: int, sigmas, folder: Path):
    out = {}
    with ProcessPoolExecutor(workers) as pool:
        for label, options in policies(sigmas):
            status = {"completed": 0, "battery_exhausted": 0, "infeasible_start": 0}
            used = []
            for st, use in pool.map(_mission, [(k, str(folder), options) for k in range(n)], chunksize=4):
                status[st] += 1
                if st == "completed":
                    used.append(use)
            out[label] = (status, float(np.mean(used)) if used else float("nan"))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--missions", type=int, default=200)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--sigmas", default="2.5,3,3.5", help="robust_sigmas values of the sweep")
    parser.add_argument("--out", type=Path, default=HERE / "results" / "missions_real.md")
    args = parser.parse_args()
    if not DATA.is_file():
        raise SystemExit(f"{DATA} is missing (it ships with the project's data/ocean)")
    n = args.missions
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        result = study(n, args.workers, [float(z) for z in args.sigmas.split(",")], Path(folder))
    seconds = time.perf_counter() - t0
    error = FORECAST["forecast_error"]
    lines = [
        "# Mission timing under a wrong forecast, on real currents", "",
        f"Produced by `python benchmarks/real_forecast.py --missions {n} --sigmas {args.sigmas}` (auvplan "
        f"{ap.__version__}, Python {platform.python_version()}, {platform.machine()}); {seconds:.0f} s on "
        f"{args.workers} workers.", "",
        f"Truth: HYCOM surface currents off the Washington coast (`data/ocean/gridded_current.nc`, read on a "
        f"{FORECAST['currents_resolution']:g} m grid, land kept). Forecast: the same field perturbed by the gridded "
        f"forecast-error model (`auvplan.currents.perturbed`): a divergence-free random current of RMS speed {error:g} "
        f"x the data's, correlated over {FORECAST['forecast_correlation_length'] / 1000:g} km, the features first "
        f"moved by {FORECAST['forecast_displacement'] / 1000:g} km (sd per axis), seeded per mission. Mission k "
        f"(k < {n}): {WAYPOINTS} waypoints drawn at sea (seed k) in lat {BOX[0]}-{BOX[1]}, lon {BOX[2]} to {BOX[3]}, "
        f"each joined to its 4 nearest; start and target the waypoints nearest the south-west and north-east "
        f"corners; battery {BATTERY_H:g} h, 5.5 knots; routes by `score_fill`. The robust policy reads "
        f"{ap.Scenario().forecast_members} forecast members (the forecast perturbed again by the same model). Battery use over the completed missions; not "
        "started: no route fits the battery with the policy's margins.", "",
        "| policy | completed | battery exhausted | not started | mean battery use |", "|---|---|---|---|---|"]
    for label, (st, u) in result.items():
        lines.append(f"| {label} | {st['completed']}/{n} | {st['battery_exhausted']}/{n} | "
                     f"{st['infeasible_start']}/{n} | {100 * u:.2f} % |")
    figure = args.out.with_name(args.out.stem + "_tradeoff.png")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tradeoff_figure({(error, n): result}, figure, "HYCOM, Washington coast")
    lines += ["", f"![battery use against exhaustion rate]({figure.name})", "",
              "Each policy's exhaustion rate and mean battery use; the robust policy over its setting "
              "robust_sigmas (the legend's forecast error is the fraction of the data's RMS speed).", ""]
    text = "\n".join(lines)
    print(text)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
