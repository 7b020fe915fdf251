"""Results out: routes, legs and mission reports as GeoJSON for GIS tools (given the LocalFrame the
mission was planned in), and as CSV and JSON for analysis.

GeoJSON positions are [longitude, latitude, elevation] with elevation = -depth (RFC 7946: WGS84,
metres up). Every function returns the data and, given ``path``, also writes it (a file that exists
is replaced only with ``overwrite=True``). ``names`` (one per graph node, e.g. a scenario's
``node_names()``) puts each node's name beside its number; CSV headers carry their units
(``actual_time_s``, ``x_m``, ``lon_deg``); legs are numbered from 1.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

from . import _core
from ._files import write_atomic
from .frame import LocalFrame
from .report import _number, check_names, node_name, report_to_dict

PathLike = Union[str, Path]


def _write(text: str, path: Optional[PathLike], overwrite: bool) -> None:
    if path is None:
        return
    p = Path(path)
    if p.exists() and not overwrite:
        raise ValueError(f"path = {str(path)!r}: exists; pass overwrite=True to replace it")
    write_atomic(p, text)


def _need_frame(frame: Any) -> LocalFrame:
    if not isinstance(frame, LocalFrame):
        raise ValueError(f"frame = {frame!r}: GeoJSON needs the LocalFrame the mission was planned in "
                         "(ap.LocalFrame(lat, lon)), to turn metres into longitude and latitude")
    return frame


def _positions(frame: LocalFrame, xyz: np.ndarray) -> List[List[float]]:
    xyz = np.asarray(xyz, float).reshape(-1, 3)
    lon, lat = frame.to_lonlat(xyz[:, 0], xyz[:, 1])
    return [[float(a), float(b), float(-c)] for a, b, c in zip(np.atleast_1d(lon), np.atleast_1d(lat), xyz[:, 2])]


def _nodes(graph: _core.OperatingGraph, nodes: Sequence[int]) -> List[int]:
    out = []
    for k, v in enumerate(nodes):
        if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not 0 <= int(v) < graph.n_nodes:
            raise ValueError(f"nodes[{k}] = {v!r}: not a node of the graph (0..{graph.n_nodes - 1})")
        out.append(int(v))
    return out


def _route_nodes(route: Any) -> List[int]:
    return list(route.nodes) if hasattr(route, "nodes") else list(route)


def route_to_geojson(graph: _core.OperatingGraph, route: Any, frame: LocalFrame, *,
                     names: Optional[Sequence[str]] = None, path: Optional[PathLike] = None,
                     overwrite: bool = False) -> Dict[str, Any]:
    """A route (a Route or a node list) as a FeatureCollection: the route as a LineString through its
    nodes (properties: nodes, time, score, status when a Route), and each stop as a Point (node,
    name, order)."""
    frame = _need_frame(frame)
    names = check_names(names, graph.n_nodes)
    nodes = _nodes(graph, _route_nodes(route))
    coords = _positions(frame, graph.positions[nodes]) if nodes else []
    props: Dict[str, Any] = {"kind": "route", "nodes": nodes}
    for name in ("time", "score", "status"):
        if hasattr(route, name):
            props[name] = getattr(route, name)
    features = [{"type": "Feature", "geometry": {"type": "LineString", "coordinates": coords}, "properties": props}]
    features += [{"type": "Feature", "geometry": {"type": "Point", "coordinates": c},
                  "properties": {"kind": "stop", "node": v, "name": node_name(names, v), "order": k}}
                 for k, (v, c) in enumerate(zip(nodes, coords))]
    data = {"type": "FeatureCollection", "features": features}
    _write(json.dumps(data), path, overwrite)
    return data


def report_to_geojson(graph: _core.OperatingGraph, report: _core.MissionReport, frame: LocalFrame, *,
                      names: Optional[Sequence[str]] = None, path: Optional[PathLike] = None,
                      overwrite: bool = False) -> Dict[str, Any]:
    """A mission as a FeatureCollection: each flown leg's path (kind "leg": its number from 1, from,
    to and their names, expected, actual, planned and start times, path status), the first route
    and every re-planned route (kind "planned_route", with the re-route's reason), and the visited
    nodes in order (kind "visit", with their names). Properties of the mission (status, policy,
    times) sit on the collection."""
    frame = _need_frame(frame)
    names = check_names(names, graph.n_nodes)
    features: List[Dict[str, Any]] = []
    for k, leg in enumerate(report.legs, 1):
        features.append({"type": "Feature", "geometry": {"type": "LineString", "coordinates": _positions(frame, leg.path)},
                         "properties": {"kind": "leg", "leg": k, "from": leg.from_node, "to": leg.to_node,
                                        "from_name": node_name(names, leg.from_node),
                                        "to_name": node_name(names, leg.to_node),
                                        "expected_time": _number(leg.expected_time),
                                        "actual_time": _number(leg.actual_time),
                                        "planned_time": _number(leg.planned_time), "start_time": leg.start_time,
                                        "path_status": leg.path_status}})
    routes = [(list(report.first_route), "first route")] + [(list(r.new_route), r.reason) for r in report.reroutes]
    for k, (nodes, why) in enumerate(routes):
        nodes = _nodes(graph, nodes)
        features.append({"type": "Feature",
                         "geometry": {"type": "LineString", "coordinates": _positions(frame, graph.positions[nodes])
                                      if nodes else []},
                         "properties": {"kind": "planned_route", "index": k, "nodes": nodes,
                                        "names": [node_name(names, v) for v in nodes], "reason": why}})
    visited = _nodes(graph, list(report.visited))
    for k, (v, c) in enumerate(zip(visited, _positions(frame, graph.positions[visited]))):
        features.append({"type": "Feature", "geometry": {"type": "Point", "coordinates": c},
                         "properties": {"kind": "visit", "node": v, "name": node_name(names, v), "order": k}})
    summary = {key: value for key, value in report_to_dict(report).items() if key != "legs" and key != "reroutes"}
    data = {"type": "FeatureCollection", "properties": summary, "features": features}
    _write(json.dumps(data), path, overwrite)
    return data


LEG_COLUMNS = ("leg", "from_node", "from_name", "to_node", "to_name", "start_time_s", "expected_time_s",
               "actual_time_s", "planned_time_s", "compute_time_s", "path_status")


def legs_to_csv(report: _core.MissionReport, *, names: Optional[Sequence[str]] = None,
                path: Optional[PathLike] = None, overwrite: bool = False) -> str:
    """The flown legs as CSV, one row per leg numbered from 1, each node with its name (its number
    without names); times in seconds (an unflyable leg's is 'inf')."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(LEG_COLUMNS)
    for k, leg in enumerate(report.legs, 1):
        w.writerow([k, leg.from_node, node_name(names, leg.from_node), leg.to_node, node_name(names, leg.to_node),
                    repr(leg.start_time), repr(leg.expected_time), repr(leg.actual_time), repr(leg.planned_time),
                    repr(leg.compute_time), leg.path_status])
    _write(out.getvalue(), path, overwrite)
    return out.getvalue()


def route_to_csv(graph: _core.OperatingGraph, route: Any, *, frame: Optional[LocalFrame] = None,
                 names: Optional[Sequence[str]] = None, path: Optional[PathLike] = None,
                 overwrite: bool = False) -> str:
    """A route's stops as CSV: order, node, name, x_m, y_m, z_m and, given the frame, lon_deg and
    lat_deg."""
    names = check_names(names, graph.n_nodes)
    nodes = _nodes(graph, _route_nodes(route))
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(["order", "node", "name", "x_m", "y_m", "z_m"] + (["lon_deg", "lat_deg"] if frame is not None else []))
    for k, v in enumerate(nodes):
        x, y, z = (float(c) for c in graph.positions[v])
        row = [k, v, node_name(names, v), repr(x), repr(y), repr(z)]
        if frame is not None:
            lon, lat = _need_frame(frame).to_lonlat(x, y)
            row += [repr(float(lon)), repr(float(lat))]
        w.writerow(row)
    _write(out.getvalue(), path, overwrite)
    return out.getvalue()


def report_to_json(report: _core.MissionReport, *, paths: bool = True, path: Optional[PathLike] = None,
                   overwrite: bool = False) -> str:
    """The whole report as JSON (with each leg's path samples unless paths=False)."""
    text = json.dumps(report_to_dict(report, paths=paths), indent=1)
    _write(text, path, overwrite)
    return text
