import math

import numpy as np
import pytest

import auvplan as ap


def one_vortex():
    return ap.LambVortexField(np.zeros((1, 2)), [2.0], [10.0])


def test_lamb_vortex_ground_truth():
    f = one_vortex()
    v = f.velocity(np.array([[2.0, 0.0]]))
    assert v.shape == (1, 2)
    assert abs(v[0, 0]) < 1e-15
    assert math.isclose(v[0, 1], 0.503026, abs_tol=1e-6)
    assert np.all(f.velocity(np.array([[0.0, 0.0, 50.0]])) == 0.0)
    r = np.linspace(0.01, 8, 80001)
    speed = np.linalg.norm(f.velocity(np.column_stack([r, np.zeros_like(r)])), axis=1)
    assert math.isclose(speed.max(), 0.507842, abs_tol=1e-6)
    assert math.isclose(r[speed.argmax()], 2.24181, abs_tol=1e-3)
    assert math.isclose(ap.LambVortexField.single_vortex_peak_speed(2.0, 10.0), 0.507842, abs_tol=1e-6)


def test_lamb_vortex_matches_an_independent_numpy_formula():
    rng = np.random.default_rng(0)
    centers = rng.uniform(0, 1000, (5, 2))
    radii = rng.uniform(50, 150, 5)
    gammas = rng.uniform(-300, 300, 5)
    f = ap.LambVortexField(centers, radii, gammas)
    pts = rng.uniform(0, 1000, (200, 2))
    u = np.zeros(200)
    v = np.zeros(200)
    for (x0, y0), rho, g in zip(centers, radii, gammas):
        dx, dy = pts[:, 0] - x0, pts[:, 1] - y0
        r2 = dx**2 + dy**2
        k = g / (2 * np.pi * r2) * (1 - np.exp(-r2 / rho**2))
        u -= k * dy
        v += k * dx
    np.testing.assert_allclose(f.velocity(pts), np.column_stack([u, v]), rtol=1e-12, atol=1e-15)


def test_random_vortex_field_is_seeded_and_scaled():
    a = ap.LambVortexField.random(11, extent=(10_000, 10_000), seed=5, peak_speed_ratio=0.4, vehicle_speed=2.0)
    b = ap.LambVortexField.random(11, extent=(10_000, 10_000), seed=5, peak_speed_ratio=0.4, vehicle_speed=2.0)
    c = ap.LambVortexField.random(11, extent=(10_000, 10_000), seed=6, peak_speed_ratio=0.4, vehicle_speed=2.0)
    np.testing.assert_array_equal(a.centers, b.centers)
    assert not np.array_equal(a.centers, c.centers)
    g = np.linspace(0, 10_000, 100)
    X, Y = np.meshgrid(g, g)
    peak = np.linalg.norm(a.velocity(np.column_stack([X.ravel(), Y.ravel()])), axis=1).max()
    assert math.isclose(peak, 0.8, rel_tol=1e-9)
    small = ap.LambVortexField.random(3, extent=(100, 50), seed=1, radius_range=(5, 10))
    assert small.centers.shape == (3, 2)
    assert np.all(small.centers[:, 1] <= 50) and np.all((small.radii >= 5) & (small.radii <= 10))


def test_uniform_field_and_time_per_point():
    f = ap.UniformCurrentField(0.3, -0.1)
    v = f.velocity(np.zeros((4, 3)), t=np.arange(4.0))
    np.testing.assert_array_equal(v, np.tile([0.3, -0.1], (4, 1)))
    assert f.is_steady


def linear_grid(out_of_domain="clamp"):
    x = np.array([0.0, 1.0, 2.5, 4.0, 10.0])
    y = np.array([-3.0, 0.0, 2.0, 7.0])
    X, Y = np.meshgrid(x, y)  # (ny, nx)
    return x, y, ap.GridCurrentField(x, y, 0.1 + 0.01 * X - 0.02 * Y, -0.3 + 0.005 * X + 0.03 * Y,
                                     out_of_domain=out_of_domain)


def test_grid_reproduces_a_linear_field_exactly():
    _, _, g = linear_grid()
    rng = np.random.default_rng(1)
    pts = np.column_stack([rng.uniform(0, 10, 500), rng.uniform(-3, 7, 500)])
    expected = np.column_stack([0.1 + 0.01 * pts[:, 0] - 0.02 * pts[:, 1], -0.3 + 0.005 * pts[:, 0] + 0.03 * pts[:, 1]])
    np.testing.assert_allclose(g.velocity(pts), expected, atol=1e-13)


def test_grid_out_of_domain_policies():
    _, _, clamp = linear_grid()
    np.testing.assert_allclose(clamp.velocity([[-5.0, 1.0]]), clamp.velocity([[0.0, 1.0]]))
    _, _, zero = linear_grid("zero")
    assert np.all(zero.velocity([[-5.0, 1.0]]) == 0)
    _, _, err = linear_grid("error")
    with pytest.raises(ap.DomainError, match="outside"):
        err.velocity([[-5.0, 1.0]])
    assert issubclass(ap.DomainError, ap.AuvplanError)
    with pytest.raises(ValueError, match="out_of_domain"):
        linear_grid("wrap")


def test_time_varying_grid_is_linear_in_time():
    x = y = np.array([0.0, 1.0])
    t = np.array([0.0, 100.0])
    u = np.stack([np.full((2, 2), 1.0), np.full((2, 2), 3.0)])
    v = np.stack([np.zeros((2, 2)), np.full((2, 2), -1.0)])
    g = ap.GridCurrentField(x, y, u, v, t)
    assert not g.is_steady
    np.testing.assert_allclose(g.velocity([[0.5, 0.5]], t=25.0), [[1.5, -0.25]])
    np.testing.assert_allclose(g.velocity([[0.5, 0.5], [0.5, 0.5]], t=[0.0, 100.0]), [[1.0, 0.0], [3.0, -1.0]])
    # The DESIGN order (x, y, t, u, v) and the keyword form give the same field.
    for same in (ap.GridCurrentField(x, y, t, u, v), ap.GridCurrentField(x, y, u, v, t=t)):
        np.testing.assert_allclose(same.velocity([[0.5, 0.5]], t=25.0), [[1.5, -0.25]])


def test_nan_is_land_and_depth_levels_interpolate():
    # NaN marks land: the current there is NaN and a leg over it cannot be flown.
    u = np.zeros((3, 3))
    u[:, 2] = np.nan
    g = ap.GridCurrentField([0, 1000, 2000], [0, 1000, 2000], u, np.zeros((3, 3)))
    assert np.isnan(g.velocity([[1500.0, 500.0, 0.0]])[0, 0])
    assert ap.straight_leg_time([100, 500, 0], [1900, 500, 0], g, 2.0) == np.inf
    assert ap.straight_leg_time([100, 100, 0], [900, 100, 0], g, 2.0) == pytest.approx(400.0)
    # Levels at 0, 50, 200 m with u = depth / 10: linear between them, the nearest outside.
    z = np.array([0.0, 50.0, 200.0])
    uz = np.broadcast_to((z / 10)[:, None, None], (3, 2, 2))
    d = ap.GridCurrentField([0, 100], [0, 100], uz, np.zeros((3, 2, 2)), z=z)
    np.testing.assert_allclose(d.velocity([[50, 50, 25], [50, 50, 125], [50, 50, 500]])[:, 0], [2.5, 12.5, 20.0])
    np.testing.assert_array_equal(d.z, z)


@pytest.mark.parametrize(
    "make, name",
    [
        (lambda: ap.GridCurrentField([0, 1, 0.5], [0, 1], np.zeros((2, 3)), np.zeros((2, 3))), "x"),
        (lambda: ap.GridCurrentField([0, np.nan], [0, 1], np.zeros((2, 2)), np.zeros((2, 2))), "x"),
        (lambda: ap.GridCurrentField([0, 1], [0, 1], np.full((2, 2), np.inf), np.zeros((2, 2))), "u"),
        (lambda: ap.GridCurrentField([0, 1], [0, 1], np.zeros((2, 2, 2)), np.zeros((2, 2, 2)), z=[5, 5]), "z"),
        (lambda: ap.GridCurrentField([0, 1], [0, 1], np.zeros((2, 2)), np.zeros((2, 2)), z=[0, 5]), "u"),
        (lambda: ap.GridCurrentField([0, 1], [0, 1], np.zeros((2, 2)), np.zeros((3, 2))), "v"),
        (lambda: ap.GridCurrentField([0, 1], [0, 1], np.zeros((2, 2, 2)), np.zeros((2, 2, 2))), "u"),
        (lambda: ap.GridCurrentField([0, 1], [0, 1], np.zeros((3, 2, 2)), np.zeros((3, 2, 2)), [0, 1]), "u"),
        (lambda: ap.GridCurrentField([0, 1], [0, 1], np.zeros((2, 2, 2)), np.zeros((2, 2, 2)), [1, 1]), "t"),
        (lambda: ap.LambVortexField(np.zeros((2, 2)), [1.0], [1.0, 2.0]), "radii"),
        (lambda: ap.LambVortexField(np.zeros((1, 2)), [-1.0], [1.0]), "radii"),
        (lambda: ap.LambVortexField(np.zeros((1, 3)), [1.0], [1.0]), "centers"),
        (lambda: ap.LambVortexField.random(0), "n_vortices"),
        (lambda: ap.LambVortexField.random(3, extent=(100,)), "extent"),
        (lambda: ap.LambVortexField.random(3, seed=-1), "seed"),
        (lambda: ap.LambVortexField.random(3, radius_range=(10, 5)), "radius_max"),
        (lambda: ap.UniformCurrentField(float("inf"), 0), "u"),
        (lambda: ap.UniformCurrentField(0.1, 0).velocity(np.zeros((2, 4))), "points"),
        (lambda: ap.UniformCurrentField(0.1, 0).velocity(np.zeros((2, 2)), t=[1.0]), "t"),
    ],
)
def test_bad_field_input_names_the_argument(make, name):
    with pytest.raises(ValueError, match=name):
        make()


def test_a_single_point_gives_one_velocity():
    field = ap.LambVortexField.random(3, extent=(10_000, 10_000), seed=7)
    many = field.velocity(np.array([[1200.0, 3400.0], [5000.0, 5000.0]]))
    one = field.velocity([1200.0, 3400.0])
    assert one.shape == (2,) and np.array_equal(one, many[0])
    assert field.velocity((1200.0, 3400.0, 20.0), t=5.0).shape == (2,)
    assert np.array_equal(field.sample([1200.0, 3400.0]), field.sample([[1200.0, 3400.0]])[0])
    with pytest.raises(ValueError, match="points"):
        field.velocity([1.0, 2.0, 3.0, 4.0])


def test_a_single_point_gives_one_answer_from_obstacles_and_the_seabed():
    zone = ap.NoGoZone([np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]])])
    obstacles = ap.Obstacles([zone])
    assert obstacles.blocked([5.0, 5.0, 1.0]) is True and obstacles.blocked((50.0, 5.0, 1.0)) is False
    assert list(obstacles.blocked(np.array([[5.0, 5.0, 1.0], [50.0, 5.0, 1.0]]))) == [True, False]
    seabed = ap.Bathymetry(np.array([0.0, 100.0]), np.array([0.0, 100.0]), np.array([[50.0, 50.0], [50.0, 50.0]]))
    assert seabed.depth([20.0, 30.0]) == pytest.approx(50.0) and seabed.depth(np.array([[20.0, 30.0]])).shape == (1,)
