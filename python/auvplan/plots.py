"""Figures of the paper, drawn from results (needs matplotlib: ``pip install auvplan[plots]``).

Each function returns the matplotlib Figure; ``save="file.png"`` also writes it. Nothing here
re-runs a planner: the figures read the paths and logs they are given.
"""

from __future__ import annotations

import math
from typing import Any, Iterable, Optional, Sequence, Tuple

import numpy as np

from . import _core


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError("auvplan.plots needs matplotlib: pip install 'auvplan[plots]'") from e
    return plt


def _points(path: Any, name: str) -> np.ndarray:
    """(m, 2|3) points of a LocalPath, a ReferencePath or an array."""
    p = getattr(path, "points", path)
    arr = np.asarray(p, dtype=float)
    if arr.ndim != 2 or arr.shape[1] not in (2, 3) or arr.shape[0] < 2:
        raise ValueError(f"{name}: must be a path or an (m, 2|3) array with m >= 2, got shape {arr.shape}")
    return arr


def _finish(fig, save: Optional[str]):
    if save is not None:
        fig.savefig(save, dpi=150, bbox_inches="tight")
    return fig


def plot_field(
    field: _core.CurrentField,
    paths: Iterable[Any] = (),
    *,
    extent: Optional[Tuple[float, float, float, float]] = None,
    t: float = 0.0,
    kind: str = "quiver",
    resolution: int = 25,
    labels: Optional[Sequence[str]] = None,
    ax: Any = None,
    save: Optional[str] = None,
):
    """The current field (arrows or streamlines, coloured by speed) with legs over it (Fig. 2).

    paths: LocalPaths, ReferencePaths or (m, 2|3) arrays. extent: (x_min, x_max, y_min, y_max) in
    m; by default a grid field's own extent, else the paths' box with a margin. t: the time at
    which the field is drawn. kind: "quiver" or "streamplot".
    """
    if kind not in ("quiver", "streamplot"):
        raise ValueError(f"kind = {kind!r}: must be 'quiver' or 'streamplot'")
    if isinstance(resolution, bool) or not isinstance(resolution, (int, np.integer)) or resolution < 2:
        raise ValueError(f"resolution = {resolution!r}: must be an integer >= 2")
    tracks = [_points(p, f"paths[{i}]") for i, p in enumerate(paths)]
    if labels is not None and len(labels) != len(tracks):
        raise ValueError(f"labels: {len(labels)} given for {len(tracks)} paths")
    if extent is None:
        if isinstance(field, _core.GridCurrentField):
            extent = (field.x[0], field.x[-1], field.y[0], field.y[-1])
        elif isinstance(field, _core.CurvilinearCurrentField):
            extent = (field.px.min(), field.px.max(), field.py.min(), field.py.max())
        elif tracks:
            allp = np.vstack([p[:, :2] for p in tracks])
            lo, hi = allp.min(0), allp.max(0)
            pad = 0.15 * max(hi[0] - lo[0], hi[1] - lo[1], 1e-9)
            extent = (lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad)
        else:
            raise ValueError("extent: needed when the field is not a grid and no paths are given")
    x0, x1, y0, y1 = (float(v) for v in extent)
    if not (x1 > x0 and y1 > y0):
        raise ValueError(f"extent = {extent!r}: needs x_min < x_max and y_min < y_max")

    plt = _pyplot()
    fig = ax.figure if ax is not None else plt.subplots(figsize=(7, 6))[0]
    ax = ax if ax is not None else fig.axes[0]
    xs, ys = np.linspace(x0, x1, resolution), np.linspace(y0, y1, resolution)
    gx, gy = np.meshgrid(xs, ys)
    uv = field.sample(np.column_stack([gx.ravel(), gy.ravel()]), t=t)  # NaN (blank) on land and off the data
    u, v = uv[:, 0].reshape(gx.shape), uv[:, 1].reshape(gx.shape)
    speed = np.hypot(u, v)
    _draw_land(ax, field, (x0, x1, y0, y1), t)
    if kind == "quiver":
        q = ax.quiver(gx, gy, u, v, speed, cmap="viridis", angles="xy")
        fig.colorbar(q, ax=ax, label="current speed (m/s)")
    else:
        s = ax.streamplot(xs, ys, u, v, color=speed, cmap="viridis", density=1.2)
        fig.colorbar(s.lines, ax=ax, label="current speed (m/s)")
    _draw_zones(ax, field)
    for i, p in enumerate(tracks):
        label = labels[i] if labels is not None else None
        line = ax.plot(p[:, 0], p[:, 1], lw=2, label=label)[0]
        ax.plot(p[0, 0], p[0, 1], "o", color=line.get_color())
        ax.plot(p[-1, 0], p[-1, 1], "s", color=line.get_color())
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.set_title("Current field and local paths")
    if labels is not None:
        ax.legend(loc="best")
    return _finish(fig, save)


def _draw_land(ax, field, extent, t: float, cells: int = 240) -> None:
    """Where the field has no water (land in the data, an obstacle, the seabed) or no data, in a
    light sand colour, from the field's own sample() on a fine grid (zones are outlined after)."""
    if not field.has_gaps:
        return
    x0, x1, y0, y1 = extent
    xs, ys = np.linspace(x0, x1, cells), np.linspace(y0, y1, cells)
    gx, gy = np.meshgrid(xs, ys)
    dry = ~np.isfinite(field.sample(np.column_stack([gx.ravel(), gy.ravel()]), t=t)[:, 0]).reshape(gx.shape)
    if dry.any():
        from matplotlib.colors import ListedColormap

        ax.pcolormesh(xs, ys, np.where(dry, 1.0, np.nan), cmap=ListedColormap(["#e8dcc0"]), shading="auto",
                      zorder=0.5, rasterized=True)


def plot_seabed_profiles(
    paths: Iterable[Any],
    seabed: Any,
    *,
    min_altitude: Optional[float] = None,
    labels: Optional[Sequence[str]] = None,
    ax: Any = None,
    save: Optional[str] = None,
):
    """Each leg's depth along its track (km flown) over the seabed beneath it: the vehicle's depth,
    the seabed's, and the seabed less the minimum altitude (the deepest the vehicle may be there).

    paths: LocalPaths or (m, 3) arrays (x, y, depth). seabed: a Bathymetry, an Obstacles or an
    ObstructedField carrying one. min_altitude: by default the Obstacles' own.
    """
    obstacles = seabed.obstacles if isinstance(seabed, _core.ObstructedField) else seabed
    if isinstance(obstacles, _core.Obstacles):
        if min_altitude is None:
            min_altitude = obstacles.min_altitude
        seabed = obstacles.bathymetry
    if not isinstance(seabed, _core.Bathymetry):
        raise ValueError("seabed: needs a Bathymetry, or Obstacles / an ObstructedField that carry one")
    min_altitude = 0.0 if min_altitude is None else float(min_altitude)
    tracks = [_points(p, f"paths[{i}]") for i, p in enumerate(paths)]
    if any(p.shape[1] < 3 for p in tracks):
        raise ValueError("paths: need (x, y, depth) points for a depth profile")
    if labels is not None and len(labels) != len(tracks):
        raise ValueError(f"labels: {len(labels)} given for {len(tracks)} paths")
    plt = _pyplot()
    fig = ax.figure if ax is not None else plt.subplots(figsize=(8, 4))[0]
    ax = ax if ax is not None else fig.axes[0]
    offset, beds = 0.0, []
    for i, p in enumerate(tracks):
        s = offset + np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p[:, :2], axis=0).T))]) / 1e3
        bed = seabed.depth(p[:, :2])
        beds.append((s, bed))
        label = labels[i] if labels is not None else f"leg {i + 1}"
        line = ax.plot(s, p[:, 2], lw=2, label=label)[0]
        if min_altitude > 0.0:
            ax.plot(s, bed - min_altitude, ":", color=line.get_color(), lw=1)
        offset = s[-1]
    finite = [b[np.isfinite(b)] for _, b in beds]
    bottom = 1.05 * max((float(b.max()) for b in finite if b.size), default=1.0) + 1.0
    for s, bed in beds:
        ax.fill_between(s, bed, bottom, color="#c9b48a", lw=0, zorder=0)
        ax.plot(s, bed, color="#8a6d3b", lw=1)
    ax.set_ylim(bottom, min(0.0, ax.get_ylim()[0]))
    ax.set_xlabel("distance flown (km)")
    ax.set_ylabel("depth (m)")
    ax.set_title("Depth along each leg over the seabed" + (f" (dotted: {min_altitude:g} m above it)"
                                                            if min_altitude > 0.0 else ""))
    ax.legend(loc="best", fontsize="small")
    return _finish(fig, save)


def _draw_zones(ax, field) -> None:
    """An ObstructedField's no-go zones as grey areas (holes left open), outlined; zones that hold
    only between two depths hatched."""
    if not isinstance(field, _core.ObstructedField):
        return
    from matplotlib.patches import PathPatch
    from matplotlib.path import Path as MplPath

    for zone in field.obstacles.zones:
        verts, codes = [], []
        for ring in zone.rings:
            closed = np.vstack([ring, ring[:1]])
            verts.extend(closed.tolist())
            codes.extend([MplPath.MOVETO] + [MplPath.LINETO] * (len(ring) - 1) + [MplPath.CLOSEPOLY])
        partial = np.isfinite(zone.min_depth) or np.isfinite(zone.max_depth)
        ax.add_patch(PathPatch(MplPath(verts, codes), facecolor="0.75" if not partial else "none",
                               edgecolor="0.35", hatch="//" if partial else None, lw=1, zorder=3))


# The paper's Fig. 3b shows v_x, v_y, θ and ψ; the physical model adds the crab angle and the
# current shortfall, drawn only when they are non-zero somewhere.
_VIOLATIONS = [
    ("surge", r"$v_x$ (m/s)"),
    ("sway", r"$v_y$ (m/s)"),
    ("pitch", r"$\theta$ (rad)"),
    ("yaw_rate", r"$\dot\psi$ (rad/s)"),
    ("crab", "crab angle (rad)"),
    ("current", "current shortfall (m/s)"),
]


def plot_convergence(path: Any, *, vehicle: Optional[_core.Vehicle] = None, save: Optional[str] = None):
    """The search of one leg (Fig. 3): (a) how far the population's cost lies above the final best,
    on a log scale (best so far, median, interquartile band, worst), so that the last seconds of
    improvement show as clearly as the first thousands; (b) each constraint's violation by the best
    path, as a share of its limit when the vehicle is given (1 = twice the limit), else in its unit.

    path: a LocalPath (or its .log).
    """
    log = getattr(path, "log", path)
    if not isinstance(log, _core.LocalPathLog):
        raise ValueError(f"path = {path!r}: must be a LocalPath or a LocalPathLog")
    if len(log) == 0:
        raise ValueError("path: its log is empty (nothing to plot)")
    plt = _pyplot()
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    it = log.iteration
    final = float(log.best[-1])
    floor = max(1e-3, 1e-6 * abs(final)) if np.isfinite(final) else 1e-3

    def above(series):
        return np.maximum(np.asarray(series, float) - final, floor)

    a.fill_between(it, above(log.q25), above(log.q75), alpha=0.3, label="population 25-75 %")
    a.plot(it, above(log.median), label="population median")
    a.plot(it, above(log.worst), lw=0.8, alpha=0.7, label="population worst")
    a.plot(it, above(log.best), lw=2, color="k", label="best so far")
    a.set_yscale("log")
    a.set_xlabel("iteration")
    a.set_ylabel(r"cost above the final best $C_\wp - C^*$ (s)")
    a.set_title(f"(a) population cost (final best {final:.1f} s; floor {floor:.0e} s)")
    a.legend(loc="best")
    limits = {} if vehicle is None else {"surge": vehicle.surge_max, "sway": vehicle.sway_max,
                                         "pitch": vehicle.pitch_max, "yaw_rate": vehicle.yaw_rate_max,
                                         "crab": vehicle.crab_angle_max, "current": vehicle.speed}
    violations = log.violations
    drawn = 0
    for key, label in _VIOLATIONS:
        series = np.asarray(violations[key], float)
        if not np.any(series > 0):
            continue
        limit = limits.get(key, math.inf)
        if math.isfinite(limit) and limit > 0:
            series, label = series / limit, label.split(" (")[0] + " / its limit"
        b.plot(it, series, label=label)
        drawn += 1
    b.set_xlabel("iteration")
    b.set_xlim(it[0], it[-1])
    b.set_ylabel("violation / limit" if vehicle is not None else "violation of the best path")
    b.set_title("(b) constraint violations of the best path")
    if drawn:
        b.legend(loc="best")
        b.set_ylim(bottom=0)
    else:
        b.text(0.5, 0.5, "no constraint violated\nby the best path at any iteration", ha="center", va="center",
               transform=b.transAxes)
        b.set_yticks([])
    fig.tight_layout()
    return _finish(fig, save)


_ROUTE_STYLES = ["-", "--", "-.", ":"]


def plot_routes(
    graph: _core.OperatingGraph,
    routes: Iterable[Any] = (),
    *,
    labels: Optional[Sequence[str]] = None,
    names: Optional[Sequence[str]] = None,
    field: Optional[_core.CurrentField] = None,
    ax: Any = None,
    save: Optional[str] = None,
):
    """The operating graph (nodes sized by score and labelled with their names, or their numbers;
    edges thin) with routes over it, each in its own colour and line style (the paper's Fig. 6
    shows a mission's first route and each re-planned one). The first route's start is a circle,
    every route's end a square, and a later route's first node (where the vehicle re-planned) a
    triangle; the legend, outside the map, says so. routes: Route objects or node lists. field:
    drawn underneath when given."""
    node_lists = [list(getattr(r, "nodes", r)) for r in routes]
    for i, nodes in enumerate(node_lists):
        if any(not (0 <= int(v) < graph.n_nodes) for v in nodes):
            raise ValueError(f"routes[{i}]: a node outside the graph's {graph.n_nodes} nodes")
    if labels is not None and len(labels) != len(node_lists):
        raise ValueError(f"labels: {len(labels)} given for {len(node_lists)} routes")
    if names is not None and len(names) != graph.n_nodes:
        raise ValueError(f"names: {len(names)} names for a graph of {graph.n_nodes} nodes")
    plt = _pyplot()
    fig = ax.figure if ax is not None else plt.subplots(figsize=(8.5, 6))[0]
    ax = ax if ax is not None else fig.axes[0]
    pos = graph.positions
    if field is not None:
        lo, hi = pos[:, :2].min(0), pos[:, :2].max(0)
        pad = 0.05 * max(hi[0] - lo[0], hi[1] - lo[1], 1e-9)
        plot_field(field, extent=(lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad), ax=ax)
    for a, b in graph.edges:
        ax.plot(pos[[a, b], 0], pos[[a, b], 1], color="0.75", lw=0.6, zorder=1)
    scores = graph.scores
    ax.scatter(pos[:, 0], pos[:, 1], s=12 + 30 * scores / max(scores.max(), 1e-12), color="0.35", zorder=2)
    if graph.n_nodes <= 200:  # beyond, the labels would hide the map
        for v in range(graph.n_nodes):
            ax.annotate(str(v) if names is None else str(names[v]), (pos[v, 0], pos[v, 1]), xytext=(3, 3),
                        textcoords="offset points", fontsize=7, color="0.25", zorder=11)
    for i, nodes in enumerate(node_lists):
        if not nodes:
            continue
        p = pos[nodes]
        label = labels[i] if labels is not None else f"route {i + 1}"
        line = ax.plot(p[:, 0], p[:, 1], _ROUTE_STYLES[i % len(_ROUTE_STYLES)], lw=2.2 - 0.3 * min(i, 3),
                       label=label, zorder=3 + i)[0]
        ax.plot(p[0, 0], p[0, 1], "o" if i == 0 else "^", ms=9, color=line.get_color(), zorder=10)
        ax.plot(p[-1, 0], p[-1, 1], "s", ms=9, color=line.get_color(), zorder=10)
    ax.set_aspect("equal")
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.set_title("Operating graph and routes")
    if node_lists:
        from matplotlib.lines import Line2D

        keys = [Line2D([], [], marker="o", ls="", color="0.3", ms=8, label="start"),
                Line2D([], [], marker="s", ls="", color="0.3", ms=8, label="a route's end (the target)")]
        if len(node_lists) > 1:
            keys.append(Line2D([], [], marker="^", ls="", color="0.3", ms=8, label="re-planned here"))
        keys.append(Line2D([], [], marker="o", ls="", color="0.35", ms=5, label="waypoint (size: score)"))
        handles, _ = ax.get_legend_handles_labels()
        ax.legend(handles=handles + keys, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0,
                  fontsize=8)
    return _finish(fig, save)


def plot_fleet(
    graph: _core.OperatingGraph,
    report: Any,
    *,
    names: Optional[Sequence[str]] = None,
    field: Optional[_core.CurrentField] = None,
    ax: Any = None,
    save: Optional[str] = None,
):
    """A fleet mission on the map (a FleetReport): the operating graph, each vehicle's flown track in
    a colour of its own (start a circle, end a square, a lost vehicle's last node a cross), and the
    re-allocations: a star where a vehicle re-planned for offered nodes, a ring in its colour round
    each node it took over."""
    plt = _pyplot()
    fig = ax.figure if ax is not None else plt.subplots(figsize=(9, 6.5))[0]
    ax = ax if ax is not None else fig.axes[0]
    plot_routes(graph, [], names=names, field=field, ax=ax)
    pos = graph.positions
    colours = plt.get_cmap("tab10").colors
    from matplotlib.lines import Line2D

    for k, (m, lost) in enumerate(zip(report.vehicles, report.lost)):
        colour = colours[k % len(colours)]
        nodes = list(m.visited)
        p = pos[nodes]
        state = "lost" if lost else m.status.replace("_", " ")
        ax.plot(p[:, 0], p[:, 1], "-", color=colour, lw=2.0, zorder=4, label=f"vehicle {k} ({state})")
        ax.plot(p[0, 0], p[0, 1], "o", ms=9, color=colour, zorder=10)
        ax.plot(p[-1, 0], p[-1, 1], "x" if lost else "s", ms=10, mew=2.5, color=colour, zorder=10)
    for r in report.reallocations:
        colour = colours[r.vehicle % len(colours)]
        ax.plot(pos[r.at_node, 0], pos[r.at_node, 1], "*", ms=14, color=colour, mec="k", mew=0.6, zorder=12)
        for v in r.taken:
            ax.plot(pos[v, 0], pos[v, 1], "o", ms=15, mfc="none", mec=colour, mew=2.0, zorder=11)
    handles, _ = ax.get_legend_handles_labels()
    keys = [Line2D([], [], marker="o", ls="", color="0.3", ms=8, label="start"),
            Line2D([], [], marker="s", ls="", color="0.3", ms=8, label="end (the target)"),
            Line2D([], [], marker="x", ls="", color="0.3", ms=8, mew=2.5, label="lost here")]
    if report.reallocations:
        keys += [Line2D([], [], marker="*", ls="", color="0.6", mec="k", ms=12, label="re-allocated here"),
                 Line2D([], [], marker="o", ls="", mfc="none", mec="0.3", ms=12, mew=2, label="node taken over")]
    ax.legend(handles=handles + keys, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=8)
    ax.set_title(f"Fleet mission: score {report.score:g} (first allocation {report.first_plan.score:g}), "
                 f"{len(report.reallocations)} re-allocations")
    return _finish(fig, save)


def plot_fleet_battery(report: Any, *, ax: Any = None, save: Optional[str] = None):
    """The battery each vehicle of a fleet mission (a FleetReport) has left over mission time: a step
    at every leg's arrival, a lost vehicle's line ending in a cross; the zero line drawn."""
    plt = _pyplot()
    fig = ax.figure if ax is not None else plt.subplots(figsize=(8, 4.5))[0]
    ax = ax if ax is not None else fig.axes[0]
    colours = plt.get_cmap("tab10").colors
    for k, (m, lost) in enumerate(zip(report.vehicles, report.lost)):
        t = [0.0] + [leg.start_time + leg.actual_time for leg in m.legs]
        left = [m.battery_time - x for x in t]
        colour = colours[k % len(colours)]
        state = "lost" if lost else m.status.replace("_", " ")
        ax.plot(t, left, "-o", ms=3, color=colour, label=f"vehicle {k} ({state})")
        if lost:
            ax.plot(t[-1], left[-1], "x", ms=10, mew=2.5, color=colour)
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("mission time (s)")
    ax.set_ylabel("battery left (s)")
    ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]))
    ax.legend(fontsize=8)
    ax.set_title("Battery left per vehicle")
    return _finish(fig, save)
