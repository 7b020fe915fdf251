"""A forecast-error model for gridded currents: the field as a forecast that is wrong might have it."""

from __future__ import annotations

import math

import numpy as np

from .. import _core, _options

#: Random Fourier modes summed for the perturbation's stream function: enough that its statistics
#: are near Gaussian (the sum of 64 cosines), few enough to evaluate on large grids.
MODES = 64


def perturbed(field: _core.GridCurrentField, amplitude: float, correlation_length: float,
              displacement: float = 0.0, seed: int = 0) -> _core.GridCurrentField:
    """The field with a seeded, spatially correlated error, on the field's own grid.

    amplitude (m/s): the RMS speed of the added current. It is divergence-free, the curl of a
    random stream function with a Gaussian covariance exp(-r^2 / 2 L^2), L = correlation_length
    (m): eddies of about that size misplaced, strengthened or missing, as in a forecast that is
    wrong (random Fourier modes, MODES of them). displacement (m): the whole field is moved by a
    random vector of that sd per axis first (the forecast's features in the wrong place). The same
    error at every time and depth: a forecast's error persists through a mission. Land stays
    land; water that the displacement would move land onto keeps its own current. Seeded: the
    same seed gives the same field; different seeds give independent errors (ensemble members).
    """
    if not isinstance(field, _core.GridCurrentField):
        raise ValueError(f"field = {type(field).__name__}: must be a GridCurrentField (read the data with "
                         "resolution=... for a regular grid)")
    for name, value, positive in (("amplitude", amplitude, False), ("correlation_length", correlation_length, True),
                                  ("displacement", displacement, False)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or (
                value <= 0 if positive else value < 0):
            raise ValueError(f"{name} = {_options.shown(value)}: must be {'positive' if positive else 'non-negative'} "
                             "and finite")
    rng = np.random.default_rng(_options.seed_value(seed))
    x, y = np.asarray(field.x, float), np.asarray(field.y, float)
    z = np.asarray(field.z, float) if len(field.z) else np.zeros(1)
    t = np.asarray(field.t, float) if len(field.t) else np.zeros(1)
    X, Y = np.meshgrid(x, y)  # (ny, nx)
    shift = displacement * rng.standard_normal(2)
    k = rng.standard_normal((MODES, 2)) / correlation_length  # the Gaussian covariance's spectrum
    phase = rng.uniform(0.0, 2.0 * math.pi, MODES)
    arg = X[..., None] * k[:, 0] + Y[..., None] * k[:, 1] + phase  # (ny, nx, modes)
    s = np.sin(arg)
    du = -(s * k[:, 1]).sum(-1)  # dpsi/dy
    dv = (s * k[:, 0]).sum(-1)  # -dpsi/dx
    rms = math.sqrt(np.mean(du ** 2 + dv ** 2))
    du, dv = (du, dv) if rms == 0.0 else (du * amplitude / rms, dv * amplitude / rms)
    u = np.empty((len(t), len(z)) + X.shape)
    v = np.empty_like(u)
    flat = np.column_stack([X.ravel(), Y.ravel()])
    # Moved, the field is read inside its own grid (the edge's current beyond it).
    source = np.column_stack([np.clip(flat[:, 0] - shift[0], x[0], x[-1]), np.clip(flat[:, 1] - shift[1], y[0], y[-1])])
    for i, ti in enumerate(t):
        for j, zj in enumerate(z):
            here = field.velocity(np.column_stack([flat, np.full(len(flat), zj)]), float(ti))
            moved = field.velocity(np.column_stack([source, np.full(len(flat), zj)]), float(ti)) \
                if displacement > 0 else here
            moved = np.where(np.isfinite(moved), moved, here)  # water keeps its own current
            u[i, j] = (moved[:, 0] + np.where(np.isfinite(here[:, 0]), 0.0, np.nan)).reshape(X.shape) + du
            v[i, j] = (moved[:, 1] + np.where(np.isfinite(here[:, 1]), 0.0, np.nan)).reshape(X.shape) + dv
    # A single snapshot or level is given back as the field has it: without that axis.
    kw = {"out_of_domain": field.out_of_domain}
    layers = slice(None) if len(z) > 1 else 0
    if len(z) > 1:
        kw["z"] = z
    if len(t) > 1:
        return _core.GridCurrentField(x, y, t, u[:, layers], v[:, layers], **kw)
    return _core.GridCurrentField(x, y, u[0, layers], v[0, layers], **kw)
