"""Every public class prints as what it is (its name and the values that identify it), never as
``<auvplan._core.X object at 0x...>``."""

import inspect

import numpy as np
import pytest

import auvplan as ap
import auvplan.plots

CLASSES = [getattr(ap, n) for n in ap.__all__
           if inspect.isclass(getattr(ap, n)) and not issubclass(getattr(ap, n), BaseException)]


@pytest.mark.parametrize("cls", CLASSES, ids=[c.__name__ for c in CLASSES])
def test_every_public_class_has_a_repr_of_its_own(cls):
    owners = [k for k in cls.__mro__ if "__repr__" in k.__dict__ and k.__module__.startswith("auvplan")]
    assert owners, f"{cls.__name__} prints as the default object repr"


def test_options_print_every_setting():
    text = repr(ap.MissionOptions())
    assert text.startswith("MissionOptions(") and "policy='robust'" in text and "robust_sigmas=3" in text and "unresolved_seconds=2" in text
    assert "kicks=5000" in repr(ap.RoutePlannerOptions()) and "threads=1" in repr(ap.RoutePlannerOptions())
    for cls in (ap.LocalPathOptions, ap.LocalPathProblemOptions, ap.MapBounds, ap.PathCostOptions,
                ap.ReferencePlannerOptions):
        assert " object at 0x" not in repr(cls()), cls.__name__


def test_mission_objects_print_their_identifying_values():
    report = ap.run_mission(ap.Scenario.paper(0))
    text = repr(report)
    assert text.startswith("MissionReport(status='completed', policy='robust', visited=")
    assert f"remaining_time={report.remaining_time:.6g}" in text
    leg = repr(report.legs[0])
    assert leg.startswith(f"LegRecord(from_node={report.legs[0].from_node}, to_node={report.legs[0].to_node}")
    graph = ap.OperatingGraph.random(40, seed=1)
    assert repr(graph) == f"OperatingGraph(n_nodes=40, n_edges={graph.n_edges})"
    field = ap.LambVortexField.random(3, extent=(10_000, 10_000), seed=7)
    assert repr(field).startswith("LambVortexField(centers=") and " object at " not in repr(field)
    spline = ap.BSpline(np.array([[0, 0, 0], [1, 1, 1], [2, 0, 1], [3, 0, 0]], dtype=float))
    assert repr(spline) == "BSpline(degree=3, control_points=array(4, 3))"


def _public_functions():
    for module in (ap, ap.export, ap.plots, ap.waypoints, ap.currents, ap.obstacles, ap.mission_map):
        for name in getattr(module, "__all__", [n for n in dir(module) if not n.startswith("_")]):
            f = getattr(module, name)
            if inspect.isfunction(f) and f.__module__.startswith("auvplan"):
                yield f"{module.__name__}.{name}", f
    for name in ("paper", "load", "save", "from_toml", "to_toml", "graph", "node_names", "validate"):
        yield f"Scenario.{name}", getattr(ap.Scenario, name)


@pytest.mark.parametrize("name, f", list(_public_functions()), ids=[n for n, _ in _public_functions()])
def test_python_signatures_show_types_not_quoted_strings(name, f):
    assert "\"'" not in str(inspect.signature(f)) and "'\"" not in str(inspect.signature(f)), name
    inspect.signature(f, eval_str=True)  # every annotation names a real type
    assert (f.__doc__ or "").strip(), f"{name} has no docstring"


@pytest.mark.parametrize("cls", CLASSES, ids=[c.__name__ for c in CLASSES])
def test_every_public_class_property_and_method_has_a_docstring(cls):
    assert (cls.__doc__ or "").strip(), f"{cls.__name__} has no docstring"
    undocumented = [name for name, member in vars(cls).items()
                    if not name.startswith("_") and not (getattr(member, "__doc__", None) or "").strip()]
    assert not undocumented, f"{cls.__name__}: {undocumented}"
