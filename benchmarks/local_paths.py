"""Local path planner benchmark: 50 seeded legs in paper-like current fields.

Each leg (1.5-3.5 km) lies in one of five fields of 11 Lamb vortices over 10 km x 10 km whose peak
current is 70 % of the vehicle speed, sampled on a 100 x 100 grid (the paper's set-up), vehicle
Vehicle.paper() (5.5 kn, pitch 20 deg, yaw rate 17 deg/s), physical cost model. In one run:

- the reference planner (fine lattice Dijkstra, default options) and the straight leg;
- the default planner (FOA + coarse reference seed + BOBYQA polish);
- the paper's FOA alone, and NLopt GN_CRS2_LM, GN_ISRES and LN_BOBYQA at the FOA's evaluation
  budget, on the same control-point problem;
- scipy's differential_evolution on the same control-point problem with the cost written in
  numpy/scipy (what a Python user would otherwise write), at the default planner's budget; and
  the same DE calling auvplan's LocalPathProblem.evaluate from Python.

Every path is timed on the same 201 arc-length samples with ap.evaluate_path.

With --obstacles: legs that must go around (benchmarks/obstacle_cases.py: discs, a wall with a gap,
archipelagos and round islands in vortices, current barriers), each against the better of two
independent optimal-time references, a fine lattice (500 cells, 6-ring stencil) and a level-set
front (benchmarks/level_set.py, 300 cells along the leg), and the analytic optimum where there is
one; beside the default reference planner and scipy's differential evolution on the same problem.
Every flown path is checked against the input polygons by a test written there, not the library's.

Usage: python benchmarks/local_paths.py [--legs 50] [--out benchmarks/results/local_paths.md]
       python benchmarks/local_paths.py --obstacles [--out benchmarks/results/local_paths_obstacles.md]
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
from scipy.interpolate import BSpline, RegularGridInterpolator
from scipy.optimize import differential_evolution

import auvplan as ap
import level_set
import obstacle_cases

EXTENT = 10000.0
MAP = (0.0, EXTENT, 0.0, EXTENT, 0.0, 100.0)
OUTPUT_SAMPLES = 201


def paper_field(seed: int, vehicle: ap.Vehicle):
    """11 Lamb vortices, peak 70 % of V, sampled on a 100 x 100 grid; the grid's axes and values."""
    lamb = ap.LambVortexField.random(11, [EXTENT, EXTENT], seed, peak_speed_ratio=0.7, vehicle_speed=vehicle.speed)
    axis = np.linspace(0.0, EXTENT, 100)
    gx, gy = np.meshgrid(axis, axis)
    uv = lamb.velocity(np.column_stack([gx.ravel(), gy.ravel()]))
    u = uv[:, 0].reshape(100, 100)
    v = uv[:, 1].reshape(100, 100)
    return ap.GridCurrentField(axis, axis, u, v), axis, u, v


def random_leg(rng: np.random.Generator):
    while True:
        start = np.array([*rng.uniform(1000.0, 9000.0, 2), rng.uniform(10.0, 90.0)])
        heading = rng.uniform(0.0, 2.0 * np.pi)
        length = rng.uniform(1500.0, 3500.0)
        goal = start + np.array([length * np.cos(heading), length * np.sin(heading), 0.0])
        goal[2] = rng.uniform(10.0, 90.0)
        if 500.0 <= goal[0] <= 9500.0 and 500.0 <= goal[1] <= 9500.0:
            return start, goal


class NumpyLegCost:
    """The control-point problem written with numpy and scipy only: the same decision vector
    (interior control points, along/cross-track in the leg frame), window, map clipping, samples
    and physical cost (ground-speed rule, pitch and yaw-rate penalties) as auvplan's."""

    def __init__(self, start, goal, axis, u, v, vehicle, options, weight=1000.0):
        n_interior, samples = options.control_points, options.samples
        self.start, self.goal = np.asarray(start, float), np.asarray(goal, float)
        h = self.goal[:2] - self.start[:2]
        self.length = np.linalg.norm(h)
        self.e1 = h / self.length
        self.e2 = np.array([-self.e1[1], self.e1[0]])
        self.n = n_interior
        self.depth = self.start[2] + (self.goal[2] - self.start[2]) * np.arange(1, n_interior + 1) / (n_interior + 1)
        degree = 3
        spans = n_interior + 2 - degree
        self.knots = np.r_[[0.0] * degree, np.linspace(0.0, 1.0, spans + 1), [1.0] * degree]
        self.u = np.linspace(0.0, 1.0, samples)
        self.iu = RegularGridInterpolator((axis, axis), u, bounds_error=False, fill_value=None)
        self.iv = RegularGridInterpolator((axis, axis), v, bounds_error=False, fill_value=None)
        self.V = vehicle.speed
        self.pitch_max, self.yaw_rate_max = vehicle.pitch_max, vehicle.yaw_rate_max
        self.weight = weight
        along, cross = options.along_margin, options.cross_margin
        lower = np.tile([-along * self.length, -cross * self.length], n_interior)
        upper = np.tile([(1 + along) * self.length, cross * self.length], n_interior)
        self.bounds = list(zip(lower, upper))

    def current(self, xy):
        pts = xy[:, ::-1]  # the interpolators take (y, x)
        return np.column_stack([self.iu(pts), self.iv(pts)])

    def ground_speed(self, d, c):
        cd = (c * d[:, :2]).sum(1)
        disc = self.V**2 - (c * c).sum(1) + cd * cd
        return cd + np.sqrt(np.maximum(disc, 0.0)), disc, cd

    def __call__(self, x):
        x = np.asarray(x, float)
        cp = np.empty((self.n + 2, 3))
        cp[0], cp[-1] = self.start, self.goal
        xy = self.start[:2] + np.outer(x[0::2], self.e1) + np.outer(x[1::2], self.e2)
        cp[1:-1, 0] = np.clip(xy[:, 0], MAP[0], MAP[1])
        cp[1:-1, 1] = np.clip(xy[:, 1], MAP[2], MAP[3])
        cp[1:-1, 2] = np.clip(self.depth, MAP[4], MAP[5])
        p = BSpline(self.knots, cp, 3)(self.u)
        seg = np.diff(p, axis=0)
        dl = np.linalg.norm(seg, axis=1)
        d = seg / dl[:, None]
        s, disc, cd = self.ground_speed(d, self.current(0.5 * (p[1:, :2] + p[:-1, :2])))
        ok = (disc >= 0.0) & (s > 0.0)
        t = np.concatenate([[0.0], np.cumsum(dl / np.where(ok, s, 0.05 * self.V))])
        cost = t[-1]
        if not ok.all():
            cperp = np.sqrt(np.maximum(0.0, (disc - self.V**2) * -1.0))
            short = np.where(disc < 0.0, cperp - self.V + np.maximum(0.0, -cd), np.maximum(0.0, -s))
            cost += self.weight * short[~ok].max()
        # Heading through the water at the samples, along s d - c with d the mean tangent.
        tang = np.vstack([d[:1], d[1:] + d[:-1], d[-1:]])
        tang /= np.linalg.norm(tang, axis=1)[:, None]
        c = self.current(p[:, :2])
        st, _, _ = self.ground_speed(tang, c)
        w = np.where((st > 0.0)[:, None], st[:, None] * tang - np.column_stack([c, np.zeros(len(c))]), self.V * tang)
        pitch = np.arctan2(-w[:, 2], np.hypot(w[:, 0], w[:, 1]))
        yaw = np.unwrap(np.arctan2(w[:, 1], w[:, 0]))
        lo, hi = np.r_[0, np.arange(len(t) - 2), len(t) - 2], np.r_[1, np.arange(2, len(t)), len(t) - 1]
        rate = (yaw[hi] - yaw[lo]) / (t[hi] - t[lo])
        cost += self.weight * max(0.0, np.abs(pitch).max() - self.pitch_max)
        cost += self.weight * max(0.0, np.abs(rate).max() - self.yaw_rate_max)
        return cost


def timed(f):
    t0 = time.perf_counter()
    r = f()
    return r, time.perf_counter() - t0


def run(n_legs: int):
    vehicle = ap.Vehicle.paper()
    fields = [paper_field(seed, vehicle) for seed in range(5)]
    rng = np.random.default_rng(2026)
    legs = [(k % 5, *random_leg(rng)) for k in range(n_legs)]
    methods = ["default", "foa alone", "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:LN_BOBYQA",
               "scipy DE (numpy cost)", "scipy DE (auvplan cost)"]
    rows = {m: [] for m in methods}
    reference_rows, agreement = [], []
    for k, (fi, start, goal) in enumerate(legs):
        field, axis, u, v = fields[fi]
        ref, ref_s = timed(lambda: ap.reference_path(start, goal, field, vehicle.speed))
        straight = ap.straight_leg_time(start, goal, field, vehicle.speed, samples=OUTPUT_SAMPLES - 1)
        reference_rows.append((ref.travel_time, straight, ref_s))
        common = dict(map_bounds=MAP)
        plans = {
            "default": lambda: ap.plan_local_path(start, goal, field, vehicle, seed=k, **common),
            "foa alone": lambda: ap.plan_local_path(start, goal, field, vehicle, seed=k, reference_seed=False,
                                                    polish=None, **common),
        }
        for name in ["nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:LN_BOBYQA"]:
            plans[name] = (lambda n=name: ap.plan_local_path(start, goal, field, vehicle, solver=n, seed=k,
                                                             reference_seed=False, polish=None, **common))
        budget = None
        for name, plan in plans.items():
            p, sec = timed(plan)
            rows[name].append((p.travel_time, p.violation, p.evaluations, sec))
            if name == "default":
                budget = p.evaluations

        # What a Python user would otherwise write: scipy DE on the same problem, same budget.
        options = ap.LocalPathProblemOptions()
        options.map = ap.MapBounds()
        for attr, value in zip(["x_min", "x_max", "y_min", "y_max", "z_min", "z_max"], MAP):
            setattr(options.map, attr, value)
        problem = ap.LocalPathProblem(start, goal, field, vehicle, options)
        numpy_cost = NumpyLegCost(start, goal, axis, u, v, vehicle, options)
        probe = np.random.default_rng(k).uniform(problem.bounds[:, 0], problem.bounds[:, 1], (5, problem.dimension))
        for x in [problem.straight(), *probe]:
            agreement.append(abs(numpy_cost(x) / problem.evaluate(x).cost - 1.0))
        popsize = 15
        maxiter = max(1, budget // (popsize * problem.dimension) - 1)
        for name, f in [("scipy DE (numpy cost)", numpy_cost),
                        ("scipy DE (auvplan cost)", lambda x: problem.evaluate(x).cost)]:
            de, sec = timed(lambda: differential_evolution(f, problem.bounds, maxiter=maxiter, popsize=popsize, tol=0.0,
                                                           polish=False, seed=k, x0=problem.straight()))
            e = ap.evaluate_path(problem.path(de.x, OUTPUT_SAMPLES), field, vehicle)
            rows[name].append((e.travel_time, sum(e.violations.values()), de.nfev, sec))
        print(f"leg {k + 1}/{n_legs}: reference {ref.travel_time:.2f} s, default {rows['default'][-1][0]:.2f} s "
              f"in {rows['default'][-1][3] * 1e3:.0f} ms, DE {rows['scipy DE (numpy cost)'][-1][0]:.2f} s in "
              f"{rows['scipy DE (numpy cost)'][-1][3]:.2f} s", flush=True)
    return legs, methods, rows, reference_rows, agreement


def table(legs, methods, rows, reference_rows, agreement) -> str:
    ref = np.array([r[0] for r in reference_rows])
    straight = np.array([r[1] for r in reference_rows])
    default_ms = statistics.median(r[3] for r in rows["default"]) * 1e3
    out = [
        "# Local path planner: 50 legs in paper-like fields",
        "",
        f"Produced by `python benchmarks/local_paths.py` (auvplan {ap.__version__}, numpy {np.__version__}, "
        f"scipy {scipy.__version__}, Python {platform.python_version()}, {platform.machine()}). "
        f"{len(legs)} legs of 1.5-3.5 km in five fields of 11 Lamb vortices over 10 km x 10 km, peak current "
        "70 % of the vehicle speed, sampled on a 100 x 100 grid; `Vehicle.paper()`, physical cost model; "
        f"every path timed on {OUTPUT_SAMPLES} arc-length samples. Ratios are travel time / reference planner's "
        "(default options: 160-cell lattice, 48 headings, relaxation); below 1 means faster than the reference.",
        "",
        f"Reference planner: median {statistics.median(r[2] for r in reference_rows) * 1e3:.0f} ms per leg. "
        f"Straight leg / reference: median {np.median(straight / ref):.4f}, worst {np.max(straight / ref):.4f}.",
        "",
        "| method | median ms / leg | median ratio | worst ratio | slower than straight | violating | median evaluations |",
        "|---|---|---|---|---|---|---|",
    ]
    for m in methods:
        t = np.array([r[0] for r in rows[m]])
        viol = np.array([r[1] for r in rows[m]])
        evals = [r[2] for r in rows[m]]
        ms = statistics.median(r[3] for r in rows[m]) * 1e3
        ratio = t / ref
        slower = int(np.sum((t > straight * (1 + 1e-9)) & np.isfinite(straight)))
        out.append(f"| {m} | {ms:.1f} | {np.median(ratio):.4f} | {np.max(ratio):.4f} | {slower} | "
                   f"{int(np.sum(viol > 0))} | {int(statistics.median(evals))} |")
    de_ms = statistics.median(r[3] for r in rows["scipy DE (numpy cost)"]) * 1e3
    de2_ms = statistics.median(r[3] for r in rows["scipy DE (auvplan cost)"]) * 1e3
    t_default = np.array([r[0] for r in rows["default"]])
    t_de = np.array([r[0] for r in rows["scipy DE (numpy cost)"]])
    out += [
        "",
        f"Speed: the default planner takes {default_ms:.1f} ms per leg (median); scipy's differential_evolution "
        f"with the cost in numpy/scipy takes {de_ms:.0f} ms at the same evaluation budget: "
        f"**{de_ms / default_ms:.0f}x**. With auvplan's C++ cost called from Python, DE takes {de2_ms:.0f} ms "
        f"({de2_ms / default_ms:.1f}x). The default planner's time is equal or better than DE's on "
        f"{int(np.sum(t_default <= t_de * (1 + 1e-9)))} of {len(legs)} legs (median DE / default "
        f"{np.median(t_de / t_default):.4f}).",
        "",
        f"The numpy cost agrees with auvplan's LocalPathProblem.evaluate to {max(agreement):.1e} (largest relative "
        f"difference over {len(agreement)} candidates: the straight leg and five random points per leg).",
        "",
    ]
    return "\n".join(out)


def obstacle_run(n_arch: int, n_round: int, n_barrier: int) -> str:
    """The --obstacles table (see the module's docstring)."""
    V = obstacle_cases.V
    rows = []
    keys = ["auvplan", "reference (default lattice)", "scipy DE (auvplan cost)"]
    summary, times, bad = {k: [] for k in keys}, {k: [] for k in keys}, {k: 0 for k in keys}
    refs = []
    for name, base, rings, a, b, analytic in obstacle_cases.cases(n_arch, n_round, n_barrier):
        field = ap.obstacles.obstruct(base, [ap.NoGoZone([r]) for r in rings]) if rings else base
        fine = ap.reference_path(a, b, field, V.speed, grid_cells=500, stencil_radius=6).travel_time

        def current(x, y, base=base):
            return base.velocity(np.column_stack([x, y]))

        def blocked(x, y, rings=rings):
            p = np.column_stack([x, y])
            return np.any([obstacle_cases.inside(r, p) for r in rings], axis=0) if rings else np.zeros(len(p), bool)

        front = level_set.arrival_time(a, b, current, V.speed, blocked=blocked, cells=200, margin=0.6)
        best = min([fine, front] + ([analytic] if analytic else []))
        refs.append((fine / best, front / best))
        leg, t_leg = timed(lambda: ap.plan_local_path(a, b, field, V, seed=1))
        ref, t_ref = timed(lambda: ap.reference_path(a, b, field, V.speed))
        problem = ap.LocalPathProblem(a, b, field, V, ap.LocalPathProblemOptions())
        popsize = 15
        maxiter = max(1, max(leg.evaluations, 1) // (popsize * problem.dimension) - 1)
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
            v = obstacle_cases.violations(rings, pts) if len(pts) else 0
            bad[key] += v
            cells.append(f"{100 * (ratio - 1):+.2f} % ({sec * 1e3:.0f} ms, {v} in land)" if math.isfinite(ratio)
                         else f"no path ({sec * 1e3:.0f} ms)")
        rows.append(f"| {name} | {best:.1f} | {100 * (fine / best - 1):+.2f} % | {100 * (front / best - 1):+.2f} % | "
                    + " | ".join(cells) + " |")
        print(rows[-1], flush=True)

    def gaps(key):
        r = np.array(summary[key])
        fin = r[np.isfinite(r)]
        return (f"{100 * (np.median(r) - 1):+.2f} %" if np.all(np.isfinite(r)) else f"{np.sum(~np.isfinite(r))} without a path",
                f"{100 * (fin.max() - 1):+.2f} %" if fin.size else "-",
                f"{np.mean(r <= 1.01) * 100:.0f} %", f"{statistics.median(times[key]) * 1e3:.0f} ms", bad[key])
    text = [
        "# Legs around obstacles and current barriers", "",
        f"Produced by `python benchmarks/local_paths.py --obstacles` (auvplan {ap.__version__}, scipy "
        f"{scipy.__version__}, Python {platform.python_version()}, {platform.machine()}); vehicle `Vehicle.paper()`, "
        "physical model. The optimum: the better of a fine lattice (500 cells, 6-ring stencil), a level-set front "
        "(200 cells along the leg, its window's border a wall) and the analytic optimum where there is one; the two reference columns are each's "
        "excess over it. Each planner's cell: its time over the optimum, its wall time, and its flown samples or "
        "segments found in land by an independent point-in-polygon and crossing test.", "",
        "| case | optimum (s) | fine lattice | level set | auvplan `plan_local_path` | reference planner (default "
        "lattice) | scipy DE on the same problem (auvplan's budget) |", "|---|---|---|---|---|---|---|", *rows, "",
        "| method | median gap | worst gap | within 1 % | median time | samples in land |", "|---|---|---|---|---|---|",
        *[f"| {k} | " + " | ".join(map(str, gaps(k))) + " |" for k in keys], "",
        "The references' polylines and fronts have no vehicle limits; auvplan's and DE's paths are B-splines checked "
        "against the vehicle's limits.",
    ]
    return "\n".join(text) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--legs", type=int, default=50)
    parser.add_argument("--obstacles", action="store_true", help="legs that must go around (see above)")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    results = Path(__file__).parent / "results"
    if args.obstacles:
        args.out = args.out or results / "local_paths_obstacles.md"
        text = obstacle_run(12, 6, 6)
    else:
        args.out = args.out or results / "local_paths.md"
        text = table(*run(args.legs))
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
