"""auvplan: plans and times long-range missions of autonomous underwater vehicles.

Everything is SI (m, s, m/s, rad) unless a name says otherwise; arrays are numpy.
"""

from . import units
from ._core import (
    AuvplanError,
    BSpline,
    CurrentField,
    DomainError,
    GridCurrentField,
    IterationLog,
    LambVortexField,
    OperatingGraph,
    OptimizeResult,
    PathEvaluation,
    PathStates,
    ReferencePath,
    SolverError,
    UniformCurrentField,
    Vehicle,
    __version__,
    evaluate_path,
    nlopt_algorithms,
    reference_path,
    solver_names,
    straight_leg_time,
    test_function_names,
)
from .optimize import minimize

__all__ = [
    "AuvplanError",
    "BSpline",
    "CurrentField",
    "DomainError",
    "GridCurrentField",
    "IterationLog",
    "LambVortexField",
    "OperatingGraph",
    "OptimizeResult",
    "PathEvaluation",
    "PathStates",
    "ReferencePath",
    "SolverError",
    "UniformCurrentField",
    "Vehicle",
    "__version__",
    "evaluate_path",
    "minimize",
    "nlopt_algorithms",
    "reference_path",
    "solver_names",
    "straight_leg_time",
    "test_function_names",
    "units",
]
