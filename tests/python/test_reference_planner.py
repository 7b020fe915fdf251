import math

import numpy as np
import pytest

import auvplan as ap


def test_uniform_current_straight_leg_and_zermelo_time():
    f = ap.UniformCurrentField(0.5, 0.0)
    r = ap.reference_path([0, 0, 0], [10, 10, 0], f, 1.0)
    assert r.reachable and r.message == ""
    assert math.isclose(r.travel_time, 10.971675, rel_tol=1e-3)
    np.testing.assert_array_equal(r.points[[0, -1]], [[0, 0, 0], [10, 10, 0]])
    e = ap.evaluate_path(r.points, f, ap.Vehicle.unconstrained(1.0))
    assert math.isclose(e.travel_time, r.travel_time)


def test_slow_lamb_vortex_at_start_is_exactly_five_seconds():
    f = ap.LambVortexField(np.zeros((1, 2)), [2.0], [10.0])
    assert math.isclose(ap.reference_path([0, 0, 0], [3, 4, 0], f, 1.0).travel_time, 5.0, rel_tol=1e-3)


def test_unreachable_goal_is_an_outcome():
    r = ap.reference_path([0, 0, 0], [-10, 0, 0], ap.UniformCurrentField(3.0, 0.0), 1.0)
    assert not r.reachable and math.isinf(r.travel_time) and "current beats the vehicle" in r.message
    assert r.points.shape == (0, 3)


@pytest.mark.parametrize(
    "kwargs, name",
    [({"speed": 0}, "speed"), ({"grid_cells": 2}, "grid_cells"), ({"stencil_radius": 0}, "stencil_radius"),
     ({"window_margin": -1}, "window_margin"), ({"goal": [0, 0]}, "goal"), ({"relax_sweeps": -1}, "relax_sweeps")],
)
def test_bad_reference_input(kwargs, name):
    args = {"start": [0, 0, 0], "goal": [5, 0, 0], "speed": 1.0}
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        ap.reference_path(args.pop("start"), args.pop("goal"), ap.UniformCurrentField(0, 0), args.pop("speed"), **args)
