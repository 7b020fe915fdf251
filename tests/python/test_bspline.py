import numpy as np
import pytest

import auvplan as ap

CONTROL = np.array([[0, 0, 0], [10, 5, 1], [20, -5, 2], [30, 8, 3], [40, 0, 1], [50, 3, 0]], float)


def test_endpoints_exact_and_shapes():
    s = ap.BSpline(CONTROL)
    assert s.degree == 3 and len(s.knots) == 10
    np.testing.assert_array_equal(s.evaluate(0.0), CONTROL[0])
    np.testing.assert_array_equal(s.evaluate(1.0), CONTROL[-1])
    assert s.evaluate(np.linspace(0, 1, 7)).shape == (7, 3)
    pts = s.sample_arc_length(40)
    np.testing.assert_array_equal(pts[[0, -1]], CONTROL[[0, -1]])


def test_derivative_and_length_against_numpy():
    s = ap.BSpline(CONTROL)
    u = np.linspace(0.05, 0.95, 19)
    h = 1e-6
    fd = (s.evaluate(u + h) - s.evaluate(u - h)) / (2 * h)
    np.testing.assert_allclose(s.derivative(u), fd, atol=1e-5)
    dense = s.sample(20001)
    poly = np.linalg.norm(np.diff(dense, axis=0), axis=1).sum()
    assert abs(s.length() - poly) < 1e-6 * poly
    chords = np.linalg.norm(np.diff(s.sample_arc_length(30), axis=0), axis=1)
    np.testing.assert_allclose(chords, s.length() / 29, rtol=0.02)


@pytest.mark.parametrize(
    "make, name",
    [
        (lambda: ap.BSpline(CONTROL[:3]), "control_points"),
        (lambda: ap.BSpline(CONTROL[:, :2]), "control_points"),
        (lambda: ap.BSpline(CONTROL, degree=0), "degree"),
        (lambda: ap.BSpline(CONTROL).evaluate(1.2), "u"),
        (lambda: ap.BSpline(CONTROL).evaluate("a"), "u"),
        (lambda: ap.BSpline(CONTROL).sample(1), "m"),
        (lambda: ap.BSpline(CONTROL).derivative(0.5, order=-1), "order"),
    ],
)
def test_bad_spline_input(make, name):
    with pytest.raises(ValueError, match=name):
        make()
