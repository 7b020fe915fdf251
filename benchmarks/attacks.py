"""Hostile inputs by class, each in a forked process of its own so that a crash or a hang is seen
as one: clear (a ValueError or AuvplanError naming what is wrong, or an answer that passes its
check), escaped (any other exception: a traceback for the user), crash (the process died on a
signal), hang (no answer in 60 s), wrong (an answer that fails its check).

    python benchmarks/attacks.py [--out benchmarks/results/attacks.md]

The table it prints is the one in docs/hardening.md. The classes: every row of
docs/malformed_inputs.md; integers past the C++ types at every integer argument; NaN, infinite and
past-double numbers at every number argument; damaged data files (CSV, GeoJSON, TOML, NetCDF);
survey patterns for the route search; every size bound; a Dask scheduler that is not one."""

from __future__ import annotations

import argparse
import multiprocessing
import sys
import tempfile
import traceback
from collections import Counter
from pathlib import Path

import numpy as np

import auvplan as ap
import auvplan.experiment  # noqa: F401 - ap.experiment.batch below

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "python"))
V = ap.Vehicle.paper()
STILL = ap.UniformCurrentField(0.0, 0.0)
A, B = [0.0, 0.0, 10.0], [1000.0, 0.0, 10.0]


def _graph():
    return ap.OperatingGraph.random(10, seed=1)


def _refused(problem: str):
    """check_route answers with the route's problem: a non-empty one is its clear error."""
    if problem:
        raise ValueError(problem)
    return problem


def _answered(answer):
    assert answer is not None


def _no_nan(answer):
    assert "nan" not in repr(answer).lower(), repr(answer)


def _route_ok(route):
    assert route.status in ("feasible", "infeasible"), route.status


def _malformed():
    from malformed_cases import CASES

    return [(f"malformed inputs ({c[0]})", c[1], c[2], c[3] if callable(c[3]) else None) for c in CASES]


INTEGERS = [2**31, 2**32 + 5, 2**63, -(2**63) - 1, 2**64, 10**30, -1]
INT_CALLS = {
    "OperatingGraph.random n_nodes": lambda v: ap.OperatingGraph.random(v),
    "OperatingGraph.random seed": lambda v: ap.OperatingGraph.random(10, seed=v),
    "plan_route start": lambda v: ap.plan_route(_graph(), v, 9, 7200.0, V),
    "plan_route seed": lambda v: ap.plan_route(_graph(), 0, 9, 7200.0, V, seed=v),
    "plan_route kicks": lambda v: ap.plan_route(_graph(), 0, 9, 7200.0, V, kicks=v),
    "check_route node": lambda v: _refused(ap.check_route(_graph(), [0, v, 9], 0, 9, 1e6, V)),
    "MissionSupervisor start": lambda v: ap.MissionSupervisor(_graph(), STILL, V, 7200.0, v, 9),
    "plan_local_path control_points": lambda v: ap.plan_local_path(A, B, STILL, V, control_points=v),
    "plan_local_path iterations": lambda v: ap.plan_local_path(A, B, STILL, V, iterations=v),
    "reference_path grid_cells": lambda v: ap.reference_path(A, B, STILL, 2.0, grid_cells=v),
    "minimize population": lambda v: ap.minimize("sphere", [[0, 1]], population=v),
    "Scenario.paper seed": lambda v: ap.Scenario.paper(v),
}

NUMBERS = [float("nan"), float("inf"), -float("inf"), 1e308, -1e308, 10**400]
NUMBER_CALLS = {
    "plan_route budget": (lambda v: ap.plan_route(_graph(), 0, 9, v, V), _route_ok),
    "Vehicle speed": (lambda v: ap.Vehicle(speed=v), None),
    "UniformCurrentField u": (lambda v: ap.UniformCurrentField(v, 0.0), None),
    "plan_local_path goal": (lambda v: ap.plan_local_path(A, [v, 0.0, 10.0], STILL, V), None),
    "evaluate_path point": (lambda v: ap.evaluate_path([[0, 0, 0], [v, 1, 0]], STILL, V), None),
    "MissionSupervisor battery_time": (lambda v: ap.MissionSupervisor(_graph(), STILL, V, v, 0, 9), None),
    "minimize bound": (lambda v: ap.minimize("sphere", [[-v, v]]), None),
    "LambVortexField radius": (lambda v: ap.LambVortexField(np.zeros((1, 2)), [v], [1.0]), None),
    "OperatingGraph position": (lambda v: ap.OperatingGraph([[0, 0, 0], [v, 0, 0]], [[0, 1]]), None),
    "plan_route time_limit": (lambda v: ap.plan_route(_graph(), 0, 9, 7200.0, V, time_limit=v), _route_ok),
    "Scenario battery_time": (lambda v: ap.Scenario.from_toml(f"[scenario]\nbattery_time = {v!r}\n"), None),
}


def _write(tmp, name, content):
    p = Path(tmp) / name
    p.write_bytes(content) if isinstance(content, bytes) else p.write_text(content)
    return p


FILES = {
    "CSV row shorter than the header": ("w.csv", "name,x,y\na,0,0\nb,100\n", ap.waypoints.from_csv),
    "CSV empty cells": ("w.csv", "x,y\n,\n1,1\n", ap.waypoints.from_csv),
    "CSV huge numbers": ("w.csv", "x,y\n0,0\n1e400,0\n", ap.waypoints.from_csv),
    "CSV binary garbage": ("w.csv", bytes(range(256)) * 8, ap.waypoints.from_csv),
    "CSV header only": ("w.csv", "x,y\n", ap.waypoints.from_csv),
    "CSV NUL bytes": ("w.csv", "x,y\n0,0\x00\n1,1\n", ap.waypoints.from_csv),
    "CSV duplicated names": ("w.csv", "name,x,y\na,0,0\na,1,1\n", ap.waypoints.from_csv),
    "CSV lat beyond 90": ("w.csv", "lon,lat\n0,95\n0,0\n", ap.waypoints.from_csv),
    "GeoJSON deep nesting": ("w.json", "[" * 100000 + "]" * 100000, ap.waypoints.from_geojson),
    "GeoJSON property list": ("w.json", '{"type":"FeatureCollection","features":[{"type":"Feature","geometry":'
                              '{"type":"Point","coordinates":[0,0]},"properties":{"score":[1]}}]}',
                              ap.waypoints.from_geojson),
    "GeoJSON properties a string": ("w.json", '{"type":"FeatureCollection","features":[{"type":"Feature",'
                                    '"geometry":{"type":"Point","coordinates":[0,0]},"properties":"x"}]}',
                                    ap.waypoints.from_geojson),
    "GeoJSON feature a number": ("w.json", '{"type":"FeatureCollection","features":[3]}', ap.waypoints.from_geojson),
    "GeoJSON coordinate 1e400": ("w.json", '{"type":"FeatureCollection","features":[{"type":"Feature","geometry":'
                                 '{"type":"Point","coordinates":[1e400,0]}}]}', ap.waypoints.from_geojson),
    "GeoJSON huge int coordinate": ("w.json", '{"type":"FeatureCollection","features":[{"type":"Feature",'
                                    '"geometry":{"type":"Point","coordinates":[' + "9" * 500 + ',0]}}]}',
                                    ap.waypoints.from_geojson),
    "GeoJSON obstacle depth a string": ("o.json", '{"type":"FeatureCollection","features":[{"type":"Feature",'
                                        '"geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1]]]},'
                                        '"properties":{"min_depth":"deep"}}]}', ap.obstacles.zones_from_geojson),
    "GeoJSON obstacle ring of huge ints": ("o.json", '{"type":"FeatureCollection","features":[{"type":"Feature",'
                                           '"geometry":{"type":"Polygon","coordinates":[[[' + "9" * 400 +
                                           ',0],[1,0],[1,1]]]}}]}', ap.obstacles.zones_from_geojson),
    "GeoJSON not UTF-8": ("w.json", b'{"type": "\xff"}', ap.waypoints.from_geojson),
    "TOML deep arrays": ("s.toml", "[scenario]\nseed = " + "[" * 100000 + "]" * 100000 + "\n", ap.Scenario.load),
    "TOML deep inline tables": ("s.toml", "[scenario]\nseed = " + "{a=" * 5000 + "1" + "}" * 5000 + "\n",
                                ap.Scenario.load),
    "TOML integer of 400 digits": ("s.toml", "[scenario]\nbattery_time = 1" + "0" * 400 + "\n", ap.Scenario.load),
    "TOML seed of 400 digits": ("s.toml", "[scenario]\nseed = 1" + "0" * 400 + "\n", ap.Scenario.load),
    "TOML binary": ("s.toml", bytes(range(256)), ap.Scenario.load),
    "TOML file outside its folder": ("s.toml", '[scenario]\nwaypoints = "/etc/passwd"\n',
                                     lambda p: ap.Scenario.load(p).graph()),
    "NetCDF random bytes": ("d.nc", b"CDF\x01" + bytes(range(256)) * 4, ap.currents.from_dataset),
    "NetCDF HDF5 signature only": ("d.nc", b"\x89HDF\r\n\x1a\n" + b"\0" * 64, ap.currents.from_dataset),
}


def _netcdf_cases():
    import xarray as xr

    def ds(nt, ny, nx, values=0.0):
        shape = (nt, ny, nx)
        return xr.Dataset({"u": (("time", "y", "x"), np.full(shape, values)),
                           "v": (("time", "y", "x"), np.full(shape, values))},
                          coords={"time": ("time", np.arange(nt, dtype=float)), "x": np.arange(nx, dtype=float),
                                  "y": np.arange(ny, dtype=float)})

    return {
        "NetCDF time axis of length 0": lambda: ap.currents.from_dataset(ds(0, 2, 2)),
        "NetCDF grid of 0 rows": lambda: ap.currents.from_dataset(ds(1, 0, 2)),
        "NetCDF infinite values": lambda: ap.currents.from_dataset(ds(1, 3, 3, np.inf)),
    }


def _fail(what):
    raise AssertionError(f"got {what!r}")


def _netcdf_all_nan():
    import xarray as xr

    z = np.full((3, 3), np.nan)
    return ap.currents.from_dataset(xr.Dataset({"u": (("y", "x"), z), "v": (("y", "x"), z)},
                                               coords={"x": [0.0, 1.0, 2.0], "y": [0.0, 1.0, 2.0]}))


def _survey_cases():
    from test_survey_patterns import PATTERNS, chain

    def one(pos):
        def run():
            g, n = chain(pos), len(pos)
            length = float(np.sum(np.hypot(*np.diff(pos, axis=0).T)))
            budget = 1.2 * length / V.speed + 1.0
            r = ap.plan_route(g, 0, n - 1, budget, V, cost_model="paper", seed=1)
            return g, r, budget

        return run

    def valid(answer):
        g, r, budget = answer
        assert r.status == "feasible", r.message
        assert ap.check_route(g, r.nodes, r.nodes[0], r.nodes[-1], budget, V, cost_model="paper") == ""

    return {name: (one(pos), valid) for name, pos in PATTERNS.items()}


def _bound_cases():
    from test_malformed_inputs import BOUNDS

    env = {"ap": ap, "A": A, "B": B, "STILL": STILL, "V": V}
    return {what: (lambda call=call: eval(call, env)) for what, call in BOUNDS}


def attacks():
    """(class, name, call, check) for every attack; check None: a clear error is expected."""
    out = [(c, n, make, check) for c, n, make, check in _malformed()]
    # A seed is a 64-bit unsigned integer: 2**31 .. 2**64 - 1 are answered, the rest refused.
    seed_ok = lambda name, v: name.endswith("seed") and 0 <= v < 2**64
    out += [("integers past the C++ types", f"{name} = {v}", (lambda f=f, v=v: lambda t: f(v))(),
             _answered if seed_ok(name, v) else None)
            for name, f in INT_CALLS.items() for v in INTEGERS]
    # ±1e308 is a finite double: an answer (no NaN in it) or a clear error both do.
    out += [("NaN, infinite and past-double numbers", f"{name} = {v!r:.20}", (lambda f=f, v=v: lambda t: f(v))(),
             check or (_no_nan if isinstance(v, float) and np.isfinite(v) else None))
            for name, (f, check) in NUMBER_CALLS.items() for v in NUMBERS]
    out += [("damaged data files", name, (lambda n=n, c=c, r=r: lambda t: r(_write(t, n, c)))(), None)
            for name, (n, c, r) in FILES.items()]
    # Answered: a missing name is the row's number; data all NaN are all land (a plan then says so).
    out += [("damaged data files", "CSV name column short",
             lambda t: ap.waypoints.from_csv(_write(t, "w.csv", "x,y,name\n0,0\n100,0,b\n")),
             lambda w: _answered(w) if w.names == ["0", "b"] else _fail(w.names)),
            ("damaged data files", "NetCDF all NaN (all land)",
             lambda t: ap.plan_local_path([0.5, 0.5, 0], [1.5, 1.5, 0], _netcdf_all_nan(), V),
             lambda leg: _answered(leg) if leg.status == "unreachable" and leg.message else _fail(leg.status))]
    out += [("damaged data files", name, (lambda f=f: lambda t: f())(), None) for name, f in _netcdf_cases().items()]
    out += [("survey patterns", name, (lambda f=f: lambda t: f())(), check)
            for name, (f, check) in _survey_cases().items()]
    out += [("size bounds", name, (lambda f=f: lambda t: f())(), None) for name, f in _bound_cases().items()]
    out += [("Dask schedulers", f"scheduler = {s!r}",
             (lambda s=s: lambda t: ap.experiment.batch(ap.Scenario(n_nodes=10), 1, Path(t) / "b", scheduler=s))(),
             None) for s in ("nonsense", "tcp://127.0.0.1:1", "tcp://127.0.0.1:99999", "tcp://no.such.invalid:1")]
    return out


def _one(make, check, pipe):
    with tempfile.TemporaryDirectory() as tmp:
        try:
            answer = make(tmp)
        except (ValueError, ap.AuvplanError) as e:
            pipe.send(("clear" if check is None or str(e) else "wrong", f"{type(e).__name__}: {e}"[:200]))
            return
        except BaseException as e:  # noqa: BLE001 - an escaped exception is what is being counted
            pipe.send(("escaped", "".join(traceback.format_exception_only(type(e), e)).strip()[:200]))
            return
        if check is None:
            pipe.send(("wrong", f"answered {answer!r:.100} where an error was expected"))
            return
        try:
            check(answer)
        except AssertionError as e:
            pipe.send(("wrong", f"answer failed its check: {e}"[:200]))
            return
        pipe.send(("clear", "answered, check passed"))


def run(timeout: float = 60.0):
    ctx = multiprocessing.get_context("fork")
    results = []
    for cls, name, make, check in attacks():
        receive, send = ctx.Pipe(duplex=False)
        p = ctx.Process(target=_one, args=(make, check, send))
        p.start()
        send.close()
        p.join(timeout)
        if p.is_alive():
            p.kill()
            p.join()
            outcome = ("hang", f"no answer in {timeout:.0f} s")
        elif receive.poll():
            outcome = receive.recv()
        else:
            outcome = ("crash", f"exit code {p.exitcode}")
        receive.close()
        results.append((cls, name, *outcome))
    return results


def table(results) -> str:
    kinds = ["clear", "escaped", "crash", "hang", "wrong"]
    by_class = {}
    for cls, _, kind, _ in results:
        by_class.setdefault(cls, Counter())[kind] += 1
    lines = ["| class | tried | clear error or checked answer | escaped | crash | hang | wrong |",
             "|---|---|---|---|---|---|---|"]
    classes = sorted({c for c in by_class if not c.startswith("malformed")}) + ["malformed inputs"]
    merged = Counter()
    for cls, counts in by_class.items():
        if cls.startswith("malformed"):
            merged.update(counts)
    rows = {**{c: by_class[c] for c in classes if c in by_class}, "malformed inputs (docs/malformed_inputs.md)": merged}
    rows.pop("malformed inputs", None)
    total = Counter()
    for cls, counts in rows.items():
        total.update(counts)
        lines.append(f"| {cls} | {sum(counts.values())} | " + " | ".join(str(counts[k]) for k in kinds) + " |")
    lines.append(f"| **all** | **{sum(total.values())}** | " + " | ".join(f"**{total[k]}**" for k in kinds) + " |")
    bad = [f"- {cls} / {name}: {kind}: {detail}" for cls, name, kind, detail in results if kind != "clear"]
    return "\n".join(lines) + ("\n\nNot clear:\n" + "\n".join(bad) if bad else "") + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, help="also write the table to this Markdown file")
    args = parser.parse_args()
    text = table(run())
    print(text)
    if args.out:
        args.out.write_text("# Hostile inputs by class\n\n`python benchmarks/attacks.py --out "
                            "benchmarks/results/attacks.md`\n\n" + text)


if __name__ == "__main__":
    main()
