"""Fuzzing the scenario parser (hypothesis-driven): whatever the text, Scenario.from_toml / load
return a valid scenario or raise ValueError naming what is wrong; nothing else escapes.

The number of examples is bounded (CI runs the fixed sequence, see conftest.py); raise it with
AUVPLAN_FUZZ_EXAMPLES=100000 for a longer session."""

import dataclasses
import math
import os

import numpy as np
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


# -- the current data loader ----------------------------------------------------------------------
xr = pytest.importorskip("xarray")

DIMS = ["time", "depth", "lat", "lon", "latitude", "longitude", "x", "y", "xi_u", "eta_u", "xi_v", "eta_v",
        "s_rho", "band"]
NAMES = ["uo", "vo", "u", "v", "water_u", "water_v", "temp"]
numbers = st.floats(allow_nan=True, allow_infinity=True, width=32)


@st.composite
def datasets(draw):
    sizes = {d: draw(st.integers(1, 4)) for d in DIMS}
    variables = {}
    for name in draw(st.lists(st.sampled_from(NAMES), min_size=1, max_size=4, unique=True)):
        dims = draw(st.lists(st.sampled_from(DIMS), min_size=1, max_size=4, unique=True))
        shape = tuple(sizes[d] for d in dims)
        values = np.array(draw(st.lists(numbers, min_size=int(np.prod(shape)), max_size=int(np.prod(shape)))),
                          dtype=np.float32).reshape(shape)
        variables[name] = (dims, values)
    coords = {}
    for d in draw(st.lists(st.sampled_from(DIMS), max_size=6, unique=True)):
        if any(d in dims for dims, _ in variables.values()):
            coords[d] = (d, np.array(draw(st.lists(numbers, min_size=sizes[d], max_size=sizes[d])), float),
                         draw(st.sampled_from([{}, {"units": "km"}, {"units": "degrees_east"}, {"positive": "up"},
                                               {"units": "furlongs"}])))
    for extra in draw(st.lists(st.sampled_from(["angle", "x_rho", "y_rho", "lon_rho", "lat_rho"]), max_size=3,
                               unique=True)):
        variables[extra] = (("eta_rho", "xi_rho"), np.full((3, 3), draw(numbers), np.float32))
    try:
        return xr.Dataset(variables, coords=coords)
    except ValueError:  # xarray itself refuses some combinations (conflicting sizes): not our input
        return xr.Dataset()


@FUZZ
@given(datasets(), st.sampled_from([None, (44.0, -4.0)]))
def test_any_dataset(ds, origin):
    try:
        field = ap.currents.from_dataset(ds, origin=origin)
    except ValueError as e:
        assert str(e)
        return
    assert isinstance(field, (ap.GridCurrentField, ap.CurvilinearCurrentField))


@FUZZ
@given(st.binary(max_size=400), st.sampled_from([b"", b"CDF\x01", b"CDF\x02", b"\x89HDF\r\n\x1a\n"]))
def test_any_data_file(tmp_path_factory, data, magic):
    path = tmp_path_factory.mktemp("fuzz") / "data.nc"
    path.write_bytes(magic + data)
    try:
        ap.currents.from_dataset(path)
    except ValueError as e:
        assert str(e)


@st.composite
def near_valid_datasets(draw):
    """A velocity pair on a plausible grid, with anything wrong in the details: axes out of order or
    repeated, NaN and infinite values, odd units, axes of one point."""
    horizontal = draw(st.sampled_from([("lat", "lon"), ("latitude", "longitude"), ("y", "x")]))
    lead = draw(st.lists(st.sampled_from(["time", "depth"]), max_size=2, unique=True))
    dims = draw(st.permutations(list(lead) + list(horizontal)))
    sizes = {d: draw(st.integers(1, 5)) for d in dims}
    shape = tuple(sizes[d] for d in dims)
    n = int(np.prod(shape))
    values = lambda: np.array(draw(st.lists(st.one_of(st.floats(-3, 3), numbers), min_size=n, max_size=n)),
                              np.float32).reshape(shape)
    axis = lambda d: np.array(draw(st.one_of(
        st.lists(st.floats(-400, 400), min_size=sizes[d], max_size=sizes[d]),
        st.lists(numbers, min_size=sizes[d], max_size=sizes[d]),
        st.just(list(np.linspace(-10.0, 10.0, sizes[d]))))), float)
    coords = {}
    for d in dims:
        if d == "time" and draw(st.booleans()):
            coords[d] = (d, np.datetime64("2024-01-01") + np.arange(sizes[d]) * np.timedelta64(
                draw(st.integers(-3, 3)), "h"))
        else:
            coords[d] = (d, axis(d), draw(st.sampled_from([{}, {"units": "km"}, {"positive": "up"},
                                                           {"units": "parsecs"}])))
    ds = xr.Dataset({"uo": (dims, values()), "vo": (dims, values())}, coords=coords)
    return ds


@FUZZ
@given(near_valid_datasets(), st.sampled_from([None, (44.0, -4.0), (89.9, 179.9)]),
       st.sampled_from([None, 5000.0, 1e-3]))
def test_any_plausible_grid(ds, origin, resolution):
    try:
        field = ap.currents.from_dataset(ds, origin=origin, resolution=resolution)
    except ValueError as e:
        assert str(e)
        return
    assert isinstance(field, (ap.GridCurrentField, ap.CurvilinearCurrentField))
    if isinstance(field, ap.GridCurrentField):
        assert np.all(np.diff(field.x) > 0) and np.all(np.diff(field.y) > 0)
    else:
        assert np.all(np.isfinite(field.px)) and np.all(np.isfinite(field.py))
