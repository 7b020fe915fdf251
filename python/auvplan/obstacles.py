"""Obstacles from the files users bring: coastlines, islands and no-go zones as GeoJSON polygons,
the seabed from a bathymetry grid (GEBCO-style NetCDF ``elevation``, or a depth variable).

- ``zones_from_geojson(path_or_dict, frame=None)``: Polygon and MultiPolygon features (a ring and its
  holes each); properties ``name``, ``min_depth`` and ``max_depth`` (m, positive down: a zone that
  holds only between those depths, e.g. a shipping lane near the surface; the whole water column
  by default). Coordinates are [lon, lat] projected into ``frame`` (a LocalFrame), or metres of the
  local frame when ``frame`` is None.
- ``bathymetry_from_dataset(ds_or_path, frame=None, variable=None, bbox=None)``: GEBCO's
  ``elevation`` (positive up, so the seabed depth is its negative; land positive) or a depth
  variable (``depth``, ``h``, ``deptho``, ``bathymetry``, CF ``sea_floor_depth_below_*``; positive
  down) on a lon/lat (or x/y metre) grid, kept on its own nodes: a :class:`Bathymetry`.
- ``obstruct(field, zones=(), bathymetry=None, min_altitude=0, max_depth=inf)``: the field with them,
  an :class:`ObstructedField` every planner respects.

Needs the ``data`` extra for bathymetry files (xarray, netCDF4, pyproj).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, List, Optional, Sequence, Union

import numpy as np

from . import _core
from ._geojson import feature_collection, features, number_property, text_property
from .frame import LocalFrame

DEPTH_VARIABLES = ("depth", "h", "deptho", "bathymetry", "bathy", "topo", "z")
DEPTH_STANDARD_NAMES = ("sea_floor_depth_below_geoid", "sea_floor_depth_below_sea_surface",
                        "sea_floor_depth_below_mean_sea_level", "sea_floor_depth")


def _ring(coords: Any, frame: Optional[LocalFrame], where: str) -> np.ndarray:
    try:
        ring = np.asarray(coords, float)
    except (TypeError, ValueError, OverflowError):  # OverflowError: an int past the largest double
        raise ValueError(f"{where}: a ring must be a list of [x, y] positions") from None
    if ring.ndim != 2 or ring.shape[1] < 2 or len(ring) < 3:
        raise ValueError(f"{where}: a ring needs at least 3 positions of [x, y], got shape {ring.shape}")
    ring = ring[:, :2]
    if not np.all(np.isfinite(ring)):
        raise ValueError(f"{where}: positions must be finite")
    if frame is None:
        return ring
    if np.any(np.abs(ring[:, 1]) > 90.0):
        raise ValueError(f"{where}: latitudes beyond ±90 degrees (positions are [lon, lat])")
    x, y = frame.to_xy(ring[:, 0], ring[:, 1])
    return np.column_stack([x, y])


def zones_from_geojson(data: Union[str, Path, dict], frame: Optional[LocalFrame] = None) -> List[_core.NoGoZone]:
    """The no-go zones of a GeoJSON FeatureCollection (see the module's description)."""
    data = feature_collection(data, "obstacles")
    zones = []
    for k, kind, geometry, props in features(data, "obstacles"):
        where = f"obstacles.features[{k}]"
        if kind not in ("Polygon", "MultiPolygon"):
            continue  # points and lines are not areas
        polygons = [geometry.get("coordinates")] if kind == "Polygon" else geometry.get("coordinates")
        if not isinstance(polygons, list):
            raise ValueError(f"{where}.geometry: coordinates must be a list")
        name = text_property(props, "name", f"zone {k}", where)
        lo = number_property(props, "min_depth", -math.inf, where, "a number of metres")
        hi = number_property(props, "max_depth", math.inf, where, "a number of metres")
        if not hi >= lo:
            raise ValueError(f"{where}.properties: max_depth = {hi} is shallower than min_depth = {lo}")
        for p, polygon in enumerate(polygons):
            if not isinstance(polygon, list) or not polygon:
                raise ValueError(f"{where}.geometry: a polygon must be a list of rings")
            rings = [_ring(r, frame, f"{where}.geometry ring {p}.{i}") for i, r in enumerate(polygon)]
            zones.append(_core.NoGoZone(rings, min_depth=lo, max_depth=hi, name=name))
    if not zones:
        raise ValueError("obstacles: the GeoJSON has no Polygon or MultiPolygon features")
    return zones


def bathymetry_from_dataset(data: Any, frame: Optional[LocalFrame] = None, variable: Optional[str] = None,
                            bbox: Optional[Sequence[float]] = None) -> _core.Bathymetry:
    """The seabed of a bathymetry grid (see the module's description). bbox: (lon_min, lat_min,
    lon_max, lat_max) (metres for a grid in metres): only that window (plus two nodes) is read."""
    from .currents import _geometry as geo
    from .currents._dataset import _bbox_mask, _index_window, _open_one
    from .currents._names import classify

    ds, opened = _open_one(data, "bathymetry")
    try:
        if variable is not None:
            if variable not in ds.data_vars:
                raise ValueError(f"variable = {variable!r}: no such variable; the data has {sorted(map(str, ds.data_vars))}")
            name = variable
        else:
            name = next((str(n) for n, v in ds.data_vars.items()
                         if v.attrs.get("standard_name") in DEPTH_STANDARD_NAMES + ("height_above_mean_sea_level",
                                                                                    "altitude")), None)
            name = name or ("elevation" if "elevation" in ds.data_vars else None)
            name = name or next((n for n in DEPTH_VARIABLES if n in ds.data_vars), None)
            if name is None:
                raise ValueError("bathymetry: no seabed variable found (GEBCO 'elevation', or one of "
                                 f"{list(DEPTH_VARIABLES)}); name it with variable=...; the data has "
                                 f"{sorted(map(str, ds.data_vars))}")
        var = ds[name]
        var = var.isel({d: 0 for d in var.dims if var.sizes[d] == 1 and len(var.dims) > 2})
        if var.ndim != 2:
            raise ValueError(f"bathymetry: {name!r} has dimensions {var.dims}; a 2-D grid is needed")
        hy, hx = var.dims
        cy, cx = (ds[d] if d in ds.variables else None for d in (hy, hx))
        if cx is None or cy is None:
            raise ValueError(f"bathymetry: axes {hx!r}/{hy!r} have no coordinate values")
        kx, ky = classify(hx, cx), classify(hy, cy)
        geographic = kx == "lon" and ky == "lat"
        a, b = np.asarray(cx.values, float), np.asarray(cy.values, float)
        if geographic:
            a = geo.wrap_longitudes(a)
        else:
            a, b = a * geo.length_factor(cx, hx), b * geo.length_factor(cy, hy)
        ga, gb = np.meshgrid(a, b)
        inside = _bbox_mask(bbox, ga, gb, geographic)
        rows, cols = _index_window(inside) if inside is not None else (slice(None), slice(None))
        ga, gb = ga[rows, cols], gb[rows, cols]
        values = np.asarray(var.isel({hy: rows, hx: cols}).values, float)
        sn, units = str(var.attrs.get("standard_name", "")), str(var.attrs.get("units", "m")).lower()
        up = name == "elevation" or sn in ("height_above_mean_sea_level", "altitude") or \
            str(var.attrs.get("positive", "")).lower() == "up"
        depth = -values if up else values
        if units in ("km", "kilometre", "kilometres", "kilometer", "kilometers"):
            depth = depth * 1000.0
        if geographic:
            if frame is None:
                raise ValueError("frame: a bathymetry in longitude/latitude needs the mission's LocalFrame")
            px, py = frame.to_xy(ga, gb)
        else:
            if frame is not None:
                raise ValueError("frame: the bathymetry is in metres with no geographic reference; omit frame")
            px, py = ga, gb
        return _core.Bathymetry(np.asarray(px, float), np.asarray(py, float), depth)
    finally:
        if opened:
            ds.close()


def obstruct(field: _core.CurrentField, zones: Sequence[_core.NoGoZone] = (),
             bathymetry: Optional[_core.Bathymetry] = None, min_altitude: float = 0.0,
             max_depth: float = math.inf) -> _core.ObstructedField:
    """The field with these obstacles: forbidden to every planner."""
    return _core.ObstructedField(field, _core.Obstacles(list(zones), bathymetry=bathymetry, min_altitude=min_altitude,
                                                        max_depth=max_depth))
