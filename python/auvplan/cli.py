"""The ``auvplan`` command line."""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
from pathlib import Path
from typing import Optional, Sequence

from . import __version__, solver_registry


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="auvplan",
        description="Plan and time long-range AUV missions (route planner, local path planner, mission supervisor).",
    )
    p.add_argument("--version", action="version", version=f"auvplan {__version__}")
    p.add_argument("--debug", action="store_true", help="show the Python traceback of an error")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.add_parser("solvers", help="list the solver names and the planners that accept each",
                   description="List solver names and the planners (route, local_path, minimize) that accept each.")
    m = sub.add_parser("mission", help="plan and fly one mission; a table of legs and a JSON report",
                       description="Plan and fly one mission (the paper's scenario unless a TOML file is given): "
                                   "print a table of its legs, write report.json and legs.csv (and mission.geojson for geographic "
                                   "data) to --out.")
    m.add_argument("scenario", nargs="?", type=Path, help="a scenario TOML file (default: Scenario.paper(--seed))")
    m.add_argument("--seed", type=int, default=None,
                   help="the scenario's seed (its random layout, vortices and forecast error) and the planners' seed, "
                        "with or without a TOML file (default: the file's seed, or 0)")
    m.add_argument("--out", type=Path, help="folder for report.json, legs.csv and mission.geojson (created; existing files are not "
                   "overwritten)")
    m.add_argument("--force", action="store_true", help="overwrite existing files in --out")
    m.add_argument("--html", action="store_true",
                   help="also write mission.html into --out: an interactive map of the field, the graph, the routes "
                        "and the flown legs (needs plotly: pip install 'auvplan[plots]')")
    m.add_argument("--allow-outside", action="store_true",
                   help="let the scenario name files outside its own folder")
    f = sub.add_parser("fleet", help="plan and fly a fleet mission; a table of legs per vehicle and a JSON report",
                       description="Plan and fly a fleet mission (a scenario with [[vehicle]] tables): the first "
                                   "allocation, then each vehicle flown by its policy, re-allocating offered nodes at "
                                   "the nodes vehicles arrive at. Prints a table of legs per vehicle; writes "
                                   "report.json, legs_K.csv per vehicle (and vehicle_K.geojson for geographic data) "
                                   "to --out, with the figures fleet.png and fleet_battery.png when matplotlib is "
                                   "installed.")
    f.add_argument("scenario", type=Path, help="a scenario TOML file with [[vehicle]] tables")
    f.add_argument("--seed", type=int, default=None, help="the scenario's seed and the planners' (default: the file's)")
    f.add_argument("--no-reallocate", action="store_true",
                   help="offered nodes (a late or lost vehicle's) stay unserved (default: the scenario's "
                        "fleet_reallocate)")
    f.add_argument("--out", type=Path, help="folder for report.json, legs_K.csv and vehicle_K.geojson (created; "
                   "existing files are not overwritten)")
    f.add_argument("--force", action="store_true", help="overwrite existing files in --out")
    f.add_argument("--html", action="store_true",
                   help="also write vehicle_K.html into --out: each vehicle's interactive map (needs plotly)")
    f.add_argument("--allow-outside", action="store_true", help="let the scenario name files outside its own folder")
    r = sub.add_parser("reproduce", help="the paper's experiment: seeded missions, summary and figures",
                       description="Fly --missions missions of the paper's scenario (seeds --seed, --seed + 1, ...) "
                                   "and write summary.json, missions.csv, report.md and Figs. 2-7 into --out.")
    r.add_argument("--missions", type=int, default=25, help="number of missions (default 25, as in the paper)")
    r.add_argument("--seed", type=int, default=0, help="the first mission's seed")
    r.add_argument("--out", type=Path, default=Path("auvplan-reproduce"), help="output folder (default ./auvplan-reproduce)")
    r.add_argument("--force", action="store_true", help="write into a folder that already holds files")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    b = sub.add_parser("batch", help="many seeded missions in parallel, resumable",
                       description="Fly missions 0 .. N-1 of a scenario (its seed + k each) in --workers processes, "
                                   "or on the Dask cluster at --scheduler; results are appended to "
                                   "DIR/missions.jsonl as they finish, and a killed batch resumes where it stopped.")
    b.add_argument("scenario", type=Path, help="a scenario TOML file")
    b.add_argument("--missions", type=int, required=True, help="number of missions")
    b.add_argument("--workers", type=int, default=1, help="processes on this machine (default 1)")
    b.add_argument("--scheduler", help="address of a Dask distributed scheduler (e.g. tcp://host:8786)")
    b.add_argument("--out", type=Path, default=Path("auvplan-batch"), help="output folder (default ./auvplan-batch)")
    b.add_argument("--no-progress", action="store_true", help="no progress bar")
    b.add_argument("--allow-outside", action="store_true",
                   help="let the scenario name files outside its own folder")
    return p


def _batch(args: argparse.Namespace) -> int:
    from .experiment import BatchInterrupted, batch
    from .scenario import Scenario

    scenario = Scenario.load(args.scenario, allow_outside=args.allow_outside)  # a ValueError: main's exit 2
    try:
        data = batch(scenario, args.missions, args.out, workers=args.workers, scheduler=args.scheduler,
                     progress=not args.no_progress)
    except BatchInterrupted as e:
        print(f"auvplan batch: {e}", file=sys.stderr)
        return 130
    print(f"{data['completed']}/{len(data['missions'])} missions completed; results in {args.out}")
    return 0


def _reproduce(args: argparse.Namespace) -> int:
    from .experiment import check_output_folder, reproduce

    if args.missions < 1 or args.seed < 0:
        print(f"auvplan reproduce: --missions {args.missions} must be positive and --seed {args.seed} non-negative",
              file=sys.stderr)
        return 2
    problem = check_output_folder(args.out, args.force)
    if problem:
        print(f"auvplan reproduce: {problem}", file=sys.stderr)
        return 2
    data = reproduce(args.out, missions=args.missions, seed=args.seed, progress=not args.no_progress)
    print(f"{data['completed']}/{args.missions} missions completed; mean remaining time "
          + (f"{data['mean_remaining_time']:.1f} s" if data["mean_remaining_time"] is not None else "-")
          + f"; written to {args.out}")
    return 0


def _mission(args: argparse.Namespace) -> int:
    from . import export
    from ._files import write_atomic
    from .report import legs_table, report_to_dict
    from .scenario import Scenario, run_mission

    if args.seed is not None and args.seed < 0:
        print(f"auvplan mission: --seed {args.seed}: must be non-negative", file=sys.stderr)
        return 2
    target = None
    if args.html and args.out is None:
        print("auvplan mission: --html writes mission.html into --out; give --out DIR", file=sys.stderr)
        return 2
    if args.html and importlib.util.find_spec("plotly") is None:  # checked before the mission flies
        print("auvplan mission: --html needs plotly: pip install 'auvplan[plots]'", file=sys.stderr)
        return 2
    if args.out is not None and args.out.exists() and not args.out.is_dir():
        print(f"auvplan mission: --out {args.out}: is a file; --out names a folder", file=sys.stderr)
        return 2
    if args.out is not None:
        target = args.out / "report.json"
        existing = [args.out / f for f in ("report.json", "legs.csv", "mission.geojson", "mission.html")
                    if (args.out / f).exists()]
        if existing and not args.force:
            print(f"auvplan mission: {existing[0]} exists; choose another --out or pass --force", file=sys.stderr)
            return 2
    # --seed means one thing in both paths: the scenario's seed, which also seeds the planners (so
    # `--seed 3` and a file saved from Scenario.paper(3) fly the same mission).
    scenario = (Scenario.load(args.scenario, allow_outside=args.allow_outside) if args.scenario is not None
                else Scenario.paper(args.seed or 0))
    if args.seed is not None:
        scenario.seed = args.seed
    report = run_mission(scenario, seed=scenario.seed)
    frame = scenario.frame()
    graph = scenario.graph() if target is not None and (frame is not None or args.html) else None
    names = scenario.node_names()  # waypoints by name wherever a node is shown
    print(legs_table(report, names))
    data = report_to_dict(report, names=names)
    if target is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        write_atomic(target, json.dumps(data, indent=2) + "\n")
        export.legs_to_csv(report, names=names, path=args.out / "legs.csv", overwrite=True)
        written = [target, args.out / "legs.csv"]
        if frame is not None:  # geographic data: the mission for GIS tools too
            export.report_to_geojson(graph, report, frame, names=names, path=args.out / "mission.geojson",
                                     overwrite=True)
            written.append(args.out / "mission.geojson")
        if args.html:
            from .mission_map import mission_map

            mission_map(graph, report, field=scenario.truth_field(), frame=frame, names=names,
                        path=args.out / "mission.html", overwrite=True)
            written.append(args.out / "mission.html")
        print("written: " + ", ".join(map(str, written)))
    else:
        print(json.dumps({k: v for k, v in data.items() if k not in ("legs", "reroutes")}, indent=2))
    return 0 if report.status != "infeasible_start" else 1


def _fleet(args: argparse.Namespace) -> int:
    from . import export
    from ._files import write_atomic
    from .fleet_mission import fleet_report_to_dict, run_fleet_mission
    from .report import legs_table
    from .scenario import Scenario

    if args.seed is not None and args.seed < 0:
        print(f"auvplan fleet: --seed {args.seed}: must be non-negative", file=sys.stderr)
        return 2
    if args.html and args.out is None:
        print("auvplan fleet: --html writes vehicle_K.html into --out; give --out DIR", file=sys.stderr)
        return 2
    if args.html and importlib.util.find_spec("plotly") is None:
        print("auvplan fleet: --html needs plotly: pip install 'auvplan[plots]'", file=sys.stderr)
        return 2
    if args.out is not None and args.out.exists() and not args.out.is_dir():
        print(f"auvplan fleet: --out {args.out}: is a file; --out names a folder", file=sys.stderr)
        return 2
    scenario = Scenario.load(args.scenario, allow_outside=args.allow_outside)
    if args.seed is not None:
        scenario.seed = args.seed
    if not scenario.vehicles:
        print(f"auvplan fleet: {args.scenario} has no [[vehicle]] tables (auvplan mission flies one vehicle)",
              file=sys.stderr)
        return 2
    k_all = range(len(scenario.vehicles))
    if args.out is not None:
        names_out = ["report.json", "fleet.png", "fleet_battery.png"] + [f"legs_{k}.csv" for k in k_all] + \
                    [f"vehicle_{k}.geojson" for k in k_all] + [f"vehicle_{k}.html" for k in k_all]
        existing = [args.out / f for f in names_out if (args.out / f).exists()]
        if existing and not args.force:
            print(f"auvplan fleet: {existing[0]} exists; choose another --out or pass --force", file=sys.stderr)
            return 2
    report = run_fleet_mission(scenario, seed=scenario.seed, reallocate=False if args.no_reallocate else None)
    names = scenario.node_names()
    for k, m in enumerate(report.vehicles):
        print(f"vehicle {k}: {m.status}{' (lost)' if report.lost[k] else ''}")
        print(legs_table(m, names))
        print()
    data = fleet_report_to_dict(report, names=names)
    print(f"fleet: {data['status']}, score {report.score:g} (first allocation {report.first_plan.score:g}), "
          f"{len(report.reallocations)} re-allocations")
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        write_atomic(args.out / "report.json", json.dumps(data, indent=2) + "\n")
        written = [args.out / "report.json"]
        frame = scenario.frame()
        graph = scenario.graph() if frame is not None or args.html else None
        for k, m in enumerate(report.vehicles):
            export.legs_to_csv(m, names=names, path=args.out / f"legs_{k}.csv", overwrite=True)
            written.append(args.out / f"legs_{k}.csv")
            if frame is not None:
                export.report_to_geojson(graph, m, frame, names=names, path=args.out / f"vehicle_{k}.geojson",
                                         overwrite=True)
                written.append(args.out / f"vehicle_{k}.geojson")
            if args.html:
                from .mission_map import mission_map

                mission_map(graph, m, field=scenario.truth_field(), frame=frame, names=names,
                            path=args.out / f"vehicle_{k}.html", overwrite=True)
                written.append(args.out / f"vehicle_{k}.html")
        if importlib.util.find_spec("matplotlib") is not None:  # the figures when matplotlib is there
            import matplotlib

            matplotlib.use("Agg")
            from . import plots

            graph = graph if graph is not None else scenario.graph()
            plots.plot_fleet(graph, report, names=names, save=str(args.out / "fleet.png"))
            plots.plot_fleet_battery(report, save=str(args.out / "fleet_battery.png"))
            written += [args.out / "fleet.png", args.out / "fleet_battery.png"]
        print("written: " + ", ".join(map(str, written)))
    return 1 if all(m.status == "infeasible_start" for m in report.vehicles) else 0


# What reaches the top of a command: bad input (exit status 2), a run that failed (1), or an
# interrupt (130). One line on stderr each, the traceback only with --debug.
_BAD_INPUT = (ValueError, TypeError, KeyError, IndexError, AttributeError, OverflowError, RecursionError,
              UnicodeError, OSError, MemoryError)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        return _run(args, parser)
    except KeyboardInterrupt:
        if args.debug:
            raise
        print(f"auvplan {args.command or ''}: interrupted".replace("  ", " "), file=sys.stderr)
        return 130
    except _BAD_INPUT as e:
        if args.debug:
            raise
        print(f"auvplan {args.command}: {_one_line(e)}", file=sys.stderr)
        return 2
    except Exception as e:  # noqa: BLE001 - the planners' own errors, and anything unforeseen
        if args.debug:
            raise
        from . import AuvplanError

        kind = "" if isinstance(e, AuvplanError) else f"internal error ({type(e).__name__}; please report it): "
        print(f"auvplan {args.command}: {kind}{_one_line(e)} (--debug shows the traceback)", file=sys.stderr)
        return 1


def _one_line(e: BaseException) -> str:
    text = " ".join(str(e).split()) or type(e).__name__
    if isinstance(e, RecursionError):
        text = "the input is nested too deeply to read"
    elif isinstance(e, MemoryError):
        text = "not enough memory for this input"
    return text if len(text) <= 400 else text[:397] + "..."


def _run(args: argparse.Namespace, parser: argparse.ArgumentParser) -> int:
    if args.command == "solvers":
        entries = solver_registry()
        width = max(len(e.name) for e in entries)
        print(f"{'solver':<{width}}  planners that accept it")
        for e in entries:
            print(f"{e.name:<{width}}  {', '.join(e.planners)}")
        return 0
    if args.command == "mission":
        return _mission(args)
    if args.command == "fleet":
        return _fleet(args)
    if args.command == "reproduce":
        return _reproduce(args)
    if args.command == "batch":
        return _batch(args)
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
