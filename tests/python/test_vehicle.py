import math

import pytest

import auvplan as ap
from auvplan.units import deg_to_rad, knots_to_mps


def test_default_and_paper_limits():
    for v in (ap.Vehicle(), ap.Vehicle.paper()):
        assert math.isclose(v.speed, knots_to_mps(5.5))
        assert math.isclose(v.surge_max, knots_to_mps(5.25))
        assert math.isclose(v.sway_max, knots_to_mps(0.97))
        assert math.isclose(v.pitch_max, deg_to_rad(20))
        assert math.isclose(v.yaw_rate_max, deg_to_rad(17))
        assert math.isinf(v.crab_angle_max)


def test_unconstrained_and_custom():
    v = ap.Vehicle.unconstrained(1.5)
    assert v.speed == 1.5 and math.isinf(v.pitch_max) and math.isinf(v.surge_max)
    w = ap.Vehicle(speed=2.0, crab_angle_max=0.3)
    assert w.crab_angle_max == 0.3 and "speed=2" in repr(w)


@pytest.mark.parametrize(
    "kwargs, name",
    [({"speed": 0}, "speed"), ({"speed": -1}, "speed"), ({"speed": "fast"}, "speed"),
     ({"pitch_max": float("nan")}, "pitch_max"), ({"yaw_rate_max": -0.1}, "yaw_rate_max"),
     ({"sway_max": None}, "sway_max")],
)
def test_bad_vehicle_names_the_field(kwargs, name):
    with pytest.raises(ValueError, match=name):
        ap.Vehicle(**kwargs)
