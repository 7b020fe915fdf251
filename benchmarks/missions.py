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


def paper_missions(n: int, **options):
    rows = []
    for k in range(n):
        t0 = time.perf_counter()
        r = ap.run_mission(ap.Scenario.paper(k), seed=k, **options)
        rows.append((k, r, time.perf_counter() - t0))
    return rows


def forecast_study(n: int, error: float):
    """Each policy with its defaults (reserve: 300 s, a 3 % forecast margin, the learnt bias)."""
    out = {}
    for policy in ("paper", "reserve"):
        status, remaining, used = {"completed": 0, "battery_exhausted": 0, "infeasible_start": 0}, [], []
        for k in range(n):
            s = ap.Scenario.paper(k)
            s.forecast_error = error
            s.policy = policy
            r = ap.run_mission(s, seed=k)
            status[r.status] += 1
            if r.status == "completed":
                remaining.append(r.remaining_time)
                used.append(r.route_time / r.battery_time)
        out[policy] = (status, float(np.mean(remaining)), float(np.mean(used)))
    return out


def batch_speedup(n: int):
    times = {}
    for workers in (1, 2):
        with tempfile.TemporaryDirectory() as d:
            t0 = time.perf_counter()
            batch(ap.Scenario.paper(0), n, Path(d), workers=workers, progress=False)
            times[workers] = time.perf_counter() - t0
    return times


def headline(rows) -> str:
    use = [r.route_time / r.battery_time for _, r, _ in rows]
    return (f"completed {sum(r.status == 'completed' for _, r, _ in rows)}/{len(rows)}, remaining time >= 0 on "
            f"{sum(r.remaining_time >= 0 for _, r, _ in rows)}/{len(rows)}, mean battery use {100 * np.mean(use):.1f} % "
            f"(min {100 * min(use):.1f} %), re-routes in {sum(len(r.reroutes) > 0 for _, r, _ in rows)}/{len(rows)} "
            f"missions, mean nodes visited {np.mean([len(set(r.visited)) for _, r, _ in rows]):.1f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--forecast-missions", type=int, default=200)
    parser.add_argument("--forecast-error", type=float, default=0.2)
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "missions.md")
    args = parser.parse_args()
    rows = paper_missions(25)
    lines = [
        "# Missions", "",
        f"Produced by `python benchmarks/missions.py` (auvplan {ap.__version__}, Python {platform.python_version()}, "
        f"{platform.machine()}). `Scenario.paper(k)`, planner seed k, default settings (paper policy, routes by "
        "`score_fill`: the most nodes, then the battery filled).", "",
        "## The paper's 25 missions", "",
        "| seed | status | nodes visited | re-routes | T_R (s) | remaining (s) | battery use | route compute (s) | "
        "path compute (s) | wall (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for k, r, sec in rows:
        lines.append(f"| {k} | {r.status} | {len(set(r.visited))} | {len(r.reroutes)} | {r.route_time:.0f} | "
                     f"{r.remaining_time:.0f} | {100 * r.route_time / r.battery_time:.1f} % | "
                     f"{r.route_compute_time:.3f} | {r.path_compute_time:.3f} | {sec:.2f} |")
    lines += ["", f"Default (`score_fill`): {headline(rows)}.",
              f"With `route_objective=\"score\"` (ties to the shorter route): {headline(paper_missions(25, route_objective='score'))}.",
              f"With `route_objective=\"time_fit\"` (eq. 8 first): {headline(paper_missions(25, route_objective='time_fit'))}.",
              ""]
    study = forecast_study(args.forecast_missions, args.forecast_error)
    n = args.forecast_missions
    lines += [f"## Forecast error {args.forecast_error} over {n} missions (seeds 0-{n - 1})", "",
              "Truth: the scenario's vortices; forecast: centres moved by 20 % of their radius, radii and circulations "
              "changed by 20 % (normal, seeded). Remaining time and battery use over the completed missions.", "",
              "| policy | completed | battery exhausted | not started (no route with the reserve) | mean remaining (s) | "
              "mean battery use |", "|---|---|---|---|---|---|"]
    for policy, (st, rem, u) in study.items():
        name = "reserve (300 s, 3 % margin, learnt bias)" if policy == "reserve" else policy
        lines.append(f"| {name} | {st['completed']}/{n} | {st['battery_exhausted']}/{n} | {st['infeasible_start']}/{n} | "
                     f"{rem:.0f} | {100 * u:.1f} % |")
    lines += ["", "## Batch (`auvplan batch`, Scenario.paper(0), missions 0..N-1)", "",
              "| missions | 1 worker (s) | 2 workers (s) | speed-up |", "|---|---|---|---|"]
    for m in (8, 40):
        speed = batch_speedup(m)
        lines.append(f"| {m} | {speed[1]:.1f} | {speed[2]:.1f} | {speed[1] / speed[2]:.2f}x |")
    lines.append("")
    text = "\n".join(lines)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
