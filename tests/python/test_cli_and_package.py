import subprocess
import sys
from importlib import resources

import pytest

import auvplan as ap


def run(*args):
    return subprocess.run([sys.executable, "-m", "auvplan", *args], capture_output=True, text=True, check=False)


def test_version_and_help():
    r = run("--version")
    assert r.returncode == 0 and r.stdout.strip() == f"auvplan {ap.__version__}"
    r = run("--help")
    assert r.returncode == 0 and "usage: auvplan" in r.stdout
    r = run("solvers")
    lines = r.stdout.splitlines()
    assert r.returncode == 0 and lines[0].split() == ["solver", "planners", "that", "accept", "it"]
    assert lines[1].split() == ["foa+ls", "route"]  # the route planner's default, which only it takes
    assert lines[2].split() == ["foa", "route,", "local_path,", "minimize"]
    assert len(lines) == 1 + len(ap.solver_registry())
    assert run("frobnicate").returncode == 2


def test_typing_files_ship():
    files = resources.files("auvplan")
    assert (files / "py.typed").is_file()
    assert (files / "_core.pyi").is_file()


def test_all_is_complete():
    for name in ap.__all__:
        assert hasattr(ap, name), name


def test_stubs_cover_every_public_core_name():
    import re

    stubs = (resources.files("auvplan") / "_core.pyi").read_text()
    declared = set(re.findall(r"^(?:class|def) (\w+)", stubs, flags=re.M))
    for name in ap.__all__:
        obj = getattr(ap, name)
        if getattr(obj, "__module__", "") == "auvplan._core" and name != "__version__":
            assert name in declared, f"{name} is missing from _core.pyi"


def test_bad_inputs_never_crash_the_interpreter():
    # A battery of bad calls in a fresh interpreter: each must raise a Python exception.
    code = r'''
import numpy as np, auvplan as ap
bad = [
    lambda: ap.evaluate_path(np.zeros((0, 3)), ap.UniformCurrentField(0, 0), ap.Vehicle()),
    lambda: ap.evaluate_path(np.ones((5, 3)) * np.arange(5)[:, None], None, ap.Vehicle()),
    lambda: ap.GridCurrentField([], [], [], []),
    lambda: ap.GridCurrentField([0, 1], [0, 1], np.zeros((0, 0)), np.zeros((0, 0))),
    lambda: ap.OperatingGraph(np.zeros((0, 3)), []),
    lambda: ap.OperatingGraph(np.zeros((2, 3)), [[0, 2**40]]),
    lambda: ap.BSpline(np.zeros((0, 3))),
    lambda: ap.minimize("sphere", np.zeros((0, 2))),
    lambda: ap.minimize("sphere", [[0, 1]], iterations=-1),
    lambda: ap.LambVortexField(np.zeros((0, 2)), [], []).velocity(np.zeros((0, 2))),
    lambda: ap.LambVortexField.random(2**40),
    lambda: ap.plan_local_path([0, 0, 0], [1, 0, 0], None, ap.Vehicle()),
    lambda: ap.plan_local_path([0, 0, 0], [np.inf, 0, 0], ap.UniformCurrentField(0, 0), ap.Vehicle()),
    lambda: ap.plan_local_path([0, 0, 0], [1, 0, 0], ap.UniformCurrentField(0, 0), ap.Vehicle(), initial_path=np.zeros((3, 3))),
    lambda: ap.LocalPathProblem([0, 0, 0], [1, 0, 0], ap.UniformCurrentField(0, 0), ap.Vehicle()).evaluate([1.0]),
    lambda: ap.LocalPathProblem([0, 0, 0], [1, 0, 0], ap.UniformCurrentField(0, 0), ap.Vehicle()).fit(np.zeros((1, 3))),
]
for f in bad:
    try:
        f()
    except (ValueError, TypeError, ap.AuvplanError):
        pass
print("survived")
'''
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "survived"


def test_mission_command(tmp_path):
    import json

    out = tmp_path / "one"
    r = run("mission", "--seed", "1", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "completed" in r.stdout and "from" in r.stdout.splitlines()[0]
    report = json.loads((out / "report.json").read_text())
    assert report["status"] == "completed" and report["visited"][0] == report["first_route"][0]
    assert report["remaining_time"] >= 0 and len(report["legs"]) == len(report["visited"]) - 1
    again = run("mission", "--seed", "1", "--out", str(out))
    assert again.returncode == 2 and "exists" in again.stderr  # never overwrites silently
    toml = tmp_path / "s.toml"
    toml.write_text("[scenario]\nseed = 4\nbattery_time = 10.0\n")
    tiny = run("mission", str(toml))
    assert tiny.returncode == 1 and "infeasible_start" in tiny.stdout
    bad = run("mission", str(tmp_path / "missing.toml"))
    assert bad.returncode == 2 and "no such file" in bad.stderr
    assert run("mission", "--help").returncode == 0


def test_seed_means_the_same_with_and_without_a_scenario_file(tmp_path):
    import json

    saved = tmp_path / "paper3.toml"
    ap.Scenario.paper(3).save(saved)
    runs = {"flag": ["--seed", "3"], "file": [str(saved)], "file and flag": [str(saved), "--seed", "3"]}
    reports = {}
    for name, args in runs.items():
        r = run("mission", *args, "--out", str(tmp_path / name.replace(" ", "_")))
        assert r.returncode == 0, r.stderr
        reports[name] = json.loads((tmp_path / name.replace(" ", "_") / "report.json").read_text())
    assert reports["flag"]["visited"] == reports["file"]["visited"] == reports["file and flag"]["visited"]
    assert reports["flag"]["route_time"] == reports["file"]["route_time"]
    other = run("mission", str(saved), "--seed", "4", "--out", str(tmp_path / "four"))
    assert other.returncode == 0, other.stderr
    assert json.loads((tmp_path / "four" / "report.json").read_text())["visited"] != reports["file"]["visited"]


def test_an_out_that_is_a_file_is_refused_before_the_mission_flies(tmp_path):
    taken = tmp_path / "taken"
    taken.write_text("mine")
    r = run("mission", "--out", str(taken))
    assert r.returncode == 2 and "is a file" in r.stderr and r.stdout == ""  # no leg table: nothing flown
    assert taken.read_text() == "mine"


def test_reproduce_command(tmp_path):
    import csv
    import json

    out = tmp_path / "paper"
    r = run("reproduce", "--missions", "3", "--seed", "5", "--out", str(out), "--no-progress")
    assert r.returncode == 0, r.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert [m["seed"] for m in summary["missions"]] == [5, 6, 7]
    for m in summary["missions"]:
        assert set(m) == {"seed", "visited", "reroutes", "route_time", "battery_time", "remaining_time",
                          "route_compute_time", "path_compute_time", "status"}
        assert m["battery_time"] == 7200.0
        if m["status"] == "completed":
            assert 0 <= m["remaining_time"] and m["route_time"] <= 7200.0
    with (out / "missions.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 3 and "route_time_s" in rows[0] and "remaining_time_s" in rows[0]  # units in headers
    with (out / "visits.csv").open() as f:
        visits = list(csv.DictReader(f))
    for m in summary["missions"]:  # one row per visit, where a list was packed into a cell
        assert [int(v["node"]) for v in visits if int(v["seed"]) == m["seed"]] == m["visited"]
    report_md = (out / "report.md").read_text()
    assert "## Files" in report_md and "- `visits.csv`:" in report_md
    for n in range(2, 8):
        assert f"*Fig. {n}:" in report_md  # a caption per figure
    for name in ["report.md", "fig2_paths.png", "fig3_convergence.png", "fig4_compute.png", "fig5_leg_times.png",
                 "fig6_reroutes.png", "fig7_mission_time.png"]:
        assert (out / name).stat().st_size > 100, name
    again = run("reproduce", "--missions", "1", "--out", str(out))
    assert again.returncode == 2 and "not empty" in again.stderr  # never overwrites silently
    assert run("reproduce", "--help").returncode == 0


def test_the_cli_reports_every_error_in_one_line_and_a_status(tmp_path, capsys):
    from auvplan.cli import main

    deep = tmp_path / "deep.toml"
    deep.write_text("[scenario]\nseed = " + "[" * 50000 + "]" * 50000 + "\n")
    assert main(["mission", str(deep)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("auvplan mission: ") and "Traceback" not in err and err.count("\n") == 1
    assert "nested too deeply" in err
    with pytest.raises(ValueError, match="nested too deeply"):  # --debug: the traceback, for a bug report
        main(["--debug", "mission", str(deep)])
