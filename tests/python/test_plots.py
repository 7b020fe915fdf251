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
    fig = plots.plot_convergence(p, vehicle=ap.Vehicle.paper(), save=str(tmp_path / "fig3.png"))
    a, b = fig.axes[:2]
    assert "population" in a.get_title() and "violations" in b.get_title()
    assert a.get_yscale() == "log"
    # (a) the best so far, as its height above the final best (floored where it reached it)
    final = p.log.best[-1]
    floor = max(1e-3, 1e-6 * abs(final))
    np.testing.assert_allclose(a.lines[-1].get_ydata(), np.maximum(p.log.best - final, floor))
    # (b) only the constraints the best path ever violated, each relative to its limit
    violated = [k for k in ("surge", "sway", "pitch", "yaw_rate", "crab", "current") if np.any(p.log.violations[k] > 0)]
    assert len(b.lines) == len(violated)
    if "pitch" in violated:
        line = next(ln for ln in b.lines if "theta" in ln.get_label())
        np.testing.assert_allclose(line.get_ydata(), p.log.violations["pitch"] / ap.Vehicle.paper().pitch_max)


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


def test_land_is_drawn_and_the_seabed_profile_follows_each_leg(tmp_path):
    # A shelf that shoals towards x = 10 km, with land beyond x = 9 km: the map shades the land,
    # the profile shows the vehicle's depth above the seabed under each leg.
    x = np.linspace(0.0, 10000.0, 41)
    y = np.linspace(0.0, 10000.0, 41)
    depth = np.tile(120.0 - 0.0135 * x, (len(y), 1))  # 120 m at x = 0, -15 m (land) at x = 10 km
    seabed = ap.Bathymetry(*np.meshgrid(x, y), depth)
    field = ap.ObstructedField(ap.UniformCurrentField(0.0, 0.1),
                               ap.Obstacles([], bathymetry=seabed, min_altitude=5.0))
    legs = [np.array([[1000.0, 2000.0, 20.0], [6000.0, 2500.0, 30.0]]),
            np.array([[6000.0, 2500.0, 30.0], [2000.0, 8000.0, 10.0]])]
    fig = plots.plot_field(field, legs, extent=(0, 10000, 0, 10000))
    shaded = [c for c in fig.axes[0].collections if c.__class__.__name__ == "QuadMesh"]
    assert len(shaded) == 1  # the land (x > 8.9 km: seabed less 5 m above the 0 m of the map's depth)
    fig = plots.plot_seabed_profiles(legs, field, save=tmp_path / "profile.png")
    ax = fig.axes[0]
    assert (tmp_path / "profile.png").stat().st_size > 0
    assert ax.get_ylim()[0] > ax.get_ylim()[1]  # depth grows downwards
    vehicle = [ln for ln in ax.lines if ln.get_linestyle() == "-" and ln.get_label().startswith("leg")]
    assert [ln.get_label() for ln in vehicle] == ["leg 1", "leg 2"]
    assert np.allclose(vehicle[0].get_ydata()[[0, -1]], [20.0, 30.0])
    dotted = [ln for ln in ax.lines if ln.get_linestyle() == ":"]
    assert len(dotted) == 2  # the seabed less the obstacles' own minimum altitude
    with pytest.raises(ValueError, match="seabed"):
        plots.plot_seabed_profiles(legs, ap.UniformCurrentField(0, 0))
    with pytest.raises(ValueError, match="depth"):
        plots.plot_seabed_profiles([np.zeros((3, 2))], seabed)


def test_route_figure_names_nodes_and_explains_its_marks():
    graph = ap.OperatingGraph.random(12, seed=3)
    names = [f"wp{k}" for k in range(12)]
    first = ap.plan_route(graph, 0, 11, 9000.0, ap.Vehicle.paper(), seed=1)
    fig = plots.plot_routes(graph, [first, first.nodes[2:]], labels=["first route", "re-route 1"], names=names)
    ax = fig.axes[0]
    assert sorted(t.get_text() for t in ax.texts) == sorted(names)  # every node labelled by name
    legend = ax.get_legend()
    entries = [t.get_text() for t in legend.get_texts()]
    assert entries[:2] == ["first route", "re-route 1"] and "re-planned here" in entries and "start" in entries
    fig.canvas.draw()
    box, map_box = legend.get_window_extent(), ax.get_window_extent()
    assert box.x0 >= map_box.x1  # the legend sits beside the map, covering no node
    with pytest.raises(ValueError, match="names"):
        plots.plot_routes(graph, [first], names=names[:3])
