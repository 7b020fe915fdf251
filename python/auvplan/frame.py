"""A local metric frame about a geographic origin, in which auvplan plans.

x points east and y north at the origin, in metres. The projection is pyproj's azimuthal
equidistant one centred on the origin (``+proj=aeqd +lat_0=.. +lon_0=.. +datum=WGS84``): distances
and directions from the origin are exact, and within 100 km of it lengths anywhere are within
0.01 %. Away from the origin the frame's y axis and true north differ by the meridian convergence;
:meth:`LocalFrame.axes` gives east and north there (from PROJ's partial derivatives), so that
velocities are turned into the frame, not just relabelled.
"""

from __future__ import annotations

import math
from typing import Tuple

import numpy as np


def _pyproj():
    try:
        import pyproj
    except ImportError:  # pragma: no cover - depends on the installation
        raise ImportError("geographic data need pyproj: pip install 'auvplan[data]'") from None
    return pyproj


def centre(lon, lat) -> Tuple[float, float]:
    """(lat, lon) of the middle of a set of points: the box centre of the latitudes, and of the
    longitudes unwrapped about their circular mean, so that points across the date line (179.9 and
    -179.9) or in 0..360 degrees near Greenwich (359.9 and 0.1) are centred where they are, not
    half a world away. Longitude in [-180, 180)."""
    lon, lat = np.asarray(lon, float).ravel(), np.asarray(lat, float).ravel()
    lon, lat = lon[np.isfinite(lon)], lat[np.isfinite(lat)]
    if lon.size == 0 or lat.size == 0:
        raise ValueError("no finite longitude and latitude to centre a frame on")
    a = np.radians(lon)
    ref = math.degrees(math.atan2(float(np.mean(np.sin(a))), float(np.mean(np.cos(a)))))
    unwrapped = (lon - ref + 180.0) % 360.0 - 180.0 + ref
    mid = 0.5 * (float(unwrapped.min()) + float(unwrapped.max()))
    return 0.5 * (float(lat.min()) + float(lat.max())), (mid + 180.0) % 360.0 - 180.0


class LocalFrame:
    """x east, y north (m) about the origin (lat, lon in degrees, WGS84)."""

    def __init__(self, lat: float, lon: float):
        for name, value, limit in (("origin latitude", lat, 90.0), ("origin longitude", lon, 360.0)):
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)) \
                    or not math.isfinite(value) or abs(value) > limit:
                raise ValueError(f"{name} = {value!r}: must be a finite number within ±{limit:g} degrees")
        self.lat = float(lat)
        self.lon = float(lon) if lon <= 180.0 else float(lon) - 360.0
        pyproj = _pyproj()
        crs = pyproj.CRS.from_proj4(f"+proj=aeqd +lat_0={self.lat} +lon_0={self.lon} +datum=WGS84 +units=m")
        self._forward = pyproj.Transformer.from_crs("EPSG:4326", crs, always_xy=True)
        self._proj = pyproj.Proj(crs)
        a, b = crs.ellipsoid.semi_major_metre, crs.ellipsoid.semi_minor_metre
        self._e2 = 1.0 - (b / a) ** 2
        self._inverse = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True)

    def __repr__(self) -> str:
        return f"LocalFrame(lat={self.lat}, lon={self.lon})"

    def to_xy(self, lon, lat) -> Tuple[np.ndarray, np.ndarray]:
        """Geographic degrees -> frame metres (arrays of any matching shape)."""
        x, y = self._forward.transform(np.asarray(lon, float), np.asarray(lat, float))
        return np.asarray(x), np.asarray(y)

    def to_lonlat(self, x, y) -> Tuple[np.ndarray, np.ndarray]:
        """Frame metres -> geographic degrees (longitude within ±180)."""
        lon, lat = self._inverse.transform(np.asarray(x, float), np.asarray(y, float))
        return np.asarray(lon), np.asarray(lat)

    def axes(self, lon, lat) -> Tuple[np.ndarray, np.ndarray]:
        """How one metre east and one metre north move in the frame at the given points, shape
        (..., 2) each (the projection's Jacobian: unit vectors at the origin, within 0.01 % of unit
        length in 100 km): a current (u east, v north) there is u * east + v * north in the frame."""
        lon, lat = np.asarray(lon, float), np.asarray(lat, float)
        f = self._proj.get_factors(lon, lat)  # partial derivatives per radian, on an ellipsoid of a = 1
        phi = np.radians(lat)
        s2 = np.sin(phi) ** 2
        prime = 1.0 / np.sqrt(1.0 - self._e2 * s2)                  # N / a
        meridian = (1.0 - self._e2) / (1.0 - self._e2 * s2) ** 1.5  # M / a
        east = np.stack([f.dx_dlam, f.dy_dlam], axis=-1) / (prime * np.cos(phi))[..., None]
        north = np.stack([f.dx_dphi, f.dy_dphi], axis=-1) / meridian[..., None]
        return east.reshape(lon.shape + (2,)), north.reshape(lon.shape + (2,))
