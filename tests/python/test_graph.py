import numpy as np
import pytest

import auvplan as ap


def square():
    p = np.array([[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0]], float)
    return ap.OperatingGraph(p, np.array([[0, 1], [1, 2], [2, 3], [3, 0]]))


def test_graph_basics():
    g = square()
    assert (g.n_nodes, g.n_edges) == (4, 4)
    np.testing.assert_array_equal(g.scores, np.ones(4))
    assert g.neighbors(0) == [1, 3]
    assert g.has_edge(3, 2) and not g.has_edge(0, 2)
    np.testing.assert_allclose(g.edge_lengths(), 10.0)
    assert g.edges.dtype.kind == "i" and g.edges.shape == (4, 2)
    assert g.is_connected()


def test_shortest_times_directional_table_and_callable():
    g = square()
    table = np.tile([1.0, 5.0], (4, 1))  # clockwise 1 s, anticlockwise 5 s
    np.testing.assert_allclose(g.shortest_times(0, table), [0, 1, 2, 3])
    assert g.shortest_path(0, 3, table) == [0, 1, 2, 3]
    np.testing.assert_allclose(g.shortest_times(0, np.full(4, 2.0)), [0, 2, 4, 2])
    t = g.shortest_times(0, lambda a, b: g.distance(a, b) / 2.0)
    np.testing.assert_allclose(t, [0, 5, 10, 5])


def test_random_graph_connected_seeded():
    for seed in range(10):
        g = ap.OperatingGraph.random(25, extent=(10_000, 10_000, 100), seed=seed, k_nearest=1)
        assert g.is_connected()
        assert g.positions.shape == (25, 3)
        assert g.positions[:, 2].max() <= 100
    a, b = ap.OperatingGraph.random(30, seed=3), ap.OperatingGraph.random(30, seed=3)
    np.testing.assert_array_equal(a.edges, b.edges)
    assert np.all(np.isfinite(a.shortest_times(0, a.edge_lengths())))


@pytest.mark.parametrize(
    "make, name",
    [
        (lambda: ap.OperatingGraph(np.zeros((3, 3)), [[0, 1], [1, 0]]), "duplicate"),
        (lambda: ap.OperatingGraph(np.zeros((3, 3)), [[0, 0]]), "self loop"),
        (lambda: ap.OperatingGraph(np.zeros((3, 3)), [[0, 3]]), "edges"),
        (lambda: ap.OperatingGraph(np.zeros((3, 3)), [[0, -1]]), "edges"),
        (lambda: ap.OperatingGraph(np.zeros((3, 3)), [[0, 1.5]]), "edges"),
        (lambda: ap.OperatingGraph(np.array([[0, 0, np.nan], [1, 1, 1]]), [[0, 1]]), "positions"),
        (lambda: ap.OperatingGraph(np.zeros((3, 2)), [[0, 1]]), "positions"),
        (lambda: ap.OperatingGraph(np.zeros((3, 3)), [[0, 1]], scores=[1, 2]), "scores"),
        (lambda: ap.OperatingGraph(np.zeros((3, 3)), [[0, 1]], scores=[1, -2, 0]), "scores"),
        (lambda: ap.OperatingGraph.random(1), "n_nodes"),
        (lambda: ap.OperatingGraph.random(5, extent=(1, 1)), "extent"),
        (lambda: ap.OperatingGraph.random(5, k_nearest=0), "k_nearest"),
        (lambda: square().shortest_times(7, np.ones(4)), "source"),
        (lambda: square().shortest_times("a", np.ones(4)), "source"),
        (lambda: square().shortest_times(0, np.ones(3)), "edge_times"),
        (lambda: square().shortest_times(0, -np.ones(4)), "edge_times"),
        (lambda: square().shortest_times(0, lambda a, b: -1.0), "edge_time"),
        (lambda: square().shortest_times(0, lambda a, b: "x"), "edge_times"),
        (lambda: square().neighbors(9), "node"),
    ],
)
def test_bad_graph_input_names_the_problem(make, name):
    with pytest.raises(ValueError, match=name):
        make()
