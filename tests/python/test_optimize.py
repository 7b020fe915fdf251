import threading

import numpy as np
import pytest

import auvplan as ap


def box(d, lo, hi):
    return np.tile([lo, hi], (d, 1))


LOG_FIELDS = ("iteration", "evaluations", "best", "best_violation", "mean", "q25", "median", "q75", "worst")


def same_log(a, b):
    return all(np.array_equal(getattr(a.log, f), getattr(b.log, f)) for f in LOG_FIELDS)


@pytest.mark.parametrize("solver", ["foa", "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:LN_BOBYQA", "nlopt:LN_SBPLX"])
def test_sphere_optimum(solver):
    r = ap.minimize("sphere", box(5, -3, 7), solver=solver, seed=3,
                    **({"iterations": 499} if solver == "foa" else {"max_evaluations": 20000}))
    assert r.cost < 1e-4
    assert np.linalg.norm(r.x) < 1e-2
    assert r.solver == solver and r.seed == 3
    assert len(r.log) > 0 and np.all(np.diff(r.log.best) <= 0)
    assert r.log.best[-1] == r.cost


def test_rastrigin_10d_within_stated_tolerance():
    # Stated in docs/optimizers.md: FOA (40 x 1500) median cost on 10-D rastrigin < 10.
    costs = [ap.minimize("rastrigin", box(10, -4, 5.12), seed=s, iterations=1499).cost for s in range(1, 6)]
    assert np.median(costs) < 10.0


def test_python_callable_objective_and_violation():
    calls = []

    def f(x):
        calls.append(1)
        return float(np.sum((x - 0.25) ** 2)), float(abs(x[0]))

    r = ap.minimize(f, [[-1, 1], [-1, 1]], solver="foa", seed=1, population=10, iterations=50)
    assert len(calls) == r.evaluations == 10 * 51
    np.testing.assert_allclose(r.x, [0.25, 0.25], atol=1e-2)
    assert r.violation == pytest.approx(abs(r.x[0]))
    assert r.log.best_violation[-1] == r.violation


def test_same_seed_same_log_other_seed_other_log():
    for solver in ("foa", "nlopt:GN_CRS2_LM"):
        a = ap.minimize("rosenbrock", box(4, -2, 3), solver=solver, seed=7, max_evaluations=2000)
        b = ap.minimize("rosenbrock", box(4, -2, 3), solver=solver, seed=7, max_evaluations=2000)
        c = ap.minimize("rosenbrock", box(4, -2, 3), solver=solver, seed=8, max_evaluations=2000)
        assert same_log(a, b) and np.array_equal(a.x, b.x)
        assert not same_log(a, c)


def test_two_python_threads_at_once_give_the_reference_answer():
    ref = {s: ap.minimize("rastrigin", box(6, -3, 5), solver=s, seed=11, max_evaluations=4000)
           for s in ("foa", "nlopt:GN_ISRES")}
    out = {}

    def run(key, solver):
        out[key] = ap.minimize("rastrigin", box(6, -3, 5), solver=solver, seed=11, max_evaluations=4000)

    threads = [threading.Thread(target=run, args=((s, i), s)) for s in ref for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for (s, _), r in out.items():
        assert same_log(r, ref[s])


def test_callback_stops_and_sees_the_log():
    seen = []

    def cb(log):
        seen.append(len(log))
        return len(log) < 4

    r = ap.minimize("ackley", box(3, -5, 5), seed=0, callback=cb)
    assert r.status == "stopped" and len(r.log) == 4 and seen[-1] == 4
    r = ap.minimize("ackley", box(3, -5, 5), solver="nlopt:GN_CRS2_LM", seed=0, log_interval=50, callback=cb)
    assert r.status == "stopped" and len(r.log) == 4


def test_exceptions_in_python_objective_and_callback_propagate():
    def boom(x):
        raise RuntimeError("objective broke")

    for solver in ("foa", "nlopt:LN_BOBYQA"):
        with pytest.raises(RuntimeError, match="objective broke"):
            ap.minimize(boom, [[0, 1]], solver=solver)
    with pytest.raises(ZeroDivisionError):
        ap.minimize("sphere", [[0, 1]], callback=lambda log: 1 / 0)


def test_statuses():
    assert ap.minimize("sphere", box(2, -1, 1), max_evaluations=100).status == "max_evaluations"
    assert ap.minimize("sphere", box(2, -1, 1), iterations=3).status == "max_iterations"
    assert ap.minimize("sphere", box(2, -1, 1), time_limit=1e-12).status == "time_limit"
    assert ap.minimize("sphere", box(2, -1, 1), solver="nlopt:LN_BOBYQA", xtol_rel=1e-8).status == "converged"


@pytest.mark.parametrize(
    "kwargs, name",
    [({"solver": "pso"}, "solver"), ({"solver": "nlopt:GN_NOPE"}, "solver"), ({"solver": 3}, "solver"),
     ({"seed": -1}, "seed"), ({"seed": 1.5}, "seed"), ({"seed": "a"}, "seed"),
     ({"population": 1}, "population"), ({"population": 2.5}, "population"), ({"kappa": 1.5}, "kappa"),
     ({"gamma": "x"}, "gamma"), ({"alpha0": float("nan")}, "alpha0"), ({"max_evaluations": -5}, "max_evaluations"),
     ({"max_evaluations": 10}, "max_evaluations"), ({"iterations": 2**70}, "iterations"),
     ({"time_limit": 0}, "time_limit"), ({"popsize": 3}, "popsize"), ({"callback": 3}, "callback"),
     ({"initial_population": np.zeros((1, 3))}, "initial_population"),
     ({"objective": "griewank"}, "objective"), ({"objective": 42}, "objective"),
     ({"bounds": [[1, 0]]}, "bounds"), ({"bounds": [[0, np.inf]]}, "bounds"), ({"bounds": [0, 1]}, "bounds"),
     ({"bounds": "x"}, "bounds"), ({"objective": lambda x: "a"}, "objective"),
     ({"solver": "nlopt:LN_BOBYQA", "iterations": 5}, "iterations"),
     ({"solver": "nlopt:LN_BOBYQA", "initial_point": [0.5, 0.5, 0.5]}, "initial_point")],
)
def test_bad_minimize_input_names_the_argument(kwargs, name):
    args = {"objective": "sphere", "bounds": box(2, -1, 1)}
    args.update(kwargs)
    with pytest.raises(ValueError, match=name):
        ap.minimize(args.pop("objective"), args.pop("bounds"), **args)


def test_solver_names():
    names = ap.solver_names("minimize")
    assert names[0] == "foa" and "nlopt:GN_CRS2_LM" in names and "nlopt:LN_BOBYQA" in names
    assert ap.solver_names("route") == ["foa+ls"] + names
    assert ap.solver_names() == [e.name for e in ap.solver_registry()]
    assert "planners=['route']" in repr(ap.solver_registry()[0])
    with pytest.raises(ValueError, match="planner = 'fleet'"):
        ap.solver_names("fleet")


def test_an_unknown_route_solver_is_refused_with_the_route_planners_names():
    graph = ap.OperatingGraph(np.zeros((2, 3)), np.array([[0, 1]]))
    with pytest.raises(ValueError, match=r"solver = 'magic'.*foa\+ls"):
        ap.plan_route(graph, 0, 1, 10.0, edge_times=np.ones((1, 2)), solver="magic")
    assert set(ap.test_function_names()) == {"sphere", "rastrigin", "rosenbrock", "ackley"}
