"""Legs that must go around, for benchmarks/local_paths.py --obstacles: the cases and an
independent check of a path against the input polygons.

Families (seeded): a disc in still water (the tangent-arc-tangent length is the analytic optimum), a
disc in a uniform current, a wall with a 400 m gap; archipelagos of six irregular, often touching,
islands in 11 Lamb vortices (peak 80 % of the vehicle speed) with the leg across the domain; fields
of round islands that do not touch, legs in random directions; and current barriers: two to four
strong Lamb vortices (peak 1.2-2 times the vehicle speed) on and near the straight leg, no land.
"""

from __future__ import annotations

import math

import numpy as np

import auvplan as ap

V = ap.Vehicle.paper()


def disc(cx, cy, r, n=128):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)]) / math.cos(math.pi / n)


def blob(rng, cx, cy, r, n=40):
    a = np.linspace(0, 2 * np.pi, n, endpoint=False) + rng.uniform(0, 1)
    rr = r * (1 + 0.3 * np.sin(3 * a + rng.uniform(0, 6)))
    return np.column_stack([cx + rr * np.cos(a), cy + rr * np.sin(a)])


def inside(ring, p):
    """Even-odd ray casting (independent of the library)."""
    x, y = p[:, 0], p[:, 1]
    out = np.zeros(len(p), bool)
    for k in range(len(ring)):
        (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % len(ring)]
        with np.errstate(divide="ignore", invalid="ignore"):
            out ^= ((y0 > y) != (y1 > y)) & (x < x0 + (y - y0) / (y1 - y0) * (x1 - x0))
    return out


def crossings(ring, p):
    """Segments of the polyline p that cross an edge of the ring (orientation test)."""
    a, b = p[:-1, None, :2], p[1:, None, :2]
    c, d = ring[None, :, :], np.roll(ring, -1, axis=0)[None, :, :]

    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])
    hit = (np.sign(orient(a, b, c)) * np.sign(orient(a, b, d)) < 0) & (np.sign(orient(c, d, a)) * np.sign(orient(c, d, b)) < 0)
    return int(hit.any(axis=1).sum())


def violations(rings, points):
    return sum(int(inside(r, points).sum()) + crossings(r, points) for r in rings)


def round_islands(rng, n=8, extent=10000.0):
    """n discs (radius 200-800 m) that keep 150 m apart, in the middle of the domain."""
    discs = []
    while len(discs) < n:
        c, r = rng.uniform(0.15 * extent, 0.85 * extent, 2), rng.uniform(200.0, 800.0)
        if all(np.hypot(*(c - c2)) > r + r2 + 150.0 for c2, r2 in discs):
            discs.append((c, r))
    return [disc(c[0], c[1], r, 64) for c, r in discs]


def barrier_field(rng):
    """2-4 Lamb vortices of peak 1.2-2 V on and near the straight leg (0, 0) -> (L, 0)."""
    k = int(rng.integers(2, 5))
    L = rng.uniform(5000.0, 9000.0)
    xs, ys = np.sort(rng.uniform(0.25, 0.75, k)) * L, rng.normal(0.0, 300.0, k)
    radii, ratio, signs = rng.uniform(500.0, 1000.0, k), rng.uniform(1.2, 2.0, k), rng.choice([-1.0, 1.0], k)
    a = ap.LambVortexField.peak_radius_ratio()
    circulation = signs * ratio * 2 * math.pi * a * radii * V.speed / (1 - math.exp(-a * a))
    return ap.LambVortexField(np.column_stack([xs, ys]), radii, circulation), L


def cases(n_arch: int, n_round: int, n_barrier: int):
    """(name, current, rings, start, goal, analytic optimum or None)."""
    out = []
    still = ap.UniformCurrentField(0.0, 0.0)
    R, d = 1000.0, 3000.0
    analytic = (2 * math.sqrt(d * d - R * R) + R * (math.pi - 2 * math.acos(R / d))) / V.speed
    out.append(("disc, still water", still, [disc(0, 0, R)], [-d, 0, 10], [d, 0, 10], analytic))
    out.append(("disc, uniform current 0.8 m/s", ap.UniformCurrentField(0.8, 0.3), [disc(0, 0, R)],
                [-d, -200, 10], [d, 300, 10], None))
    lo = np.array([[-50, -5000], [50, -5000], [50, 1500], [-50, 1500]], float)
    hi = np.array([[-50, 1900], [50, 1900], [50, 5000], [-50, 5000]], float)
    out.append(("wall with a 400 m gap, still water", still, [lo, hi], [-3000, 0, 10], [3000, 0, 10],
                (2 * math.hypot(2950, 1500) + 100) / V.speed))
    rng = np.random.default_rng(3)
    s = 0
    while len(out) < 3 + n_arch:
        field = ap.LambVortexField.random(11, extent=(10000, 10000), seed=s, peak_speed_ratio=0.8)
        rings = [blob(rng, *rng.uniform(2000, 8000, 2), rng.uniform(300, 900)) for _ in range(6)]
        s += 1
        a, b = np.array([800.0, 800.0]), np.array([9200.0, 9200.0])
        if any(inside(r, np.array([a, b])).any() for r in rings):
            continue
        out.append((f"archipelago {s - 1}", field, rings, [*a, 10.0], [*b, 10.0], None))
    rng = np.random.default_rng(11)
    k = 0
    while k < n_round:
        field = ap.LambVortexField.random(11, extent=(10000, 10000), seed=100 + k, peak_speed_ratio=0.8)
        rings = round_islands(rng)
        a, b = rng.uniform(300, 9700, 2), rng.uniform(300, 9700, 2)
        if np.hypot(*(b - a)) < 6000 or any(inside(r, np.array([a, b])).any() for r in rings):
            continue
        if not any(crossings(r, np.array([a, b])) for r in rings):
            continue  # the straight leg must meet an island
        out.append((f"round islands {k}", field, rings, [*a, 10.0], [*b, 10.0], None))
        k += 1
    rng = np.random.default_rng(5)
    for k in range(n_barrier):
        field, L = barrier_field(rng)
        out.append((f"current barrier {k}", field, [], [0.0, 0.0, 10.0], [L, 0.0, 10.0], None))
    return out
