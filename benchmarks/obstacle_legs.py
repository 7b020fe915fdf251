"""Legs that must go around: islands, a wall with a gap, and vortices, beside the lattice reference
planner and scipy's differential evolution on the same control-point problem.

Cases (seeded): a disc in still water (the tangent-arc-tangent length is the analytic optimum), a
disc in a uniform current, a wall with a 400 m gap, and archipelagos of six irregular islands in 11
Lamb vortices (peak 80 % of the vehicle speed) with the leg across the domain. Every planner's path
is checked against the input polygons with a point-in-polygon and segment test written here (not the
library's), on its flown samples. The optimum is estimated by the better of the analytic length
(still water) and a fine lattice (500 cells, 6-ring stencil).

Usage: python benchmarks/obstacle_legs.py [--archipelagos 12] [--out benchmarks/results/obstacle_legs.md]
"""

from __future__ import annotations

import argparse
import math
import platform
import statistics
import time
from pathlib import Path

import numpy as np
import scipy
from scipy.optimize import differential_evolution

import auvplan as ap

V = ap.Vehicle.paper()


def disc(cx, cy, r, n=128):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)]) / math.cos(math.pi / n)


def blob(rng, cx, cy, r, n=40):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False) + rng.uniform(0, 1)
    rr = r * (1 + 0.3 * np.sin(3 * a + rng.uniform(0, 6)))
    return np.column_stack([cx + rr * np.cos(a), cy + rr * np.sin(a)])


def inside(ring, p):
    """Even-odd ray casting (independent of the library)."""
    x, y = p[:, 0], p[:, 1]
    out = np.zeros(len(p), bool)
    for k in range(len(ring)):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % len(ring)]
        with np.errstate(divide="ignore", invalid="ignore"):
            out ^= ((y0 > y) != (y1 > y)) & (x < x0 + (y - y0) / (y1 - y0) * (x1 - x0))
    return out


def crossings(ring, p):
    """Segments of the polyline p that cross an edge of the ring (orientation test)."""
    a, b = p[:-1, None, :2], p[1:, None, :2]
    c, d = ring[None, :, :], np.roll(ring, -1, axis=0)[None, :, :]

    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])
    hit = (np.sign(orient(a, b, c)) * np.sign(orient(a, b, d)) < 0) & (np.sign(orient(c, d, a)) * np.sign(orient(c, d, b)) < 0)
    return int(hit.any(axis=1).sum())


def violations(rings, points):
    return sum(int(inside(r, points).sum()) + crossings(r, points) for r in rings)


def cases(n_arch: int):
    out = []
    still = ap.UniformCurrentField(0.0, 0.0)
    R, d = 1000.0, 3000.0
    analytic = (2 * math.sqrt(d * d - R * R) + R * (math.pi - 2 * math.acos(R / d))) / V.speed
    out.append(("disc, still water", still, [disc(0, 0, R)], [-d, 0, 10], [d, 0, 10], analytic))
    out.append(("disc, uniform current 0.8 m/s", ap.UniformCurrentField(0.8, 0.3), [disc(0, 0, R)],
                [-d, -200, 10], [d, 300, 10], None))
    lo = np.array([[-50, -5000], [50, -5000], [50, 1500], [-50, 1500]], float)
    hi = np.array([[-50, 1900], [50, 1900], [50, 5000], [-50, 5000]], float)
    out.append(("wall with a 400 m gap, still water", still, [lo, hi], [-3000, 0, 10], [3000, 0, 10],
                (2 * math.hypot(2950, 1500) + 100) / V.speed))
    rng = np.random.default_rng(3)
    s = 0
    while len(out) < 3 + n_arch:
        field = ap.LambVortexField.random(11, extent=(10000, 10000), seed=s, peak_speed_ratio=0.8)
        rings = [blob(rng, *rng.uniform(2000, 8000, 2), rng.uniform(300, 900)) for _ in range(6)]
        s += 1
        a, b = np.array([800.0, 800.0]), np.array([9200.0, 9200.0])
        if any(inside(r, np.array([a, b])).any() for r in rings):
            continue
        out.append((f"archipelago {s - 1}", field, rings, [*a, 10.0], [*b, 10.0], None))
    return out


def timed(f):
    t0 = time.perf_counter()
    r = f()
    return r, time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--archipelagos", type=int, default=12)
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "obstacle_legs.md")
    args = parser.parse_args()
    rows = []
    summary = {"auvplan": [], "reference (default lattice)": [], "scipy DE (auvplan cost)": []}
    times = {k: [] for k in summary}
    bad = {k: 0 for k in summary}
    for name, base, rings, a, b, analytic in cases(args.archipelagos):
        field = ap.obstacles.obstruct(base, [ap.NoGoZone([r]) for r in rings])
        fine = ap.reference_path(a, b, field, V.speed, grid_cells=500, stencil_radius=6).travel_time
        best = min(fine, analytic) if analytic else fine
        leg, t_leg = timed(lambda: ap.plan_local_path(a, b, field, V, seed=1))
        ref, t_ref = timed(lambda: ap.reference_path(a, b, field, V.speed))
        problem = ap.LocalPathProblem(a, b, field, V, ap.LocalPathProblemOptions())
        budget = max(leg.evaluations, 1)
        popsize = 15
        maxiter = max(1, budget // (popsize * problem.dimension) - 1)
        de, t_de = timed(lambda: differential_evolution(lambda x: problem.evaluate(x).cost, problem.bounds,
                                                        maxiter=maxiter, popsize=popsize, tol=0.0, polish=False,
                                                        seed=1, x0=problem.straight()))
        de_eval = ap.evaluate_path(problem.path(de.x, 201), field, V)
        results = {"auvplan": (leg.travel_time if leg.status == "feasible" else math.inf, leg.points, t_leg),
                   "reference (default lattice)": (ref.travel_time, ref.points, t_ref),
                   "scipy DE (auvplan cost)": (de_eval.travel_time if de_eval.feasible else math.inf,
                                               problem.path(de.x, 201), t_de)}
        cells = []
        for key, (t, pts, sec) in results.items():
            ratio = t / best
            summary[key].append(ratio)
            times[key].append(sec)
            v = violations(rings, pts) if len(pts) else 0
            bad[key] += v
            cells.append(f"{100 * (ratio - 1):+.2f} % ({sec * 1e3:.0f} ms, {v} in land)" if math.isfinite(ratio)
                         else f"no path ({sec * 1e3:.0f} ms)")
        rows.append(f"| {name} | {best:.1f} | " + " | ".join(cells) + " |")
        print(rows[-1], flush=True)

    def gaps(key):
        r = np.array(summary[key])
        fin = r[np.isfinite(r)]
        return (f"{100 * (np.median(r) - 1):+.2f} %" if np.all(np.isfinite(r)) else f"{np.sum(~np.isfinite(r))} without a path",
                f"{100 * (fin.max() - 1):+.2f} %" if fin.size else "-",
                f"{np.mean(r <= 1.01) * 100:.0f} %", f"{statistics.median(times[key]) * 1e3:.0f} ms", bad[key])
    text = [
        "# Legs around obstacles", "",
        f"Produced by `python benchmarks/obstacle_legs.py` (auvplan {ap.__version__}, scipy {scipy.__version__}, "
        f"Python {platform.python_version()}, {platform.machine()}); vehicle `Vehicle.paper()`, physical model. Each "
        "cell: the leg's time over the best estimate of the optimum (the analytic length in still water, else a "
        "500-cell lattice with a 6-ring stencil), the wall time, and the flown samples or segments found in land by "
        "an independent point-in-polygon and crossing test.", "",
        "| case | optimum (s) | auvplan `plan_local_path` | reference planner (default lattice) | scipy DE on the same "
        "problem (auvplan's budget) |", "|---|---|---|---|---|", *rows, "",
        "| method | median gap | worst gap | within 1 % | median time | samples in land |", "|---|---|---|---|---|---|",
        *[f"| {k} | " + " | ".join(map(str, gaps(k))) + " |" for k in summary], "",
        "The reference planner's polyline has corners (no vehicle limits); auvplan's and DE's paths are B-splines "
        "checked against the vehicle's limits.",
    ]
    args.out.write_text("\n".join(text) + "\n")
    print(f"written: {args.out}")


if __name__ == "__main__":
    main()
