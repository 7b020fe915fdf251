import math

import numpy as np
import pytest

import auvplan as ap

V = ap.Vehicle.unconstrained(1.0)


def square():
    # 0-1-2-3-0 and the diagonal 0-2; at unit speed the times are the lengths 3, 4, 3, 4, 5.
    p = np.array([[0, 0, 0], [3, 0, 0], [3, 4, 0], [0, 4, 0]], float)
    return ap.OperatingGraph(p, [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2]])


@pytest.mark.parametrize("seed", range(6))
def test_routes_are_valid_on_random_graphs(seed):
    g = ap.OperatingGraph.random(15 + 5 * seed, seed=seed, k_nearest=2 + seed % 3)
    target = (7 * seed + 3) % g.n_nodes
    times = ap.expected_edge_times(g, ap.Vehicle.paper(), cost_model="paper")
    shortest = g.shortest_times(0, times)[target]
    for factor in (0.7, 1.0, 2.0, 5.0):
        budget = shortest * factor + (1000.0 if target == 0 else 0.0)
        r = ap.plan_route(g, 0, target, budget, edge_times=times, seed=seed)
        if budget < shortest:
            assert r.status == "infeasible" and r.nodes == [] and r.message
            continue
        assert r.status == "feasible"
        assert ap.check_route(g, r.nodes, 0, target, budget, edge_times=times) == ""
        assert r.time == pytest.approx(r.expected_leg_times.sum()) and r.time <= budget * (1 + 1e-9)
        assert r.score == len(set(r.nodes))  # every node worth 1


def test_brute_force_optimum_on_a_small_graph():
    g = ap.OperatingGraph.random(7, seed=11, k_nearest=3)
    times = ap.expected_edge_times(g, V, cost_model="paper")
    best = 0
    edges = [tuple(e) for e in g.edges]
    budget = 2.5 * g.shortest_times(0, times)[4]

    def walk(u, used, t, seen):
        nonlocal best
        if u == 4:
            best = max(best, len(seen))
        for v in g.neighbors(u):
            k = g.edge_index(u, v)
            if k in used:
                continue
            dt = times[k][0 if edges[k][0] == u else 1]
            if t + dt <= budget:
                walk(v, used | {k}, t + dt, seen | {v})

    walk(0, frozenset(), 0.0, frozenset({0}))
    assert ap.plan_route(g, 0, 4, budget, V, cost_model="paper").score == best


def test_time_fit_is_the_papers_equation_8():
    g = square()
    assert ap.route_time_fit_cost(7.0, 12.0) == pytest.approx(5 * 7 / 12)
    r = ap.plan_route(g, 0, 2, 19.0, V, cost_model="paper", objective="time_fit")
    assert r.time == pytest.approx(19.0) and r.cost == pytest.approx(0.0)  # 0-1-2-3-0-2 fills it
    r = ap.plan_route(g, 0, 2, 12.0, V, cost_model="paper", objective="time_fit")
    assert r.time == pytest.approx(7.0) and r.cost == pytest.approx(5 * 7 / 12)


def test_score_fill_fills_the_battery_without_losing_score():
    # 0-1-2 in a line (10 + 10) and a loop 1-3-4-1 (5 + 6 + 5) through nodes worth nothing: score
    # ties to the shorter route, score_fill takes the loop when it fits.
    p = np.array([[0, 0, 0], [10, 0, 0], [20, 0, 0], [7, 4, 0], [13, 4, 0]], float)
    g = ap.OperatingGraph(p, [[0, 1], [1, 2], [1, 3], [3, 4], [4, 1]], scores=[1, 1, 1, 0, 0])
    short = ap.plan_route(g, 0, 2, 40.0, V, cost_model="paper", objective="score")
    fill = ap.plan_route(g, 0, 2, 40.0, V, cost_model="paper", objective="score_fill")
    assert short.nodes == [0, 1, 2] and short.time == pytest.approx(20.0)
    assert fill.score == short.score == 3
    assert fill.time == pytest.approx(36.0) and len(fill.nodes) == 6 and fill.cost == -3
    assert ap.check_route(g, fill.nodes, 0, 2, 40.0, V, cost_model="paper") == ""
    assert ap.plan_route(g, 0, 2, 35.0, V, cost_model="paper", objective="score_fill").nodes == [0, 1, 2]
    with pytest.raises(ValueError, match="objective"):
        ap.plan_route(g, 0, 2, 40.0, V, objective="fill")


def test_determinism_replanning_and_round_trips():
    g = ap.OperatingGraph.random(40, seed=5)
    veh = ap.Vehicle.paper()
    a = ap.plan_route(g, 0, 39, 7200, veh, seed=2)
    b = ap.plan_route(g, 0, 39, 7200, veh, seed=2)
    assert a.nodes == b.nodes and np.array_equal(a.log.best, b.log.best)
    flown = [(a.nodes[0], a.nodes[1])]
    rest = ap.plan_route(g, a.nodes[1], 39, 7200 - a.expected_leg_times[0], veh, removed_edges=flown,
                         collected=a.nodes[:2])
    assert rest.status == "feasible" and rest.nodes[0] == a.nodes[1]
    legs = set(zip(rest.nodes, rest.nodes[1:]))
    assert flown[0] not in legs and flown[0][::-1] not in legs
    assert rest.score == len(set(rest.nodes) - set(a.nodes[:2]))
    loop = ap.plan_route(g, 7, 7, 7200, veh)
    assert loop.nodes[0] == loop.nodes[-1] == 7 and len(loop.nodes) > 3


def test_physical_edge_times_and_one_way_currents():
    g = square()
    times = ap.expected_edge_times(g, V, field=ap.UniformCurrentField(0.5, 0.0))
    assert times[0, 0] == pytest.approx(3 / 1.5) and times[0, 1] == pytest.approx(3 / 0.5)
    strong = ap.expected_edge_times(g, V, field=ap.UniformCurrentField(2.0, 0.0))
    assert math.isinf(strong[0, 1])  # 1 -> 0 against a current twice the vehicle's speed
    r = ap.plan_route(g, 1, 0, 100, V, field=ap.UniformCurrentField(2.0, 0.0))
    assert r.status in ("feasible", "infeasible")  # only what the current allows, never a crash
    if r.status == "feasible":
        assert ap.check_route(g, r.nodes, 1, 0, 100, edge_times=strong) == ""


def test_solvers_side_by_side():
    g = ap.OperatingGraph.random(30, seed=9)
    scores = {}
    for solver in ["foa+ls", "foa", "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES"]:
        r = ap.plan_route(g, 0, 29, 6000, ap.Vehicle.paper(), solver=solver, seed=1)
        assert r.solver == solver and r.status == "feasible" and len(r.log) > 0
        scores[solver] = r.score
    assert scores["foa+ls"] >= max(scores.values())


def test_cut_off_target_is_infeasible():
    g = ap.OperatingGraph(np.array([[0, 0, 0], [1, 0, 0], [5, 0, 0], [6, 0, 0]], float), [[0, 1], [2, 3]])
    r = ap.plan_route(g, 0, 3, 100, V)
    assert r.status == "infeasible" and "cannot be reached" in r.message and r.nodes == []


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"start": 99}, "start"),
        ({"target": -1}, "target"),
        ({"start": 1.5}, "start"),
        ({"budget": -5}, "budget"),
        ({"budget": float("nan")}, "budget"),
        ({"budget": float("inf")}, "budget"),
        ({"objective": "fastest"}, "objective"),
        ({"solver": "tabu"}, "solver"),
        ({"cost_model": "magic"}, "cost_model"),
        ({"edge_times": np.ones(3)}, "edge_times"),
        ({"edge_times": -np.ones(5)}, "edge_times"),
        ({"removed_edges": [42]}, "removed_edges"),
        ({"removed_edges": [(0, 0)]}, "removed_edges"),
        ({"collected": [17]}, "collected"),
        ({"delays": [1.0]}, "delays"),
        ({"kicks": -1}, "kicks"),
        ({"warp": 3}, "warp"),
        ({"seed": -2}, "seed"),
    ],
)
def test_bad_input_names_the_argument(kwargs, name):
    args = dict(start=0, target=2, budget=20.0)
    for k in ("start", "target", "budget"):
        if k in kwargs:
            args[k] = kwargs.pop(k)
    with pytest.raises(ValueError, match=name):
        ap.plan_route(square(), args["start"], args["target"], args["budget"], V, **kwargs)


def test_scores_must_match_the_nodes():
    with pytest.raises(ValueError, match="scores"):
        ap.OperatingGraph(np.zeros((3, 3)) + np.arange(3)[:, None], [[0, 1], [1, 2]], scores=[1.0, 2.0])


def test_plot_routes(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from auvplan import plots

    g = ap.OperatingGraph.random(40, seed=1)
    first = ap.plan_route(g, 0, 39, 7200, ap.Vehicle.paper())
    second = ap.plan_route(g, first.nodes[3], 39, 5000, ap.Vehicle.paper(),
                           removed_edges=list(zip(first.nodes[:3], first.nodes[1:4])), collected=first.nodes[:4])
    fig = plots.plot_routes(g, [first, second], labels=["first", "re-planned"], save=str(tmp_path / "fig6.png"))
    assert (tmp_path / "fig6.png").stat().st_size > 1000
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()][:2] == ["first", "re-planned"]
    with pytest.raises(ValueError, match="routes"):
        plots.plot_routes(g, [[0, 99]])
