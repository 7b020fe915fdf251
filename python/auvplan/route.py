"""ap.plan_route: battery-bounded routing on the operating graph, options checked by name."""

from __future__ import annotations

import math
import operator
from typing import Any, Iterable, Optional

from . import _core, _options


def _node(graph: _core.OperatingGraph, value: Any, name: str) -> int:
    if isinstance(value, bool):
        raise ValueError(f"{name} = {value!r}: must be a node index")
    try:
        node = operator.index(value)
    except TypeError:
        raise ValueError(f"{name} = {value!r}: must be a node index") from None
    if not 0 <= node < graph.n_nodes:
        raise ValueError(f"{name} = {node}: unknown node (the graph has {graph.n_nodes})")
    return node


def _edges(graph: _core.OperatingGraph, value: Optional[Iterable[Any]]) -> list:
    """Edge indices, or (a, b) node pairs, as edge indices."""
    out = []
    for item in value or ():
        if isinstance(item, (tuple, list)) or getattr(item, "shape", ()) == (2,):
            a, b = (_node(graph, v, "removed_edges") for v in item)
            k = graph.edge_index(a, b)
            if k < 0:
                raise ValueError(f"removed_edges: ({a}, {b}) is not an edge of the graph")
            out.append(k)
        else:
            try:
                k = operator.index(item)
            except TypeError:
                raise ValueError(f"removed_edges: {item!r} is neither an edge index nor a node pair") from None
            if not 0 <= k < graph.n_edges:
                raise ValueError(f"removed_edges = {k}: unknown edge (the graph has {graph.n_edges})")
            out.append(k)
    return out


def request(graph, start, target, budget, vehicle=None, *, field=None, cost_model="physical", edge_times=None,
            delays=None, removed_edges=None, collected=None) -> _core.RouteRequest:
    """The RouteRequest plan_route builds (also for ap.check_route)."""
    r = _core.RouteRequest()
    r.start = _node(graph, start, "start")
    r.target = _node(graph, target, "target")
    budget = _options.coerce("budget", budget, "float")
    if not (budget >= 0.0 and math.isfinite(budget)):
        raise ValueError(f"budget = {budget!r}: must be non-negative and finite")
    r.budget = budget
    if edge_times is None:
        if vehicle is None:
            raise ValueError("vehicle = None: needed to compute the edge times (or give edge_times)")
        if field is None:
            field = _core.UniformCurrentField(0.0, 0.0)  # still water
        edge_times = _core.expected_edge_times(graph, vehicle, cost_model=cost_model, field=field, delays=delays)
    else:
        import numpy as np

        times = np.asarray(edge_times, dtype=float)
        if times.ndim == 1:
            times = np.column_stack([times, times])  # the same both ways
        edge_times = times
    r.edge_times = edge_times
    r.removed_edges = _edges(graph, removed_edges)
    r.collected = [_node(graph, v, "collected") for v in (collected or ())]
    return r


def plan_route(
    graph: _core.OperatingGraph,
    start: int,
    target: int,
    budget: float,
    vehicle: Optional[_core.Vehicle] = None,
    *,
    field: Optional[_core.CurrentField] = None,
    objective: str = "score",
    cost_model: str = "physical",
    solver: str = "foa+ls",
    seed: int = 0,
    edge_times: Any = None,
    delays: Any = None,
    removed_edges: Optional[Iterable[Any]] = None,
    collected: Optional[Iterable[int]] = None,
    **options: Any,
) -> _core.Route:
    """The route from ``start`` to ``target`` (node indices) within ``budget`` seconds.

    objective: "score" (collect the most node score; ties to the shorter time), "score_fill" (the
        most node score; ties to the time closest to the budget: fill the battery) or "time_fit"
        (the paper's eq. 8: the route time as close to the budget as possible from below).
    Expected leg times: ``edge_times`` ((m,) or (m, 2) seconds, column 1 the reverse direction), or
        computed from the vehicle: cost_model "paper" (l_ij / V + delays) or "physical" (the
        straight leg through ``field``, direction-dependent; no field = still water).
    solver: "foa+ls" (default: FOA + local search + iterated local search), "foa" (the paper's
        priority-vector FOA alone) or "nlopt:<ALGORITHM>" over the same priority vectors.
    Re-planning: any start node and remaining budget, ``removed_edges`` (edge indices or node
        pairs already flown) and ``collected`` nodes (their scores not counted again).
    options: population, iterations (the plain FOA's), time_limit (seconds: bounds the whole call;
        the best route found by then is returned), memetic_iterations, local_search_rounds, kicks,
        restarts, threads (workers for the local search's chains; the result for a seed does not
        depend on it unless the time limit cuts the search short), and NLopt's max_evaluations,
        xtol_rel, ftol_rel, population, log_interval, callback (the FOA's, per iteration).
    The route's ``progress`` lists every better route found, with its time since the call began.

    An impossible request (the fastest start -> target path exceeds the budget, or there is none)
    returns status "infeasible" with a message and no nodes; bad input raises ValueError.
    """
    if not isinstance(solver, str):
        raise ValueError(f"solver = {solver!r}: must be 'foa+ls', 'foa' or 'nlopt:<ALGORITHM>'")
    if not isinstance(objective, str):
        raise ValueError(f"objective = {objective!r}: must be 'score', 'score_fill' or 'time_fit'")
    if not isinstance(cost_model, str):
        raise ValueError(f"cost_model = {cost_model!r}: must be 'physical' or 'paper'")
    seed = _options.seed_value(seed)
    r = request(graph, start, target, budget, vehicle, field=field, cost_model=cost_model, edge_times=edge_times,
                delays=delays, removed_edges=removed_edges, collected=collected)
    o = _core.RoutePlannerOptions()
    o.solver = solver
    o.objective = objective
    solver_options = o.settings.nlopt if solver.startswith("nlopt:") else o.settings.foa
    targets = _options.fields(solver_options, exclude=("seed", "initial_population", "initial_point"))
    targets.update(_options.fields(o, exclude=("solver", "objective", "settings")))
    _options.apply(options, targets, "plan_route")
    o.settings.foa.seed = seed
    o.settings.nlopt.seed = seed
    return _core._plan_route(graph, r, o)


def check_route(graph, nodes, start, target, budget, vehicle=None, **request_options) -> str:
    """'' when ``nodes`` is a valid route (edges exist and are not removed, none twice, within
    the budget), else why not. The request is built as plan_route builds it."""
    return _core.check_route(graph, nodes, request(graph, start, target, budget, vehicle, **request_options))
