"""Fleet route planner benchmark: Chao, Golden & Wasil's team orienteering instances, OR-Tools, scale.

1. The 387 team orienteering instances (../shared/benchmarks/team_orienteering, or --instances DIR):
   2-4 vehicles from node 0 to the last node, each within the budget tmax, plain Euclidean lengths
   (unrounded) as times, against the best-known scores of its best_known.csv. auvplan's plan_fleet
   at default settings, seed 0, one core; beside it OR-Tools routing (the same vehicles, optional
   nodes as disjunctions with the score as penalty, the budget as a dimension, guided local search)
   given the same wall time as auvplan took, at least 1 s. Every route is re-checked here from the
   coordinates: it starts at 0, ends at the last node, its length summed in visiting order is at most
   tmax, and no customer is on two routes.
2. Scale: seeded random operating graphs (k = 4 nearest, the paper's density) of 100 to 1 000 nodes
   and 3 or 10 paper vehicles (their own starts, one shared target), paper edge times: plan time,
   score and the time growth.

Usage: python benchmarks/fleet_routes.py [--quick] [--out benchmarks/results/fleet_routes.md]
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
DEFAULT_INSTANCES = HERE.parent.parent / "shared" / "benchmarks" / "team_orienteering"


def read_instance(path: Path):
    """(vehicles, tmax, points, scores) of a Chao team orienteering file."""
    lines = [line.split() for line in path.read_text().splitlines() if line.strip()]
    assert lines[0][0] == "n" and lines[1][0] == "m" and lines[2][0] == "tmax", path
    n, m, tmax = int(lines[0][1]), int(lines[1][1]), float(lines[2][1])
    rows = np.array([[float(v) for v in row] for row in lines[3:3 + n]])
    return m, tmax, rows[:, :2], rows[:, 2]


def complete_graph(pts: np.ndarray, scores: np.ndarray) -> ap.OperatingGraph:
    n = len(pts)
    edges = np.array([(i, j) for i in range(n) for j in range(i + 1, n)])
    return ap.OperatingGraph(np.column_stack([pts, np.zeros(n)]), edges, scores)


def top_score(pts, scores, tmax, routes) -> float:
    """The score of TOP routes, checked from the coordinates (raises when a route is not valid)."""
    n = len(pts)
    seen = set()
    for route in routes:
        if not route:
            continue
        assert route[0] == 0 and route[-1] == n - 1, route
        length = 0.0
        for a, b in zip(route, route[1:]):
            length += math.hypot(*(pts[a] - pts[b]))
        assert length <= tmax, (length, tmax)
        customers = route[1:-1]
        assert len(set(customers)) == len(customers) and not seen & set(customers), "a customer twice"
        seen |= set(customers)
    return float(sum(scores[v] for v in seen))


def auvplan_top(pts, scores, m, tmax, seed=0):
    graph = complete_graph(pts, scores)
    lengths = graph.edge_lengths()
    n = len(pts)
    vehicles = [dict(start=0, target=n - 1, budget=tmax, edge_times=lengths) for _ in range(m)]
    t0 = time.perf_counter()
    plan = ap.plan_fleet(graph, vehicles, seed=seed)
    sec = time.perf_counter() - t0
    routes = [r.nodes for r in plan.routes]
    assert ap.check_fleet(graph, routes, vehicles) == ""
    score = top_score(pts, scores, tmax, routes)
    assert abs(score - plan.score) < 1e-9, (score, plan.score)
    return score, sec


def ortools_top(pts, scores, m, tmax, seconds):
    """Team orienteering with OR-Tools routing; arc lengths x 10^4 rounded up, so that a route it
    accepts fits the real budget. No solution (no route fits at all) scores 0."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    n = len(pts)
    dist = np.linalg.norm(pts[:, None, :] - pts[None, :, :], axis=2)
    scale = 10000.0
    arcs = np.ceil(dist * scale).astype(np.int64)
    manager = pywrapcp.RoutingIndexManager(n, m, [0] * m, [n - 1] * m)
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitCallback(lambda i, j: int(arcs[manager.IndexToNode(i), manager.IndexToNode(j)]))
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    routing.AddDimension(transit, 0, int(math.floor(tmax * scale)), True, "time")
    big = int(arcs.sum()) + 1  # any score outweighs any length
    for v in range(1, n - 1):
        routing.AddDisjunction([manager.NodeToIndex(v)], int(scores[v]) * big)
    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = routing_enums_pb2.FirstSolutionStrategy.PARALLEL_CHEAPEST_INSERTION
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    params.time_limit.FromMilliseconds(int(seconds * 1000))
    t0 = time.perf_counter()
    solution = routing.SolveWithParameters(params)
    sec = time.perf_counter() - t0
    if solution is None:
        return 0.0, sec
    routes = []
    for k in range(m):
        index, nodes = routing.Start(k), []
        while not routing.IsEnd(index):
            nodes.append(manager.IndexToNode(index))
            index = solution.Value(routing.NextVar(index))
        nodes.append(manager.IndexToNode(index))
        routes.append(nodes)
    return top_score(pts, scores, tmax, routes), sec


def have_ortools() -> bool:
    try:
        import ortools  # noqa: F401
    except ImportError:
        return False
    return True


def team_section(root: Path, quick: bool):
    if not root.is_dir():
        return ["## 1. Team orienteering (Chao, Golden & Wasil)", "",
                f"Skipped: {root} is not there (../shared/benchmarks/team_orienteering).", ""], []
    best = {row["instance"]: float(row["best_known"]) for row in csv.DictReader((root / "best_known.csv").open())}
    files = sorted(root.glob("p*.txt"), key=lambda p: [int(x) if x.isdigit() else x for x in p.stem[1:].split(".")])
    if quick:  # every set and fleet size, a few budgets each
        files = [f for f in files if f.stem.split(".")[2] in ("c", "g", "k", "p")]
    ortools = have_ortools()
    rows = []
    for path in files:
        m, tmax, pts, scores = read_instance(path)
        score, sec = auvplan_top(pts, scores, m, tmax)
        bk = best[path.stem]
        row = dict(instance=path.stem, set=int(path.stem[1:].split(".")[0]), m=m, n=len(pts), best=bk,
                   score=score, sec=sec)
        if ortools:
            row["ortools"], row["ortools_sec"] = ortools_top(pts, scores, m, tmax, max(1.0, sec))
        rows.append(row)
        print(f"{path.stem}: {score:g} (best known {bk:g}{', OR-Tools %g' % row['ortools'] if ortools else ''}) "
              f"in {sec:.2f} s", flush=True)

    def gap(r):
        return 0.0 if r["best"] == 0 else (r["best"] - r["score"]) / r["best"] * 100

    lines = ["## 1. Team orienteering (Chao, Golden & Wasil)", "",
             f"{'A quick subset (budgets c, g, k, p) of the' if quick else 'All'} {len(rows)} instances of "
             "../shared/benchmarks/team_orienteering: 2-4 vehicles from node 0 to the last "
             "node, each within tmax, unrounded Euclidean lengths; plan_fleet at default settings, seed 0, one core. "
             "Gap = (best known - auvplan) / best known. OR-Tools: routing with disjunctions and guided local search, "
             "given auvplan's wall time, at least 1 s. Every route re-checked from the coordinates.", "",
             "| set | nodes | instances | best known reached | mean gap | max gap | median s | max s |"
             + (" at least OR-Tools |" if ortools else ""),
             "|---|---|---|---|---|---|---|---|" + ("---|" if ortools else "")]
    for s in sorted({r["set"] for r in rows}):
        rs = [r for r in rows if r["set"] == s]
        reached = sum(r["score"] >= r["best"] - 1e-9 for r in rs)
        line = (f"| {s} | {rs[0]['n']} | {len(rs)} | {reached}/{len(rs)} | {statistics.mean(map(gap, rs)):.3f} % | "
                f"{max(map(gap, rs)):.2f} % | {statistics.median(r['sec'] for r in rs):.2f} | "
                f"{max(r['sec'] for r in rs):.2f} |")
        if ortools:
            line += f" {sum(r['score'] >= r['ortools'] - 1e-9 for r in rs)}/{len(rs)} |"
        lines.append(line)
    reached = sum(r["score"] >= r["best"] - 1e-9 for r in rows)
    lines += ["", f"- All: best known reached on {reached}/{len(rows)} ({100 * reached / len(rows):.1f} %), mean gap "
              f"{statistics.mean(map(gap, rows)):.3f} %, median time {statistics.median(r['sec'] for r in rows):.2f} s, "
              f"max {max(r['sec'] for r in rows):.2f} s."]
    if ortools:
        worse = [r for r in rows if r["score"] < r["ortools"] - 1e-9]
        or_gap = statistics.mean(0.0 if r["best"] == 0 else (r["best"] - r["ortools"]) / r["best"] * 100 for r in rows)
        lines.append(f"- OR-Tools: mean gap {or_gap:.2f} %; auvplan scores at least as much on "
                     f"{len(rows) - len(worse)}/{len(rows)}"
                     + (": below it on " + ", ".join(f"{r['instance']} ({r['score']:g} vs {r['ortools']:g})"
                                                     for r in worse) if worse else "") + ".")
    misses = [r for r in rows if r["score"] < r["best"] - 1e-9]
    if misses:
        lines.append("- Below the best known: " + ", ".join(f"{r['instance']} ({r['score']:g} vs {r['best']:g})"
                                                          for r in misses) + ".")
    return lines + [""], rows


def scale_section(quick: bool):
    sizes = [100, 250, 500] if quick else [100, 250, 500, 1000]
    vehicle = ap.Vehicle.paper()
    lines = ["## 2. Scale", "",
             "Seeded random operating graphs (k = 4 nearest), K paper vehicles starting at nodes 0 .. K-1, all "
             "ending at the last node, paper edge times; each battery fits the fastest path home plus a share of "
             "1/K of half the graph's edge time. Default settings, seed 0.", "",
             "| nodes | vehicles | battery (s) | score | of all | plan s |", "|---|---|---|---|---|---|"]
    times, collected = {}, {}
    for n in sizes:
        graph = ap.OperatingGraph.random(n_nodes=n, k_nearest=4, seed=n)
        edge_times = ap.expected_edge_times(graph, vehicle, cost_model="paper")
        for k in (3, 10):
            total = float(edge_times[:, 0].sum())
            home = max(graph.shortest_times(s, edge_times)[n - 1] for s in range(k))
            battery = home + 0.5 * total / k / 4  # a route of about an eighth of the edges' time per vehicle
            vehicles = [dict(start=s, target=n - 1, budget=battery, edge_times=edge_times) for s in range(k)]
            t0 = time.perf_counter()
            plan = ap.plan_fleet(graph, vehicles)
            sec = time.perf_counter() - t0
            assert ap.check_fleet(graph, [r.nodes for r in plan.routes], vehicles) == ""
            times[(n, k)] = sec
            collected[(n, k)] = plan.score / graph.scores.sum()
            lines.append(f"| {n} | {k} | {battery:.0f} | {plan.score:g} | {plan.score / graph.scores.sum() * 100:.0f} % "
                         f"| {sec:.2f} |")
            print(f"scale n={n} K={k}: {plan.score:g} in {sec:.2f} s", flush=True)
    lines.append("")
    for k in (3, 10):
        # A fleet that collects every node stops at once (10 vehicles on 100 nodes): the growth is
        # fitted over the sizes where it does not.
        fitted = [n for n in sizes if collected[(n, k)] < 1.0]
        steps = ", ".join(f"{a}-{b}: n^{math.log(times[(b, k)] / times[(a, k)]) / math.log(b / a):.2f}"
                          for a, b in zip(fitted, fitted[1:]))
        slope = np.polyfit(np.log(fitted), np.log([times[(n, k)] for n in fitted]), 1)[0] if len(fitted) > 1 else math.nan
        lines.append(f"- {k} vehicles: time ~ n^{slope:.2f} (least squares over {', '.join(map(str, fitted))} nodes; "
                     f"between sizes {steps}).")
    return lines + [""]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a subset of the instances and sizes")
    parser.add_argument("--instances", type=Path, default=DEFAULT_INSTANCES)
    parser.add_argument("--out", type=Path, default=HERE / "results" / "fleet_routes.md")
    args = parser.parse_args()
    import numpy

    versions = f"auvplan {ap.__version__}, numpy {numpy.__version__}, Python {platform.python_version()}"
    if have_ortools():
        import ortools

        versions += f", OR-Tools {ortools.__version__}"
    lines = ["# Fleet route planner benchmarks", "",
             f"Produced by `python benchmarks/fleet_routes.py{' --quick' if args.quick else ''}` ({versions}, "
             f"{platform.machine()}).", ""]
    team, _ = team_section(args.instances, args.quick)
    lines += team
    lines += scale_section(args.quick)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
