import json

import pytest

import auvplan as ap
from auvplan.experiment import batch


def small_scenario():
    s = ap.Scenario.paper(10)
    s.n_nodes = 20  # short missions: these tests are about the batch machinery
    s.battery_time = 3000.0
    return s


def lines(path):
    return [json.loads(line) for line in path.read_text().splitlines()]


def test_batch_in_processes_matches_one_by_one(tmp_path):
    s = small_scenario()
    alone = batch(s, 3, tmp_path / "alone", workers=1, progress=False)
    parallel = batch(s, 3, tmp_path / "parallel", workers=2, progress=False)
    assert [m["seed"] for m in parallel["missions"]] == [10, 11, 12]
    for a, b in zip(alone["missions"], parallel["missions"]):
        assert a["visited"] == b["visited"] and a["reroutes"] == b["reroutes"]  # same seed, same mission
    assert sorted(e["mission"] for e in lines(tmp_path / "parallel" / "missions.jsonl")) == [0, 1, 2]


def test_killed_batch_resumes_without_loss_or_repeat(tmp_path):
    s = small_scenario()
    out = tmp_path / "b"
    batch(s, 2, out, progress=False)
    log = out / "missions.jsonl"
    # A kill in the middle of writing the third mission leaves a torn line.
    with log.open("a") as f:
        f.write('{"mission": 2, "seed": 12, "vis')
    data = batch(s, 4, out, progress=False)
    entries = lines(log)
    assert sorted(e["mission"] for e in entries) == [0, 1, 2, 3]  # each exactly once
    assert [m["seed"] for m in data["missions"]] == [10, 11, 12, 13]
    assert json.loads((out / "summary.json").read_text())["missions"] == data["missions"]


def test_batch_on_a_dask_cluster(tmp_path):
    import distributed  # the batch extra; make test installs it
    s = small_scenario()
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        data = batch(s, 2, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False)
    here = batch(s, 2, tmp_path / "here", progress=False)
    assert [m["visited"] for m in data["missions"]] == [m["visited"] for m in here["missions"]]


def test_batch_command_and_bad_input(tmp_path):
    import subprocess
    import sys

    toml = tmp_path / "s.toml"
    small_scenario().save(toml)
    r = subprocess.run([sys.executable, "-m", "auvplan", "batch", str(toml), "--missions", "2", "--out",
                        str(tmp_path / "cli"), "--no-progress"], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    assert len(lines(tmp_path / "cli" / "missions.jsonl")) == 2
    with pytest.raises(ValueError, match="missions"):
        batch(small_scenario(), 0, tmp_path / "x")
    with pytest.raises(ValueError, match="workers"):
        batch(small_scenario(), 1, tmp_path / "x", workers=0)
