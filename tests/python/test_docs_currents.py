"""docs/currents.md's examples run as written on the real data shipped in data/ocean/, from the
checkout's top folder."""

import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("xarray")

import auvplan as ap  # noqa: E402
from auvplan.cli import main  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
DOC = (ROOT / "docs" / "currents.md").read_text()


def block(language, after):
    section = DOC[DOC.index(after):]
    return re.search(rf"```{language}\n(.*?)```", section, flags=re.S).group(1)


@pytest.fixture
def at_root(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    return tmp_path


def test_the_reading_example_runs(at_root):
    exec(compile(block("python", "## Reading a current file"), "docs/currents.md", "exec"), {})


def test_the_python_mission_example_runs(at_root, capsys, monkeypatch):
    code = block("python", "## A mission on real data").replace('path="', f'path="{at_root}/')
    exec(compile(code, "docs/currents.md", "exec"), {})
    out = capsys.readouterr().out
    assert out.startswith("completed")
    assert (at_root / "mission.geojson").is_file() and (at_root / "legs.csv").is_file()


def test_the_scenario_file_in_the_docs_is_the_shipped_one_and_flies(at_root):
    assert block("toml", "## A mission on real data") == (ROOT / "data" / "ocean" / "wa_mission.toml").read_text()
    out = at_root / "run1"
    assert main(["mission", str(ROOT / "data" / "ocean" / "wa_mission.toml"), "--out", str(out)]) == 0
    assert {p.name for p in out.iterdir()} == {"report.json", "legs.csv", "mission.geojson"}


def test_the_waypoints_are_at_sea_and_the_mission_never_touches_land():
    field = ap.currents.from_dataset(ROOT / "data" / "ocean" / "gridded_current.nc", origin=(48.0, -125.0))
    wp = ap.waypoints.from_csv(ROOT / "data" / "ocean" / "wa_waypoints.csv", origin=(48.0, -125.0))
    assert np.all(np.isfinite(field.sample(wp.graph.positions)))
    report = ap.MissionSupervisor(wp.graph, field, ap.Vehicle.paper(), 86400.0, wp.index("A"),
                                  wp.index("H")).run(field)
    assert report.status == "completed"
    for leg in report.legs:  # every flown sample in water at the time it was flown
        assert np.all(np.isfinite(field.sample(leg.path, t=leg.start_time)))
