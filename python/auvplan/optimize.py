"""ap.minimize: one entry point to every solver, with options checked by name."""

from __future__ import annotations

import math
import operator
from typing import Any, Callable, Union

from . import _core

# Option name -> kind, per solver family. Kinds: "int", "count" (int >= 0), "float", "array",
# "callable".
_FOA_OPTIONS = {
    "population": "int",
    "iterations": "int",
    "beta0": "float",
    "gamma": "float",
    "alpha0": "float",
    "kappa": "float",
    "time_limit": "float",
    "max_evaluations": "int",
    "initial_population": "array",
    "callback": "callable",
}
_NLOPT_OPTIONS = {
    "max_evaluations": "int",
    "time_limit": "float",
    "xtol_rel": "float",
    "ftol_rel": "float",
    "population": "int",
    "log_interval": "int",
    "initial_point": "array",
    "callback": "callable",
}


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
    if solver == "foa":
        table, family = _FOA_OPTIONS, "foa"
    elif solver.startswith("nlopt:"):
        table, family = _NLOPT_OPTIONS, "nlopt"
    else:
        _core._minimize("sphere", [[0.0, 1.0]], solver, {}, {})  # raises, listing the known solvers
        raise AssertionError("unreachable")
    checked = {}
    for name, value in options.items():
        if name not in table:
            raise ValueError(
                f"{name} = {value!r}: not an option of solver {solver!r}; valid: {', '.join(sorted(table))}"
            )
        checked[name] = _coerce(name, value, table[name])
    checked["seed"] = seed
    foa = checked if family == "foa" else {}
    nlopt = checked if family == "nlopt" else {}
    return _core._minimize(objective, bounds, solver, foa, nlopt)
