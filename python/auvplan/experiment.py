"""The paper's experiment: seeded missions of Scenario.paper, their summary, table and figures.

``reproduce(out, missions=25, seed=0)`` flies mission k on ``Scenario.paper(seed + k)`` with planner seed
``seed + k`` and writes, into ``out``: summary.json, missions.csv (one row per mission, units in the
headers), visits.csv (one row per node visited), reports.json, report.md (the tables, each figure
with its caption, the files listed) and the figures
fig2_paths.png (legs over the current), fig3_convergence.png (one leg's search), fig4_compute.png
(route and path planning times per mission), fig5_leg_times.png (t_ij against T_℘), fig6_reroutes.png
(one mission's first and re-planned routes) and fig7_mission_time.png (the battery left per mission).
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import math
import os
from pathlib import Path
from typing import Any, Dict, List, Optional

import numpy as np

from . import __version__
from ._files import write_atomic
from .local_path import plan_local_path
from .report import report_to_dict
from .scenario import Scenario, run_mission

#: A mission's row in summary.json (reproduce and batch).
SUMMARY_KEYS = ["seed", "visited", "reroutes", "route_time", "battery_time", "remaining_time", "route_compute_time",
                "path_compute_time", "status"]
#: missions.csv: one row per mission, units in the headers (visits.csv lists the nodes visited).
MISSION_COLUMNS = [("seed", "seed"), ("status", "status"), ("nodes_visited", None), ("reroutes", "reroutes"),
                   ("route_time_s", "route_time"), ("battery_time_s", "battery_time"),
                   ("remaining_time_s", "remaining_time"), ("route_compute_time_s", "route_compute_time"),
                   ("path_compute_time_s", "path_compute_time")]
#: What each figure of reproduce shows, for report.md.
CAPTIONS = {
    "fig2_paths.png": "Fig. 2: the first mission's flown legs over the true current field.",
    "fig3_convergence.png": "Fig. 3: the local path planner's search on the leg (of all missions) whose path beat "
                            "the straight line most: the population's cost above the final best (log scale) and "
                            "the best path's constraint violations relative to their limits.",
    "fig4_compute.png": "Fig. 4: route and path planning time of each mission, by mission seed.",
    "fig5_leg_times.png": "Fig. 5: every leg of every mission, flown time against its expected time t_ij "
                          "(on the dashed line a leg took what the route planner expected).",
    "fig6_reroutes.png": "Fig. 6: the first route and the re-planned routes of the mission that re-routed most "
                         "(nodes numbered; triangles: where the vehicle re-planned).",
    "mission_map.html": "Map: the mission of Fig. 6 as an interactive page (field, graph, routes, flown legs; hover "
                        "for leg times).",
    "fig7_mission_time.png": "Fig. 7: the battery left at the target by each mission (T_tau - T_R; below zero: "
                             "the battery ran out), by mission seed, with the mean battery use.",
}
FILES = {
    "summary.json": "the missions and their means",
    "missions.csv": "one row per mission (seed, status, nodes visited, re-routes, times in s)",
    "visits.csv": "one row per node visited (seed, order, node, name)",
    "reports.json": "every mission's whole report (legs, re-routes)",
    "report.md": "this report",
}


def _progress(iterable, total: int, show: bool):
    if not show:
        return iterable
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return iterable
    return tqdm(iterable, total=total, desc="missions", unit="mission")


def fly(missions: int, seed: int, progress: bool = True, **options: Any) -> List[tuple]:
    """(scenario, report) of each mission; the paper's policy unless `options` name another (the
    paper's experiment, not the library's default policy)."""
    options.setdefault("policy", "paper")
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
    fig = plots.plot_field(truth, [leg.path for leg in first.legs])
    fig.axes[0].set_title(f"Mission seed {scenario.seed}: the legs flown over the true current")
    fig.savefig(out / "fig2_paths.png", dpi=150, bbox_inches="tight")
    names.append("fig2_paths.png")
    plt.close("all")

    legs = [(sc, r, k, leg) for sc, r in results for k, leg in enumerate(r.legs, 1)]
    if legs:
        # Fig. 3 shows the leg where the search has the most work to do: of all missions' feasible
        # legs, the one whose planned path beat the straight leg (t_ij) by the largest share (a leg the
        # straight line already serves converges in a few iterations and shows nothing).
        def gain(item):
            leg = item[3]
            return (leg.expected_time - leg.planned_time) / leg.planned_time if leg.planned_time > 0 else -math.inf

        feasible = [item for item in legs if item[3].path_status == "feasible"]
        sc, _, k, leg = max(feasible or legs, key=gain)
        graph = sc.graph()
        again = plan_local_path(graph.positions[leg.from_node], graph.positions[leg.to_node], sc.truth_field(),
                                sc.vehicle(), seed=sc.seed, start_time=leg.start_time)
        fig = plots.plot_convergence(again, vehicle=sc.vehicle())
        fig.suptitle(f"Mission seed {sc.seed}, leg {k} (node {leg.from_node} to node {leg.to_node}): the leg whose "
                     f"path beat the straight line most (t_ij {leg.expected_time:.0f} s, path {again.travel_time:.0f} s)",
                     y=1.03)
        fig.savefig(out / "fig3_convergence.png", dpi=150, bbox_inches="tight")
        names.append("fig3_convergence.png")
        plt.close("all")

    # Missions are independent: points per mission seed, no line joining them.
    k = np.array([sc.seed for sc, _ in results])
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(k, [r.route_compute_time for _, r in results], "o", label="route planning (first plan and re-plans)")
    ax.plot(k, [r.path_compute_time for _, r in results], "s", label="path planning (all legs)")
    ax.set_xlabel("mission seed")
    ax.set_ylabel("compute time (s)")
    ax.set_ylim(bottom=0)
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
    ax.set_title(f"Every leg of the {len(results)} missions (seeds {results[0][0].seed}-{results[-1][0].seed})")
    fig.savefig(out / "fig5_leg_times.png", dpi=150, bbox_inches="tight")
    names.append("fig5_leg_times.png")
    plt.close(fig)

    scenario, most = max(results, key=lambda sr: len(sr[1].reroutes))
    routes = [most.first_route] + [r.new_route for r in most.reroutes if r.new_route]
    labels = ["first route"] + [f"re-route {i + 1} at node {r.at_node}" for i, r in enumerate(most.reroutes) if r.new_route]
    fig = plots.plot_routes(scenario.graph(), routes, labels=labels, names=scenario.node_names())
    fig.axes[0].set_title(f"Mission seed {scenario.seed}: the first route and its {len(routes) - 1} re-route(s)"
                          if len(routes) > 1 else
                          f"No mission re-routed; mission seed {scenario.seed}'s route")
    fig.savefig(out / "fig6_reroutes.png", dpi=150, bbox_inches="tight")
    names.append("fig6_reroutes.png")
    plt.close("all")
    try:  # the same mission as an interactive page, where plotly is installed
        from .mission_map import mission_map

        mission_map(scenario.graph(), most, field=scenario.truth_field(), names=scenario.node_names(),
                    title=f"Mission seed {scenario.seed} (the mission that re-routed most)",
                    path=out / "mission_map.html", overwrite=True)
        names.append("mission_map.html")
    except ImportError:
        pass

    # The margin is the point: the battery left at the target per mission (T_tau - T_R), on a
    # scale where tens of seconds show, with its zero line (below it: the battery ran out).
    left = np.array([r.battery_time - r.route_time for _, r in results])
    use = np.mean([r.route_time / r.battery_time for _, r in results])
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.bar(k, left, color=np.where(left >= 0, "tab:blue", "tab:red"), label=r"battery left $T_\tau - T_R$")
    ax.axhline(0.0, color="k", lw=1)
    ax.set_xlabel("mission seed")
    ax.set_ylabel("battery left at the target (s)")
    ax.set_title(f"Battery left per mission (mean battery use {100 * use:.1f} % of {results[0][1].battery_time:.0f} s)")
    ax.legend(loc="upper right")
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
    write_atomic(out / "summary.json", json.dumps(data, indent=2) + "\n")
    table = io.StringIO()
    w = csv.writer(table, lineterminator="\n")
    w.writerow([header for header, _ in MISSION_COLUMNS])
    for row in data["missions"]:
        w.writerow([len(set(row["visited"])) if key is None else row[key] for _, key in MISSION_COLUMNS])
    write_atomic(out / "missions.csv", table.getvalue())
    visits = io.StringIO()
    w = csv.writer(visits, lineterminator="\n")
    w.writerow(["seed", "order", "node", "name"])
    for (scenario, _), row in zip(results, data["missions"]):
        names = scenario.node_names()
        for order, node in enumerate(row["visited"]):
            w.writerow([row["seed"], order, node, names[node]])
    write_atomic(out / "visits.csv", visits.getvalue())
    write_atomic(out / "reports.json", json.dumps([report_to_dict(r) for _, r in results]) + "\n")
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
    for n in (n for n in names if n.endswith(".png")):
        lines += ["", f"![{CAPTIONS[n].split(':')[0]}]({n})", "", f"*{CAPTIONS[n]}*"]
    lines += ["", "## Files", ""] + [f"- `{f}`: {what}" for f, what in FILES.items()]
    lines += [f"- `{n}`: {CAPTIONS[n].split(': ', 1)[1]}" for n in names] + [""]
    write_atomic(out / "report.md", "\n".join(lines))
    return data


def check_output_folder(out: Optional[Path], force: bool) -> Optional[str]:
    """Why `out` may not be written (it holds files and force is off), or None."""
    if out is not None and out.exists() and any(out.iterdir()) and not force:
        return f"{out} is not empty; choose another --out or pass --force"
    return None


# -- batches -----------------------------------------------------------------------------------

def _die_with_parent() -> None:
    """Worker start-up: on Linux, the kernel kills the worker when its parent dies (kill -9 of the
    batch included), so no worker lives on; Ctrl-C is the parent's to handle."""
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        import ctypes

        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
        if os.getppid() == 1:  # the parent died before prctl: go now
            os._exit(1)
    except (OSError, AttributeError):  # not Linux: the pool's own shutdown still ends the workers
        pass


def _one_mission(scenario_toml: str, k: int, base: Optional[str] = None, allow_outside: bool = False) -> Dict[str, Any]:
    """Mission k of a batch: the scenario with seed + k, planner seed the same. Runs in a worker;
    the files the scenario names are found from its own folder, `base`, as in the parent."""
    scenario = Scenario.from_toml(scenario_toml)
    if base is not None:
        scenario._base = Path(base)
        scenario._allow_outside = allow_outside
    scenario.seed += k
    if scenario.vehicles:
        return _one_fleet_mission(scenario, k)
    report = run_mission(scenario, seed=scenario.seed)
    data = report_to_dict(report)
    row = {key: data[key] for key in ("visited", "route_time", "battery_time", "remaining_time", "route_compute_time",
                                      "path_compute_time", "status")}
    row["reroutes"] = len(report.reroutes)
    row["seed"] = scenario.seed
    return {"mission": k, **row, "report": data}


def _one_fleet_mission(scenario: Scenario, k: int) -> Dict[str, Any]:
    """Mission k of a fleet batch, in the same row as a single vehicle's: the nodes the fleet
    collected, the longest vehicle's time, the batteries and the time left (of the vehicles not
    lost) summed, the fleet's status; the whole fleet report beside it."""
    from .fleet_mission import fleet_report_to_dict, run_fleet_mission

    report = run_fleet_mission(scenario, seed=scenario.seed)
    data = fleet_report_to_dict(report)
    flying = [m for m, lost in zip(report.vehicles, report.lost) if not lost]
    row = {
        "visited": data["collected"],
        "route_time": max(m.route_time for m in report.vehicles),
        "battery_time": sum(m.battery_time for m in report.vehicles),
        "remaining_time": sum(m.remaining_time for m in flying),
        "route_compute_time": sum(m.route_compute_time for m in report.vehicles),
        "path_compute_time": sum(m.path_compute_time for m in report.vehicles),
        "status": data["status"],
        "reroutes": sum(len(m.reroutes) for m in report.vehicles),
        "seed": scenario.seed,
    }
    return {"mission": k, **row, "report": data}


def _read_log(log: Path) -> tuple:
    """(missions already in the log, whether the log needs tidying): a line cut short by a kill is
    ignored (its mission is flown again), and so is a mission recorded twice after the first."""
    done: Dict[int, Dict[str, Any]] = {}
    if not log.exists():
        return done, False
    text = log.read_text()
    untidy = bool(text) and not text.endswith("\n")
    for line in text.splitlines():
        try:
            entry = json.loads(line)
        except json.JSONDecodeError:
            untidy = True
            continue
        if isinstance(entry, dict) and isinstance(entry.get("mission"), int):
            untidy = untidy or entry["mission"] in done
            done.setdefault(entry["mission"], entry)
        else:
            untidy = True
    return done, untidy


class BatchInterrupted(Exception):
    """A batch stopped by Ctrl-C (SIGINT) or SIGTERM: every finished mission is in the log."""

    def __init__(self, out: Path, recorded: int, missions: int):
        super().__init__(f"interrupted: {recorded} of {missions} missions are recorded in {out / 'missions.jsonl'}; "
                         "run the same command again to fly the rest")
        self.out, self.recorded, self.missions = out, recorded, missions


@contextlib.contextmanager
def _locked(out: Path):
    """Holds out/.batch.lock for the batch: a second batch into the same folder is refused."""
    import fcntl

    with open(out / ".batch.lock", "a+") as f:
        try:
            fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            f.seek(0)
            holder = f.read().strip() or "another process"
            raise ValueError(f"out = {str(out)!r}: another batch ({holder}) is writing there; wait for it or "
                             "choose another --out") from None
        f.seek(0)
        f.truncate()
        f.write(f"pid {os.getpid()}\n")
        f.flush()
        try:
            yield
        finally:
            fcntl.flock(f.fileno(), fcntl.LOCK_UN)


def _manifest(scenario: Scenario) -> Dict[str, Any]:
    """What a batch is: its scenario (and so its seeds, seed + k for mission k) and the version."""
    text = scenario.to_toml()
    return {"auvplan": __version__, "scenario_sha256": hashlib.sha256(text.encode()).hexdigest(),
            "first_seed": scenario.seed, "scenario": text}


def _check_manifest(out: Path, log: Path, want: Dict[str, Any]) -> None:
    path = out / "batch.json"
    if not path.exists():
        if log.exists() and log.stat().st_size > 0:
            raise ValueError(f"out = {str(out)!r}: holds missions.jsonl but no batch.json saying which scenario they "
                             "fly; they cannot be resumed safely: choose another --out")
        write_atomic(path, json.dumps(want, indent=2) + "\n")
        return
    try:
        have = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise ValueError(f"out = {str(out)!r}: its batch.json cannot be read ({e}); choose another --out") from None
    if not isinstance(have, dict) or have.get("scenario_sha256") != want["scenario_sha256"]:
        raise ValueError(f"out = {str(out)!r}: holds a batch of another scenario (see its batch.json); resuming it "
                         "with this one would mix their missions: choose another --out")
    if have.get("auvplan") != want["auvplan"]:
        raise ValueError(f"out = {str(out)!r}: its missions were flown by auvplan {have.get('auvplan')}, this is "
                         f"{want['auvplan']}; resuming would mix their results: choose another --out")


def batch(scenario: Scenario, missions: int, out: Path, workers: int = 1, scheduler: Optional[str] = None,
          progress: bool = True) -> Dict[str, Any]:
    """Fly missions 0 .. missions - 1 of `scenario` (seed + k each) in parallel processes, or on the Dask
    cluster at `scheduler`; each result is appended to out/missions.jsonl (flushed to the disk) as it
    finishes, so a batch that was killed resumes where it stopped, with no mission lost or counted
    twice. out/batch.json records what the batch is (scenario, seeds, version): resuming with anything
    else is refused, and a lock keeps a second batch out of the folder. Ctrl-C (or SIGTERM) stops it
    cleanly: BatchInterrupted, every finished mission recorded. Writes out/summary.json."""
    if isinstance(missions, bool) or not isinstance(missions, int) or missions < 1:
        raise ValueError(f"missions = {missions!r}: must be a positive integer")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers = {workers!r}: must be a positive integer")
    scenario.validate()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    log = out / "missions.jsonl"
    with _locked(out):
        _check_manifest(out, log, _manifest(scenario))
        done, untidy = _read_log(log)
        if untidy:  # a torn last line or a repeat: a tidy copy replaces the log in one rename
            write_atomic(log, "".join(json.dumps(done[k]) + "\n" for k in sorted(done)))
        _fly_batch(scenario, [k for k in range(missions) if k not in done], log, done, workers, scheduler, progress,
                   out, missions)
        rows = [{key: done[k][key] for key in SUMMARY_KEYS} for k in sorted(done) if k < missions]
        completed = [r for r in rows if r["status"] == "completed"]
        data = {
            "auvplan": __version__,
            "policy": scenario.policy,
            "missions": rows,
            "completed": len(completed),
            "mean_remaining_time": float(np.mean([r["remaining_time"] for r in completed])) if completed else None,
        }
        write_atomic(out / "summary.json", json.dumps(data, indent=2) + "\n")
    return data


@contextlib.contextmanager
def _sigterm_as_interrupt():
    """SIGTERM stops a batch as Ctrl-C does (in the main thread; elsewhere it is left alone)."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


@contextlib.contextmanager
def _interrupts_held():
    """Ctrl-C and SIGTERM wait (blocked, not lost) until the block is done: the batch's interrupt
    handling must see a mission either logged and marked done, or neither. Signals reach Python in
    the main thread only, so elsewhere nothing needs holding."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "pthread_sigmask"):
        yield
        return
    held = {signal.SIGINT, signal.SIGTERM}
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _connect(client_type: Any, scheduler: str) -> Any:
    """A Dask client of the scheduler, or a ValueError naming it. The scheduler is asked who it is
    first, within 10 s: a Client() that meets a peer which accepts but never answers hangs past its
    own timeout, and one that fails to start can leave itself as dask's global scheduler."""
    import asyncio
    import threading

    from distributed.comm import connect

    def refused(e: BaseException) -> ValueError:
        detail = f"{type(e).__name__}: {e}" if str(e) else "no answer in 10 s"
        return ValueError(f"scheduler = {scheduler!r}: no Dask scheduler answers there ({detail})")

    async def identity() -> Any:
        comm = await connect(scheduler, timeout=10)
        try:
            await comm.write({"op": "identity"})
            return await comm.read()
        finally:
            comm.abort()

    answer: Dict[str, Any] = {}

    def ask() -> None:  # in a thread of its own: the caller may be inside an event loop (Jupyter)
        try:
            answer["identity"] = asyncio.run(asyncio.wait_for(identity(), 10))
        except Exception as e:  # noqa: BLE001 - the parser's ValueError, OSError, TimeoutError, ...
            answer["error"] = e

    thread = threading.Thread(target=ask, name="auvplan-dask-probe", daemon=True)
    thread.start()
    thread.join(30.0)
    who = answer.get("identity")
    if not (isinstance(who, dict) and who.get("type") == "Scheduler"):
        raise refused(answer.get("error") or RuntimeError(f"answered as {who!r:.60}")) from None
    return client_type(scheduler, timeout="10s")


def _fly_batch(scenario: Scenario, todo: List[int], log: Path, done: Dict[int, Dict[str, Any]], workers: int,
               scheduler: Optional[str], progress: bool, out: Path, missions: int) -> None:
    """Fly the missions `todo`, recording each as it finishes. On the first Ctrl-C no new mission
    starts and those in flight are finished and recorded; a second one abandons them."""
    import sys

    text = scenario.to_toml()
    base = getattr(scenario, "_base", None)
    where = (str(base) if base is not None else None, bool(getattr(scenario, "_allow_outside", False)))

    def record(entry: Dict[str, Any]) -> None:
        if entry["mission"] in done:
            return
        # One write() of the whole line on an O_APPEND descriptor: a kill leaves the line there or
        # not (a torn line needs a kill inside the kernel's copy; the reader skips one if met).
        data = (json.dumps(entry) + "\n").encode()
        with _interrupts_held():  # a Ctrl-C between the write and `done` would record the mission again
            fd = os.open(log, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
            try:
                written = 0
                while written < len(data):
                    written += os.write(fd, data[written:])
                os.fsync(fd)
            finally:
                os.close(fd)
            done[entry["mission"]] = entry

    try:
        with _sigterm_as_interrupt():
            if todo and scheduler is not None:
                from distributed import Client, as_completed

                with _connect(Client, scheduler) as client:
                    futures = [client.submit(_one_mission, text, k, *where, pure=False) for k in todo]
                    try:
                        for future in _progress(as_completed(futures), len(futures), progress):
                            record(future.result())
                    except KeyboardInterrupt:
                        client.cancel([f for f in futures if not f.done()])
                        for f in futures:
                            if f.status == "finished":
                                record(f.result())
                        raise
            elif todo and workers > 1:
                import multiprocessing
                from concurrent.futures import ProcessPoolExecutor, as_completed as completed

                pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                           initializer=_die_with_parent)
                try:
                    futures = [pool.submit(_one_mission, text, k, *where) for k in todo]
                    try:
                        for future in _progress(completed(futures), len(futures), progress):
                            record(future.result())
                    except KeyboardInterrupt:
                        for f in futures:
                            f.cancel()
                        flying = [f for f in futures if not f.cancelled() and not f.done()]
                        print(f"stopping: finishing the {len(flying)} missions in flight (Ctrl-C again to abandon "
                              "them)", file=sys.stderr, flush=True)
                        try:
                            for f in completed([f for f in futures if not f.cancelled()]):
                                if f.exception() is None:
                                    record(f.result())
                        except KeyboardInterrupt:
                            for process in list(getattr(pool, "_processes", {}).values()):
                                process.kill()
                        raise
                finally:
                    pool.shutdown(wait=False, cancel_futures=True)
            else:
                for k in _progress(todo, len(todo), progress):
                    record(_one_mission(text, k, *where))
    except KeyboardInterrupt:
        raise BatchInterrupted(out, len([k for k in done if k < missions]), missions) from None
