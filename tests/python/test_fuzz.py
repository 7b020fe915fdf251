"""Fuzzing the scenario parser (hypothesis-driven): whatever the text, Scenario.from_toml / load
return a valid scenario or raise ValueError naming what is wrong; nothing else escapes.

The number of examples is bounded (CI runs the fixed sequence, see conftest.py); raise it with
AUVPLAN_FUZZ_EXAMPLES=100000 for a longer session."""

import dataclasses
import math
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import auvplan as ap

EXAMPLES = int(os.environ.get("AUVPLAN_FUZZ_EXAMPLES", "300"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, suppress_health_check=[HealthCheck.too_slow])
FIELDS = [f.name for f in dataclasses.fields(ap.Scenario)]

toml_values = st.one_of(
    st.integers(-(2**70), 2**70).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(lambda x: repr(x).replace("inf", "inf").lower()),
    st.sampled_from(["nan", "inf", "-inf", "+inf", "true", "false", "[]", "[1, 2]", "{}", "0x10", "1e400", "-0.0",
                     '"paper"', '"reserve"', '""', '"\\u0000"', "1979-05-27", "'''x'''"]),
    st.text(max_size=20).map(lambda t: '"' + t.replace("\\", "\\\\").replace('"', '\\"') + '"'),
)


def parse(text):
    try:
        s = ap.Scenario.from_toml(text)
    except ValueError as e:
        assert str(e), "an error must say what is wrong"
        return None
    s.validate()  # what parsed is valid
    assert ap.Scenario.from_toml(s.to_toml()) == s  # and round-trips
    return s


@FUZZ
@given(st.text(max_size=400))
def test_any_text(text):
    parse(text)


@FUZZ
@given(st.lists(st.tuples(st.sampled_from(FIELDS + ["bogus", "seed.x", "n nodes"]), toml_values), max_size=8),
       st.booleans())
def test_scenario_tables_with_any_values(items, with_header):
    lines = (["[scenario]"] if with_header else []) + [f"{k} = {v}" for k, v in items]
    s = parse("\n".join(lines) + "\n")
    if s is not None:
        for name in ("battery_time", "extent_x", "speed_knots"):
            assert math.isfinite(getattr(s, name)) and getattr(s, name) > 0


@FUZZ
@given(st.binary(max_size=300))
def test_any_file(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("fuzz") / "scenario.toml"
    path.write_bytes(data)
    try:
        ap.Scenario.load(path)
    except ValueError as e:
        assert str(e)


@pytest.mark.parametrize("text, name", [
    ("[scenario]\nn_nodes = 100000000000\n", "n_nodes"),
    ("[scenario]\ngrid = 1000000\n", "grid"),
    ("[scenario]\nn_vortices = -1\n", "n_vortices"),
    ("[scenario]\nk_nearest = 0\n", "k_nearest"),
    ("[scenario]\nseed = -3\n", "seed"),
])
def test_sizes_that_would_exhaust_the_machine_are_refused(text, name):
    with pytest.raises(ValueError, match=name):
        ap.Scenario.from_toml(text)
