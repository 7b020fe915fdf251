"""ap.plan_fleet: vehicles of their own speeds share a graph; routes valid, nodes counted once,
deterministic, and bad input named."""

import itertools

import numpy as np
import pytest

import auvplan as ap


def _graph(n=40, seed=3):
    return ap.OperatingGraph.random(n_nodes=n, k_nearest=4, seed=seed)


def _fleet(g, budgets=(9000.0, 12000.0, 7000.0), speeds=(2.0, 2.8, 1.6)):
    n = g.n_nodes
    return [dict(start=k, target=n - 1 - k, budget=b, vehicle=_vehicle(s)) for k, (b, s) in enumerate(zip(budgets, speeds))]


def _vehicle(speed):
    return ap.Vehicle(speed=speed)


def test_routes_fit_their_own_batteries_and_nodes_count_once():
    g = _graph()
    vehicles = _fleet(g)
    plan = ap.plan_fleet(g, vehicles, cost_model="paper", seed=1)
    assert ap.check_fleet(g, [r.nodes for r in plan.routes], vehicles, cost_model="paper") == ""
    scores = g.scores
    credited = {}
    for k, route in enumerate(plan.routes):
        assert route.status == "feasible"
        assert route.time <= vehicles[k]["budget"] * (1 + 1e-9)
        own = [v for v, o in enumerate(plan.owner) if o == k]
        assert set(own) <= set(route.nodes)
        assert route.score == pytest.approx(scores[own].sum())
        for v in own:
            assert v not in credited
            credited[v] = k
    visited = set(itertools.chain.from_iterable(r.nodes for r in plan.routes))
    assert plan.score == pytest.approx(scores[sorted(visited)].sum())
    # The slow vehicle's edge times are its own: the same route takes it longer.
    slow = ap.plan_route(g, 0, g.n_nodes - 1, 7000.0, _vehicle(1.6), cost_model="paper")
    fast = ap.plan_route(g, 0, g.n_nodes - 1, 7000.0, _vehicle(2.8), cost_model="paper")
    assert fast.score > slow.score


def test_two_vehicles_collect_more_than_one_and_the_plan_is_deterministic():
    g = _graph(60, 5)
    one = [dict(start=0, target=59, budget=8000.0, vehicle=_vehicle(2.0))]
    two = one + [dict(start=0, target=59, budget=8000.0, vehicle=_vehicle(2.0))]
    p1 = ap.plan_fleet(g, one, cost_model="paper")
    p2 = ap.plan_fleet(g, two, cost_model="paper", seed=4)
    p2_again = ap.plan_fleet(g, two, cost_model="paper", seed=4)
    assert p2.score > p1.score
    assert [r.nodes for r in p2.routes] == [r.nodes for r in p2_again.routes]
    assert p2.progress and p2.progress[-1].score == p2.score


def test_edge_times_collected_and_score_fill():
    g = _graph()
    lengths = g.edge_lengths()
    vehicles = [dict(start=0, target=39, budget=float(lengths.sum()) / 6, edge_times=lengths),
                dict(start=2, target=30, budget=float(lengths.sum()) / 8, edge_times=np.column_stack([lengths] * 2))]
    plan = ap.plan_fleet(g, vehicles, collected=[5, 6], objective="score_fill")
    assert plan.owner[5] == -1 and plan.owner[6] == -1
    assert ap.check_fleet(g, [r.nodes for r in plan.routes], vehicles) == ""


def test_a_vehicle_that_cannot_start_is_reported_and_the_others_planned():
    g = _graph()
    vehicles = [dict(start=0, target=39, budget=1.0, vehicle=_vehicle(2.0)),
                dict(start=0, target=39, budget=9000.0, vehicle=_vehicle(2.0))]
    plan = ap.plan_fleet(g, vehicles, cost_model="paper")
    assert plan.routes[0].status == "infeasible" and plan.routes[0].nodes == []
    assert "more than the budget" in plan.routes[0].message
    assert plan.routes[1].status == "feasible" and plan.score > 0


def test_check_fleet_finds_a_route_over_its_battery():
    g = _graph()
    vehicles = _fleet(g)
    plan = ap.plan_fleet(g, vehicles, cost_model="paper")
    tight = [dict(v, budget=v["budget"] * 0.2) for v in vehicles]
    assert "over the budget" in ap.check_fleet(g, [r.nodes for r in plan.routes], tight, cost_model="paper")
    assert "routes for" in ap.check_fleet(g, [plan.routes[0].nodes], vehicles, cost_model="paper")


@pytest.mark.parametrize("vehicles, options, message", [
    ([], {}, "vehicles = []"),
    ({"start": 0}, {}, "must be a list"),
    ([{"start": 0, "target": 39}], {}, "vehicles[0]: missing 'budget'"),
    ([{"start": 0, "target": 39, "budget": 10.0, "speed": 2}], {}, "unknown key 'speed'"),
    ([{"start": 0, "target": 99, "budget": 10.0}], {}, "vehicles[0].target = 99"),
    ([{"start": 0, "target": 39, "budget": -5.0}], {}, "vehicles[0].budget"),
    ([{"start": 0, "target": 39, "budget": 10.0}], {}, "vehicles[0].vehicle = None"),
    ([{"start": 0, "target": 39, "budget": 10.0, "edge_times": "x"}], {}, ""),
    ([{"start": 0, "target": 39, "budget": 10.0, "vehicle": None, "edge_times": None}], {"objective": "time_fit"},
     "objective = 'time_fit'"),
    ([{"start": 0, "target": 39, "budget": 10.0, "vehicle": None}], {"kiks": 3}, "kiks = 3: not an option"),
    ([{"start": 0, "target": 39, "budget": 10.0, "vehicle": None}], {"time_limit": 0.0}, "time_limit"),
])
def test_bad_input_is_named(vehicles, options, message):
    g = _graph()
    for entry in vehicles if isinstance(vehicles, list) else []:
        if "vehicle" in entry and entry["vehicle"] is None and "edge_times" not in entry:
            entry["vehicle"] = _vehicle(2.0)
    with pytest.raises(ValueError, match=None if not message else message.replace("[", r"\[").replace("]", r"\]")
                       .replace("(", r"\(").replace(")", r"\)")):
        ap.plan_fleet(g, vehicles, cost_model="paper", **options)
