"""An interactive mission map: one self-contained HTML page (plotly; ``pip install auvplan[plots]``)
with the current field, the operating graph, the first route, the re-routes and the flown legs, each a
layer the legend turns on and off, with hover details (a leg's expected and flown time, a node's name
and score).

plotly draws both cases with one library and no outside resources: the local frame in metres, and
geographic missions in longitude and latitude (axes scaled so that a degree of longitude is as long
as it is at the mission's latitude). The page embeds plotly.js, so it opens offline.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, List, Optional, Sequence, Union

import numpy as np

from . import _core
from .frame import LocalFrame
from .report import check_names, node_name

PathLike = Union[str, Path]


def _plotly():
    try:
        import plotly.graph_objects as go
    except ImportError:  # pragma: no cover - the extra is missing
        raise ImportError("the mission map needs plotly: pip install 'auvplan[plots]'") from None
    return go


def mission_map(graph: _core.OperatingGraph, report: _core.MissionReport, *,
                field: Optional[_core.CurrentField] = None, frame: Optional[LocalFrame] = None,
                names: Optional[Sequence[str]] = None, title: str = "", path: Optional[PathLike] = None,
                overwrite: bool = False) -> str:
    """The mission as a self-contained HTML page; returns the HTML and, given path, writes it (an
    existing file only with overwrite=True). field: drawn underneath (current speed shaded, arrows
    its direction), sampled at the mission's start. frame: draw in longitude and latitude."""
    from .export import _write

    go = _plotly()
    names = check_names(names, graph.n_nodes)
    if frame is not None and not isinstance(frame, LocalFrame):
        raise ValueError(f"frame = {frame!r}: must be a LocalFrame or None")
    pos = np.asarray(graph.positions, float)

    def xy(points: np.ndarray):
        points = np.asarray(points, float).reshape(-1, 3)
        if frame is None:
            return points[:, 0], points[:, 1]
        lon, lat = frame.to_lonlat(points[:, 0], points[:, 1])
        return np.atleast_1d(lon), np.atleast_1d(lat)

    traces: List[Any] = []
    lo, hi = pos[:, :2].min(0), pos[:, :2].max(0)
    pad = 0.05 * max(float(np.max(hi - lo)), 1.0)
    if field is not None:
        traces += _field_layers(go, field, (lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad), frame)
    ex, ey = [], []
    for a, b in np.asarray(graph.edges):
        x, y = xy(pos[[a, b]])
        ex += [x[0], x[1], None]
        ey += [y[0], y[1], None]
    traces.append(go.Scatter(x=ex, y=ey, mode="lines", line=dict(color="#bbbbbb", width=1), name="graph edges",
                             hoverinfo="skip"))
    x, y = xy(pos)
    scores = np.asarray(graph.scores, float)
    traces.append(go.Scatter(
        x=x, y=y, mode="markers+text", text=[node_name(names, v) for v in range(graph.n_nodes)],
        textposition="top right", textfont=dict(size=9, color="#555555"),
        marker=dict(size=6 + 8 * scores / max(scores.max(), 1e-12), color="#444444"), name="waypoints",
        hovertext=[f"node {v} ({node_name(names, v)}), score {scores[v]:g}" for v in range(graph.n_nodes)],
        hoverinfo="text"))
    routes = [("first route", "the route planned at the start", list(report.first_route))] + [
        (f"re-route {k} at {node_name(names, r.at_node)}", f"re-route {k}: {r.reason}", list(r.new_route))
        for k, r in enumerate(report.reroutes, 1) if len(r.new_route)]
    for k, (label, why, nodes) in enumerate(routes):
        x, y = xy(pos[nodes])
        traces.append(go.Scatter(x=x, y=y, mode="lines", name=label, line=dict(width=2, dash="solid" if k == 0 else "dash"),
                                 hovertext=why, hoverinfo="text"))
    for k, leg in enumerate(report.legs, 1):
        x, y = xy(leg.path)
        late = leg.actual_time - leg.expected_time
        text = (f"leg {k}: {node_name(names, leg.from_node)} to {node_name(names, leg.to_node)}<br>"
                f"expected t_ij {leg.expected_time:.1f} s, flown {leg.actual_time:.1f} s ({late:+.1f} s)<br>"
                f"left at {leg.start_time:.0f} s, path {leg.path_status}")
        traces.append(go.Scatter(x=x, y=y, mode="lines", line=dict(color="black", width=2.5), name="flown legs",
                                 legendgroup="flown", showlegend=k == 1, hovertext=text, hoverinfo="text"))
    for k, r in enumerate(report.reroutes, 1):
        x, y = xy(pos[[r.at_node]])
        traces.append(go.Scatter(x=x, y=y, mode="markers", marker=dict(symbol="triangle-up", size=14, color="red"),
                                 name="re-planned here", legendgroup="replan", showlegend=k == 1,
                                 hovertext=f"re-route {k} at {node_name(names, r.at_node)}: {r.reason}, "
                                           f"{r.remaining_time:.0f} s left", hoverinfo="text"))
    fig = go.Figure(traces)
    heading = title or (f"Mission: {report.status}, {len(report.visited)} nodes visited, {len(report.reroutes)} "
                        f"re-route(s), {report.remaining_time:.0f} s of {report.battery_time:.0f} s left")
    fig.update_layout(title=heading, template="plotly_white", hovermode="closest",
                      legend=dict(x=1.02, y=1.0), width=1000, height=800)
    if frame is None:
        fig.update_xaxes(title="x east (m)")
        fig.update_yaxes(title="y north (m)", scaleanchor="x", scaleratio=1.0)
    else:
        fig.update_xaxes(title="longitude (°)")
        fig.update_yaxes(title="latitude (°)", scaleanchor="x", scaleratio=1.0 / math.cos(math.radians(frame.lat)))
    html = fig.to_html(include_plotlyjs=True, full_html=True, div_id="mission-map")
    _write(html, path, overwrite)
    return html


def _field_layers(go, field: _core.CurrentField, extent, frame: Optional[LocalFrame]) -> List[Any]:
    """The current's speed as a shaded layer and its direction as short arrows (lines with a dot)."""
    x0, x1, y0, y1 = extent
    gx, gy = np.linspace(x0, x1, 60), np.linspace(y0, y1, 60)
    X, Y = np.meshgrid(gx, gy)
    uv = field.sample(np.column_stack([X.ravel(), Y.ravel()]))
    speed = np.hypot(uv[:, 0], uv[:, 1]).reshape(X.shape)
    if frame is None:
        ax, ay = gx, gy
    else:
        lon, _ = frame.to_lonlat(gx, np.full_like(gx, 0.5 * (y0 + y1)))
        _, lat = frame.to_lonlat(np.full_like(gy, 0.5 * (x0 + x1)), gy)
        ax, ay = np.atleast_1d(lon), np.atleast_1d(lat)
    layers = [go.Heatmap(x=ax, y=ay, z=speed, colorscale="Blues", opacity=0.6, name="current speed",
                         colorbar=dict(title="m/s", x=1.02, len=0.35, y=0.0, yanchor="bottom"), showlegend=True,
                         hovertemplate="current %{z:.2f} m/s<extra></extra>")]
    step = 5
    ux, uy, scale = [], [], 0.6 * (x1 - x0) / 60 * step / max(float(np.nanmax(speed)), 1e-9)
    for j in range(0, len(gy), step):
        for i in range(0, len(gx), step):
            u, v = uv[j * len(gx) + i]
            if not (np.isfinite(u) and np.isfinite(v)):
                continue
            p = np.array([[gx[i], gy[j], 0.0], [gx[i] + scale * u, gy[j] + scale * v, 0.0]])
            if frame is not None:
                lon, lat = frame.to_lonlat(p[:, 0], p[:, 1])
                p = np.column_stack([lon, lat])
            ux += [p[0, 0], p[1, 0], None]
            uy += [p[0, 1], p[1, 1], None]
    layers.append(go.Scatter(x=ux, y=uy, mode="lines", line=dict(color="#3b6ea8", width=1), name="current direction",
                             hoverinfo="skip"))
    return layers
