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
