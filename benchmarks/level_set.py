"""An independent time-optimal reference for one leg: the level-set method of Lolla et al.
(Ocean Modelling 2014), written here in numpy, sharing no code with auvplan's planners.

The reachable set's boundary is the zero level of phi, evolved by

    d(phi)/dt + V |grad phi| + u . grad phi = 0,

V the vehicle's speed through the water (0 inside obstacles, where u is 0 too) and u the current
(steady, sampled on the grid). The arrival time at the goal is the first time phi(goal) <= 0,
interpolated between steps. Second-order ENO differences, upwind for both terms (the Godunov rule
for V |grad phi|, the current's sign for u . grad phi), second-order Runge-Kutta (Heun) in time,
a CFL number of 0.4. The front starts as the exact circle of a short time tau in the current at the
start (radius V tau = 8 cells about start + u tau), so the point source needs no resolving.

Its error is first-to-second order in the spacing; `--check` in local_paths.py measures it on the
closed forms (a uniform current; the tangent-arc-tangent path round a disc in still water).
"""

from __future__ import annotations

import math

import numpy as np


def _eno2(phi: np.ndarray, h: float, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """Backward and forward second-order ENO differences along axis (edge-padded)."""
    p = np.pad(phi, [(2, 2) if a == axis else (0, 0) for a in range(phi.ndim)], mode="edge")
    n = phi.shape[axis]

    def s(k):  # p shifted: index i + k of the original
        return np.take(p, np.arange(2 + k, 2 + k + n), axis=axis)

    d1m = (s(0) - s(-1)) / h
    d1p = (s(1) - s(0)) / h
    d2m = (s(0) - 2 * s(-1) + s(-2)) / h
    d2c = (s(1) - 2 * s(0) + s(-1)) / h
    d2p = (s(2) - 2 * s(1) + s(0)) / h
    minmod_m = np.where(np.abs(d2m) < np.abs(d2c), d2m, d2c)
    minmod_p = np.where(np.abs(d2c) < np.abs(d2p), d2c, d2p)
    return d1m + 0.5 * minmod_m, d1p - 0.5 * minmod_p


def _rate(phi, h, speed, u, v):
    """-(V |grad phi| + u . grad phi), upwind."""
    dxm, dxp = _eno2(phi, h, 1)
    dym, dyp = _eno2(phi, h, 0)
    # Godunov for V |grad phi| with V >= 0 (front moving outward).
    gx = np.maximum(np.maximum(dxm, 0.0) ** 2, np.minimum(dxp, 0.0) ** 2)
    gy = np.maximum(np.maximum(dym, 0.0) ** 2, np.minimum(dyp, 0.0) ** 2)
    grad = np.sqrt(gx + gy)
    adv = np.where(u > 0, u * dxm, u * dxp) + np.where(v > 0, v * dym, v * dyp)
    return -(speed * grad + adv)


def arrival_time(start, goal, current, speed: float, blocked=None, cells: int = 300, margin: float = 0.3,
                 max_time: float | None = None) -> float:
    """Fastest time start -> goal (horizontal, m) at water speed `speed` (m/s).

    current(x, y) -> (u, v) arrays for arrays of points; blocked(x, y) -> bool array (obstacles),
    or None. cells: grid cells along the leg's length; margin: the window around start and goal in
    leg lengths. Returns inf when the front never reaches the goal.
    """
    s, g = np.asarray(start, float)[:2], np.asarray(goal, float)[:2]
    L = float(np.linalg.norm(g - s))
    h = L / cells
    lo, hi = np.minimum(s, g) - margin * L, np.maximum(s, g) + margin * L
    xs = np.arange(lo[0], hi[0] + h, h)
    ys = np.arange(lo[1], hi[1] + h, h)
    X, Y = np.meshgrid(xs, ys)
    uv = np.asarray(current(X.ravel(), Y.ravel()), float)
    u, v = uv[:, 0].reshape(X.shape), uv[:, 1].reshape(X.shape)
    F = np.full(X.shape, float(speed))
    if blocked is not None:
        land = np.asarray(blocked(X.ravel(), Y.ravel()), bool).reshape(X.shape)
        F[land] = 0.0
        u[land] = 0.0
        v[land] = 0.0
    u0, v0 = (float(c) for c in np.asarray(current(np.array([s[0]]), np.array([s[1]])), float)[0])
    tau = 8.0 * h / speed  # a smaller circle: its apex-like start lags the front by about a cell
    c = s + tau * np.array([u0, v0])
    phi = np.hypot(X - c[0], Y - c[1]) - speed * tau
    t = tau
    dt = 0.4 * h / (speed + float(np.max(np.hypot(u, v))))
    # The goal's value by bilinear interpolation.
    fx, fy = (g[0] - xs[0]) / h, (g[1] - ys[0]) / h
    i, j = int(fx), int(fy)
    ax, ay = fx - i, fy - j

    def at_goal(p):
        return ((1 - ax) * (1 - ay) * p[j, i] + ax * (1 - ay) * p[j, i + 1] + (1 - ax) * ay * p[j + 1, i]
                + ax * ay * p[j + 1, i + 1])

    limit = max_time if max_time is not None else 20.0 * L / speed
    previous = at_goal(phi)
    while t < limit:
        k1 = _rate(phi, h, F, u, v)
        k2 = _rate(phi + dt * k1, h, F, u, v)
        phi = phi + 0.5 * dt * (k1 + k2)
        now = at_goal(phi)
        if now <= 0.0:
            return t + dt * previous / (previous - now)
        previous, t = now, t + dt
    return math.inf
