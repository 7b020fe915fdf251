"""Mission benchmarks: the paper's 25 missions and the re-routing policies under forecast error.

Usage: python benchmarks/missions.py [--forecast-missions 1000] [--forecast-errors 0.2,0.3] [--sigmas 2.5,3,3.5] [--workers 2]
                                     [--out benchmarks/results/missions.md]

The forecast study flies every policy (paper, reserve, robust over a sweep of robust_sigmas) over
the same missions and writes a trade-off figure, benchmarks/results/missions_tradeoff.png. The batch
speed-up is benchmarks/batch.py.
"""

from __future__ import annotations

import argparse
import platform
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

import auvplan as ap


def paper_missions(n: int, **options):
    rows = []
    for k in range(n):
        t0 = time.perf_counter()
        r = ap.run_mission(ap.Scenario.paper(k), seed=k, **{"policy": "paper", **options})
        rows.append((k, r, time.perf_counter() - t0))
    return rows


def policies(sigmas):
    """The policies of the forecast study: (label, run_mission options). The robust policy's main
    setting, robust_sigmas, is swept over `sigmas`; the row marked default is the library's default."""
    return [("paper", {"policy": "paper"}),
            ("reserve (300 s, 3 % margin, learnt bias)", {"policy": "reserve"})] + [
        (f"robust, {z:g} sigmas" + (" (default)" if z == ap.MissionOptions().robust_sigmas else ""),
         {"policy": "robust", "robust_sigmas": z}) for z in sigmas]


def _forecast_mission(job):
    seed, error, options = job
    s = ap.Scenario.paper(seed)
    s.forecast_error = error
    r = ap.run_mission(s, seed=seed, **options)
    return r.status, r.route_time / r.battery_time


def forecast_study(n: int, error: float, workers: int, sigmas):
    """Every policy over the same n missions (Scenario.paper(k), planner seed k, k < n)."""
    out = {}
    with ProcessPoolExecutor(workers) as pool:
        for label, options in policies(sigmas):
            status = {"completed": 0, "battery_exhausted": 0, "infeasible_start": 0}
            used = []
            for st, use in pool.map(_forecast_mission, [(k, error, options) for k in range(n)], chunksize=8):
                status[st] += 1
                if st == "completed":
                    used.append(use)
            out[label] = (status, float(np.mean(used)) if used else float("nan"))
    return out


def tradeoff_figure(studies, path: Path, scenario: str = "Scenario.paper") -> None:
    """Battery use against exhaustion rate: each policy a point, the robust sweep a curve."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for (error, n), study in studies.items():
        robust = [(st["battery_exhausted"] / n * 100, 100 * u, label) for label, (st, u) in study.items()
                  if label.startswith("robust")]
        line, = ax.plot([r[0] for r in robust], [r[1] for r in robust], "o-", label=f"robust, forecast error {error}")
        for x, y, label in robust:
            ax.annotate(label.split(",")[1].split("(")[0].strip(), (x, y), textcoords="offset points", xytext=(4, -10),
                        fontsize=7, color=line.get_color())
        for label, marker in (("paper", "s"), ("reserve", "^")):
            st, u = next(v for k, v in study.items() if k.startswith(label))
            ax.plot(st["battery_exhausted"] / n * 100, 100 * u, marker, color=line.get_color(), mfc="none",
                    label=f"{label}, forecast error {error}")
    ax.set_xlabel("missions that exhaust the battery (%)")
    ax.set_ylabel("mean battery use of completed missions (%)")
    ax.set_title(f"Re-routing policies under a wrong forecast ({scenario})", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def headline(rows) -> str:
    use = [r.route_time / r.battery_time for _, r, _ in rows]
    return (f"completed {sum(r.status == 'completed' for _, r, _ in rows)}/{len(rows)}, remaining time >= 0 on "
            f"{sum(r.remaining_time >= 0 for _, r, _ in rows)}/{len(rows)}, mean battery use {100 * np.mean(use):.1f} % "
            f"(min {100 * min(use):.1f} %), re-routes in {sum(len(r.reroutes) > 0 for _, r, _ in rows)}/{len(rows)} "
            f"missions, mean nodes visited {np.mean([len(set(r.visited)) for _, r, _ in rows]):.1f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--forecast-missions", type=int, default=1000)
    parser.add_argument("--forecast-errors", default="0.2,0.3", help="comma-separated forecast errors")
    parser.add_argument("--workers", type=int, default=2, help="processes for the forecast study")
    parser.add_argument("--sigmas", default="2.5,3,3.5", help="the robust policy's robust_sigmas swept")
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "missions.md")
    args = parser.parse_args()
    rows = paper_missions(25)
    lines = [
        "# Missions", "",
        f"Produced by `python benchmarks/missions.py --forecast-missions {args.forecast_missions} --forecast-errors {args.forecast_errors} --sigmas {args.sigmas}` (auvplan {ap.__version__}, Python {platform.python_version()}, "
        f"{platform.machine()}). `Scenario.paper(k)`, planner seed k, default settings (routes by "
        "`score_fill`: the most nodes, then the battery filled); the paper's missions with the paper policy.", "",
        "## The paper's 25 missions", "",
        "| seed | status | nodes visited | re-routes | T_R (s) | remaining (s) | battery use | route compute (s) | "
        "path compute (s) | wall (s) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for k, r, sec in rows:
        lines.append(f"| {k} | {r.status} | {len(set(r.visited))} | {len(r.reroutes)} | {r.route_time:.0f} | "
                     f"{r.remaining_time:.0f} | {100 * r.route_time / r.battery_time:.1f} % | "
                     f"{r.route_compute_time:.3f} | {r.path_compute_time:.3f} | {sec:.2f} |")
    lines += ["", f"Default (`score_fill`): {headline(rows)}.",
              f"With `route_objective=\"score\"` (ties to the shorter route): {headline(paper_missions(25, route_objective='score'))}.",
              f"With `route_objective=\"time_fit\"` (eq. 8 first): {headline(paper_missions(25, route_objective='time_fit'))}.",
              ""]
    n = args.forecast_missions
    studies = {}
    for error in (float(e) for e in args.forecast_errors.split(",")):
        t0 = time.perf_counter()
        study = studies[(error, n)] = forecast_study(n, error, args.workers,
                                                     [float(z) for z in args.sigmas.split(",")])
        lines += [f"## Forecast error {error} over {n} missions (seeds 0-{n - 1})", "",
                  f"Truth: the scenario's vortices; forecast: centres moved by {error:g} of their radius, radii and "
                  f"circulations changed by {100 * error:g} % (normal, seeded). Every policy flies the same {n} missions; "
                  "battery use over the completed missions; not started: no route fits the battery with the policy's "
                  f"margins; the robust policy reads {ap.Scenario().forecast_members} forecast members (`Scenario.forecast_ensemble`: the forecast perturbed again by the same error model). {time.perf_counter() - t0:.0f} s on {args.workers} workers.", "",
                  "| policy | completed | battery exhausted | not started | mean battery use |", "|---|---|---|---|---|"]
        for label, (st, u) in study.items():
            lines.append(f"| {label} | {st['completed']}/{n} | {st['battery_exhausted']}/{n} | "
                         f"{st['infeasible_start']}/{n} | {100 * u:.2f} % |")
        lines.append("")
    figure = args.out.with_name(args.out.stem + "_tradeoff.png")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tradeoff_figure(studies, figure)
    lines += [f"![battery use against exhaustion rate]({figure.name})", "",
              "The trade-off: each policy's exhaustion rate and mean battery use; the robust policy over its "
              "setting robust_sigmas.", ""]
    text = "\n".join(lines)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
