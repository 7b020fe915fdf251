"""ROMS and CROCO: C-grid velocities to ρ-points under the model's own masks, and terrain-following
s-levels to depths.

ROMS stores u on (eta_u, xi_u) and v on (eta_v, xi_v); CROCO names the same points (eta_rho, xi_u)
and (eta_v, xi_rho). Either way u sits between two ρ-points in ξ and v between two in η. Land:
``mask_rho`` = 0 is a land cell (the ρ-point is NaN); ``mask_u``/``mask_v`` = 0 is a wall, where the
model's velocity is 0 (no flow through the coast), so a coastal ρ-point averages its wet face with
0, as ROMS itself does; without masks, fill values are missing faces and a ρ-point with both faces
missing is land. ``wetdry_mask_rho`` (drying banks) makes a ρ-point land at the times it is 0.
"""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

#: Depths (m) a ROMS field is interpolated to by default, down to its deepest bottom.
STANDARD_DEPTHS = (0, 2, 5, 10, 15, 20, 30, 40, 50, 75, 100, 125, 150, 200, 250, 300, 400, 500, 600, 750, 1000,
                   1250, 1500, 2000, 2500, 3000, 4000, 5000, 6000)


def is_c_grid(uvar, vvar) -> bool:
    return any(d.startswith(("xi_", "eta_")) for d in tuple(uvar.dims[-2:]) + tuple(vvar.dims[-2:]))


def _mask(ds, name: str, shape) -> Optional[np.ndarray]:
    if name not in ds.variables:
        return None
    m = np.asarray(ds[name].values, float)
    if m.shape[-2:] != tuple(shape):
        raise ValueError(f"data: {name} has shape {m.shape}, the velocities need {tuple(shape)}")
    return m


def to_rho(ds, u: np.ndarray, v: np.ndarray, t_dim: Optional[str]):
    """u (..., ny, nx-1), v (..., ny-1, nx) -> their values at the interior ρ-points (..., ny-2, nx-2),
    still along ξ and η; land NaN."""
    ny, nx = u.shape[-2], u.shape[-1] + 1
    if v.shape[-2:] != (ny - 1, nx):
        raise ValueError(f"data: ROMS u {u.shape[-2:]} and v {v.shape[-2:]} do not fit one ρ-grid")
    mask_rho = _mask(ds, "mask_rho", (ny, nx))
    mask_u = _mask(ds, "mask_u", (ny, nx - 1))
    mask_v = _mask(ds, "mask_v", (ny - 1, nx))
    if mask_u is None and mask_rho is not None:
        mask_u = mask_rho[:, :-1] * mask_rho[:, 1:]
    if mask_v is None and mask_rho is not None:
        mask_v = mask_rho[:-1, :] * mask_rho[1:, :]
    u, v = u.copy(), v.copy()
    if mask_u is not None:
        u = np.where(mask_u == 0, 0.0, u)  # a wall: no flow through the coast (also undoes packed-zero land)
    if mask_v is not None:
        v = np.where(mask_v == 0, 0.0, v)
    with np.errstate(invalid="ignore"):
        ur = np.nanmean(np.stack([u[..., 1:-1, :-1], u[..., 1:-1, 1:]]), axis=0) if mask_u is None else \
            0.5 * (u[..., 1:-1, :-1] + u[..., 1:-1, 1:])
        vr = np.nanmean(np.stack([v[..., :-1, 1:-1], v[..., 1:, 1:-1]]), axis=0) if mask_v is None else \
            0.5 * (v[..., :-1, 1:-1] + v[..., 1:, 1:-1])
    land = np.zeros(ur.shape, bool)
    if mask_rho is not None:
        land |= mask_rho[1:-1, 1:-1] == 0
    if "wetdry_mask_rho" in ds.variables and t_dim is not None and t_dim in ds["wetdry_mask_rho"].dims:
        wd = np.asarray(ds["wetdry_mask_rho"].transpose(t_dim, ...).values, float)[..., 1:-1, 1:-1]
        wd = wd.reshape(wd.shape[:1] + (1,) * (ur.ndim - 3) + wd.shape[1:])
        land |= np.broadcast_to(wd == 0, ur.shape)
    ur[land] = np.nan
    vr[land] = np.nan
    return ur, vr


def level_depths(ds, s_dim: str, t_dim: Optional[str]) -> np.ndarray:
    """Depths (m, positive down) of the s-levels at the interior ρ-points, (t?, s, eta, xi), from
    h, hc, Cs_r (CROCO: Cs_rho), the s coordinate, zeta (0 when absent) and Vtransform (1 or 2;
    CROCO files without it use its default, 2)."""
    cs_name = "Cs_r" if "Cs_r" in ds.variables else "Cs_rho" if "Cs_rho" in ds.variables else None
    sc_name = s_dim if s_dim in ds.variables else "sc_r" if "sc_r" in ds.variables else None
    missing = [n for n, have in (("h", "h" in ds.variables), ("hc", "hc" in ds.variables),
                                 ("Cs_r or Cs_rho", cs_name is not None), (s_dim, sc_name is not None)) if not have]
    if missing:
        raise ValueError(f"data: ROMS s-levels need {missing} to become depths; or pick one level with s_level=")
    h = np.asarray(ds["h"].values, float)[1:-1, 1:-1]
    hc = float(np.asarray(ds["hc"].values).ravel()[0])
    cs = np.asarray(ds[cs_name].values, float)[:, None, None]
    sc = np.asarray(ds[sc_name].values, float)[:, None, None]
    if "zeta" in ds.variables:
        zeta = ds["zeta"]
        zeta = np.asarray((zeta.transpose(t_dim, ...) if t_dim in zeta.dims else zeta).values, float)[..., 1:-1, 1:-1]
        zeta = np.nan_to_num(zeta)  # land has no surface height
    else:
        zeta = np.zeros(h.shape)
    if t_dim is not None and zeta.ndim == 2:
        zeta = np.broadcast_to(zeta, (ds.sizes[t_dim],) + zeta.shape)
    zeta = zeta[..., None, :, :]  # (t?, 1, eta, xi)
    vt = int(np.asarray(ds["Vtransform"].values).ravel()[0]) if "Vtransform" in ds.variables else 2
    if vt == 2:
        stretch = (hc * sc + h * cs) / (hc + h)
        z = zeta + (zeta + h) * stretch
    elif vt == 1:
        stretch = hc * sc + (h - hc) * cs
        z = stretch + zeta * (1.0 + stretch / h)
    else:
        raise ValueError(f"data: ROMS Vtransform = {vt}: 1 or 2 expected")
    return -z


def depth_levels(depths: Optional[Sequence[float]], levels: np.ndarray) -> np.ndarray:
    if depths is None:
        bottom = float(np.nanmax(levels))
        return np.array([d for d in STANDARD_DEPTHS if d < bottom] + [bottom], float)
    z = np.asarray(depths, float).ravel()
    if z.size == 0 or not np.all(np.isfinite(z)) or np.any(np.diff(z) <= 0):
        raise ValueError(f"depths = {depths!r}: must be finite and strictly increasing")
    return z


def to_depths(values: np.ndarray, levels: np.ndarray, z: np.ndarray, axis: int) -> np.ndarray:
    """Profiles on s-levels (along `axis`) interpolated linearly to the depths z: the top level's
    value above it, NaN below the bottom (the sea floor)."""
    val = np.moveaxis(values, axis, -1)
    dep = np.moveaxis(np.broadcast_to(levels, values.shape), axis, -1)
    order = np.argsort(dep, axis=-1)
    dep, val = np.take_along_axis(dep, order, -1), np.take_along_axis(val, order, -1)
    n = dep.shape[-1]
    out = []
    for depth in z:
        k = np.sum(dep < depth, axis=-1, keepdims=True)
        lo, hi = np.clip(k - 1, 0, n - 1), np.clip(k, 0, n - 1)
        d0, d1 = np.take_along_axis(dep, lo, -1), np.take_along_axis(dep, hi, -1)
        v0, v1 = np.take_along_axis(val, lo, -1), np.take_along_axis(val, hi, -1)
        w = np.where(d1 > d0, (depth - d0) / np.where(d1 > d0, d1 - d0, 1.0), 0.0)
        level = v0 + w * (v1 - v0)
        level = np.where(k == 0, val[..., :1], level)      # above the top level
        level = np.where(k == n, np.nan, level)            # below the bottom
        out.append(level[..., 0])
    return np.moveaxis(np.stack(out, axis=-1), -1, axis)

