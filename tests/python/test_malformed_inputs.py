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


# Every size bound documented in docs/hardening.md, each hit once: (what, call).
BOUNDS = [
    ("OperatingGraph.random n_nodes", "ap.OperatingGraph.random(10**7)"),
    ("control_points", "ap.plan_local_path(A, B, STILL, V, control_points=10**6)"),
    ("samples", "ap.plan_local_path(A, B, STILL, V, samples=10**8)"),
    ("output_samples", "ap.plan_local_path(A, B, STILL, V, output_samples=10**9)"),
    ("grid_cells", "ap.reference_path(A, B, STILL, 2.0, grid_cells=10**6)"),
    ("samples_per_move", "ap.reference_path(A, B, STILL, 2.0, samples_per_move=10**6)"),
    ("population", "ap.minimize(lambda x: 0.0, [[0, 1]], population=10**9)"),
    ("scenario n_nodes", "ap.Scenario.from_toml('[scenario]\\nn_nodes = 10000000\\n')"),
    ("scenario grid", "ap.Scenario.from_toml('[scenario]\\ngrid = 100000\\n')"),
    ("scenario n_vortices", "ap.Scenario.from_toml('[scenario]\\nn_vortices = 10000000\\n')"),
    ("scenario k_nearest", "ap.Scenario.from_toml('[scenario]\\nk_nearest = 10000000\\n')"),
]


def test_every_size_bound_refuses_before_allocating():
    # Each bound is checked before memory is taken: in a fresh process, hitting every bound in turn
    # raises its ValueError and grows the peak memory by far less than 200 MB (measured, not timed).
    import subprocess
    import sys

    code = "\n".join([
        "import resource, auvplan as ap",
        "A, B, STILL, V = [0, 0, 10], [1000, 0, 10], ap.UniformCurrentField(0, 0), ap.Vehicle.paper()",
        "before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss",
        *[f"try:\n    {call}\n    raise SystemExit({what!r} + ': no error')\nexcept ValueError:\n    pass"
          for what, call in BOUNDS],
        "print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before)",
    ])
    grown_kb = int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
    assert grown_kb < 200 * 1024
