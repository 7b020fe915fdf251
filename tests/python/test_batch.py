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


def test_a_batch_folder_holds_one_batch(tmp_path):
    s = small_scenario()
    batch(s, 2, tmp_path, progress=False)
    manifest = json.loads((tmp_path / "batch.json").read_text())
    assert manifest["first_seed"] == 10 and "n_nodes = 20" in manifest["scenario"]
    # The same scenario resumes (and extends); another one is refused, nothing mixed.
    assert len(batch(s, 3, tmp_path, progress=False)["missions"]) == 3
    other = small_scenario()
    other.seed = 11
    with pytest.raises(ValueError, match="another scenario"):
        batch(other, 3, tmp_path, progress=False)
    assert sorted(e["mission"] for e in lines(tmp_path / "missions.jsonl")) == [0, 1, 2]
    # A log with no manifest cannot say what it holds.
    bare = tmp_path / "bare"
    bare.mkdir()
    (bare / "missions.jsonl").write_text((tmp_path / "missions.jsonl").read_text())
    with pytest.raises(ValueError, match="no batch.json"):
        batch(s, 3, bare, progress=False)


def test_a_second_batch_into_a_busy_folder_is_refused(tmp_path):
    import fcntl

    s = small_scenario()
    batch(s, 1, tmp_path, progress=False)
    with open(tmp_path / ".batch.lock", "a+") as f:  # another batch holds the folder
        fcntl.flock(f.fileno(), fcntl.LOCK_EX)
        with pytest.raises(ValueError, match="another batch"):
            batch(s, 2, tmp_path, progress=False)
    assert len(batch(s, 2, tmp_path, progress=False)["missions"]) == 2  # free again


def _start_batch(tmp_path, workers):
    import subprocess
    import sys

    scenario = tmp_path / "s.toml"
    s = ap.Scenario.paper(3)
    s.n_nodes = 25
    s.battery_time = 4000.0
    s.save(scenario)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "auvplan", "batch", str(scenario), "--missions", "40", "--workers", str(workers),
           "--out", str(out), "--no-progress"]
    return subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True), out


def _wait_for_records(out, n):
    import time

    while not ((out / "missions.jsonl").exists() and len(lines(out / "missions.jsonl")) >= n):
        time.sleep(0.05)


def test_ctrl_c_stops_a_batch_cleanly_with_every_finished_mission_kept(tmp_path):
    import signal

    proc, out = _start_batch(tmp_path, workers=2)
    _wait_for_records(out, 2)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130
    assert "Traceback" not in err and "run the same command again" in err
    entries = lines(out / "missions.jsonl")
    assert len({e["mission"] for e in entries}) == len(entries)  # nothing twice, the log parses
    assert 2 <= len(entries) < 40


def test_a_ctrl_c_while_a_mission_is_logged_records_it_once(tmp_path, monkeypatch):
    # The Ctrl-C lands inside the log's fsync, after the line is written: the interrupt handling,
    # which records the finished missions, must not write that one again.
    import os as _os
    import signal

    from auvplan.experiment import BatchInterrupted

    s = ap.Scenario.paper(3)
    s.n_nodes = 25
    s.battery_time = 4000.0
    real_fsync = _os.fsync
    sent = []

    def fsync_then_ctrl_c(fd):
        real_fsync(fd)
        if not sent and _os.readlink(f"/proc/self/fd/{fd}").endswith("missions.jsonl"):
            sent.append(True)
            _os.kill(_os.getpid(), signal.SIGINT)

    monkeypatch.setattr(_os, "fsync", fsync_then_ctrl_c)
    with pytest.raises(BatchInterrupted):
        batch(s, 6, tmp_path, workers=2, progress=False)
    entries = lines(tmp_path / "missions.jsonl")
    assert sent and entries
    assert len({e["mission"] for e in entries}) == len(entries)


def test_workers_die_with_a_killed_batch(tmp_path):
    import signal
    import subprocess
    import time
    from pathlib import Path

    proc, out = _start_batch(tmp_path, workers=2)
    _wait_for_records(out, 1)
    children = [int(p) for p in subprocess.run(["pgrep", "-P", str(proc.pid)], capture_output=True,
                                                   text=True).stdout.split()]
    assert children

    def running(pid):
        try:
            return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
        except OSError:
            return False

    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    proc.stderr.close()
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and any(running(c) for c in children):
        time.sleep(0.1)
    assert not [c for c in children if running(c)]
    for line in (out / "missions.jsonl").read_text().splitlines()[:-1]:
        json.loads(line)  # every complete line parses (the last may be torn)


def test_saving_a_scenario_that_fails_half_way_leaves_the_old_file(tmp_path, monkeypatch):
    import os as _os

    path = tmp_path / "s.toml"
    ap.Scenario.paper(1).save(path)
    before = path.read_text()

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(_os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        ap.Scenario.paper(2).save(path)
    assert path.read_text() == before
    assert [p.name for p in tmp_path.iterdir()] == ["s.toml"]  # no temporary left behind


KILLS = 50


def test_fifty_kills_at_random_moments_lose_nothing_and_record_nothing_twice(tmp_path):
    # `auvplan batch` killed with SIGKILL 50 times at seeded random moments (during start-up, the
    # tidying rewrite of the log, flying, recording; every other run with two worker processes;
    # before every fifth run a torn last line is planted, as a kill inside the kernel's write would
    # leave it, so that the rewrite runs and can be hit). After each kill every complete line of
    # the log is a JSON record and no mission is there twice; the finished batch holds every mission
    # once, each the mission an uninterrupted batch flies.
    import random
    import subprocess
    import sys
    import time

    toml = tmp_path / "k.toml"
    toml.write_text("[scenario]\nn_nodes = 12\nseed = 5\npolicy = \"paper\"\n")  # quick missions: kills land mid-batch
    n = 200
    reference = batch(ap.Scenario.load(toml), n, tmp_path / "ref", workers=2, progress=False)["missions"]
    out, rng = tmp_path / "b", random.Random(13)
    log = out / "missions.jsonl"
    command = [sys.executable, "-m", "auvplan", "batch", str(toml), "--missions", str(n), "--out", str(out),
               "--no-progress"]
    recorded = []
    for k in range(KILLS):
        if k % 5 == 4 and log.exists():
            with log.open("a") as f:
                f.write('{"mission": 99999, "vis')
        proc = subprocess.Popen(command + (["--workers", "2"] if k % 2 else []), stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        time.sleep(rng.uniform(0.0, 1.0))
        proc.kill()
        proc.wait()
        if not log.exists():
            continue
        text = log.read_text()
        complete = text.splitlines() if text.endswith("\n") else text.splitlines()[:-1]
        missions = [json.loads(line)["mission"] for line in complete]  # every complete line parses
        assert len(missions) == len(set(missions)), f"kill {k}: a mission recorded twice"
        recorded.append(len(missions))
    assert recorded and recorded[-1] < n  # the kills did interrupt the batch
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    entries = lines(log)
    assert sorted(e["mission"] for e in entries) == list(range(n))
    for e in entries:
        r = reference[e["mission"]]
        assert (e["visited"], e["status"], e["route_time"], e["seed"]) == (r["visited"], r["status"], r["route_time"],
                                                                           r["seed"])
