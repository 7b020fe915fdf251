"""Mission reports as plain data (JSON-ready dicts) and as a terminal table."""

from __future__ import annotations

import math
from typing import Any, Dict

from . import _core


def _number(x: float) -> Any:
    """JSON has no infinity: an unreachable time is null."""
    return None if not math.isfinite(x) else float(x)


def report_to_dict(report: "_core.MissionReport", *, paths: bool = False) -> Dict[str, Any]:
    """The report as JSON-ready data (seconds; a leg's path samples only with paths=True)."""
    legs = []
    for leg in report.legs:
        item = {
            "from": leg.from_node,
            "to": leg.to_node,
            "expected_time": _number(leg.expected_time),
            "actual_time": _number(leg.actual_time),
            "planned_time": _number(leg.planned_time),
            "start_time": _number(leg.start_time),
            "compute_time": leg.compute_time,
            "path_status": leg.path_status,
        }
        if paths:
            item["path"] = leg.path.tolist()
        legs.append(item)
    return {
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
        "reroutes": [
            {"at_node": r.at_node, "reason": r.reason, "old_route": list(r.old_route), "new_route": list(r.new_route),
             "remaining_time": r.remaining_time, "compute_time": r.compute_time}
            for r in report.reroutes
        ],
    }


def legs_table(report: "_core.MissionReport") -> str:
    """A fixed-width table of the legs, then the mission's totals."""
    rerouted_after = {}
    for r in report.reroutes:
        rerouted_after[r.at_node] = rerouted_after.get(r.at_node, 0) + 1
    lines = [f"{'leg':>4} {'from':>5} {'to':>5} {'t_ij (s)':>10} {'flown (s)':>10} {'ms':>7}  "]
    for k, leg in enumerate(report.legs, 1):
        late = leg.actual_time > leg.expected_time * (1 + 1e-12)
        note = "late, re-routed" if late and leg.to_node in rerouted_after else ("late" if late else "")
        lines.append(f"{k:>4} {leg.from_node:>5} {leg.to_node:>5} {leg.expected_time:>10.1f} {leg.actual_time:>10.1f} "
                     f"{1e3 * leg.compute_time:>7.1f}  {note}")
    lines.append(f"{report.status} ({report.policy} policy): {len(report.visited)} nodes visited, "
                 f"{len(report.reroutes)} re-routes, {report.route_time:.0f} s of {report.battery_time:.0f} s flown, "
                 f"{report.remaining_time:.0f} s left, {report.compute_time:.2f} s planning"
                 + (f" - {report.message}" if report.message else ""))
    lines += [f"warning: {w}" for w in report.warnings]
    return "\n".join(lines)
