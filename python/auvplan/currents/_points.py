"""Scattered current measurements (x, y, u, v) interpolated onto a regular grid."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Union

import numpy as np

from .. import _core


def _grid(pts: np.ndarray, resolution: float):
    if isinstance(resolution, bool) or not (isinstance(resolution, (int, float)) and math.isfinite(resolution)
                                            and resolution > 0):
        raise ValueError(f"resolution = {resolution!r}: must be a positive number of metres")
    x0, x1, y0, y1 = pts[:, 0].min(), pts[:, 0].max(), pts[:, 1].min(), pts[:, 1].max()
    if not (x1 > x0 and y1 > y0):
        raise ValueError("table: the points do not span an area")
    nx, ny = int(math.ceil((x1 - x0) / resolution)) + 1, int(math.ceil((y1 - y0) / resolution)) + 1
    if nx * ny > 4_000_000:
        raise ValueError(f"resolution = {resolution}: a {ny} x {nx} grid is too large")
    return np.linspace(x0, x1, max(nx, 2)), np.linspace(y0, y1, max(ny, 2))


def from_points(table: Union[str, Path, np.ndarray], *, resolution: float,
                out_of_domain: str = "clamp") -> _core.GridCurrentField:
    """Scattered points (x, y, u, v), metres and m/s, as a CSV with a header naming those columns
    (any order, other columns ignored) or an (n, 4) array, linearly interpolated onto a regular
    grid of the given spacing over their extent; outside the points' hull the field is NaN
    (no data: forbidden)."""
    from scipy.interpolate import LinearNDInterpolator

    if isinstance(table, (str, Path)):
        path = Path(table)
        if not path.is_file():
            raise ValueError(f"table = {str(table)!r}: no such file")
        try:
            data = np.genfromtxt(path, delimiter=",", names=True, dtype=float, encoding="utf-8")
        except (ValueError, UnicodeDecodeError) as e:
            raise ValueError(f"table = {str(table)!r}: not a CSV of numbers ({e})") from None
        names = data.dtype.names or ()
        missing = [c for c in ("x", "y", "u", "v") if c not in names]
        if missing:
            raise ValueError(f"table = {str(table)!r}: needs columns x, y, u, v; missing {missing} (has {list(names)})")
        pts = np.column_stack([np.atleast_1d(data[c]) for c in ("x", "y", "u", "v")])
    else:
        pts = np.asarray(table, float)
        if pts.ndim != 2 or pts.shape[1] != 4:
            raise ValueError(f"table.shape = {pts.shape}: must be (n, 4) columns x, y, u, v")
    if len(pts) < 3:
        raise ValueError(f"table: {len(pts)} point(s); at least 3 not on one line are needed")
    if not np.all(np.isfinite(pts[:, :2])):
        raise ValueError("table: x and y must be finite")
    if np.isinf(pts[:, 2:]).any():
        raise ValueError("table: u and v must be finite (NaN marks missing data)")
    x, y = _grid(pts, resolution)
    tx, ty = np.meshgrid(x, y)
    try:
        f = LinearNDInterpolator(pts[:, :2], pts[:, 2:], fill_value=np.nan)(tx, ty)
    except Exception as e:  # qhull: all points on a line, or repeated
        raise ValueError(f"table: the points do not span an area ({type(e).__name__})") from None
    return _core.GridCurrentField(x, y, f[..., 0], f[..., 1], out_of_domain=out_of_domain)
