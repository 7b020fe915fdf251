"""A ``repr`` for every bound class that has none of its own: the class name and the few values
that identify an object (an options object shows all its settings; arrays show their shape)."""

from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from . import _core

# The values that identify an object of each class, in the order shown. Options classes (all plain
# settings) list none: every public setting is shown.
_IDENTIFYING = {
    "BSpline": ("degree", "control_points"),
    "Bathymetry": ("resolution",),
    "BrysonHoField": (),
    "CurrentField": (),
    "CurvilinearCurrentField": ("px", "t"),
    "FleetPlan": ("score", "routes", "wall_time"),
    "FleetReport": ("score", "vehicles", "lost"),
    "FleetSupervisor": ("size",),
    "FleetRequest": ("vehicles", "collected"),
    "GridCurrentField": ("x", "y", "z", "t"),
    "IterationLog": ("iteration", "best"),
    "LambVortexField": ("centers", "circulations"),
    "LegRecord": ("from_node", "to_node", "start_time", "expected_time", "actual_time", "path_status"),
    "LinearShearField": ("rate",),
    "LocalPathLog": ("iteration", "travel_time"),
    "LocalPathProblem": ("dimension", "leg_length"),
    "MissionReport": ("status", "policy", "visited", "reroutes", "remaining_time", "battery_time"),
    "MissionSupervisor": ("current_node", "done"),
    "Obstacles": ("zones", "bathymetry", "max_depth", "min_altitude"),
    "ObstructedField": ("field", "obstacles"),
    "OperatingGraph": ("n_nodes", "n_edges"),
    "PathStates": ("time",),
    "ReallocationRecord": ("vehicle", "at_node", "time", "taken"),
    "RerouteRecord": ("at_node", "remaining_time", "reason", "old_route", "new_route"),
    "RouteRequest": ("start", "target", "budget", "edge_times", "removed_edges", "collected"),
    "SolverSettings": ("foa", "nlopt"),
    "VehicleLoss": ("vehicle", "time"),
}

_OPTIONS = ("FireflyOptions", "FleetMissionOptions", "FleetPlannerOptions", "FleetVehicle", "NloptOptions", "LocalPathOptions", "LocalPathProblemOptions", "MapBounds",
            "MissionOptions", "PathCostOptions", "ReferencePlannerOptions", "RoutePlannerOptions")


def _value(v: Any) -> str:
    if callable(v) and not isinstance(v, (int, float, str)):
        v = v()
    if isinstance(v, np.ndarray):
        return f"array{v.shape}" if v.size > 4 else np.array2string(v, precision=4, separator=", ")
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, tuple)) and len(v) > 6:
        return f"[{len(v)} items]"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, str):
        return repr(v)
    if v is None or isinstance(v, (bool, int)):
        return repr(v)
    text = repr(v)
    return text if len(text) <= 60 and " object at 0x" not in text else type(v).__name__


def _settings(obj: Any) -> Iterable[str]:
    return [name for name in dir(type(obj)) if not name.startswith("_")
            and isinstance(getattr(type(obj), name), property)]


def _make_repr(name: str, fields: tuple):
    def __repr__(self) -> str:
        shown = fields if fields or name not in _OPTIONS else _settings(self)
        parts = []
        for f in shown:
            try:
                parts.append(f"{f}={_value(getattr(self, f))}")
            except Exception:  # noqa: BLE001 - a value that cannot be read is left out, never raised
                continue
        return f"{name}({', '.join(parts)})"

    __repr__.__name__ = "__repr__"
    return __repr__


def install() -> None:
    """Attach the reprs (called once, on import)."""
    for name in (*_IDENTIFYING, *_OPTIONS):
        cls = getattr(_core, name)
        if "__repr__" not in cls.__dict__:
            cls.__repr__ = _make_repr(name, _IDENTIFYING.get(name, ()))
