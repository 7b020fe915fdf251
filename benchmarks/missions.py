"""Mission benchmarks: the paper's 25 missions, forecast error over 200 missions, batch speed-up.

Usage: python benchmarks/missions.py [--forecast-missions 200] [--out benchmarks/results/missions.md]
"""

from __future__ import annotations

import argparse
import platform
import tempfile
import time
from pathlib import Path

import numpy as np

import auvplan as ap
from auvplan.experiment import batch


def paper_missions(n: int):
    rows = []
    for k in range(n):
        t0 = time.perf_counter()
        r = ap.run_mission(ap.Scenario.paper(k), seed=k)
        rows.append((k, r, time.perf_counter() - t0))
    return rows


def forecast_study(n: int, error: float):
    out = {}
    for policy, extra in (("paper", {}), ("reserve", {"reserve": 300.0})):
        exhausted, remaining, used = 0, [], []
        for k in range(n):
            s = ap.Scenario.paper(k)
            s.forecast_error = error
            s.policy = policy
            r = ap.run_mission(s, seed=k, **extra)
            exhausted += r.status == "battery_exhausted"
            remaining.append(r.remaining_time)
            used.append(r.route_time / r.battery_time)
        out[policy] = (exhausted, float(np.mean(remaining)), float(np.mean(used)))
    return out


def batch_speedup(n: int):
    times = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as d:
            t0 = time.perf_counter()
            batch(ap.Scenario.paper(0), n, Path(d), workers=workers, progress=False)
            times[workers] = time.perf_counter() - t0
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--forecast-missions", type=int, default=200)
    parser.add_argument("--forecast-error", type=float, default=0.2)
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "missions.md")
    args = parser.parse_args()
    rows = paper_missions(25)
    use = [r.route_time / r.battery_time for _, r, _ in rows]
    lines = [
        "# Missions", "",
        f"Produced by `python benchmarks/missions.py` (auvplan {ap.__version__}, Python {platform.python_version()}, "
        f"{platform.machine()}). `Scenario.paper(k)`, planner seed k, default settings, paper policy.", "",
        "## The paper's 25 missions", "",
        "| seed | status | nodes visited | re-routes | T_R (s) | remaining (s) | battery use | route compute (s) | "
        "path compute (s) | wall (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for k, r, sec in rows:
        lines.append(f"| {k} | {r.status} | {len(set(r.visited))} | {len(r.reroutes)} | {r.route_time:.0f} | "
                     f"{r.remaining_time:.0f} | {100 * r.route_time / r.battery_time:.1f} % | "
                     f"{r.route_compute_time:.3f} | {r.path_compute_time:.3f} | {sec:.2f} |")
    lines += ["",
              f"Completed {sum(r.status == 'completed' for _, r, _ in rows)}/25, remaining time >= 0 on "
              f"{sum(r.remaining_time >= 0 for _, r, _ in rows)}/25, mean battery use {100 * np.mean(use):.1f} % "
              f"(min {100 * min(use):.1f} %), re-routes in {sum(len(r.reroutes) > 0 for _, r, _ in rows)}/25 missions, "
              f"mean nodes visited {np.mean([len(set(r.visited)) for _, r, _ in rows]):.1f}.", ""]
    study = forecast_study(args.forecast_missions, args.forecast_error)
    lines += [f"## Forecast error {args.forecast_error} over {args.forecast_missions} missions", "",
              "| policy | battery exhausted | mean remaining (s) | mean battery use |", "|---|---|---|---|"]
    for policy, (ex, rem, u) in study.items():
        lines.append(f"| {policy}{' (reserve 300 s)' if policy == 'reserve' else ''} | {ex}/{args.forecast_missions} | "
                     f"{rem:.0f} | {100 * u:.1f} % |")
    speed = batch_speedup(8)
    lines += ["", "## Batch", "",
              f"8 missions: 1 worker {speed[1]:.1f} s, 2 workers {speed[2]:.1f} s: {speed[1] / speed[2]:.2f}x.", ""]
    text = "\n".join(lines)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
