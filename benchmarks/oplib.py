"""OPLib orienteering instances (TSPLIB graphs with node scores) read as auvplan route requests.

The format is OPLib's (../shared/benchmarks/oplib/FORMAT.md): TSPLIB 95 keywords, plus COST_LIMIT,
NODE_SCORE_SECTION and DEPOT_SECTION. Distances follow TSPLIB 95 exactly (EUC_2D and ATT rounded,
CEIL_2D, GEO on the TSPLIB sphere, explicit matrices in the usual layouts), so that a route's length
is the one EA4OP's scores are measured in. A route is a cycle from the depot back to it whose length
is within COST_LIMIT; its score counts the depot.

OPLib's third generation (scores growing with the distance from the depot) is not among the shared
files; ``generation3`` derives it from a first-generation file with OPLib's own formula,
1 + floor(99 d(depot, i) / max_j d(depot, j)).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass
class Instance:
    name: str
    generation: str
    coordinates: np.ndarray  # (n, 2); zeros for matrices without coordinates
    distances: np.ndarray    # (n, n) integer TSPLIB distances
    scores: np.ndarray       # (n,)
    cost_limit: float
    depot: int               # 0-based

    @property
    def n(self) -> int:
        return len(self.scores)


def _nint(x):
    return np.floor(x + 0.5)


def _geo_radians(v: np.ndarray) -> np.ndarray:
    deg = np.trunc(v)  # TSPLIB's degrees.minutes, with its own value of pi
    return 3.141592 * (deg + 5.0 * (v - deg) / 3.0) / 180.0


def coordinate_distances(kind: str, xy: np.ndarray) -> np.ndarray:
    """TSPLIB 95's distance of each pair for a coordinate EDGE_WEIGHT_TYPE."""
    dx = xy[:, None, 0] - xy[None, :, 0]
    dy = xy[:, None, 1] - xy[None, :, 1]
    if kind == "EUC_2D":
        return _nint(np.sqrt(dx * dx + dy * dy))
    if kind == "CEIL_2D":
        return np.ceil(np.sqrt(dx * dx + dy * dy))
    if kind == "ATT":
        r = np.sqrt((dx * dx + dy * dy) / 10.0)
        t = _nint(r)
        return np.where(t < r, t + 1.0, t)
    if kind == "GEO":
        lat, lon = _geo_radians(xy[:, 0]), _geo_radians(xy[:, 1])
        q1 = np.cos(lon[:, None] - lon[None, :])
        q2 = np.cos(lat[:, None] - lat[None, :])
        q3 = np.cos(lat[:, None] + lat[None, :])
        d = np.trunc(6378.388 * np.arccos(np.clip(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0)) + 1.0)
        np.fill_diagonal(d, 0.0)
        return d
    raise ValueError(f"EDGE_WEIGHT_TYPE = {kind}: not supported")


def explicit_distances(layout: str, values: list[float], n: int) -> np.ndarray:
    """An EDGE_WEIGHT_SECTION in one of TSPLIB's matrix layouts."""
    d = np.zeros((n, n))
    it = iter(values)
    if layout == "FULL_MATRIX":
        for i in range(n):
            for j in range(n):
                d[i, j] = next(it)
        return d
    for i in range(n):
        if layout == "UPPER_ROW":
            cols = range(i + 1, n)
        elif layout == "UPPER_DIAG_ROW":
            cols = range(i, n)
        elif layout == "LOWER_ROW":
            cols = range(0, i)
        elif layout == "LOWER_DIAG_ROW":
            cols = range(0, i + 1)
        else:
            raise ValueError(f"EDGE_WEIGHT_FORMAT = {layout}: not supported")
        for j in cols:
            d[i, j] = d[j, i] = next(it)
    return d


def read(path: Path, generation: str = "") -> Instance:
    text = Path(path).read_text().splitlines()
    spec: dict[str, str] = {}
    sections: dict[str, list[str]] = {}
    current = None
    for line in text:
        s = line.strip()
        if not s or s == "EOF":
            continue
        first = s.split()[0].rstrip(":")
        if first.endswith("_SECTION"):
            current = first
            sections[current] = []
        elif current is not None and (first[0].isdigit() or first[0] in "+-."):
            sections[current].append(s)
        else:
            key, value = s.split(":", 1)
            spec[key.strip()] = value.strip()
            current = None
    n = int(spec["DIMENSION"])
    kind = spec["EDGE_WEIGHT_TYPE"]
    xy = np.zeros((n, 2))
    for name in ("NODE_COORD_SECTION", "DISPLAY_DATA_SECTION"):
        if name in sections:
            rows = [r.split() for r in sections[name]]
            for r in rows[:n]:
                xy[int(r[0]) - 1] = float(r[1]), float(r[2])
            break
    if kind == "EXPLICIT":
        values = [float(v) for r in sections["EDGE_WEIGHT_SECTION"] for v in r.split()]
        distances = explicit_distances(spec["EDGE_WEIGHT_FORMAT"], values, n)
    else:
        distances = coordinate_distances(kind, xy)
    scores = np.zeros(n)
    for r in sections["NODE_SCORE_SECTION"]:
        i, s = r.split()[:2]
        scores[int(i) - 1] = float(s)
    depot = int(sections.get("DEPOT_SECTION", ["1"])[0].split()[0]) - 1
    return Instance(spec["NAME"], generation, xy, distances, scores, float(spec["COST_LIMIT"]), depot)


def generation3(instance: Instance) -> Instance:
    """OPLib's third generation on the same graph and cost limit: scores growing with the distance
    from the depot (1 + floor(99 d(depot, i) / max_j d(depot, j)))."""
    d = instance.distances[instance.depot]
    scores = 1.0 + np.floor(99.0 * d / d.max())
    return Instance(instance.name, "gen3", instance.coordinates, instance.distances, scores, instance.cost_limit,
                    instance.depot)


def as_request(instance: Instance):
    """The complete graph, its edge times (the distances) and the depot, for plan_route."""
    import auvplan as ap

    n = instance.n
    i, j = np.triu_indices(n, 1)
    edges = np.column_stack([i, j])
    graph = ap.OperatingGraph(np.column_stack([instance.coordinates, np.zeros(n)]), edges, instance.scores)
    times = instance.distances[i, j].astype(float)
    return graph, times


def route_length(instance: Instance, nodes) -> float:
    nodes = list(nodes)
    return float(sum(instance.distances[a, b] for a, b in zip(nodes, nodes[1:])))
