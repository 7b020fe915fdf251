"""Every row of docs/malformed_inputs.md: the input gets the error (or the answer) the table says,
and the table and the cases agree row for row."""

import re
from pathlib import Path

import pytest

pytest.importorskip("xarray")

from malformed_cases import CASES  # noqa: E402

DOC = Path(__file__).resolve().parents[2] / "docs" / "malformed_inputs.md"


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_malformed_input(tmp_path, case):
    _, _, make, gets = case
    if callable(gets):
        gets(make(tmp_path))
    else:
        with pytest.raises(ValueError, match=gets):
            make(tmp_path)


def test_the_table_lists_every_case():
    rows = re.findall(r"^\| (M\d\d) \| (.+?) \|", DOC.read_text(), flags=re.M)
    assert [r[0] for r in rows] == [c[0] for c in CASES]
    assert [r[1] for r in rows] == [c[1] for c in CASES]
    assert len(rows) >= 30


def test_the_size_bounds_refuse_before_allocating():
    # Each bound is checked before memory is taken: the refusals together stay far below 200 MB
    # of peak memory in a fresh process (measured, not timed).
    import subprocess
    import sys

    code = (
        "import resource, auvplan as ap\n"
        "before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
        "calls = [lambda: ap.OperatingGraph.random(10**7),\n"
        "         lambda: ap.plan_local_path([0, 0, 10], [1000, 0, 10], ap.UniformCurrentField(0, 0),\n"
        "                                    ap.Vehicle.paper(), control_points=10**6),\n"
        "         lambda: ap.reference_path([0, 0, 10], [1000, 0, 10], ap.UniformCurrentField(0, 0), 2.0,\n"
        "                                   grid_cells=10**6),\n"
        "         lambda: ap.minimize(lambda x: 0.0, [[0, 1]], population=10**9)]\n"
        "for call in calls:\n"
        "    try:\n"
        "        call()\n"
        "        raise SystemExit('no error')\n"
        "    except ValueError:\n"
        "        pass\n"
        "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before)\n"
    )
    grown_kb = int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
    assert grown_kb < 200 * 1024
