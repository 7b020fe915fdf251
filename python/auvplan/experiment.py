"""The paper's experiment: seeded missions of Scenario.paper, their summary, table and figures.

``reproduce(out, missions=25, seed=0)`` flies mission k on ``Scenario.paper(seed + k)`` with planner seed
``seed + k`` and writes, into ``out``: summary.json, missions.csv, report.md and the figures
fig2_paths.png (legs over the current), fig3_convergence.png (one leg's search), fig4_compute.png
(route and path planning times per mission), fig5_leg_times.png (t_ij against T_℘), fig6_reroutes.png
(one mission's first and re-planned routes) and fig7_mission_time.png (mission time against the battery).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any, Dict, List, Optional

import numpy as np

from . import __version__, _core
from .local_path import plan_local_path
from .report import report_to_dict
from .scenario import Scenario, run_mission

SUMMARY_KEYS = ["seed", "visited", "reroutes", "route_time", "battery_time", "remaining_time", "route_compute_time",
                "path_compute_time", "status"]


def _progress(iterable, total: int, show: bool):
    if not show:
        return iterable
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return iterable
    return tqdm(iterable, total=total, desc="missions", unit="mission")


def fly(missions: int, seed: int, progress: bool = True, **options: Any) -> List[tuple]:
    """(scenario, report) of each mission."""
    out = []
    for k in _progress(range(missions), missions, progress):
        scenario = Scenario.paper(seed + k)
        out.append((scenario, run_mission(scenario, seed=seed + k, **options)))
    return out


def summary(results: List[tuple], seed: int) -> Dict[str, Any]:
    rows = []
    for k, (_, r) in enumerate(results):
        rows.append({"seed": seed + k, "visited": list(r.visited), "reroutes": len(r.reroutes),
                     "route_time": r.route_time, "battery_time": r.battery_time, "remaining_time": r.remaining_time,
                     "route_compute_time": r.route_compute_time, "path_compute_time": r.path_compute_time,
                     "status": r.status})
    done = [r for r in rows if r["status"] == "completed"]
    return {
        "auvplan": __version__,
        "policy": results[0][1].policy if results else "paper",
        "missions": rows,
        "completed": len(done),
        "mean_remaining_time": float(np.mean([r["remaining_time"] for r in done])) if done else None,
        "mean_nodes_visited": float(np.mean([len(set(r["visited"])) for r in rows])) if rows else None,
        "mean_reroutes": float(np.mean([r["reroutes"] for r in rows])) if rows else None,
        "mean_battery_use": float(np.mean([r["route_time"] / r["battery_time"] for r in rows])) if rows else None,
    }


def _figures(results: List[tuple], out: Path) -> List[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from . import plots

    names = []
    scenario, first = results[0]
    truth = scenario.truth_field()
    plots.plot_field(truth, [leg.path for leg in first.legs], save=str(out / "fig2_paths.png"))
    names.append("fig2_paths.png")
    plt.close("all")

    if first.legs:
        graph = scenario.graph()
        leg = first.legs[0]
        again = plan_local_path(graph.positions[leg.from_node], graph.positions[leg.to_node], truth,
                                scenario.vehicle(), seed=scenario.seed, start_time=leg.start_time)
        plots.plot_convergence(again, save=str(out / "fig3_convergence.png"))
        names.append("fig3_convergence.png")
        plt.close("all")

    k = np.arange(1, len(results) + 1)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(k, [r.route_compute_time for _, r in results], "o-", label="route planning")
    ax.plot(k, [r.path_compute_time for _, r in results], "s-", label="path planning (all legs)")
    ax.set_xlabel("mission")
    ax.set_ylabel("compute time (s)")
    ax.set_title("Planning time per mission")
    ax.legend()
    fig.savefig(out / "fig4_compute.png", dpi=150, bbox_inches="tight")
    names.append("fig4_compute.png")
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.5, 5))
    expected = np.array([leg.expected_time for _, r in results for leg in r.legs])
    actual = np.array([leg.actual_time for _, r in results for leg in r.legs])
    if expected.size:
        ax.scatter(expected, actual, s=10, alpha=0.6)
        top = float(np.nanmax(np.concatenate([expected, actual[np.isfinite(actual)]])))
        ax.plot([0, top], [0, top], "k--", lw=1, label=r"$T_\wp = t_{ij}$")
        ax.legend()
    ax.set_xlabel(r"expected leg time $t_{ij}$ (s)")
    ax.set_ylabel(r"flown leg time $T_\wp$ (s)")
    ax.set_title("Legs of all missions")
    fig.savefig(out / "fig5_leg_times.png", dpi=150, bbox_inches="tight")
    names.append("fig5_leg_times.png")
    plt.close(fig)

    scenario, most = max(results, key=lambda sr: len(sr[1].reroutes))
    routes = [most.first_route] + [r.new_route for r in most.reroutes if r.new_route]
    labels = ["first route"] + [f"re-route {i + 1} at node {r.at_node}" for i, r in enumerate(most.reroutes) if r.new_route]
    plots.plot_routes(scenario.graph(), routes, labels=labels, save=str(out / "fig6_reroutes.png"))
    names.append("fig6_reroutes.png")
    plt.close("all")

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.bar(k, [r.route_time for _, r in results], label=r"mission time $T_R$")
    ax.axhline(results[0][1].battery_time, color="r", lw=1.5, label=r"battery $T_\tau$")
    ax.set_xlabel("mission")
    ax.set_ylabel("time (s)")
    ax.set_title("Mission time against the battery")
    ax.legend(loc="lower right")
    fig.savefig(out / "fig7_mission_time.png", dpi=150, bbox_inches="tight")
    names.append("fig7_mission_time.png")
    plt.close(fig)
    return names


def reproduce(out: Path, missions: int = 25, seed: int = 0, progress: bool = True, figures: bool = True,
              **options: Any) -> Dict[str, Any]:
    """Fly the missions and write their summary, table, report and figures into `out` (created)."""
    if isinstance(missions, bool) or not isinstance(missions, int) or missions < 1:
        raise ValueError(f"missions = {missions!r}: must be a positive integer")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results = fly(missions, seed, progress, **options)
    data = summary(results, seed)
    (out / "summary.json").write_text(json.dumps(data, indent=2) + "\n")
    with (out / "missions.csv").open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(SUMMARY_KEYS)
        for row in data["missions"]:
            w.writerow([" ".join(map(str, row[key])) if key == "visited" else row[key] for key in SUMMARY_KEYS])
    (out / "reports.json").write_text(json.dumps([report_to_dict(r) for _, r in results]) + "\n")
    names = _figures(results, out) if figures else []
    rows = data["missions"]
    lines = [
        "# auvplan reproduce: the paper's experiment",
        "",
        f"{missions} missions of `Scenario.paper(seed)`, seeds {seed}-{seed + missions - 1}, policy {data['policy']}, "
        f"auvplan {__version__}.",
        "",
        "| missions completed | mean nodes visited | mean re-routes | mean battery use | mean remaining time (s) | "
        "mean route compute (s) | mean path compute (s) |",
        "|---|---|---|---|---|---|---|",
        f"| {data['completed']}/{missions} | {data['mean_nodes_visited']:.1f} | {data['mean_reroutes']:.1f} | "
        f"{100 * data['mean_battery_use']:.1f} % | "
        + (f"{data['mean_remaining_time']:.1f}" if data["mean_remaining_time"] is not None else "-")
        + f" | {np.mean([r['route_compute_time'] for r in rows]):.3f} | "
          f"{np.mean([r['path_compute_time'] for r in rows]):.3f} |",
        "",
        "| seed | status | nodes | re-routes | route time (s) | remaining (s) |",
        "|---|---|---|---|---|---|",
    ]
    lines += [f"| {r['seed']} | {r['status']} | {len(set(r['visited']))} | {r['reroutes']} | {r['route_time']:.0f} | "
              f"{r['remaining_time']:.0f} |" for r in rows]
    lines += [""] + [f"![{n}]({n})" for n in names] + [""]
    (out / "report.md").write_text("\n".join(lines))
    return data


def check_output_folder(out: Optional[Path], force: bool) -> Optional[str]:
    """Why `out` may not be written (it holds files and force is off), or None."""
    if out is not None and out.exists() and any(out.iterdir()) and not force:
        return f"{out} is not empty; choose another --out or pass --force"
    return None


# -- batches -----------------------------------------------------------------------------------

def _one_mission(scenario_toml: str, k: int) -> Dict[str, Any]:
    """Mission k of a batch: the scenario with seed + k, planner seed the same. Runs in a worker."""
    scenario = Scenario.from_toml(scenario_toml)
    scenario.seed += k
    report = run_mission(scenario, seed=scenario.seed)
    data = report_to_dict(report)
    row = {key: data[key] for key in ("visited", "route_time", "battery_time", "remaining_time", "route_compute_time",
                                      "path_compute_time", "status")}
    row["reroutes"] = len(report.reroutes)
    row["seed"] = scenario.seed
    return {"mission": k, **row, "report": data}


def _finished(log: Path) -> Dict[int, Dict[str, Any]]:
    """Missions already in the log; a line cut short by a kill is ignored (and flown again)."""
    done: Dict[int, Dict[str, Any]] = {}
    if not log.exists():
        return done
    for line in log.read_text().splitlines():
        try:
            entry = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(entry, dict) and isinstance(entry.get("mission"), int):
            done[entry["mission"]] = entry
    return done


def batch(scenario: Scenario, missions: int, out: Path, workers: int = 1, scheduler: Optional[str] = None,
          progress: bool = True) -> Dict[str, Any]:
    """Fly missions 0 .. missions - 1 of `scenario` (seed + k each) in parallel processes, or on the Dask
    cluster at `scheduler`; each result is appended to out/missions.jsonl as it finishes, so a batch that
    was killed resumes where it stopped, with no mission lost or counted twice. Writes out/summary.json."""
    if isinstance(missions, bool) or not isinstance(missions, int) or missions < 1:
        raise ValueError(f"missions = {missions!r}: must be a positive integer")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers = {workers!r}: must be a positive integer")
    scenario.validate()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "missions.jsonl"
    done = _finished(log)
    # Rewrite the log without a torn last line before appending to it.
    log.write_text("".join(json.dumps(done[k]) + "\n" for k in sorted(done)))
    todo = [k for k in range(missions) if k not in done]
    text = scenario.to_toml()

    def record(entry: Dict[str, Any]) -> None:
        with log.open("a") as f:
            f.write(json.dumps(entry) + "\n")
            f.flush()
        done[entry["mission"]] = entry

    if todo and scheduler is not None:
        from distributed import Client, as_completed

        with Client(scheduler) as client:
            futures = [client.submit(_one_mission, text, k, pure=False) for k in todo]
            for future in _progress(as_completed(futures), len(futures), progress):
                record(future.result())
    elif todo and workers > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed as completed

        with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = [pool.submit(_one_mission, text, k) for k in todo]
            for future in _progress(completed(futures), len(futures), progress):
                record(future.result())
    else:
        for k in _progress(todo, len(todo), progress):
            record(_one_mission(text, k))

    rows = [{key: done[k][key] for key in SUMMARY_KEYS} for k in sorted(done) if k < missions]
    completed = [r for r in rows if r["status"] == "completed"]
    data = {
        "auvplan": __version__,
        "policy": scenario.policy,
        "missions": rows,
        "completed": len(completed),
        "mean_remaining_time": float(np.mean([r["remaining_time"] for r in completed])) if completed else None,
    }
    (out / "summary.json").write_text(json.dumps(data, indent=2) + "\n")
    return data
