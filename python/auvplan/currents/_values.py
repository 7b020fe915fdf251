"""Velocity values in m/s with land as NaN: packed values unpacked, fill and missing values, and
the land in CF masks beside the velocities."""

from __future__ import annotations

import numpy as np


def unpacked(var) -> np.ndarray:
    """A variable's values as floats: packed values (a Dataset opened with mask_and_scale=False)
    are unpacked here, fill and missing values become NaN; infinite values are refused."""
    values = np.asarray(var.values)
    attrs = var.attrs
    out = values.astype(float)
    if any(k in attrs for k in ("scale_factor", "add_offset", "_FillValue", "missing_value")):
        for key in ("_FillValue", "missing_value"):
            if key in attrs:
                out[np.isin(values, np.atleast_1d(attrs[key]))] = np.nan
        out = out * float(attrs.get("scale_factor", 1.0)) + float(attrs.get("add_offset", 0.0))
    if np.isinf(out).any():
        raise ValueError(f"data: {var.name!r} has infinite values; NaN marks land or missing data")
    return out


def _flag(attrs, *words) -> list:
    """The flag values whose meaning names one of `words` (CF flag_values / flag_meanings)."""
    if "flag_values" not in attrs or "flag_meanings" not in attrs:
        return []
    values = np.atleast_1d(attrs["flag_values"])
    meanings = str(attrs["flag_meanings"]).split()
    return [v for v, m in zip(values, meanings) if any(w in m.lower() for w in words)]


def land_masks(ds, dims) -> list:
    """Boolean land masks over the horizontal dims `dims` (and possibly depth/time) that the
    dataset carries beside its velocities: CF flag masks (flag_meanings naming land, or a mask's
    naming water),
    CF binary masks (land_binary_mask, sea_binary_mask) and the usual 0/1 masks (NEMO tmask,
    umask, vmask; generic mask, land_mask, sea_mask). Each as (DataArray of bools, name)."""
    out = []
    for name in ds.variables:
        var = ds[name]
        if not set(dims) <= set(var.dims) or name in dims:
            continue
        attrs, sn, low = var.attrs, str(var.attrs.get("standard_name", "")), str(name).lower()
        # Flag variables are masks only when a meaning names land, or when the variable calls itself
        # a mask (so a quality flag meaning "sea_ice" does not turn the rest into land).
        land_values = _flag(attrs, "land")
        is_mask = "mask" in f"{low} {sn} {attrs.get('long_name', '')}".lower()
        water_values = _flag(attrs, "water", "sea", "ocean", "wet") if is_mask else []
        if land_values:
            out.append((var.isin(land_values), name))
        elif water_values:
            out.append((~var.isin(water_values), name))
        elif sn == "land_binary_mask" or low in ("land_mask", "landmask", "lsm"):
            out.append((var == 1, name))
        elif sn == "sea_binary_mask" or low in ("mask", "sea_mask", "seamask", "tmask", "umask", "vmask",
                                                 "wet", "wetmask", "mask_water"):
            out.append((var == 0, name))
    return out
