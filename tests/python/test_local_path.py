import math
import threading

import numpy as np
import pytest

import auvplan as ap

FREE = ap.Vehicle.unconstrained(1.0)


@pytest.mark.parametrize("case", ap.zermelo_cases(), ids=lambda c: c.name)
def test_zermelo_cases_reach_their_optimum(case):
    p = ap.plan_local_path(case.start, case.goal, case.field, ap.Vehicle.unconstrained(case.speed), seed=3)
    assert p.status == "feasible" and p.feasible and p.message == ""
    tol = 1e-3 if case.name.startswith("uniform") else 1e-2
    assert case.optimum * (1 - 1e-4) <= p.travel_time <= case.optimum * (1 + tol)
    np.testing.assert_array_equal(p.points[0], case.start)
    np.testing.assert_allclose(p.points[-1], case.goal, atol=1e-9)
    # The reported numbers are those of the returned samples.
    e = ap.evaluate_path(p.points, case.field, ap.Vehicle.unconstrained(case.speed))
    assert e.travel_time == pytest.approx(p.travel_time, rel=1e-12)


def test_result_arrays_and_log_for_the_figures():
    c = ap.zermelo_cases()[-1]
    p = ap.plan_local_path(c.start, c.goal, c.field, FREE, reference_seed=False, polish=None, iterations=30)
    assert p.points.shape == (201, 3)
    assert p.control_points.shape == (10, 3)
    assert p.x.shape == (16,)
    assert set(p.violations) == {"surge", "sway", "pitch", "yaw_rate", "crab", "current"}
    assert p.violation == 0.0
    log = p.log
    assert len(log) == 31
    for series in [log.best, log.mean, log.q25, log.median, log.q75, log.worst, log.travel_time,
                   *log.violations.values()]:
        assert series.shape == (31,)
    assert np.all(np.diff(log.best) <= 0)
    assert np.all(log.best <= log.median) and np.all(log.median <= log.worst)
    assert p.solver == "foa" and p.solver_status == "max_iterations" and math.isnan(p.reference_time)
    assert p.states.time.shape == (201,)


def test_same_seed_same_path_and_threads_plan_in_parallel():
    c = ap.zermelo_cases()[4]
    one = ap.plan_local_path(c.start, c.goal, c.field, FREE, seed=9)
    results = [None, None]

    def work(i):
        results[i] = ap.plan_local_path(c.start, c.goal, c.field, FREE, seed=9)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r.x, one.x)
        assert r.travel_time == one.travel_time


def test_unreachable_leg_is_a_status_not_an_exception():
    p = ap.plan_local_path([0, 0, 0], [-10, 0, 0], ap.UniformCurrentField(2.0, 0.0), FREE)
    assert p.status == "unreachable" and not p.feasible
    assert math.isinf(p.travel_time) and math.isfinite(p.cost)
    assert "current" in p.message


def test_time_varying_field_uses_the_start_time():
    x = np.linspace(-20, 40, 3)
    y = np.linspace(-20, 20, 3)
    t = np.array([0.0, 1000.0])
    u = np.stack([np.zeros((3, 3)), np.full((3, 3), 10.0)])  # u(t) = 0.01 t
    field = ap.GridCurrentField(x, y, u, np.zeros_like(u), t=t)
    for t0 in (0.0, 100.0):
        p = ap.plan_local_path([0, 0, 0], [10, 0, 0], field, FREE, start_time=t0)
        a, b = 1.0 + 0.01 * t0, 0.01
        assert p.travel_time == pytest.approx((-a + math.sqrt(a * a + 2 * b * 10)) / b, rel=1e-3)


def test_warm_start_accepts_a_previous_path():
    c = ap.zermelo_cases()[-1]
    first = ap.plan_local_path(c.start, c.goal, c.field, FREE)
    again = ap.plan_local_path(c.start, c.goal, c.field, FREE, initial_path=first, iterations=3,
                               reference_seed=False)
    assert again.travel_time <= first.travel_time * (1 + 1e-3)


def test_nlopt_solvers_and_paper_cost_model():
    c = ap.zermelo_cases()[3]
    for solver in ["nlopt:GN_CRS2_LM", "nlopt:LN_BOBYQA"]:
        p = ap.plan_local_path(c.start, c.goal, c.field, FREE, solver=solver, max_evaluations=3000)
        assert p.solver == solver and p.travel_time <= c.optimum * 1.01
    p = ap.plan_local_path([0, 0, 0], [30, 40, 0], ap.UniformCurrentField(0.3, 0), FREE, cost_model="paper")
    assert p.travel_time == pytest.approx(50.0, rel=1e-9)


def test_map_bounds_hold_the_path():
    p = ap.plan_local_path([0, 0, 0], [6, 0, 0], ap.LinearShearField(0.5), FREE, map_bounds=(-1, 7, 0, 10))
    assert p.points[:, 1].min() >= 0.0
    assert p.travel_time < 6.0


def test_local_path_problem_for_other_optimisers():
    c = ap.zermelo_cases()[3]
    problem = ap.LocalPathProblem(c.start, c.goal, c.field, FREE)
    assert problem.bounds.shape == (problem.dimension, 2)
    r = ap.minimize(lambda x: problem.evaluate(x).cost, problem.bounds, seed=1, iterations=150)
    assert problem.evaluate(r.x).travel_time < 5.2
    assert problem.evaluate(problem.straight()).travel_time == pytest.approx(6.0, rel=1e-9)
    fitted = problem.fit(problem.path(r.x, 300))
    assert problem.evaluate(fitted).travel_time == pytest.approx(problem.evaluate(r.x).travel_time, rel=0.02)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"solver": "simplex"}, "solver"),
        ({"cost_model": "quantum"}, "cost_model"),
        ({"control_points": 0}, "control_points"),
        ({"samples": 2}, "samples"),
        ({"population": 1}, "population"),
        ({"iterations": -1}, "iterations"),
        ({"polish": "foa"}, "polish"),
        ({"polish": 3}, "polish"),
        ({"reference_seed": 1}, "reference_seed"),
        ({"cross_margin": float("nan")}, "cross_margin"),
        ({"map_bounds": (0, 1)}, "map_bounds"),
        ({"map_bounds": (1, 0, 0, 1)}, "map.x"),
        ({"initial_path": [[0, 0]]}, "initial_path"),
        ({"warp_speed": 9}, "warp_speed"),
        ({"seed": -1}, "seed"),
        ({"goal": [0, 0, 0]}, "goal"),
        ({"start": [0, float("nan"), 0]}, "start"),
        ({"reference_grid_cells": 1}, "grid_cells"),
    ],
)
def test_bad_input_names_the_argument(kwargs, name):
    args = {"start": [0, 0, 0], "goal": [5, 0, 0]}
    for k in ("start", "goal"):
        if k in kwargs:
            args[k] = kwargs.pop(k)
    with pytest.raises(ValueError, match=name):
        ap.plan_local_path(args["start"], args["goal"], ap.UniformCurrentField(0, 0), FREE, **kwargs)
