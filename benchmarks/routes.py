"""Route planner benchmark: classic orienteering sets, OR-Tools, and scale.

1. The 89 instances of Tsiligirides 1-3 and Chao 64/66 (../shared/benchmarks/orienteering, or
   --instances DIR): complete graphs, Euclidean lengths as times (speed 1), start node 0, end node
   1, against the best-known scores. auvplan's default solver ("foa+ls"), the paper's FOA alone
   ("foa") and NLopt over the same priority vectors, and OR-Tools routing (optional nodes as
   disjunctions with the score as penalty, the budget as a dimension, guided local search, 1 s),
   with two first-solution strategies (parallel cheapest insertion, all unperformed).
2. Seeded random orienteering instances of 50, 100 and 200 nodes: the default solver against
   OR-Tools.
3. Scale: seeded random operating graphs (k = 4 nearest) of 100, 1 000 and 10 000 nodes with budgets
   that allow routes of about 10, 50 and 200 nodes: plan time and score.

Usage: python benchmarks/routes.py [--quick] [--out benchmarks/results/routes.md]
OR-Tools is a benchmark-only extra (pip install ortools); without it its columns are skipped.
"""

from __future__ import annotations

import argparse
import csv
import math
import platform
import statistics
import time
from pathlib import Path

import numpy as np

import auvplan as ap

HERE = Path(__file__).resolve().parent
DEFAULT_INSTANCES = HERE.parent.parent / "shared" / "benchmarks" / "orienteering"
UNIT = ap.Vehicle.unconstrained(1.0)


def read_instance(path: Path):
    rows = [line.split() for line in path.read_text().splitlines() if line.strip()]
    tmax = float(rows[0][0])
    pts = np.array([[float(x), float(y)] for x, y, _ in rows[1:]])
    scores = np.array([float(s) for _, _, s in rows[1:]])
    return tmax, pts, scores


def complete_graph(pts: np.ndarray, scores: np.ndarray) -> ap.OperatingGraph:
    n = len(pts)
    edges = np.array([(i, j) for i in range(n) for j in range(i + 1, n)])
    return ap.OperatingGraph(np.column_stack([pts, np.zeros(n)]), edges, scores)


def route_length(pts: np.ndarray, nodes) -> float:
    p = pts[list(nodes)]
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())


def ortools_op(pts, scores, start, end, tmax, strategy: str, seconds: float = 1.0):
    """Orienteering with OR-Tools routing: the score of the route it finds and its wall time."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    n = len(pts)
    scale = 10000.0  # integer arc lengths, rounded up: a route OR-Tools accepts fits the real budget
    dist = np.ceil(np.linalg.norm(pts[:, None, :] - pts[None, :, :], axis=2) * scale).astype(np.int64)
    manager = pywrapcp.RoutingIndexManager(n, 1, [start], [end])
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitCallback(
        lambda i, j: int(dist[manager.IndexToNode(i), manager.IndexToNode(j)]))
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    routing.AddDimension(transit, 0, int(math.floor(tmax * scale)), True, "time")
    big = int(dist.sum()) + 1  # any score outweighs any length
    for v in range(n):
        if v not in (start, end):
            routing.AddDisjunction([manager.NodeToIndex(v)], int(scores[v]) * big)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = getattr(routing_enums_pb2.FirstSolutionStrategy, strategy)
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    params.time_limit.FromMilliseconds(int(seconds * 1000))
    t0 = time.perf_counter()
    solution = routing.SolveWithParameters(params)
    sec = time.perf_counter() - t0
    if solution is None:
        return 0.0, sec, []
    index, nodes = routing.Start(0), []
    while not routing.IsEnd(index):
        nodes.append(manager.IndexToNode(index))
        index = solution.Value(routing.NextVar(index))
    nodes.append(manager.IndexToNode(index))
    assert route_length(pts, nodes) <= tmax * (1 + 1e-9)
    return float(scores[sorted(set(nodes))].sum()), sec, nodes


def auvplan_op(graph, pts, start, end, tmax, solver="foa+ls", seed=0):
    lengths = graph.edge_lengths()
    t0 = time.perf_counter()
    r = ap.plan_route(graph, start, end, tmax, edge_times=lengths, solver=solver, seed=seed)
    sec = time.perf_counter() - t0
    assert r.status == "feasible"
    assert ap.check_route(graph, r.nodes, start, end, tmax, edge_times=lengths) == ""
    return r.score, sec


def have_ortools() -> bool:
    try:
        import ortools  # noqa: F401
    except ImportError:
        return False
    return True


STRATEGIES = ["PARALLEL_CHEAPEST_INSERTION", "ALL_UNPERFORMED"]


def classic_sets(root: Path, quick: bool, lines: list):
    best_known = list(csv.DictReader((root / "best_known.csv").open()))
    if quick:
        best_known = best_known[::8]
    solvers = ["foa+ls", "foa", "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES"]
    ortools = have_ortools()
    results = {s: [] for s in solvers + ([f"ortools {s}" for s in STRATEGIES] if ortools else [])}
    per_instance = []
    for row in best_known:
        tmax, pts, scores = read_instance(root / row["set"] / row["instance_file"])
        graph = complete_graph(pts, scores)
        bk = float(row["best_known_score"])
        entry = {"instance": row["instance_file"], "best": bk}
        for s in solvers:
            score, sec = auvplan_op(graph, pts, 0, 1, tmax, solver=s)
            results[s].append((score, sec, bk))
            entry[s] = (score, sec)
        if ortools:
            for strategy in STRATEGIES:
                score, sec, _ = ortools_op(pts, scores, 0, 1, tmax, strategy)
                results[f"ortools {strategy}"].append((score, sec, bk))
                entry[f"ortools {strategy}"] = (score, sec)
        per_instance.append(entry)
        print(f"{row['instance_file']}: best {bk:g}, default {entry['foa+ls'][0]:g} in {entry['foa+ls'][1]:.3f} s"
              + (f", OR-Tools {max(entry[f'ortools {s}'][0] for s in STRATEGIES):g}" if ortools else ""), flush=True)
    n = len(best_known)
    lines += [
        f"## 1. Classic orienteering sets ({n} instances)",
        "",
        "Tsiligirides 1-3, Chao 64/66; complete graphs, Euclidean times, start 0, end 1; seed 0.",
        "",
        "| solver | best-known reached | mean gap | worst gap | median s | max s |",
        "|---|---|---|---|---|---|",
    ]
    for name, rows in results.items():
        gaps = [(bk - s) / bk for s, _, bk in rows]
        hits = sum(s >= bk - 1e-9 for s, _, bk in rows)
        secs = [t for _, t, _ in rows]
        lines.append(f"| {name} | {hits}/{n} ({100 * hits / n:.0f} %) | {100 * statistics.mean(gaps):.2f} % | "
                     f"{100 * max(gaps):.2f} % | {statistics.median(secs):.3f} | {max(secs):.3f} |")
    lines.append("")
    if ortools:
        lines += versus_ortools(per_instance, "the classic sets")
    return per_instance


def versus_ortools(per_instance, what: str):
    n = len(per_instance)
    best_or = [max(e[f"ortools {s}"][0] for s in STRATEGIES) for e in per_instance]
    at_least = sum(e["foa+ls"][0] >= b - 1e-9 for e, b in zip(per_instance, best_or))
    fast = sum(e["foa+ls"][0] >= b - 1e-9 and e["foa+ls"][1] <= 0.2 * min(e[f"ortools {s}"][1] for s in STRATEGIES)
               for e, b in zip(per_instance, best_or))
    ratio = statistics.median(e["foa+ls"][1] / min(e[f"ortools {s}"][1] for s in STRATEGIES) for e in per_instance)
    return [
        f"Against OR-Tools on {what} (the better of its two strategies on each instance): the default solver "
        f"scores at least as much on {at_least}/{n} ({100 * at_least / n:.0f} %), and does so in at most a fifth "
        f"of OR-Tools' time on {fast}/{n} ({100 * fast / n:.0f} %); median time ratio {ratio:.3f}.",
        "",
    ]


def random_instances(quick: bool, lines: list):
    ortools = have_ortools()
    per_instance = []
    table = ["| nodes | seed | Tmax | default score | default s | OR-Tools score (PCI / AU) | OR-Tools s |",
             "|---|---|---|---|---|---|---|"]
    for n in (50, 100, 200):
        for seed in range(2 if quick else 5):
            rng = np.random.default_rng(1000 * n + seed)
            pts = rng.uniform(0.0, 100.0, (n, 2))
            scores = rng.integers(1, 11, n).astype(float)
            scores[:2] = 0.0
            tmax = float(rng.uniform(0.25, 0.5) * 0.7124 * math.sqrt(n * 100.0 * 100.0))  # 25-50 % of a tour
            graph = complete_graph(pts, scores)
            score, sec = auvplan_op(graph, pts, 0, 1, tmax)
            entry = {"foa+ls": (score, sec)}
            cells = ["-", "-"]
            if ortools:
                for strategy in STRATEGIES:
                    entry[f"ortools {strategy}"] = ortools_op(pts, scores, 0, 1, tmax, strategy)[:2]
                cells = [" / ".join(f"{entry[f'ortools {s}'][0]:g}" for s in STRATEGIES),
                         " / ".join(f"{entry[f'ortools {s}'][1]:.2f}" for s in STRATEGIES)]
            per_instance.append(entry)
            table.append(f"| {n} | {seed} | {tmax:.1f} | {score:g} | {sec:.3f} | {cells[0]} | {cells[1]} |")
            print(f"random {n} nodes seed {seed}: default {score:g} in {sec:.3f} s", flush=True)
    lines += ["## 2. Random orienteering instances", "",
              "Uniform points in 100 x 100, scores 1-10, start 0, end 1, Tmax 25-50 % of a tour's length estimate.",
              ""] + table + [""]
    if ortools:
        lines += versus_ortools(per_instance, "the random instances")
    return per_instance


def scale(quick: bool, lines: list):
    vehicle = ap.Vehicle.paper()
    table = ["| nodes | route nodes (target) | budget (s) | score | route nodes | plan s |", "|---|---|---|---|---|---|"]
    for n in (100, 1000) if quick else (100, 1000, 10000):
        side = 10000.0 * math.sqrt(n / 40.0)  # the paper's density: 40 nodes per 10 km x 10 km
        graph = ap.OperatingGraph.random(n, extent=(side, side, 100.0), seed=1)
        times = ap.expected_edge_times(graph, vehicle, cost_model="paper")
        shortest = graph.shortest_times(0, times)[n - 1]
        leg = float(np.median(times[:, 0]))
        for nodes in (10, 50, 200):
            budget = max(nodes * leg * 1.15, shortest * 1.05)
            t0 = time.perf_counter()
            r = ap.plan_route(graph, 0, n - 1, budget, edge_times=times)
            sec = time.perf_counter() - t0
            assert ap.check_route(graph, r.nodes, 0, n - 1, budget, edge_times=times) == ""
            table.append(f"| {n} | {nodes} | {budget:.0f} | {r.score:g} | {len(r.nodes)} | {sec:.3f} |")
            print(f"scale {n} nodes, {nodes}-node budget: score {r.score:g} in {sec:.3f} s", flush=True)
    lines += ["## 3. Scale", "",
              "Seeded random operating graphs (k = 4 nearest, the paper's node density), start 0, target n - 1, "
              "`Vehicle.paper()`, paper edge times, default solver.", ""] + table + [""]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, default=DEFAULT_INSTANCES)
    parser.add_argument("--quick", action="store_true", help="a subset, for a smoke run")
    parser.add_argument("--out", type=Path, default=HERE / "results" / "routes.md")
    args = parser.parse_args()
    versions = f"auvplan {ap.__version__}, numpy {np.__version__}, Python {platform.python_version()}"
    if have_ortools():
        import ortools

        versions += f", OR-Tools {ortools.__version__}"
    lines = ["# Route planner benchmarks", "",
             f"Produced by `python benchmarks/routes.py` ({versions}, {platform.machine()}).", ""]
    classic = classic_sets(args.instances, args.quick, lines)
    random = random_instances(args.quick, lines)
    if have_ortools():
        lines += versus_ortools(classic + random, "all the instances of sections 1 and 2")
    scale(args.quick, lines)
    text = "\n".join(lines)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
