"""Firefly optimisers side by side: auvplan's FOA, NiaPy's FireflyAlgorithm, mealpy's OriginalFFA.

30-D rastrigin and rosenbrock, population 40, 500 iterations, 5 seeds each, all in one run.
Each library runs with its own default FA parameters (what a user gets); auvplan runs twice:
with its built-in C++ objective and with the same numpy objective the others call.
Writes benchmarks/results/optimizers.md.

    make bench            # or: python benchmarks/optimizers.py [--seeds 5] [--out PATH]
"""

from __future__ import annotations

import argparse
import importlib.metadata as md
import os
import platform
import statistics
import time
from pathlib import Path

import numpy as np

import auvplan as ap

DIM, POP, ITERS = 30, 40, 500
FUNCTIONS = {
    "rastrigin": (lambda x: float(10 * x.size + np.sum(x * x - 10 * np.cos(2 * np.pi * x))), -5.12, 5.12),
    "rosenbrock": (lambda x: float(np.sum(100 * (x[1:] - x[:-1] ** 2) ** 2 + (1 - x[:-1]) ** 2)), -5.0, 10.0),
}


def run_auvplan(fn, seed, native):
    f, lo, hi = FUNCTIONS[fn]
    t = time.perf_counter()
    r = ap.minimize(fn if native else f, np.tile([lo, hi], (DIM, 1)), solver="foa", seed=seed,
                    population=POP, iterations=ITERS)
    return time.perf_counter() - t, r.evaluations, r.cost


def run_niapy(fn, seed):
    from niapy.algorithms.basic import FireflyAlgorithm
    from niapy.problems import Problem
    from niapy.task import Task

    f, lo, hi = FUNCTIONS[fn]

    class Objective(Problem):
        def __init__(self):
            super().__init__(DIM, lo, hi)

        def _evaluate(self, x):
            return f(x)

    task = Task(problem=Objective(), max_iters=ITERS)
    t = time.perf_counter()
    _, cost = FireflyAlgorithm(population_size=POP, seed=seed).run(task)
    return time.perf_counter() - t, task.evals, float(cost)


def run_mealpy(fn, seed):
    from mealpy import FFA, FloatVar

    f, lo, hi = FUNCTIONS[fn]
    problem = {"bounds": FloatVar(lb=(lo,) * DIM, ub=(hi,) * DIM), "minmax": "min", "obj_func": f, "log_to": None}
    model = FFA.OriginalFFA(epoch=ITERS, pop_size=POP)
    t = time.perf_counter()
    best = model.solve(problem, seed=seed)
    return time.perf_counter() - t, model.nfe_counter, float(best.target.fitness)


RUNNERS = {
    "auvplan foa (C++ objective)": lambda fn, s: run_auvplan(fn, s, True),
    "auvplan foa (numpy objective)": lambda fn, s: run_auvplan(fn, s, False),
    "NiaPy FireflyAlgorithm": run_niapy,
    "mealpy OriginalFFA": run_mealpy,
}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "optimizers.md")
    args = p.parse_args()
    seeds = list(range(1, args.seeds + 1))
    rows, summary = [], []
    for fn in FUNCTIONS:
        med = {}
        for name, run in RUNNERS.items():
            results = []
            for s in seeds:
                wall, evals, cost = run(fn, s)
                results.append((wall, evals, cost))
                rows.append(f"| {fn} | {name} | {s} | {wall:.3f} | {evals} | {cost:.4g} |")
                print(rows[-1], flush=True)
            med[name] = (statistics.median(r[0] for r in results), statistics.median(r[1] for r in results),
                         statistics.median(r[2] for r in results))
        ref = med["auvplan foa (C++ objective)"]
        for name, (wall, evals, cost) in med.items():
            summary.append(f"| {fn} | {name} | {wall:.3f} | {ref[0] and wall / ref[0]:.0f}x | {evals:.0f} | {cost:.4g} |")
    versions = ", ".join(f"{pkg} {md.version(pkg)}" for pkg in ("auvplan", "niapy", "mealpy", "numpy"))
    text = "\n".join([
        "# Firefly optimisers side by side",
        "",
        f"{DIM}-D rastrigin and rosenbrock, population {POP}, {ITERS} iterations, seeds {seeds[0]}..{seeds[-1]};"
        " each library with its default FA parameters. Produced by `python benchmarks/optimizers.py`"
        " (`make bench`).",
        "",
        f"Machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python"
        f" {platform.python_version()}; {versions}.",
        "",
        "Evaluations differ at the same population and iterations: NiaPy and mealpy evaluate after every move"
        " towards a brighter firefly (up to population² per iteration), auvplan once per firefly per iteration.",
        "",
        "## Medians over the seeds",
        "",
        "| function | optimiser | wall time (s) | time / auvplan (C++ objective) | evaluations | final cost |",
        "|---|---|---|---|---|---|",
        *summary,
        "",
        "## Every run",
        "",
        "| function | optimiser | seed | wall time (s) | evaluations | final cost |",
        "|---|---|---|---|---|---|",
        *rows,
        "",
    ])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
