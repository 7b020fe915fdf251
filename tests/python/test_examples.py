"""The Python examples run."""

import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_compare_solvers_runs():
    r = subprocess.run([sys.executable, str(EXAMPLES / "compare_solvers.py")], capture_output=True, text=True,
                       check=False)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[1].startswith("foa") and lines[-1].startswith("straight leg time")
