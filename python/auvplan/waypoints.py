"""Operating graphs from waypoint files: CSV or GeoJSON, in metres or in longitude/latitude.

- CSV: a header naming ``x, y`` (metres) or ``lon, lat`` (degrees), optionally ``z`` / ``depth``
  (m, positive down; default 0), ``score`` (default 1) and ``name`` (default the row number).
- GeoJSON: Point features are the waypoints ([lon, lat] or [lon, lat, elevation]; elevation is
  -depth unless a ``depth`` property says otherwise; ``name`` and ``score`` properties);
  LineString features of two positions, when present, are the edges (each end matched to the
  waypoint at that position, within 1 m).

Edges: given (pairs of names or row numbers, or the GeoJSON lines), or else each waypoint joined to
its ``k_nearest`` nearest and the pieces joined by their closest pairs until the graph is connected
(as ``OperatingGraph.random`` does).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._geojson import feature_collection, features, is_number, number_property, text_property
from .frame import LocalFrame, centre


@dataclasses.dataclass
class Waypoints:
    """An operating graph read from a file, with its waypoints' names and the frame used (None
    for a file in metres)."""

    graph: _core.OperatingGraph
    names: List[str]
    frame: Optional[LocalFrame]

    def index(self, name: Union[str, int]) -> int:
        """The node of a waypoint by name (or an index given as an int)."""
        return _lookup(self.names, name)


def _lookup(names: List[str], name: Union[str, int]) -> int:
    if isinstance(name, (int, np.integer)) and not isinstance(name, bool):
        if 0 <= int(name) < len(names):
            return int(name)
    elif str(name) in names:
        return names.index(str(name))
    raise ValueError(f"waypoint = {name!r}: no such waypoint; known: {names[:10]}{' ...' if len(names) > 10 else ''}")


_CHUNK = 256  # rows of the distance table held at once: memory O(n * _CHUNK), not O(n^2)


def _distances(xy: np.ndarray, rows: slice) -> np.ndarray:
    d = np.hypot(xy[rows, None, 0] - xy[None, :, 0], xy[rows, None, 1] - xy[None, :, 1])
    d[np.arange(d.shape[0]), np.arange(rows.start, rows.start + d.shape[0])] = np.inf  # not itself
    return d


def _join_nearest(xy: np.ndarray, k: int) -> List[Tuple[int, int]]:
    """Each waypoint joined to its k nearest (ties by index), then the pieces joined by their
    closest pairs (Boruvka rounds), computed a block of rows at a time."""
    n = len(xy)
    k = min(k, n - 1)
    edges = set()
    for start in range(0, n, _CHUNK):
        rows = slice(start, min(n, start + _CHUNK))
        d = _distances(xy, rows)
        near = np.argpartition(d, k - 1, axis=1)[:, :k] if k < n - 1 else np.argsort(d, axis=1)[:, :k]
        i = np.repeat(np.arange(rows.start, rows.stop), k)
        j = near.ravel()
        edges.update(zip(np.minimum(i, j).tolist(), np.maximum(i, j).tolist()))
    parent = list(range(n))

    def root(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in edges:
        parent[root(a)] = root(b)
    while True:
        comp = np.array([root(i) for i in range(n)])
        if len(set(comp.tolist())) == 1:
            break
        # Each piece's closest pair to another piece, all pieces at once.
        dmin, jmin = np.empty(n), np.empty(n, dtype=np.int64)
        for start in range(0, n, _CHUNK):
            rows = slice(start, min(n, start + _CHUNK))
            d = _distances(xy, rows)
            d[comp[rows, None] == comp[None, :]] = np.inf
            jmin[rows] = np.argmin(d, axis=1)
            dmin[rows] = d[np.arange(d.shape[0]), jmin[rows]]
        order = np.lexsort((np.arange(n), dmin, comp))
        _, first = np.unique(comp[order], return_index=True)
        for i in order[first]:
            a, b = min(int(i), int(jmin[i])), max(int(i), int(jmin[i]))
            edges.add((a, b))
            parent[root(a)] = root(b)
    return sorted(edges)


def _build(xy: np.ndarray, depth: np.ndarray, scores: np.ndarray, names: List[str],
           edges: Optional[Sequence[Tuple[Any, Any]]], k_nearest: int, frame: Optional[LocalFrame],
           source: str) -> Waypoints:
    n = len(xy)
    if n < 2:
        raise ValueError(f"{source}: {n} waypoint(s); at least 2 are needed")
    if len(set(names)) != n:
        raise ValueError(f"{source}: waypoint names repeat")
    for label, a in (("position", xy), ("depth", depth), ("score", scores)):
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{source}: a waypoint's {label} is not a finite number")
    if isinstance(k_nearest, bool) or not isinstance(k_nearest, int) or k_nearest < 1:
        raise ValueError(f"k_nearest = {k_nearest!r}: must be a positive integer")
    if edges is None:
        pairs = _join_nearest(xy, k_nearest)
    else:
        pairs = []
        for k, e in enumerate(edges):
            if not isinstance(e, (tuple, list)) or len(e) != 2:
                raise ValueError(f"edges[{k}] = {e!r}: must be a pair of waypoints")
            pairs.append((_lookup(names, e[0]), _lookup(names, e[1])))
    positions = np.column_stack([xy, depth])
    graph = _core.OperatingGraph(positions, np.asarray(pairs, dtype=np.int64).reshape(-1, 2), scores)
    return Waypoints(graph, names, frame)


def _frame(origin: Optional[Tuple[float, float]], lon: np.ndarray, lat: np.ndarray) -> LocalFrame:
    if origin is not None:
        if not isinstance(origin, (tuple, list)) or len(origin) != 2:
            raise ValueError(f"origin = {origin!r}: must be (lat, lon) in degrees")
        return LocalFrame(float(origin[0]), float(origin[1]))
    return LocalFrame(*centre(lon, lat))


def _numbers(values: List[Any], label: str, source: str) -> np.ndarray:
    """A column as numbers; an error names the row and the column, not the value (an error quotes no
    more of a data file than its column names)."""
    out = np.empty(len(values))
    for k, v in enumerate(values):
        if v is None:  # csv.DictReader's filler for a row shorter than the header
            raise ValueError(f"{source}: row {k + 1} has no {label!r} value (fewer fields than the header)")
        try:
            out[k] = float(v)
        except (TypeError, ValueError):
            raise ValueError(f"{source}: row {k + 1}, column {label!r}: not a number") from None
    return out


def from_csv(path: Union[str, Path], *, origin: Optional[Tuple[float, float]] = None, k_nearest: int = 4,
             edges: Optional[Sequence[Tuple[Any, Any]]] = None) -> Waypoints:
    """Waypoints from a CSV file (see the module's description); origin (lat, lon) for lon/lat files
    (default their centre)."""
    import csv

    p = Path(path)
    source = f"waypoints = {str(path)!r}"
    if not p.is_file():
        raise ValueError(f"{source}: no such file")
    try:
        with p.open(newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except (UnicodeDecodeError, csv.Error) as e:
        raise ValueError(f"{source}: not a CSV text file ({e})") from None
    if not rows:
        raise ValueError(f"{source}: no waypoints (a header and one row per waypoint are needed)")
    columns = {c.strip().lower(): c for c in rows[0].keys() if c is not None}
    col = lambda name: [r[columns[name]] for r in rows]
    frame = None
    if "x" in columns and "y" in columns:
        xy = np.column_stack([_numbers(col("x"), "x", source), _numbers(col("y"), "y", source)])
    elif "lon" in columns and "lat" in columns:
        lon, lat = _numbers(col("lon"), "lon", source), _numbers(col("lat"), "lat", source)
        if not (np.all(np.abs(lat) <= 90) and np.all(np.abs(lon) <= 360)):
            raise ValueError(f"{source}: lat must lie within ±90 and lon within ±360 degrees")
        frame = _frame(origin, lon, lat)
        xy = np.column_stack(frame.to_xy(lon, lat))
    else:
        raise ValueError(f"{source}: needs columns x, y (metres) or lon, lat (degrees); has {list(columns)}")
    zname = "depth" if "depth" in columns else ("z" if "z" in columns else None)
    depth = _numbers(col(zname), zname, source) if zname else np.zeros(len(rows))
    scores = _numbers(col("score"), "score", source) if "score" in columns else np.ones(len(rows))
    names = [(r[columns["name"]] or "").strip() or str(k) for k, r in enumerate(rows)] if "name" in columns \
        else [str(k) for k in range(len(rows))]
    return _build(xy, depth, scores, names, edges, k_nearest, frame, source)


def from_geojson(path_or_data: Union[str, Path, Dict[str, Any]], *, origin: Optional[Tuple[float, float]] = None,
                 k_nearest: int = 4) -> Waypoints:
    """Waypoints (and edges, when it has LineStrings) from a GeoJSON FeatureCollection."""
    source = f"waypoints = {str(path_or_data)!r}" if isinstance(path_or_data, (str, Path)) else "waypoints"
    data = feature_collection(path_or_data, "waypoints")
    points, lines = [], []
    position = lambda c: isinstance(c, list) and len(c) in (2, 3) and all(is_number(v) for v in c)
    for k, kind, geometry, props in features(data, "waypoints"):
        coords = geometry.get("coordinates")
        if kind == "Point":
            if not position(coords):
                raise ValueError(f"{source}: features[{k}]: a Point's coordinates must be [lon, lat] or "
                                 "[lon, lat, height] in finite numbers")
            where = f"waypoints.features[{k}]"
            depth = number_property(props, "depth", -coords[2] if len(coords) == 3 else 0.0, where, "a depth in metres")
            score = number_property(props, "score", 1.0, where, "a number")
            points.append((coords, depth, score, text_property(props, "name", str(len(points)), where)))
        elif kind == "LineString":
            if not (isinstance(coords, list) and len(coords) == 2 and all(position(c) for c in coords)):
                raise ValueError(f"{source}: features[{k}]: an edge is a LineString of two positions")
            lines.append(coords)
    if not points:
        raise ValueError(f"{source}: no Point features (waypoints)")
    lon = np.array([p[0][0] for p in points], float)
    lat = np.array([p[0][1] for p in points], float)
    if not (np.all(np.abs(lat) <= 90) and np.all(np.abs(lon) <= 360)):
        raise ValueError(f"{source}: lat must lie within ±90 and lon within ±360 degrees")
    frame = _frame(origin, lon, lat)
    xy = np.column_stack(frame.to_xy(lon, lat))
    depth = np.array([p[1] for p in points])
    scores = np.array([p[2] for p in points])
    names = [p[3] for p in points]
    edges = None
    if lines:
        edges = []
        for k, (a, b) in enumerate(lines):
            ends = []
            for c in (a, b):
                x, y = frame.to_xy(c[0], c[1])
                d = np.hypot(xy[:, 0] - x, xy[:, 1] - y)
                if d.min() > 1.0:
                    raise ValueError(f"{source}: edge {k} ends at {c} where there is no waypoint")
                ends.append(int(np.argmin(d)))
            edges.append(tuple(ends))
    return _build(xy, depth, scores, names, edges, k_nearest, frame, source)
