"""ap.plan_local_path: one leg's B-spline path through the current, options checked by name."""

from __future__ import annotations

import math
from typing import Any, Dict, Tuple

from . import _core, _options


def _map_bounds(value: Any) -> _core.MapBounds:
    """(x_min, x_max, y_min, y_max) or (..., z_min, z_max), or a MapBounds."""
    if isinstance(value, _core.MapBounds):
        return value
    try:
        sides = [float(v) for v in value]
    except (TypeError, ValueError):
        raise ValueError(f"map_bounds = {value!r}: must be (x_min, x_max, y_min, y_max[, z_min, z_max])") from None
    if len(sides) not in (4, 6) or any(math.isnan(v) for v in sides):
        raise ValueError(f"map_bounds = {value!r}: must be 4 or 6 numbers (x_min, x_max, y_min, y_max[, z_min, z_max])")
    bounds = _core.MapBounds()
    names = ["x_min", "x_max", "y_min", "y_max", "z_min", "z_max"]
    for name, v in zip(names, sides):
        setattr(bounds, name, v)
    return bounds


def _targets(options: _core.LocalPathOptions, solver: str) -> Dict[str, Tuple[Any, str]]:
    solver_options = options.settings.foa if solver == "foa" else options.settings.nlopt
    targets = {}
    targets.update(_options.fields(solver_options, exclude=("seed", "initial_population", "initial_point")))
    targets.update(_options.fields(options.reference, "reference_", exclude=("start_time",)))
    targets.update(_options.fields(options.problem.cost, exclude=("cost_model",)))
    targets.update(_options.fields(options.problem, exclude=("map", "cost")))
    targets.update(_options.fields(options, exclude=("solver", "settings", "problem", "reference")))
    return targets


def plan_local_path(
    start: Any,
    goal: Any,
    field: _core.CurrentField,
    vehicle: _core.Vehicle,
    *,
    cost_model: str = "physical",
    solver: str = "foa",
    seed: int = 0,
    **options: Any,
) -> _core.LocalPath:
    """The path of one leg from ``start`` (3,) to ``goal`` (3,) (m; x east, y north, z depth).

    cost_model: "physical" (constant water speed, the ground track followed) or "paper" (eq. 6-7).
    solver: "foa" (the paper's Firefly Optimisation Algorithm, 100 iterations) or any
        "nlopt:<ALGORITHM>" (see ``auvplan.solver_names()``), at the FOA's evaluation budget.
    seed: the same seed gives the same path.
    options, by name:
        start_time (s, where a time-varying field is read), control_points (interior, 8),
        degree (3), samples (per evaluation, 24), along_margin (0.35) and cross_margin (0.6) of
        the window in leg lengths, depth_margin (m, 0: depth not optimised), map_bounds
        ((x_min, x_max, y_min, y_max[, z_min, z_max])), weight_surge ... weight_current (eq. 7),
        reference_seed (True: a coarse lattice reference path seeds the search), reference_grid_cells,
        reference_stencil_radius, reference_window_margin, reference_relax_sweeps, reference_clearance,
        reference_samples_per_move, polish ("nlopt:LN_SBPLX", None for none), polish_evaluations,
        spread_candidates, initial_path ((m,3) array or a LocalPath: warm start), output_samples,
        and the solver's own options (foa: population, iterations, beta0, gamma, alpha0, kappa,
        time_limit, max_evaluations, callback; nlopt: max_evaluations, time_limit, xtol_rel,
        ftol_rel, population, log_interval, callback).
        ``reference_seed=False, polish=None`` is the paper's FOA alone.

    Returns a LocalPath. No reachable path is an ordinary outcome (status "unreachable", a
    message that says why); bad input raises ValueError naming the argument. The GIL is released
    while planning.
    """
    if not isinstance(solver, str):
        raise ValueError(f"solver = {solver!r}: must be a name such as 'foa' or 'nlopt:GN_CRS2_LM'")
    if not isinstance(cost_model, str):
        raise ValueError(f"cost_model = {cost_model!r}: must be 'physical' or 'paper'")
    seed = _options.seed_value(seed)
    o = _core.LocalPathOptions()
    o.solver = solver
    o.problem.cost.cost_model = cost_model
    options = dict(options)
    if "map_bounds" in options:
        o.problem.map = _map_bounds(options.pop("map_bounds"))
    warm = options.get("initial_path")
    if isinstance(warm, _core.LocalPath):
        options["initial_path"] = warm.points
    targets = _targets(o, solver if solver == "foa" else "nlopt")
    _options.apply(options, targets, "plan_local_path")
    o.settings.foa.seed = seed
    o.settings.nlopt.seed = seed
    return _core._plan_local_path(start, goal, field, vehicle, o)
