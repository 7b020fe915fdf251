import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

import auvplan as ap  # noqa: E402
from auvplan import plots  # noqa: E402

FREE = ap.Vehicle.unconstrained(1.0)


@pytest.fixture(scope="module")
def leg():
    c = ap.zermelo_cases()[-1]
    return c, ap.plan_local_path(c.start, c.goal, c.field, FREE, seed=1)


def test_field_with_legs_saves_a_png(tmp_path, leg):
    c, p = leg
    ref = ap.reference_path(c.start, c.goal, c.field, 1.0)
    out = tmp_path / "fig2.png"
    fig = plots.plot_field(c.field, [p, ref], labels=["B-spline", "reference"], save=str(out))
    assert out.stat().st_size > 1000
    ax = fig.axes[0]
    assert len(ax.get_legend().get_texts()) == 2
    np.testing.assert_allclose(ax.lines[0].get_xydata(), p.points[:, :2])


def test_streamlines_of_a_grid_field_use_its_extent(tmp_path):
    axis = np.linspace(0, 1000, 20)
    u = np.ones((20, 20)) * 0.3
    field = ap.GridCurrentField(axis, axis, u, np.zeros_like(u))
    fig = plots.plot_field(field, kind="streamplot")
    assert fig.axes[0].get_xlim() == (0.0, 1000.0)


def test_convergence_figure_has_both_panels(tmp_path, leg):
    _, p = leg
    fig = plots.plot_convergence(p, save=str(tmp_path / "fig3.png"))
    a, b = fig.axes[:2]
    assert "population" in a.get_title() and "violations" in b.get_title()
    assert len(b.lines) == 4  # v_x, v_y, θ, ψ̇ (crab and current are zero here)
    np.testing.assert_array_equal(a.lines[-1].get_ydata(), p.log.best)


def test_bad_plot_input():
    with pytest.raises(ValueError, match="extent"):
        plots.plot_field(ap.UniformCurrentField(0, 0))
    with pytest.raises(ValueError, match="kind"):
        plots.plot_field(ap.UniformCurrentField(0, 0), extent=(0, 1, 0, 1), kind="arrows")
    with pytest.raises(ValueError, match="paths"):
        plots.plot_field(ap.UniformCurrentField(0, 0), [np.zeros(3)], extent=(0, 1, 0, 1))
    with pytest.raises(ValueError, match="path"):
        plots.plot_convergence("not a path")


def test_field_with_obstacles_draws_the_zones(tmp_path):
    a = np.linspace(0, 2 * np.pi, 32, endpoint=False)
    ring = np.column_stack([5000 + 800 * np.cos(a), 5000 + 800 * np.sin(a)])
    field = ap.obstacles.obstruct(ap.UniformCurrentField(0.2, 0.0),
                                  [ap.NoGoZone([ring], name="island"),
                                   ap.NoGoZone([ring + 2500.0], max_depth=15.0, name="lane")])
    leg = ap.plan_local_path([2000, 5000, 10], [8000, 5000, 10], field, ap.Vehicle.paper(), seed=1)
    fig = plots.plot_field(field, [leg], extent=(0, 10000, 0, 10000), save=tmp_path / "zones.png")
    ax = fig.axes[0]
    assert len(ax.patches) == 2 and (tmp_path / "zones.png").stat().st_size > 0
