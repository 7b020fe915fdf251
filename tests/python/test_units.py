import math

import auvplan as ap
from auvplan import units


def test_knot_and_degrees():
    assert units.KNOT == 1852.0 / 3600.0
    assert math.isclose(units.knots_to_mps(5.5), 2.8294444, rel_tol=1e-7)
    assert math.isclose(units.mps_to_knots(units.knots_to_mps(3.3)), 3.3)
    assert math.isclose(units.deg_to_rad(180.0), math.pi)
    assert math.isclose(units.rad_to_deg(units.deg_to_rad(17.0)), 17.0)
    assert ap.units is units
