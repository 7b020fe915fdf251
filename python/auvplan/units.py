"""Knots and degrees to SI and back (1 kn = 1852/3600 m/s). The C++ definitions, re-exported."""

from ._core.units import KNOT, deg_to_rad, knots_to_mps, mps_to_knots, rad_to_deg

__all__ = ["KNOT", "deg_to_rad", "knots_to_mps", "mps_to_knots", "rad_to_deg"]
