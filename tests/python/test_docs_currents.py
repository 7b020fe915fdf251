"""docs/currents.md's mission example and scenario file run as written, on fixture files of the
names they use."""

import re
from pathlib import Path

import pytest

pytest.importorskip("xarray")

from auvplan.cli import main  # noqa: E402
from test_currents import copernicus  # noqa: E402
from test_scenario_files import WAYPOINTS  # noqa: E402

DOC = (Path(__file__).resolve().parents[2] / "docs" / "currents.md").read_text()


def block(language, after):
    section = DOC[DOC.index(after):]
    return re.search(rf"```{language}\n(.*?)```", section, flags=re.S).group(1)


@pytest.fixture
def data_dir(tmp_path, monkeypatch):
    copernicus(tmp_path, land=False)  # cmems.nc
    (tmp_path / "waypoints.csv").write_text(WAYPOINTS)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_the_python_mission_example_runs(data_dir, capsys):
    exec(compile(block("python", "## A mission on a Copernicus-style"), "docs/currents.md", "exec"), {})
    assert capsys.readouterr().out.startswith("completed")
    assert (data_dir / "mission.geojson").is_file() and (data_dir / "legs.csv").is_file()


def test_the_scenario_file_example_runs(data_dir):
    (data_dir / "mission.toml").write_text(block("toml", "## A mission on a Copernicus-style"))
    assert main(["mission", "mission.toml", "--out", "run1"]) == 0
    assert {p.name for p in (data_dir / "run1").iterdir()} == {"report.json", "legs.csv", "mission.geojson"}
