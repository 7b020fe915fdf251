"""ap.minimize: one entry point to every solver, with options checked by name."""

from __future__ import annotations

import math
import operator
from typing import Any, Callable, Union

from . import _core

# Options whose values are not plain numbers; every other option takes the type of its default.
_SPECIAL = {"initial_population": "array", "initial_point": "array", "callback": "callable"}


def _option_names(options: Any) -> list:
    return sorted(n for n in dir(options) if not n.startswith("_") and n != "seed")


def _coerce(name: str, value: Any, kind: str) -> Any:
    if kind == "int":
        if isinstance(value, bool):
            raise ValueError(f"{name} = {value!r}: must be an integer")
        try:
            return operator.index(value)
        except TypeError:
            raise ValueError(f"{name} = {value!r}: must be an integer") from None
    if kind == "float":
        if isinstance(value, (bool, str)) or value is None:
            raise ValueError(f"{name} = {value!r}: must be a number")
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{name} = {value!r}: must be a number") from None
        if math.isnan(v):
            raise ValueError(f"{name} = {value!r}: must not be NaN")
        return v
    if kind == "callable":
        if value is not None and not callable(value):
            raise ValueError(f"{name} = {value!r}: must be callable or None")
        return value
    return value  # arrays are checked by shape in the core


def minimize(
    objective: Union[str, Callable[..., Any]],
    bounds: Any,
    *,
    solver: str = "foa",
    seed: int = 0,
    **options: Any,
) -> _core.OptimizeResult:
    """Minimise ``objective`` over the box ``bounds`` (d, 2) of (lower, upper) rows.

    objective: a built-in test function name ("sphere", "rastrigin", "rosenbrock", "ackley")
        or a callable ``f(x: ndarray) -> float`` (or ``-> (cost, violation)``).
    solver: "foa" or "nlopt:<ALGORITHM>" (see ``auvplan.solver_names()``).
    seed: the run's seed; the same seed gives the same result and log.
    options: solver options by name. foa: population, iterations, beta0, gamma, alpha0, kappa,
        time_limit, max_evaluations, initial_population, callback. nlopt: max_evaluations,
        time_limit, xtol_rel, ftol_rel, population, log_interval, initial_point, callback.
        ``callback(log)`` runs after each logged iteration; returning False stops the solver.

    Bad input raises ValueError naming the argument. The GIL is released while the solver runs
    (a Python objective takes it back for each evaluation).
    """
    if not isinstance(solver, str):
        raise ValueError(f"solver = {solver!r}: must be a name such as 'foa' or 'nlopt:GN_CRS2_LM'")
    seed = _coerce("seed", seed, "int")
    if seed < 0 or seed >= 2**64:
        raise ValueError(f"seed = {seed!r}: must lie in [0, 2**64)")
    settings = _core.SolverSettings()
    if solver == "foa":
        target = settings.foa
    elif solver.startswith("nlopt:"):
        target = settings.nlopt
    else:
        _core._minimize("sphere", [[0.0, 1.0]], solver, settings)  # raises, listing the known solvers
        raise AssertionError("unreachable")
    valid = _option_names(target)
    for name, value in options.items():
        if name not in valid:
            raise ValueError(f"{name} = {value!r}: not an option of solver {solver!r}; valid: {', '.join(valid)}")
        kind = _SPECIAL.get(name) or ("int" if isinstance(getattr(target, name), int) else "float")
        value = _coerce(name, value, kind)
        if kind == "int" and value < 0:
            raise ValueError(f"{name} = {value!r}: must be non-negative")
        try:
            setattr(target, name, value)
        except TypeError:
            raise ValueError(f"{name} = {value!r}: out of range") from None
    target.seed = seed
    return _core._minimize(objective, bounds, solver, settings)
