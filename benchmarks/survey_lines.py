"""Route planning time on survey patterns as they grow: waypoints on one straight line (a transect)
and lawn-mower grids, each waypoint joined to the next five, budget 1.2 x the pattern's length.
The route search must stay near n log n here (issue 13): it once crashed above 120 collinear
waypoints, then grew as about n^1.8.

    python benchmarks/survey_lines.py [--sizes 1000,2000,...] [--seeds 3]

Prints a table (median wall time over seeds, per size) and the growth exponent between sizes,
beside n log n, and writes benchmarks/results/survey_lines.md. No other tool is run beside it:
the OR solvers a user would pick (OR-Tools) take a full n x n matrix, 8 GB at 32 000 waypoints.
"""

import argparse
import math
import os
import statistics
import time

import numpy as np

import auvplan as ap

V = ap.Vehicle.paper()
RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results", "survey_lines.md")


def line(n):
    return np.column_stack([np.linspace(0.0, 10.0 * (n - 1), n), np.zeros(n)])


def lawn_mower(n):
    """Rows of 100 waypoints 10 m apart, 50 m between rows, flown boustrophedon."""
    rows = max(1, n // 100)
    pts = []
    for r in range(rows):
        xs = np.linspace(0.0, 990.0, 100)
        pts += [(x, 50.0 * r) for x in (xs if r % 2 == 0 else xs[::-1])]
    return np.array(pts)


def chain_graph(pos, reach=5):
    n = len(pos)
    i = np.repeat(np.arange(n), reach)
    j = i + np.tile(np.arange(1, reach + 1), n)
    keep = j < n
    return ap.OperatingGraph(np.column_stack([pos, np.full(n, 10.0)]), np.column_stack([i[keep], j[keep]]))


def run(pattern, n, seed):
    pos = pattern(n)
    g = chain_graph(pos)
    length = float(np.sum(np.hypot(*np.diff(pos, axis=0).T)))
    budget = 1.2 * length / V.speed + 1.0
    t0 = time.perf_counter()
    r = ap.plan_route(g, 0, len(pos) - 1, budget, V, cost_model="paper", seed=seed)
    wall = time.perf_counter() - t0
    assert r.status == "feasible", r.message
    return wall, len(set(r.nodes)) / len(pos)


def main():
    ap_ = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap_.add_argument("--sizes", default="1000,2000,4000,8000,16000,32000,64000")
    ap_.add_argument("--seeds", type=int, default=5)
    ap_.add_argument("--out", default=RESULTS)
    args = ap_.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    lines = ["# Route planning on survey patterns as they grow", "",
             f"`python benchmarks/survey_lines.py --sizes {args.sizes} --seeds {args.seeds}`: median wall time of "
             f"`plan_route` (default settings, one thread, seeds 0-{args.seeds - 1}) on waypoints joined to the next "
             "five, budget 1.2 x the pattern's length; the share of waypoints the route collects; the growth "
             "exponent from the size before (n log n gives 1 + 1/ln n, about 1.1 here).", ""]
    for name, pattern in (("one straight line", line), ("lawn-mower grid (rows of 100)", lawn_mower)):
        lines += [f"## {name}", "", "| waypoints | median s | min s | max s | collected | exponent | n log n exponent |",
                  "|---|---|---|---|---|---|---|"]
        previous, medians = None, []
        for n in sizes:
            runs = [run(pattern, n, seed) for seed in range(args.seeds)]
            walls = [w for w, _ in runs]
            med = statistics.median(walls)
            collected = min(c for _, c in runs)
            if previous:
                pn, pm = previous
                exponent = f"{math.log(med / pm) / math.log(n / pn):.2f}"
                nlogn = f"{math.log((n * math.log(n)) / (pn * math.log(pn))) / math.log(n / pn):.2f}"
            else:
                exponent = nlogn = "-"
            previous = (n, med)
            medians.append(med)
            row = f"| {n} | {med:.2f} | {min(walls):.2f} | {max(walls):.2f} | {collected:.1%} | {exponent} | {nlogn} |"
            lines.append(row)
            print(name, row, flush=True)
        logn = np.log(sizes)
        fit = np.polyfit(logn, np.log(medians), 1)[0]
        fit_nlogn = np.polyfit(logn, np.log(np.array(sizes) * logn), 1)[0]
        lines += ["", f"Fitted over all sizes: time ~ n^{fit:.2f} (n log n fits as n^{fit_nlogn:.2f}).", ""]
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", args.out)


if __name__ == "__main__":
    main()
