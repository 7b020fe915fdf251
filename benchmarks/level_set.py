"""An independent time-optimal reference for one leg: the level-set method of Lolla et al.
(Ocean Modelling 2014), written here in numpy, sharing no code with auvplan's planners.

The reachable set's boundary is the zero level of phi, evolved by

    d(phi)/dt + V |grad phi| + u . grad phi = 0,

V the vehicle's speed through the water (0 inside obstacles, where u is 0 too) and u the current
(steady, sampled on the grid). The arrival time at the goal is the first time phi(goal) <= 0,
interpolated between steps. Second-order ENO differences, upwind for both terms (the Godunov rule
for V |grad phi|, the current's sign for u . grad phi), second-order Runge-Kutta (Heun) in time,
a CFL number of 0.4. The window's border is a wall. No difference crosses an obstacle's boundary (first order beside one), and
phi is re-set every four steps to the signed distance to the front measured round the obstacles
(scikit-fmm's fast marching on the masked grid): without it the levels behind an obstacle would
move on as if it were not there. The front starts as the exact circle of a short time tau in the current at the
start (radius V tau = 8 cells about start + u tau), so the point source needs no resolving.

Its error is first-to-second order in the spacing: +0.05 % on a uniform current's closed form, +0.8 to
+1.2 % round a disc in still water (the obstacle's staircase), so near obstacles it is a pessimistic
reference. The window must hold the optimal path with room to spare: where the path runs along the
window's edge the front was seen to run faster than physics allows (1.5 % on a current barrier whose
optimal path touched a 0.4-leg-length window), hence the wall at the border and the wider window the
benchmark uses (0.6).
"""

from __future__ import annotations

import math

import numpy as np


def _shifted(a: np.ndarray, k: int, axis: int) -> np.ndarray:
    """a[i + k] along axis, edge-padded."""
    p = np.pad(a, [(2, 2) if ax == axis else (0, 0) for ax in range(a.ndim)], mode="edge")
    return np.take(p, np.arange(2 + k, 2 + k + a.shape[axis]), axis=axis)


def _eno2(phi: np.ndarray, h: float, axis: int, land: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Backward and forward differences along axis: second-order ENO where the stencil is all
    water, first order where it touches land, and none across a land neighbour (no information
    crosses an obstacle's boundary)."""
    s = {k: _shifted(phi, k, axis) for k in range(-2, 3)}
    w = {k: ~_shifted(land, k, axis) for k in range(-2, 3)}
    d1m = (s[0] - s[-1]) / h
    d1p = (s[1] - s[0]) / h
    d2m = (s[0] - 2 * s[-1] + s[-2]) / h
    d2c = (s[1] - 2 * s[0] + s[-1]) / h
    d2p = (s[2] - 2 * s[1] + s[0]) / h
    minmod_m = np.where(np.abs(d2m) < np.abs(d2c), d2m, d2c)
    minmod_p = np.where(np.abs(d2c) < np.abs(d2p), d2c, d2p)
    all_m, all_p = w[-2] & w[-1] & w[1], w[-1] & w[1] & w[2]
    dm = np.where(w[-1], d1m + np.where(all_m, 0.5 * minmod_m, 0.0), 0.0)
    dp = np.where(w[1], d1p - np.where(all_p, 0.5 * minmod_p, 0.0), 0.0)
    return dm, dp


def _rate(phi, h, speed, u, v, land):
    """-(V |grad phi| + u . grad phi), upwind."""
    dxm, dxp = _eno2(phi, h, 1, land)
    dym, dyp = _eno2(phi, h, 0, land)
    # Godunov for V |grad phi| with V >= 0 (front moving outward).
    gx = np.maximum(np.maximum(dxm, 0.0) ** 2, np.minimum(dxp, 0.0) ** 2)
    gy = np.maximum(np.maximum(dym, 0.0) ** 2, np.minimum(dyp, 0.0) ** 2)
    grad = np.sqrt(gx + gy)
    adv = np.where(u > 0, u * dxm, u * dxp) + np.where(v > 0, v * dym, v * dyp)
    return np.where(land, 0.0, -(speed * grad + adv))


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
    # The window's border is a wall: a front may not run along the edge of the grid faster than
    # physics allows (a padded edge let it, where a window clips the optimal path), so a window too
    # small can only make the time longer, never shorter.
    obstacles = bool((F == 0.0).any())
    F[0, :] = F[-1, :] = F[:, 0] = F[:, -1] = 0.0
    for a in (u, v):
        a[0, :] = a[-1, :] = a[:, 0] = a[:, -1] = 0.0
    land = F == 0.0
    if obstacles:
        import skfmm  # scikit-fmm: fast-marching distances that go round masked cells

    steps = 0
    while t < limit:
        if obstacles and steps % 4 == 0:
            # Every level but the front moves too, straight past an obstacle: re-set phi to the
            # signed distance to the front measured round the obstacles (land cells keep theirs),
            # so that no level can arrive behind one before the front.
            phi = np.where(land, phi, np.ma.filled(skfmm.distance(np.ma.MaskedArray(phi, mask=land), dx=h), 0.0))
        steps += 1
        k1 = _rate(phi, h, F, u, v, land)
        k2 = _rate(phi + dt * k1, h, F, u, v, land)
        phi = phi + 0.5 * dt * (k1 + k2)
        now = at_goal(phi)
        if now <= 0.0:
            return t + dt * previous / (previous - now)
        previous, t = now, t + dt
    return math.inf
