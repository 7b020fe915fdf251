"""ap.minimize: one entry point to every solver, with options checked by name."""

from __future__ import annotations

from typing import Any, Callable, Union

from . import _core, _options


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
    seed = _options.seed_value(seed)
    settings = _core.SolverSettings()
    if solver == "foa":
        target = settings.foa
    elif solver.startswith("nlopt:"):
        target = settings.nlopt
    else:
        _core._minimize("sphere", [[0.0, 1.0]], solver, settings)  # raises, listing the known solvers
        raise AssertionError("unreachable")
    _options.apply(options, _options.fields(target), f"solver {solver!r}")
    target.seed = seed
    return _core._minimize(objective, bounds, solver, settings)
