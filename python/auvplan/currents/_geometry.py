"""Where the data's grid nodes are and which way their velocity components point: 1-D lon/lat
axes, 2-D lon/lat auxiliary coordinates, projected x/y with a CF ``grid_mapping`` (pyproj builds
the CRS from the CF attributes), or plain x/y in metres; grid-relative components turned to
east/north by the grid's own angle."""

from __future__ import annotations

from typing import Optional, Tuple

import numpy as np

from ..frame import LocalFrame, centre
from ._names import classify


def length_factor(var, name: str, angular_ok: bool = False) -> float:
    """Metres per unit of a projected or metric axis (1 for the degrees of a rotated-pole axis,
    which its CRS takes as they are, when angular_ok)."""
    units = str(var.attrs.get("units", "m")).strip().lower() if var is not None else "m"
    if units in ("m", "metre", "metres", "meter", "meters", "", "1"):
        return 1.0
    if angular_ok and units.startswith("degree"):
        return 1.0
    if units in ("km", "kilometre", "kilometres", "kilometer", "kilometers"):
        return 1000.0
    raise ValueError(f"data: axis {name!r} has units {units!r}; metres or km expected")


def check_finite(name: str, values: np.ndarray) -> None:
    if values.size and not np.all(np.isfinite(values)):
        raise ValueError(f"data: axis {name!r} has non-finite values")


def wrap_longitudes(lon: np.ndarray) -> np.ndarray:
    """Longitudes into ±180, unless the data cross the date line (then 0..360)."""
    wrapped = (lon + 180.0) % 360.0 - 180.0
    s = np.unique(wrapped.ravel())
    if s.size > 2:
        steps = np.diff(s)
        if steps.max() > 3 * np.median(steps) and steps.max() > 1.0:  # a gap: the data straddle ±180
            return lon % 360.0
    return wrapped


def named_coordinates(var) -> list:
    """The auxiliary coordinates a variable names (CF `coordinates`; xarray keeps it in encoding)."""
    return (str(var.attrs.get("coordinates", "")) + " " + str(var.encoding.get("coordinates", ""))).split()


def auxiliary_lonlat(ds, var, hy: str, hx: str) -> Optional[Tuple[str, str]]:
    """Names of 2-D longitude and latitude coordinates over (hy, hx), if the data have them: those
    the variable names first, then any in the dataset."""
    candidates = named_coordinates(var) + [str(n) for n in ds.variables]
    lon = lat = None
    for name in candidates:
        if name not in ds.variables or set(ds[name].dims) != {hy, hx}:
            continue
        kind = classify(name, ds[name])
        if kind == "lon" and lon is None:
            lon = name
        elif kind == "lat" and lat is None:
            lat = name
    if lon is None or lat is None:
        return None
    return lon, lat


def crs_of(ds, var):
    """The pyproj CRS of a variable's CF grid_mapping, or None."""
    gm = var.attrs.get("grid_mapping") or var.encoding.get("grid_mapping")
    if not gm:
        return None
    gm = str(gm).split(":")[0].strip()
    if gm not in ds.variables:
        raise ValueError(f"data: {var.name!r} names grid_mapping {gm!r}, which the data do not have")
    import pyproj

    try:
        return pyproj.CRS.from_cf(dict(ds[gm].attrs))
    except Exception as e:  # pyproj raises CRSError and others for attributes it cannot read
        raise ValueError(f"data: grid_mapping {gm!r} is not a projection pyproj can build ({e})") from None


def projected_to_lonlat(crs, x: np.ndarray, y: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    import pyproj

    to_geo = pyproj.Transformer.from_crs(crs, "EPSG:4326", always_xy=True)
    lon, lat = to_geo.transform(x, y)
    return np.asarray(lon, float), np.asarray(lat, float)


def frame_for(origin, lon: np.ndarray, lat: np.ndarray) -> LocalFrame:
    if origin is None:  # the data's centre, across the date line or Greenwich alike
        return LocalFrame(*centre(lon, lat))
    if not isinstance(origin, (tuple, list, np.ndarray)) or len(origin) != 2:
        raise ValueError(f"origin = {origin!r}: must be (lat, lon) in degrees")
    return LocalFrame(float(origin[0]), float(origin[1]))


def grid_angle(lon: np.ndarray, lat: np.ndarray) -> np.ndarray:
    """The angle (rad) from east to the grid's ξ (column) axis at each node, from the nodes' own
    positions (central differences, one-sided at the edges)."""
    dlon = np.gradient(np.unwrap(np.radians(lon), axis=1), axis=1)
    dlat = np.gradient(np.radians(lat), axis=1)
    return np.arctan2(dlat, dlon * np.cos(np.radians(lat)))


def to_frame_components(frame: LocalFrame, lon, lat, ue, vn):
    """Currents (east, north) at nodes (lon, lat) into the frame's x, y components."""
    east, north = frame.axes(lon, lat)
    return ue * east[..., 0] + vn * north[..., 0], ue * east[..., 1] + vn * north[..., 1]


def rotate(u, v, angle):
    """Grid-relative (ξ, η) components to east/north, ξ at `angle` from east (the ROMS convention)."""
    c, s = np.cos(angle), np.sin(angle)
    return u * c - v * s, u * s + v * c


def check_lat(name: str, lat: np.ndarray) -> None:
    if np.any(np.abs(lat[np.isfinite(lat)]) > 90.0):
        raise ValueError(f"data: latitude {name!r} has values beyond ±90 degrees")
