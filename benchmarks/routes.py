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
4. OPLib (../shared/benchmarks/oplib, or --oplib DIR): gen1, gen2 and a derived gen3 up to 2 392 nodes
   against EA4OP's stored scores, OR-Tools beside up to 400 nodes, per size band; the time growth; the
   time limit and 1 against 2 threads on large instances; a convergence figure
   (results/routes_convergence.png). --oplib-set quick (default) | all | none.

Usage: python benchmarks/routes.py [--quick] [--oplib-set all] [--out benchmarks/results/routes.md]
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
DEFAULT_OPLIB = HERE.parent.parent / "shared" / "benchmarks" / "oplib"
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
    """Orienteering with OR-Tools routing on Euclidean points: the score, its wall time, the route."""
    dist = np.linalg.norm(pts[:, None, :] - pts[None, :, :], axis=2)
    return ortools_on_matrix(dist, scores, start, end, tmax, strategy, seconds)


def ortools_on_matrix(dist, scores, start, end, tmax, strategy: str, seconds: float = 1.0):
    """Orienteering with OR-Tools routing (optional nodes as disjunctions with the score as penalty,
    the budget as a dimension, guided local search) on a distance matrix."""
    from ortools.constraint_solver import pywrapcp, routing_enums_pb2

    n = len(dist)
    scale = 10000.0  # integer arc lengths, rounded up: a route OR-Tools accepts fits the real budget
    arcs = np.ceil(np.asarray(dist) * scale).astype(np.int64)
    manager = pywrapcp.RoutingIndexManager(n, 1, [start], [end])
    routing = pywrapcp.RoutingModel(manager)
    transit = routing.RegisterTransitCallback(
        lambda i, j: int(arcs[manager.IndexToNode(i), manager.IndexToNode(j)]))
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    routing.AddDimension(transit, 0, int(math.floor(tmax * scale)), True, "time")
    big = int(arcs.sum()) + 1  # any score outweighs any length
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
    length = float(sum(dist[a][b] for a, b in zip(nodes, nodes[1:])))
    assert length <= tmax * (1 + 1e-9)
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


BANDS = [(0, 100, "<= 100"), (101, 200, "101-200"), (201, 400, "201-400"), (401, 1000, "401-1 000"),
         (1001, 2500, "1 001-2 500")]


def band_of(n: int) -> str:
    return next(name for lo, hi, name in BANDS if lo <= n <= hi)


def oplib_instances(root: Path, which: str):
    """The OPLib instances of the study: gen1 and gen2 as shared, gen3 derived from gen1 (oplib.py).
    quick: up to 400 nodes every third instance by size, and three larger ones, per generation."""
    import oplib

    refs = {r["instance"]: r for r in csv.DictReader((root / "reference_scores.csv").open())}
    rows = sorted(refs.values(), key=lambda r: (int(r["n"]), r["instance"]))
    out = []
    for gen in ("gen1", "gen2", "gen3"):
        source = "gen1" if gen == "gen3" else gen
        mine = [r for r in rows if r["gen"] == source]
        if which == "quick":
            small = [r for r in mine if int(r["n"]) <= 400][::3]
            large = [r for r in mine if int(r["n"]) > 400]
            mine = small + [large[len(large) // 4], large[len(large) // 2], large[-1]]
        for r in mine:
            inst = oplib.read(root / "instances" / source / f"{r['instance']}.oplib", source)
            ref = float(r["ea4op_score"]) if gen != "gen3" else None
            if gen == "gen3":
                inst = oplib.generation3(inst)
            out.append((r["instance"].replace(source, gen), inst, ref))
    return out


def plan_oplib(inst, **options):
    import oplib

    graph, times = oplib.as_request(inst)
    t0 = time.perf_counter()
    r = ap.plan_route(graph, inst.depot, inst.depot, inst.cost_limit, edge_times=times, **options)
    sec = time.perf_counter() - t0
    assert r.status == "feasible", r.message
    assert ap.check_route(graph, r.nodes, inst.depot, inst.depot, inst.cost_limit, edge_times=times) == ""
    assert oplib.route_length(inst, r.nodes) <= inst.cost_limit
    return r, sec


def growth_exponents(points):
    """Slopes of log(median time) over log(median n) between consecutive size bands, and overall."""
    by_band = {}
    for n, sec in points:
        by_band.setdefault(band_of(n), []).append((n, sec))
    meds = [(statistics.median(n for n, _ in v), statistics.median(t for _, t in v))
            for name in [b[2] for b in BANDS] if (v := by_band.get(name))]
    slopes = [math.log(t2 / t1) / math.log(n2 / n1) for (n1, t1), (n2, t2) in zip(meds, meds[1:])]
    xs = np.log([n for n, _ in points])
    ys = np.log([t for _, t in points])
    overall = float(np.polyfit(xs, ys, 1)[0])
    return meds, slopes, overall


def oplib_study(root: Path, which: str, lines: list, figure: Path):
    """Section 4: OPLib against EA4OP's stored scores, OR-Tools beside (up to 400 nodes, the same
    wall time as auvplan's, at least 1 s), the time growth, the time limit, threads, convergence."""
    if not (root / "reference_scores.csv").exists():
        lines += ["## 4. OPLib", "", f"Skipped: {root} is not there (../shared/benchmarks/oplib).", ""]
        print(f"OPLib skipped: {root} not found", flush=True)
        return
    ortools = have_ortools()
    results = []
    for name, inst, ref in oplib_instances(root, which):
        r, sec = plan_oplib(inst)
        entry = {"name": name, "gen": inst.generation, "n": inst.n, "ref": ref, "score": r.score, "sec": sec,
                 "inst": inst}
        if ortools and inst.n <= 400:
            entry["ortools"] = ortools_on_matrix(inst.distances, inst.scores, inst.depot, inst.depot,
                                                 inst.cost_limit, "PARALLEL_CHEAPEST_INSERTION", max(1.0, sec))[0]
        results.append(entry)
        print(f"{name}: n {inst.n}, score {r.score:g} (EA4OP {ref if ref is not None else '-'}"
              f"{', OR-Tools %g' % entry['ortools'] if 'ortools' in entry else ''}) in {sec:.2f} s", flush=True)
    lines += ["## 4. OPLib (Kobeaga, Merino & Lozano's set) against EA4OP", "",
              f"{'All' if which == 'all' else 'A quick subset of the'} OPLib instances of ../shared/benchmarks/oplib "
              "(gen1: unit scores, gen2: pseudo-random scores, gen3: scores growing with the distance from the depot, "
              "derived from the gen1 files by OPLib's formula; no EA4OP score is shared for it), default settings, "
              "seed 0, one thread. Gap = (EA4OP - auvplan) / EA4OP; negative: auvplan's route scores more. Every "
              "route is checked against the TSPLIB distances and the cost limit.", "",
              "| generation | nodes | instances | mean gap | max gap | at or above EA4OP | median s | max s | "
              "at least OR-Tools |",
              "|---|---|---|---|---|---|---|---|---|"]
    for gen in ("gen1", "gen2", "gen3"):
        for lo, hi, band in BANDS:
            rows = [e for e in results if e["gen"] == gen and lo <= e["n"] <= hi]
            if not rows:
                continue
            secs = [e["sec"] for e in rows]
            with_ref = [e for e in rows if e["ref"]]
            gaps = [(e["ref"] - e["score"]) / e["ref"] for e in with_ref]
            gap_cells = (f"{100 * statistics.mean(gaps):.2f} % | {100 * max(gaps):.2f} % | "
                         f"{sum(g <= 1e-12 for g in gaps)}/{len(gaps)}") if gaps else "- | - | -"
            versus = [e for e in rows if "ortools" in e]
            ort = f"{sum(e['score'] >= e['ortools'] for e in versus)}/{len(versus)}" if versus else "-"
            lines.append(f"| {gen} | {band} | {len(rows)} | {gap_cells} | {statistics.median(secs):.2f} | "
                         f"{max(secs):.2f} | {ort} |")
    lines.append("")
    for lo_hi in ((0, 400), (0, 2500)):
        rows = [e for e in results if e["ref"] and lo_hi[0] <= e["n"] <= lo_hi[1]]
        if rows:
            gaps = [(e["ref"] - e["score"]) / e["ref"] for e in rows]
            lines.append(f"- gen1 and gen2 up to {lo_hi[1]} nodes: mean gap {100 * statistics.mean(gaps):.2f} %, "
                         f"at or above EA4OP on {sum(g <= 1e-12 for g in gaps)}/{len(gaps)} "
                         f"({100 * sum(g <= 1e-12 for g in gaps) / len(gaps):.0f} %), median time "
                         f"{statistics.median(e['sec'] for e in rows):.2f} s.")
    beaten = [e for e in results if e["ref"] and e["score"] > e["ref"]]
    lines.append(f"- Above EA4OP's stored score on {len(beaten)} instances: " +
                 (", ".join(f"{e['name']} ({e['score']:g} vs {e['ref']:g})" for e in beaten) or "none") + ".")
    versus = [e for e in results if "ortools" in e]
    if versus:
        worse = [e for e in versus if e["score"] < e["ortools"]]
        lines.append(f"- OR-Tools (routing with disjunctions, guided local search, the same wall time, at least 1 s; "
                     f"up to 400 nodes): auvplan scores at least as much on {len(versus) - len(worse)}/{len(versus)}"
                     + ("; less on " + ", ".join(f"{e['name']} ({e['score']:g} vs {e['ortools']:g})" for e in worse)
                        if worse else "") + ".")
    meds, slopes, overall = growth_exponents([(e["n"], e["sec"]) for e in results])
    lines += ["", "Time growth (median time per size band, default effort): " +
              ", ".join(f"{n:.0f} nodes {t:.2f} s" for n, t in meds) + "; exponents between bands " +
              ", ".join(f"{s:.2f}" for s in slopes) + f"; least-squares fit over all instances: time ~ n^{overall:.2f}.",
              ""]
    time_limit_and_threads(results, lines, figure)


def time_limit_and_threads(results, lines: list, figure: Path):
    """The time limit held on the largest instances, 1 against 2 threads in the same wall time, and the
    convergence (best score over time) as a figure."""
    large = sorted((e for e in results if e["ref"] and e["n"] > 400), key=lambda e: e["n"])
    if not large:
        return
    picks = large[:: max(1, len(large) // 4)][:4]
    lines += ["### Time limit and threads", "",
              "Large instances with `time_limit` = 5 s and an effort no 5 s can finish (kicks = 10^7, restarts = "
              "1 000): the whole call's wall time, and the score with 1 and 2 threads (this machine has 2 cores).", "",
              "| instance | nodes | threads | wall s | score | gap to EA4OP |", "|---|---|---|---|---|---|"]
    curves = []
    gaps = {1: [], 2: []}
    for e in picks:
        inst = e["inst"]
        for threads in (1, 2):
            r, sec = plan_oplib(inst, time_limit=5.0, kicks=10_000_000, restarts=1000, threads=threads)
            gap = (e["ref"] - r.score) / e["ref"]
            gaps[threads].append(gap)
            lines.append(f"| {e['name']} | {e['n']} | {threads} | {sec:.2f} | {r.score:g} | {100 * gap:.2f} % |")
            curves.append((e["name"], threads, [(p.seconds, p.score / e["ref"]) for p in r.progress]))
            print(f"{e['name']} threads {threads}: {r.score:g} in {sec:.2f} s", flush=True)
    lines += ["", f"Mean gap at 5 s: {100 * statistics.mean(gaps[1]):.2f} % with 1 thread, "
              f"{100 * statistics.mean(gaps[2]):.2f} % with 2.", ""]
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    for (name, threads, pts), colour in zip(curves, [c for c in plt.rcParams["axes.prop_cycle"].by_key()["color"]
                                                     for _ in (1, 2)]):
        if pts:
            xs, ys = zip(*pts)
            ax.step(xs, ys, where="post", color=colour, linestyle="-" if threads == 1 else "--",
                    label=f"{name}, {threads} thread{'s' if threads > 1 else ''}")
    ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("best score / EA4OP's score")
    ax.set_title("Route planner convergence on OPLib (time_limit 5 s)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(figure, dpi=120)
    lines += [f"![convergence]({figure.name})", "",
              "Best score over time (Route.progress) for each instance above, as a share of EA4OP's score; solid: "
              "1 thread, dashed: 2 threads.", ""]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=Path, default=DEFAULT_INSTANCES)
    parser.add_argument("--quick", action="store_true", help="a subset, for a smoke run")
    parser.add_argument("--out", type=Path, default=HERE / "results" / "routes.md")
    parser.add_argument("--oplib", type=Path, default=DEFAULT_OPLIB, help="the OPLib folder")
    parser.add_argument("--oplib-set", choices=["quick", "all", "none"], default="quick",
                        help="which OPLib instances (section 4): a quick subset (default), all, or none")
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
    if args.oplib_set != "none":
        oplib_study(args.oplib, args.oplib_set, lines, args.out.with_name("routes_convergence.png"))
    text = "\n".join(lines)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
