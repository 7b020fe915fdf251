"""Property-based tests (hypothesis) over random graphs, fields and budgets: every route valid and
within its budget, every local path from start to goal, every mission's remaining time consistent
with its legs."""

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import auvplan as ap

V = ap.Vehicle.paper()
FAST = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def graphs(draw, max_nodes=40):
    n = draw(st.integers(2, max_nodes))
    return ap.OperatingGraph.random(n, seed=draw(st.integers(0, 2**32 - 1)), k_nearest=draw(st.integers(1, 5)))


@st.composite
def vortex_fields(draw):
    return ap.LambVortexField.random(draw(st.integers(1, 12)), seed=draw(st.integers(0, 2**32 - 1)),
                                     peak_speed_ratio=draw(st.floats(0.0, 0.9)))


@FAST
@given(g=graphs(), start=st.integers(0, 39), target=st.integers(0, 39), factor=st.floats(0.3, 6.0),
       objective=st.sampled_from(["score", "score_fill", "time_fit"]), seed=st.integers(0, 1000))
def test_every_route_is_valid_and_within_budget(g, start, target, factor, objective, seed):
    start, target = start % g.n_nodes, target % g.n_nodes
    times = ap.expected_edge_times(g, V, cost_model="paper")
    shortest = g.shortest_times(start, times)[target]
    budget = max(shortest, 100.0) * factor
    r = ap.plan_route(g, start, target, budget, edge_times=times, objective=objective, seed=seed,
                      kicks=60)
    if shortest > budget:
        assert r.status == "infeasible" and r.nodes == [] and r.message
        return
    assert r.status == "feasible", r.message
    assert r.nodes[0] == start and r.nodes[-1] == target
    assert ap.check_route(g, r.nodes, start, target, budget, edge_times=times) == ""
    assert r.time <= budget * (1 + 1e-9)
    assert math.isclose(r.time, float(np.sum(r.expected_leg_times)), rel_tol=1e-12, abs_tol=1e-9)


@FAST
@given(field=vortex_fields(), a=st.tuples(st.floats(0, 10000), st.floats(0, 10000)),
       b=st.tuples(st.floats(0, 10000), st.floats(0, 10000)), seed=st.integers(0, 1000))
def test_every_local_path_runs_from_start_to_goal(field, a, b, seed):
    start, goal = np.array([a[0], a[1], 20.0]), np.array([b[0], b[1], 20.0])
    if np.linalg.norm(goal - start) < 1.0:
        goal = start + np.array([50.0, 0.0, 0.0])
    p = ap.plan_local_path(start, goal, field, V, seed=seed, iterations=10, polish_evaluations=50)
    np.testing.assert_allclose(p.points[0], start, atol=1e-6)
    np.testing.assert_allclose(p.points[-1], goal, atol=1e-6)
    assert p.status in ("feasible", "limits_violated", "unreachable")
    if p.status == "unreachable":
        assert math.isinf(p.travel_time)
    else:
        assert math.isfinite(p.travel_time) and p.travel_time > 0


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(g=graphs(max_nodes=25), field=vortex_fields(), battery=st.floats(500.0, 8000.0),
       policy=st.sampled_from(["paper", "reserve"]), slow=st.floats(0.8, 1.4), seed=st.integers(0, 1000))
def test_mission_remaining_time_is_consistent_with_its_legs(g, field, battery, policy, slow, seed):
    o = ap.MissionOptions()
    o.policy = policy
    o.path.settings.foa.iterations = 8
    o.path.polish_evaluations = 40
    o.route.kicks = 40
    o.route.settings.foa.seed = o.path.settings.foa.seed = seed
    target = g.n_nodes - 1
    # The truth: the same vortices, stronger or weaker by `slow`.
    truth = ap.LambVortexField(field.centers, field.radii, field.circulations * slow)
    r = ap.MissionSupervisor(g, field, V, battery, 0, target, o).run(truth)
    assert r.status in ("completed", "battery_exhausted", "infeasible_start")
    flown = sum(leg.actual_time for leg in r.legs)
    assert math.isclose(r.route_time, flown, rel_tol=1e-12, abs_tol=1e-9) or math.isinf(flown)
    if math.isfinite(flown):
        assert math.isclose(r.remaining_time, battery - flown, rel_tol=1e-12, abs_tol=1e-6)
    assert r.visited[0] == 0 and len(r.visited) == len(r.legs) + 1
    for k, leg in enumerate(r.legs):
        assert (leg.from_node, leg.to_node) == (r.visited[k], r.visited[k + 1])
    if r.status == "completed":
        assert r.visited[-1] == target and r.remaining_time >= 0
    if r.status == "infeasible_start":
        assert r.legs == []
    for reroute in r.reroutes:  # no plan is given more than the time left
        assert reroute.remaining_time <= battery + 1e-9
