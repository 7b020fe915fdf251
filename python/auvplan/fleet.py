"""ap.plan_fleet: the routes of several vehicles sharing one operating graph (the team orienteering
problem with currents), each vehicle with its own start, target, battery and speed."""

from __future__ import annotations

from typing import Any, Iterable, Mapping, Optional, Sequence

from . import _core, _options
from .route import _node, request as _route_request

# What a vehicle's entry may hold; start, target and budget are required.
_VEHICLE_KEYS = ("start", "target", "budget", "vehicle", "edge_times", "delays", "removed_edges", "collected")


def fleet_request(graph: _core.OperatingGraph, vehicles: Sequence[Mapping[str, Any]], *,
                  field: Optional[_core.CurrentField] = None, cost_model: str = "physical",
                  collected: Optional[Iterable[int]] = None) -> _core.FleetRequest:
    """The FleetRequest plan_fleet builds: one RouteRequest per vehicle entry (as plan_route builds
    it; each vehicle's edge times from its own ``vehicle`` through ``field``, or its ``edge_times``)."""
    if isinstance(vehicles, Mapping) or isinstance(vehicles, (str, bytes)):
        raise ValueError(f"vehicles = {vehicles!r}: must be a list of vehicle entries (dicts)")
    try:
        entries = list(vehicles)
    except TypeError:
        raise ValueError(f"vehicles = {vehicles!r}: must be a list of vehicle entries (dicts)") from None
    if not entries:
        raise ValueError("vehicles = []: a fleet needs at least one vehicle")
    r = _core.FleetRequest()
    requests = []
    for k, entry in enumerate(entries):
        name = f"vehicles[{k}]"
        if not isinstance(entry, Mapping):
            raise ValueError(f"{name} = {entry!r}: must be a dict with start, target, budget and vehicle")
        unknown = sorted(set(entry) - set(_VEHICLE_KEYS))
        if unknown:
            raise ValueError(f"{name}: unknown key {unknown[0]!r} (known: {', '.join(_VEHICLE_KEYS)})")
        missing = [key for key in ("start", "target", "budget") if key not in entry]
        if missing:
            raise ValueError(f"{name}: missing {missing[0]!r}")
        try:
            requests.append(_route_request(
                graph, entry["start"], entry["target"], entry["budget"], entry.get("vehicle"), field=field,
                cost_model=cost_model, edge_times=entry.get("edge_times"), delays=entry.get("delays"),
                removed_edges=entry.get("removed_edges"), collected=entry.get("collected")))
        except ValueError as e:
            raise ValueError(f"{name}.{e}") from None
    r.vehicles = requests
    r.collected = [_node(graph, v, "collected") for v in (collected or ())]
    return r


def plan_fleet(
    graph: _core.OperatingGraph,
    vehicles: Sequence[Mapping[str, Any]],
    *,
    field: Optional[_core.CurrentField] = None,
    cost_model: str = "physical",
    objective: str = "score",
    seed: int = 0,
    collected: Optional[Iterable[int]] = None,
    **options: Any,
) -> _core.FleetPlan:
    """The routes of a fleet: together they collect the most node score, a node's score counted
    once (for the vehicle credited with it: ``plan.owner``), each route within its own battery.

    vehicles: one dict per vehicle with ``start``, ``target`` (node indices), ``budget`` (its
        battery time, s) and either ``vehicle`` (a Vehicle: its edge times are computed through
        ``field`` by ``cost_model``, so speeds may differ) or ``edge_times`` ((m,) or (m, 2) s);
        optionally ``removed_edges``, ``collected``, ``delays``.
    objective: "score" (ties to the shorter routes) or "score_fill" (ties to the fuller batteries).
    collected: nodes the fleet has already collected (their scores count for no vehicle).
    options: kicks, restarts, patience (the iterated local search's effort; by default 18
        chains of 1 000 kicks when every vehicle reaches at most 120 nodes, else 6) and time_limit
        (s: it bounds the whole call; the best fleet found by then is returned).
    A vehicle whose fastest start -> target path does not fit its battery gets an "infeasible"
    route with the reason and no nodes; the others are planned. Deterministic for a seed.
    """
    if not isinstance(objective, str) or objective not in ("score", "score_fill"):
        raise ValueError(f"objective = {objective!r}: must be 'score' or 'score_fill'")
    if not isinstance(cost_model, str):
        raise ValueError(f"cost_model = {cost_model!r}: must be 'physical' or 'paper'")
    r = fleet_request(graph, vehicles, field=field, cost_model=cost_model, collected=collected)
    o = _core.FleetPlannerOptions()
    o.objective = objective
    _options.apply(options, _options.fields(o, exclude=("objective", "seed")), "plan_fleet")
    o.seed = _options.seed_value(seed)
    return _core._plan_fleet(graph, r, o)


def check_fleet(graph: _core.OperatingGraph, routes: Sequence[Sequence[int]],
                vehicles: Sequence[Mapping[str, Any]], **request_options: Any) -> str:
    """'' when ``routes`` (one node list per vehicle; empty: the vehicle stays unused) are valid
    for the vehicles, each route for its own request, else why not."""
    r = fleet_request(graph, vehicles, **request_options)
    return _core._check_fleet(graph, [[_node(graph, v, "routes") for v in route] for route in routes], r)
