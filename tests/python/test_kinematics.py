import math

import numpy as np
import pytest

import auvplan as ap


def line(a, b, m=9):
    return np.linspace(a, b, m)


@pytest.mark.parametrize(
    "current, goal, expected",
    [((0.5, 0), (10, 0), 6.666667), ((0.5, 0), (0, 10), 11.547005), ((0.5, 0), (-10, 0), 20.0),
     ((0.5, 0), (10, 10), 10.971675), ((0.3, 0.4), (10, 0), 8.220202)],
)
def test_zermelo_straight_legs(current, goal, expected):
    f = ap.UniformCurrentField(*current)
    v = ap.Vehicle.unconstrained(1.0)
    pts = line([0, 0, 0], [goal[0], goal[1], 0])
    e = ap.evaluate_path(pts, f, v)
    assert math.isclose(e.travel_time, expected, abs_tol=1e-6)
    assert e.feasible
    assert math.isclose(ap.straight_leg_time([0, 0, 0], [goal[0], goal[1], 0], f, 1.0), expected, abs_tol=1e-6)


def test_closed_form_against_independent_formula():
    # Zermelo: the ground speed along d solves |s d - c| = V; check s by reconstructing the
    # water velocity for random directions and currents.
    rng = np.random.default_rng(2)
    for _ in range(50):
        c = rng.uniform(-0.7, 0.7, 2)  # |c| < V: every direction is reachable
        ang = rng.uniform(0, 2 * np.pi)
        d = np.array([np.cos(ang), np.sin(ang), 0.0])
        e = ap.evaluate_path(np.array([[0, 0, 0], 100 * d]), ap.UniformCurrentField(*c), ap.Vehicle.unconstrained(1.0))
        s = 100 / e.travel_time
        w = s * d - np.array([c[0], c[1], 0])
        assert math.isclose(np.linalg.norm(w), 1.0, rel_tol=1e-12)
        np.testing.assert_allclose(e.states.water_velocity[0], w, atol=1e-12)


@pytest.mark.parametrize("goal", [(-10, 0), (0, 10)])
def test_strong_current_makes_upstream_and_cross_legs_infeasible(goal):
    e = ap.evaluate_path(line([0, 0, 0], [goal[0], goal[1], 0]), ap.UniformCurrentField(2.0, 0),
                         ap.Vehicle.unconstrained(1.0))
    assert not e.feasible
    assert math.isinf(e.travel_time)
    assert math.isfinite(e.cost) and e.violations["current"] > 0
    assert math.isinf(ap.straight_leg_time([0, 0, 0], [goal[0], goal[1], 0], ap.UniformCurrentField(2.0, 0), 1.0))


def test_states_are_complete_and_consistent():
    f = ap.LambVortexField.random(11, seed=3, peak_speed_ratio=0.3)
    v = ap.Vehicle.paper()
    s = ap.BSpline(np.array([[1000, 1000, 10], [3000, 2500, 30], [5000, 2000, 60], [8000, 6000, 40]]))
    pts = s.sample_arc_length(300)
    e = ap.evaluate_path(pts, f, v)
    st = e.states
    for name in ("time", "yaw", "pitch", "yaw_rate"):
        assert getattr(st, name).shape == (300,)
    for name in ("position", "ground_velocity", "water_velocity"):
        assert getattr(st, name).shape == (300, 3)
    assert st.current.shape == (300, 2)
    np.testing.assert_allclose(np.linalg.norm(st.water_velocity, axis=1), v.speed, rtol=1e-12)
    np.testing.assert_allclose(st.ground_velocity - st.water_velocity,
                               np.column_stack([st.current, np.zeros(300)]), atol=1e-12)
    np.testing.assert_allclose(st.current, f.velocity(pts))
    assert np.all(np.diff(st.time) > 0) and st.time[0] == 0.0
    assert math.isclose(e.travel_time, st.time[-1])
    assert math.isclose(e.length, np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())
    assert set(e.violations) == {"surge", "sway", "pitch", "yaw_rate", "crab", "current"}
    # Refining the sampling changes the time very little (midpoint rule, second order).
    fine = ap.evaluate_path(s.sample_arc_length(1200), f, v)
    assert abs(fine.travel_time - e.travel_time) < 1e-3 * e.travel_time


def test_paper_model_literal_and_physical_differ():
    v = ap.Vehicle.paper()
    f = ap.UniformCurrentField(0.5, 0.0)
    pts = line([0, 0, 0], [1000, 0, 0], 11)
    paper = ap.evaluate_path(pts, f, v, cost_model="paper")
    phys = ap.evaluate_path(pts, f, v)
    assert math.isclose(paper.travel_time, 1000 / v.speed)
    assert math.isclose(phys.travel_time, 1000 / (v.speed + 0.5))
    assert paper.violations["surge"] > 0  # V + u_c exceeds the 5.25 kn surge limit
    assert phys.violations["surge"] == 0
    with pytest.raises(ValueError, match="cost_model"):
        ap.evaluate_path(pts, f, v, cost_model="fastest")


def test_time_varying_field_read_when_the_vehicle_is_there():
    x = y = np.array([-1e3, 1e3])
    t = np.array([0.0, 49.0, 51.0, 1e4])
    u = np.stack([np.full((2, 2), c) for c in (0.5, 0.5, -0.5, -0.5)])
    g = ap.GridCurrentField(x, y, u, np.zeros_like(u), t)
    pts = line([0, 0, 0], [150, 0, 0], 1501)
    assert abs(ap.evaluate_path(pts, g, ap.Vehicle.unconstrained(1.0)).travel_time - 200.0) < 1.0
    late = ap.evaluate_path(pts, g, ap.Vehicle.unconstrained(1.0), start_time=100.0)
    assert math.isclose(late.travel_time, 300.0, rel_tol=1e-9)
    assert late.states.time[0] == 100.0


@pytest.mark.parametrize(
    "kwargs, name",
    [({"points": np.zeros((1, 3))}, "points"), ({"points": np.zeros((3, 3))}, "points"),
     ({"points": np.zeros((3, 2))}, "points"), ({"points": "abc"}, "points"),
     ({"points": [[0, 0, 0], [1, np.nan, 0]]}, "points"), ({"start_time": np.inf}, "start_time"),
     ({"weight_pitch": -1.0}, "weight_pitch"), ({"cost_model": "x"}, "cost_model")],
)
def test_bad_path_input(kwargs, name):
    args = {"points": line([0, 0, 0], [10, 0, 0], 3)}
    args.update(kwargs)
    pts = args.pop("points")
    with pytest.raises(ValueError, match=name):
        ap.evaluate_path(pts, ap.UniformCurrentField(0, 0), ap.Vehicle(), **args)
