"""Mission reports as plain data (JSON-ready dicts) and as a terminal table.

Nodes are shown by name wherever a person reads them: `names` (one string per graph node; a
scenario's are ``Scenario.node_names()``: its waypoints' names, else the node numbers) puts a
name beside every node number. Legs are numbered from 1 everywhere (table, CSV, GeoJSON)."""

from __future__ import annotations

import math
from typing import Any, Dict, Optional, Sequence

from . import _core


def _number(x: float) -> Any:
    """JSON has no infinity: an unreachable time is null."""
    return None if not math.isfinite(x) else float(x)


def node_name(names: Optional[Sequence[str]], node: int) -> str:
    """A node's name: names[node], or its number when there are no names."""
    return str(node) if names is None else str(names[node])


def check_names(names: Optional[Sequence[str]], n_nodes: int) -> Optional[Sequence[str]]:
    """names, checked to name every node (None passes)."""
    if names is not None and len(names) != n_nodes:
        raise ValueError(f"names: {len(names)} names for a graph of {n_nodes} nodes; give one per node")
    return names


def report_to_dict(report: _core.MissionReport, *, paths: bool = False,
                   names: Optional[Sequence[str]] = None) -> Dict[str, Any]:
    """The report as JSON-ready data (seconds; a leg's path samples only with paths=True; with
    names, each node number has its name beside it: from_name, visited_names, ...)."""
    legs = []
    for k, leg in enumerate(report.legs, 1):
        item = {
            "leg": k,
            "from": leg.from_node,
            "to": leg.to_node,
            "expected_time": _number(leg.expected_time),
            "actual_time": _number(leg.actual_time),
            "planned_time": _number(leg.planned_time),
            "start_time": _number(leg.start_time),
            "compute_time": leg.compute_time,
            "path_status": leg.path_status,
        }
        if names is not None:
            item["from_name"], item["to_name"] = node_name(names, leg.from_node), node_name(names, leg.to_node)
        if paths:
            item["path"] = leg.path.tolist()
        legs.append(item)
    reroutes = []
    for r in report.reroutes:
        item = {"at_node": r.at_node, "reason": r.reason, "old_route": list(r.old_route), "new_route": list(r.new_route),
                "remaining_time": r.remaining_time, "compute_time": r.compute_time}
        if names is not None:
            item["at_name"] = node_name(names, r.at_node)
            item["new_route_names"] = [node_name(names, v) for v in r.new_route]
        reroutes.append(item)
    data = {
        "status": report.status,
        "message": report.message,
        "policy": report.policy,
        "visited": list(report.visited),
        "first_route": list(report.first_route),
        "battery_time": report.battery_time,
        "route_time": _number(report.route_time),
        "remaining_time": _number(report.remaining_time),
        "route_compute_time": report.route_compute_time,
        "path_compute_time": report.path_compute_time,
        "compute_time": report.compute_time,
        "mission_cost": _number(report.mission_cost),
        "score": report.score,
        "warnings": list(report.warnings),
        "dropped_edges": [{"edge": d.edge, "from_node": d.from_node, "to_node": d.to_node, "reason": d.reason}
                          for d in report.dropped_edges],
        "legs": legs,
        "reroutes": reroutes,
    }
    if names is not None:
        data["visited_names"] = [node_name(names, v) for v in report.visited]
        data["first_route_names"] = [node_name(names, v) for v in report.first_route]
    return data


def legs_table(report: _core.MissionReport, names: Optional[Sequence[str]] = None) -> str:
    """A fixed-width table of the legs (numbered from 1; nodes by name when names are given), then
    the mission's totals."""
    rerouted_after = {}
    for r in report.reroutes:
        rerouted_after[r.at_node] = rerouted_after.get(r.at_node, 0) + 1
    shown = [(node_name(names, leg.from_node), node_name(names, leg.to_node)) for leg in report.legs]
    width = max([5] + [max(len(a), len(b)) for a, b in shown])
    lines = [f"{'leg':>4} {'from':>{width}} {'to':>{width}} {'t_ij (s)':>10} {'flown (s)':>10} {'ms':>7}  "]
    for k, (leg, (a, b)) in enumerate(zip(report.legs, shown), 1):
        late = leg.actual_time > leg.expected_time * (1 + 1e-12)
        note = "late, re-routed" if late and leg.to_node in rerouted_after else ("late" if late else "")
        lines.append(f"{k:>4} {a:>{width}} {b:>{width}} {leg.expected_time:>10.1f} {leg.actual_time:>10.1f} "
                     f"{1e3 * leg.compute_time:>7.1f}  {note}")
    lines.append(f"{report.status} ({report.policy} policy): {len(report.visited)} nodes visited, "
                 f"{len(report.reroutes)} re-routes, {report.route_time:.0f} s of {report.battery_time:.0f} s flown, "
                 f"{report.remaining_time:.0f} s left, {report.compute_time:.2f} s planning"
                 + (f" - {report.message}" if report.message else ""))
    lines += [f"warning: {w}" for w in report.warnings]
    return "\n".join(lines)
