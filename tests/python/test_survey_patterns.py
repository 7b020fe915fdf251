"""Survey patterns, the most common AUV layouts, are degenerate point sets for a route search:
every waypoint on one line, lawn-mower grids, circles, duplicated and coincident points, lines with
a micrometre of jitter. The route planner must return a valid route on each (it once crashed above
120 collinear waypoints and took seconds on nearly collinear ones)."""

import numpy as np
import pytest

import auvplan as ap

V = ap.Vehicle.paper()


def chain(pos, reach=5):
    """Each waypoint joined to the next `reach` (survey graphs are sparse)."""
    n = len(pos)
    return ap.OperatingGraph(np.column_stack([pos, np.full(n, 10.0)]),
                             [[i, j] for i in range(n) for j in range(i + 1, min(n, i + 1 + reach))])


def line(n, jitter=0.0):
    x = np.linspace(0.0, 20000.0, n)
    y = np.random.default_rng(n).normal(0.0, jitter, n) if jitter else np.zeros(n)
    return np.column_stack([x, y])


def lawn_mower(rows, per_row):
    pts = []
    for r in range(rows):
        xs = np.linspace(0.0, 5000.0, per_row)
        pts += [(x, 400.0 * r) for x in (xs if r % 2 == 0 else xs[::-1])]
    return np.array(pts)


def circle(n):
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([3000.0 * np.cos(a), 3000.0 * np.sin(a)])


PATTERNS = {
    "150 on a line": line(150),
    "600 on a line": line(600),
    "300 on a line, 1 cm jitter": line(300, 0.01),
    "300 on a line, 1 micrometre jitter": line(300, 1e-6),
    "lawn-mower 12 x 25": lawn_mower(12, 25),
    "circle of 400": circle(400),
    "10 000 on a line": line(10000),
    "every point three times": np.repeat(line(100), 3, axis=0),
    "all 200 at one spot but the ends": np.vstack([[0.0, 0.0], np.full((198, 2), 5000.0), [10000.0, 0.0]]),
}


@pytest.mark.parametrize("name", list(PATTERNS))
def test_route_on_a_survey_pattern_is_valid(name):
    pos = PATTERNS[name]
    g = chain(pos)
    n = len(pos)
    length = float(np.sum(np.hypot(*np.diff(pos, axis=0).T)))
    budget = 1.2 * length / V.speed + 1.0
    r = ap.plan_route(g, 0, n - 1, budget, V, cost_model="paper", seed=1)
    assert r.status == "feasible", r.message
    assert r.nodes[0] == 0 and r.nodes[-1] == n - 1
    assert ap.check_route(g, r.nodes, 0, n - 1, budget, V, cost_model="paper") == ""
    # The budget holds the whole chain in order: a good route collects nearly all of it.
    assert len(set(r.nodes)) >= 0.9 * n
