"""Fleet mission study: seeded fleet missions on a paper-like area with a wrong forecast, one vehicle
lost mid-mission in half of them, flown with re-allocation and without.

Each mission: Scenario.paper(seed) with 60 waypoints in 10 km x 10 km, forecast_error 0.2 (the
planners see perturbed vortices), the robust policy; three vehicles starting at the nodes nearest
the south-west, north-west and south-east corners, all ending at the node nearest the north-east
corner: the paper's vehicle with a 7 200 s battery, one with 6 000 s, one at 5 kn with 6 600 s. In odd seeds one
vehicle (seed // 2 mod 3) is lost at a seeded time between 1 500 and 3 500 s. The same missions are
flown with re-allocation (the others take the lost or late vehicle's nodes at their next arrivals)
and without.

Usage: python benchmarks/fleet_missions.py [--missions 200] [--workers 2] [--out benchmarks/results/fleet_missions.md]
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import auvplan as ap

HERE = Path(__file__).resolve().parent


def scenario(seed: int) -> ap.Scenario:
    s = ap.Scenario.paper(seed)
    s.n_nodes = 60
    s.forecast_error = 0.2
    s.policy = "robust"
    graph = s.graph()
    p = graph.positions[:, :2]

    def nearest(x, y):
        return int(np.argmin(np.hypot(p[:, 0] - x, p[:, 1] - y)))

    starts = [nearest(0, 0), nearest(0, s.extent_y), nearest(s.extent_x, 0)]
    s.vehicles = [dict(start=starts[0]), dict(start=starts[1], battery_time=6000.0),
                  dict(start=starts[2], speed_knots=5.0, battery_time=6600.0)]
    if seed % 2 == 1:
        rng = np.random.default_rng(seed)
        s.vehicles[(seed // 2) % 3]["lost_at"] = float(rng.uniform(1500.0, 3500.0))
    return s


def fly(seed: int) -> dict:
    s = scenario(seed)
    row = {"seed": seed, "loss": seed % 2 == 1}
    for reallocate in (True, False):
        t0 = time.perf_counter()
        r = ap.run_fleet_mission(s, seed=seed, reallocate=reallocate)
        key = "with" if reallocate else "without"
        row[key] = {
            "score": r.score,
            "first_plan_score": r.first_plan.score,
            "statuses": [m.status for m in r.vehicles],
            "exhausted": sum(m.status == "battery_exhausted" for m in r.vehicles),
            "use": [m.route_time / m.battery_time for m, lost in zip(r.vehicles, r.lost)
                    if not lost and m.status == "completed"],
            "reallocations": len(r.reallocations),
            "taken": sum(len(x.taken) for x in r.reallocations),
            "seconds": time.perf_counter() - t0,
        }
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--missions", type=int, default=200)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=HERE / "results" / "fleet_missions.md")
    args = parser.parse_args()
    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        rows = list(pool.map(fly, range(args.missions)))
    wall = time.perf_counter() - t0

    def summary(rs, key):
        scores = [r[key]["score"] for r in rs]
        use = [u for r in rs for u in r[key]["use"]]
        return (f"{sum(r[key]['exhausted'] for r in rs)} | {statistics.mean(scores):.2f} | "
                f"{statistics.mean(use) * 100:.1f} % | {statistics.mean(r[key]['reallocations'] for r in rs):.1f} | "
                f"{statistics.mean(r[key]['taken'] for r in rs):.2f}")

    lines = ["# Fleet mission study", "",
             f"Produced by `python benchmarks/fleet_missions.py --missions {args.missions}` (auvplan {ap.__version__}, "
             f"Python {platform.python_version()}, {args.workers} workers, {wall:.0f} s).", "",
             "Scenario.paper(seed) with 60 waypoints, forecast_error 0.2, robust policy; three vehicles (the paper's "
             "vehicle with 7 200 s, one with 6 000 s, one at 5 kn with 6 600 s) from three corners to the north-east one; in odd "
             "seeds one vehicle lost at a seeded time in 1 500-3 500 s. The same missions flown with and without "
             "re-allocation.", "",
             "| missions | re-allocation | vehicles exhausted | mean fleet score | mean battery use (completed) | "
             "mean re-allocations | mean nodes taken over |",
             "|---|---|---|---|---|---|---|"]
    for label, rs in (("all", rows), ("a vehicle lost", [r for r in rows if r["loss"]]),
                      ("none lost", [r for r in rows if not r["loss"]])):
        for key in ("with", "without"):
            lines.append(f"| {label} ({len(rs)}) | {key} | {summary(rs, key)} |")
    lost = [r for r in rows if r["loss"]]
    gain = [r["with"]["score"] - r["without"]["score"] for r in lost]
    lines += ["",
              f"- With a vehicle lost: re-allocation collected {statistics.mean(gain):+.2f} score per mission on average "
              f"({sum(g > 0 for g in gain)} missions more, {sum(g < 0 for g in gain)} less, "
              f"{sum(g == 0 for g in gain)} the same).",
              f"- Vehicles that ran out of battery: {sum(r[k]['exhausted'] for r in rows for k in ('with', 'without'))} "
              f"of {6 * len(rows)} vehicle missions.",
              f"- First allocation's planned score: mean {statistics.mean(r['with']['first_plan_score'] for r in rows):.2f}.",
              ""]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
