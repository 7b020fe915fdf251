"""Current data from the files users bring, as a :class:`GridCurrentField` the planners use.

``from_dataset(ds_or_path, ...)`` reads an xarray Dataset or any file xarray opens (NetCDF):

- the velocity variables are found by CF ``standard_name`` first (``eastward_sea_water_velocity``,
  ``sea_water_x_velocity``, ...) and by the usual names second (Copernicus Marine ``uo``/``vo``,
  HYCOM ``water_u``/``water_v``, ROMS ``u``/``v``, ...); ``u=``/``v=`` name them outright;
- geographic grids (longitude/latitude coordinates; longitudes 0..360 wrap to ±180) are projected
  into a :class:`~auvplan.frame.LocalFrame` about ``origin`` (lat, lon; default the data's centre) and
  resampled onto a regular x/y grid inside the data, the currents turned from east/north into the
  frame's axes;
- ROMS C-grids (``u`` on ``(eta_u, xi_u)``, ``v`` on ``(eta_v, xi_v)``) are averaged to the interior
  ρ-points, rotated by the grid ``angle`` to east/north, and resampled onto a regular grid from
  ``x_rho``/``y_rho`` (metres) or ``lon_rho``/``lat_rho``;
- plain regular ``x``/``y`` grids in metres (or km) are taken as they are;
- packed values (``scale_factor``, ``add_offset``, ``_FillValue``) are decoded by xarray;
- land and missing values stay NaN: the planners treat them as forbidden, never as still water;
- depth levels (positive down; ``positive = "up"`` axes are flipped) become the field's z axis, read
  at the vehicle's depth; a time axis becomes seconds since ``time_origin`` (default its first time).

``from_points(table, ...)`` interpolates a CSV (or array) of scattered points onto a grid.

Needs the ``data`` extra: ``pip install 'auvplan[data]'`` (xarray, pyproj, scipy, netCDF4).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from .frame import LocalFrame

EAST_STANDARD_NAMES = (
    "eastward_sea_water_velocity", "surface_eastward_sea_water_velocity",
    "eastward_sea_water_velocity_assuming_no_tide", "baroclinic_eastward_sea_water_velocity",
    "sea_water_x_velocity", "sea_water_x_velocity_at_u_location",
)
NORTH_STANDARD_NAMES = (
    "northward_sea_water_velocity", "surface_northward_sea_water_velocity",
    "northward_sea_water_velocity_assuming_no_tide", "baroclinic_northward_sea_water_velocity",
    "sea_water_y_velocity", "sea_water_y_velocity_at_v_location",
)
EAST_NAMES = ("uo", "water_u", "u", "U", "uvel", "east_vel", "ucur")
NORTH_NAMES = ("vo", "water_v", "v", "V", "vvel", "north_vel", "vcur")
LON_NAMES = ("longitude", "lon", "nav_lon", "long")
LAT_NAMES = ("latitude", "lat", "nav_lat")
DEPTH_NAMES = ("depth", "z", "lev", "level", "deptht", "depthu", "depthv")
TIME_NAMES = ("time", "t", "ocean_time", "time_counter")


def _xarray():
    try:
        import xarray
    except ImportError:  # pragma: no cover - depends on the installation
        raise ImportError("current data need xarray: pip install 'auvplan[data]'") from None
    return xarray


def _open(data: Any):
    xr = _xarray()
    if isinstance(data, xr.Dataset):
        return data
    if isinstance(data, (str, Path)):
        path = Path(data)
        if not path.is_file():
            raise ValueError(f"data = {str(data)!r}: no such file")
        try:
            with xr.open_dataset(path) as ds:
                return ds.load()
        except Exception as e:  # netCDF4, h5py and xarray raise many kinds for a corrupt file
            raise ValueError(f"data = {str(data)!r}: not a readable current data file ({type(e).__name__}: {e})") \
                from None
    raise ValueError(f"data = {type(data).__name__}: must be an xarray.Dataset or a path to a file")


def _find(ds, standard_names: Sequence[str], names: Sequence[str], given: Optional[str], which: str) -> str:
    if given is not None:
        if given not in ds.data_vars:
            raise ValueError(f"{which} = {given!r}: no such variable; the data has {sorted(map(str, ds.data_vars))}")
        return given
    for name, var in ds.data_vars.items():
        if var.attrs.get("standard_name") in standard_names:
            return str(name)
    for name in names:
        if name in ds.data_vars:
            return name
    raise ValueError(f"data: no {which} velocity found (standard_name {standard_names[0]!r} or the like, or a "
                     f"variable named one of {list(names)}); name it with {which}=...; the data has "
                     f"{sorted(map(str, ds.data_vars))}")


def _kind(ds, dim: str) -> str:
    """What a dimension is: 'lon', 'lat', 'x', 'y', 'depth', 'time' or 'other'."""
    coord = ds[dim] if dim in ds.variables else None
    attrs = coord.attrs if coord is not None else {}
    standard, units = attrs.get("standard_name", ""), str(attrs.get("units", "")).lower()
    low = dim.lower()
    if standard == "longitude" or units in ("degrees_east", "degree_east", "degree_e") or low in LON_NAMES:
        return "lon"
    if standard == "latitude" or units in ("degrees_north", "degree_north", "degree_n") or low in LAT_NAMES:
        return "lat"
    if standard == "time" or low in TIME_NAMES or (coord is not None and np.issubdtype(coord.dtype, np.datetime64)):
        return "time"
    if standard in ("depth", "height") or attrs.get("axis") == "Z" or low in DEPTH_NAMES:
        return "depth"
    if low in ("x", "easting") or standard == "projection_x_coordinate":
        return "x"
    if low in ("y", "northing") or standard == "projection_y_coordinate":
        return "y"
    return "other"


def _metres(ds, dim: str) -> float:
    units = str(ds[dim].attrs.get("units", "m")).lower() if dim in ds.variables else "m"
    if units in ("m", "metre", "metres", "meter", "meters", ""):
        return 1.0
    if units in ("km", "kilometre", "kilometres", "kilometer", "kilometers"):
        return 1000.0
    raise ValueError(f"data: axis {dim!r} has units {units!r}; metres or km expected")


def _seconds(values: np.ndarray, time_origin: Any, dim: str) -> np.ndarray:
    if np.issubdtype(values.dtype, np.datetime64):
        origin = values[0] if time_origin is None else np.datetime64(time_origin)
        return (values - origin) / np.timedelta64(1, "s")
    values = np.asarray(values, float)
    _check_axis(dim, values)
    return values - (values[0] if time_origin is None else float(time_origin))


def _check_axis(name: str, values: np.ndarray) -> None:
    if values.size and not np.all(np.isfinite(values)):
        raise ValueError(f"data: axis {name!r} has non-finite values")


def _order(values: np.ndarray, name: str) -> np.ndarray:
    """Indices that sort an axis increasingly; refuses repeated values."""
    _check_axis(name, values)
    order = np.argsort(values, kind="stable")
    if np.any(np.diff(values[order]) <= 0):
        raise ValueError(f"data: axis {name!r} repeats a value; its values must be distinct")
    return order


def _wrap_longitudes(lon: np.ndarray) -> np.ndarray:
    """Longitudes into ±180, unless the data cross the date line (then 0..360)."""
    wrapped = (lon + 180.0) % 360.0 - 180.0
    s = np.sort(wrapped)
    if s.size > 2:
        steps = np.diff(s)
        if steps.max() > 3 * np.median(steps):  # a gap: the data straddle ±180
            return lon % 360.0
    return wrapped


def from_dataset(data: Any, *, u: Optional[str] = None, v: Optional[str] = None,
                 origin: Optional[Tuple[float, float]] = None, resolution: Optional[float] = None,
                 time_origin: Any = None, depths: Optional[Sequence[float]] = None,
                 s_level: Optional[int] = None, out_of_domain: str = "clamp") -> "_core.GridCurrentField":
    """The current field of a dataset (see the module's description).

    u, v: the velocity variables' names (found when omitted). origin: (lat, lon) of the local frame
    for geographic data (default the data's centre; use the same frame for the waypoints).
    resolution: the resampled grid's spacing in metres (default: the data's own; for ROMS the
    smaller of its ξ and η spacings).
    time_origin: mission time 0 (a date, or a number in the data's time unit; default the first
    time). ROMS s-levels (terrain-following) become the field's depths: each column's levels from
    h, hc, Cs_r, zeta and Vtransform, interpolated linearly to ``depths`` (default: standard depths
    down to the deepest bottom; NaN below a column's bottom); ``s_level`` takes one level instead
    (-1 the top). out_of_domain: "clamp" | "zero" | "error" outside the data (x, y, t).
    """
    ds = _open(data)
    u_name = _find(ds, EAST_STANDARD_NAMES, EAST_NAMES, u, "u")
    v_name = _find(ds, NORTH_STANDARD_NAMES, NORTH_NAMES, v, "v")
    if u_name == v_name:
        raise ValueError(f"u = v = {u_name!r}: the two velocity components must be different variables")
    uvar, vvar = ds[u_name], ds[v_name]
    if any(d.startswith(("xi_", "eta_")) for d in uvar.dims):
        return _from_roms(ds, uvar, vvar, origin, resolution, time_origin, depths, s_level, out_of_domain)
    if set(uvar.dims) == set(vvar.dims):
        vvar = vvar.transpose(*uvar.dims)  # the same grid, stored in another order
    if uvar.dims != vvar.dims:
        raise ValueError(f"data: {u_name!r} has dimensions {uvar.dims} but {v_name!r} has {vvar.dims}; "
                         "they must share a grid")
    kinds = {d: _kind(ds, d) for d in uvar.dims}
    # Dimensions of length one that are not axes (a single time, a single depth) are dropped.
    for d, k in list(kinds.items()):
        if k == "other":
            if uvar.sizes[d] != 1:
                raise ValueError(f"data: {u_name!r} has a dimension {d!r} of size {uvar.sizes[d]} that is not "
                                 "longitude/latitude, x/y, depth or time")
            uvar, vvar = uvar.isel({d: 0}), vvar.isel({d: 0})
            del kinds[d]
    found = {k: d for d, k in kinds.items()}
    if len(found) != len(kinds):
        raise ValueError(f"data: {u_name!r} has two dimensions of the same kind: {kinds}")
    geographic = "lon" in found and "lat" in found
    if not geographic and not ("x" in found and "y" in found):
        raise ValueError(f"data: {u_name!r} has dimensions {tuple(kinds)}: it needs longitude and latitude, "
                         "or x and y in metres")
    hx, hy = (found["lon"], found["lat"]) if geographic else (found["x"], found["y"])
    lead = [found[k] for k in ("time", "depth") if k in found]
    order = lead + [hy, hx]
    uu = _unpacked(uvar.transpose(*order))
    vv = _unpacked(vvar.transpose(*order))

    t = z = None
    if "time" in found:
        t = _seconds(np.asarray(ds[found["time"]].values), time_origin, found["time"])
        tk = _order(t, found["time"])
        t, uu, vv = t[tk], uu[tk], vv[tk]
    if "depth" in found:
        dname = found["depth"]
        z = np.asarray(ds[dname].values, float)
        if str(ds[dname].attrs.get("positive", "down")).lower() == "up" or (z.size and np.all(z <= 0) and z.min() < 0):
            z = -z  # heights (positive up) into depths
        zk = _order(z, dname)
        axis = 1 if t is not None else 0
        z, uu, vv = z[zk], np.take(uu, zk, axis=axis), np.take(vv, zk, axis=axis)

    for name in (hx, hy):
        if name not in ds.variables:
            raise ValueError(f"data: axis {name!r} has no coordinate values (positions are needed, not indices)")
    ax, ay = np.asarray(ds[hx].values, float), np.asarray(ds[hy].values, float)
    _check_axis(hx, ax)
    _check_axis(hy, ay)
    if geographic:
        if np.any(np.abs(ay) > 90.0):
            raise ValueError(f"data: latitude {hy!r} has values beyond ±90 degrees")
        ax = _wrap_longitudes(ax)
    xk, yk = _order(ax, hx), _order(ay, hy)
    ax, ay = ax[xk], ay[yk]
    uu, vv = uu[..., yk, :][..., xk], vv[..., yk, :][..., xk]
    if len(ax) < 2 or len(ay) < 2:
        raise ValueError(f"data: the grid is {len(ay)} x {len(ax)}; at least 2 x 2 points are needed")

    if geographic:
        x, y, uu, vv = _resample_geographic(ax, ay, uu, vv, origin, resolution)
    else:
        x, y = ax * _metres(ds, hx), ay * _metres(ds, hy)
    return _field(x, y, uu, vv, t, z, out_of_domain)


def _unpacked(var) -> np.ndarray:
    """A variable's values in m/s: packed values (a Dataset opened with mask_and_scale=False) are
    unpacked here, fill and missing values become NaN; infinite values are refused."""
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


def _field(x, y, uu, vv, t, z, out_of_domain) -> "_core.GridCurrentField":
    return _core.GridCurrentField(x, y, uu, vv, t, z=z, out_of_domain=out_of_domain)


def _frame_for(origin, lon: np.ndarray, lat: np.ndarray) -> LocalFrame:
    if origin is None:
        return LocalFrame(0.5 * (float(np.nanmin(lat)) + float(np.nanmax(lat))),
                          0.5 * (float(np.nanmin(lon)) + float(np.nanmax(lon))))
    if not isinstance(origin, (tuple, list, np.ndarray)) or len(origin) != 2:
        raise ValueError(f"origin = {origin!r}: must be (lat, lon) in degrees")
    return LocalFrame(float(origin[0]), float(origin[1]))


def _target_axes(px: np.ndarray, py: np.ndarray, shape: Tuple[int, int], resolution: Optional[float],
                 inside: bool) -> Tuple[np.ndarray, np.ndarray]:
    """A regular grid over projected points px, py (2-D, like the source grid): inside the data
    (the largest box within its outline) when `inside`, else over its bounding box."""
    if inside:
        x0, x1 = np.nanmax(px[:, 0]), np.nanmin(px[:, -1])
        y0, y1 = np.nanmax(py[0, :]), np.nanmin(py[-1, :])
    else:
        x0, x1, y0, y1 = np.nanmin(px), np.nanmax(px), np.nanmin(py), np.nanmax(py)
    if not (x1 > x0 and y1 > y0):
        raise ValueError("data: the grid covers no area once projected")
    if resolution is None:
        nx, ny = shape[1], shape[0]
    else:
        if isinstance(resolution, bool) or not (isinstance(resolution, (int, float)) and math.isfinite(resolution)
                                                and resolution > 0):
            raise ValueError(f"resolution = {resolution!r}: must be a positive number of metres")
        nx, ny = int(math.ceil((x1 - x0) / resolution)) + 1, int(math.ceil((y1 - y0) / resolution)) + 1
        if nx * ny > 4_000_000:
            raise ValueError(f"resolution = {resolution}: a {ny} x {nx} grid is too large")
    return np.linspace(x0, x1, max(nx, 2)), np.linspace(y0, y1, max(ny, 2))


def _resample_geographic(lon, lat, uu, vv, origin, resolution):
    """A regular lon/lat grid into the frame: target points inverse-projected, the source bilinear
    in lon/lat there (exact for a field linear in lon/lat), east/north turned into the frame."""
    from scipy.interpolate import RegularGridInterpolator

    frame = _frame_for(origin, lon, lat)
    glon, glat = np.meshgrid(lon, lat)
    px, py = frame.to_xy(glon, glat)
    x, y = _target_axes(px, py, glon.shape, resolution, inside=True)
    tx, ty = np.meshgrid(x, y)
    qlon, qlat = frame.to_lonlat(tx, ty)
    if lon.max() > 180.0:  # a 0..360 grid across the date line
        qlon = qlon % 360.0
    lead = uu.shape[:-2]
    stack = lambda a: np.moveaxis(a.reshape((-1,) + a.shape[-2:]), 0, -1)  # (nlat, nlon, snapshots)
    points = np.column_stack([qlat.ravel(), qlon.ravel()])
    out = []
    for a in (uu, vv):
        f = RegularGridInterpolator((lat, lon), stack(a), method="linear", bounds_error=False, fill_value=np.nan)
        out.append(np.moveaxis(f(points), -1, 0).reshape(lead + tx.shape))
    east, north = frame.axes(qlon, qlat)
    ue, vn = out
    fu = ue * east[..., 0] + vn * north[..., 0]
    fv = ue * east[..., 1] + vn * north[..., 1]
    return x, y, fu, fv


def _from_roms(ds, uvar, vvar, origin, resolution, time_origin, depths, s_level, out_of_domain):
    """ROMS: C-grid velocities averaged to interior ρ-points, rotated by `angle` to east/north,
    resampled from the (curvilinear) ρ-point positions onto a regular grid."""
    from scipy.interpolate import LinearNDInterpolator

    for dims, want in ((uvar.dims[-2:], ("eta_u", "xi_u")), (vvar.dims[-2:], ("eta_v", "xi_v"))):
        if tuple(dims) != want:
            raise ValueError(f"data: a ROMS velocity must end in dimensions {want}, got {tuple(dims)}")
    lead_dims = list(uvar.dims[:-2])
    t, s_dim, t_dim = None, None, None
    for d in list(lead_dims):
        if d.startswith("s_"):
            n = uvar.sizes[d]
            if s_level is not None:
                if isinstance(s_level, bool) or not isinstance(s_level, int) or not -n <= s_level < n:
                    raise ValueError(f"s_level = {s_level!r}: the data have {n} s-levels (0 .. {n - 1}, -1 the top)")
                uvar, vvar = uvar.isel({d: s_level}), vvar.isel({d: s_level})
                lead_dims.remove(d)
            else:
                s_dim = d
        elif _kind(ds, d) == "time":
            t = _seconds(np.asarray(ds[d].values), time_origin, d)
            t_dim = d
        elif uvar.sizes[d] == 1:
            uvar, vvar = uvar.isel({d: 0}), vvar.isel({d: 0})
            lead_dims.remove(d)
        else:
            raise ValueError(f"data: ROMS dimension {d!r} (size {uvar.sizes[d]}) is not time or an s-level")
    order = [d for d in (t_dim, s_dim) if d is not None]
    uvar = uvar.transpose(*order, "eta_u", "xi_u")
    vvar = vvar.transpose(*order, "eta_v", "xi_v")
    u = _unpacked(uvar)
    v = _unpacked(vvar)
    # Interior ρ-points: u between its two neighbours in ξ, v in η.
    ur = 0.5 * (u[..., 1:-1, :-1] + u[..., 1:-1, 1:])
    vr = 0.5 * (v[..., :-1, 1:-1] + v[..., 1:, 1:-1])
    if ur.shape != vr.shape:
        raise ValueError(f"data: ROMS u {u.shape[-2:]} and v {v.shape[-2:]} do not fit one ρ-grid")
    if "angle" in ds.variables:
        angle = np.asarray(ds["angle"].values, float)[1:-1, 1:-1]
        if str(ds["angle"].attrs.get("units", "radians")).lower().startswith("deg"):
            angle = np.radians(angle)
    else:
        angle = np.zeros(ur.shape[-2:])
    ue = ur * np.cos(angle) - vr * np.sin(angle)
    vn = ur * np.sin(angle) + vr * np.cos(angle)
    if "x_rho" in ds.variables and "y_rho" in ds.variables and origin is None:
        px = np.asarray(ds["x_rho"].values, float)[1:-1, 1:-1]
        py = np.asarray(ds["y_rho"].values, float)[1:-1, 1:-1]
        fu, fv = ue, vn
    elif "lon_rho" in ds.variables and "lat_rho" in ds.variables:
        lon = np.asarray(ds["lon_rho"].values, float)
        lat = np.asarray(ds["lat_rho"].values, float)[1:-1, 1:-1]
        _check_axis("lon_rho", lon)
        _check_axis("lat_rho", lat)
        lon = _wrap_longitudes(lon)[1:-1, 1:-1]
        frame = _frame_for(origin, lon, lat)
        px, py = frame.to_xy(lon, lat)
        east, north = frame.axes(lon, lat)
        fu = ue * east[..., 0] + vn * north[..., 0]
        fv = ue * east[..., 1] + vn * north[..., 1]
    else:
        raise ValueError("data: a ROMS grid needs x_rho/y_rho (metres) or lon_rho/lat_rho")
    _check_axis("x_rho / lon_rho", px)
    _check_axis("y_rho / lat_rho", py)
    z = None
    if s_dim is not None:  # terrain-following s-levels into fixed depths
        level_depths = _roms_depths(ds, s_dim, t_dim)  # (t?, s, eta, xi) at the interior ρ-points
        z = _depth_levels(depths, level_depths)
        fu, fv = (_to_depths(a, level_depths, z, axis=1 if t_dim else 0) for a in (fu, fv))
    if resolution is None:  # about the data's own spacing: the smaller of the ξ and η steps
        resolution = float(min(np.nanmedian(np.hypot(np.diff(px, axis=1), np.diff(py, axis=1))),
                               np.nanmedian(np.hypot(np.diff(px, axis=0), np.diff(py, axis=0)))))
    x, y = _target_axes(px, py, px.shape, resolution, inside=False)
    tx, ty = np.meshgrid(x, y)
    lead = fu.shape[:-2]
    src = np.column_stack([px.ravel(), py.ravel()])
    values = np.concatenate([np.moveaxis(a.reshape((-1,) + a.shape[-2:]), 0, -1).reshape(src.shape[0], -1)
                             for a in (fu, fv)], axis=1)
    try:
        f = LinearNDInterpolator(src, values, fill_value=np.nan)(tx, ty)  # (ny, nx, 2 * snapshots)
    except Exception as e:  # qhull: the ρ-points do not span an area
        raise ValueError(f"data: the ROMS ρ-points do not span an area ({type(e).__name__})") from None
    half = f.shape[-1] // 2
    gu = np.moveaxis(f[..., :half], -1, 0).reshape(lead + tx.shape)
    gv = np.moveaxis(f[..., half:], -1, 0).reshape(lead + tx.shape)
    if t is not None:
        tk = _order(t, "time")
        t, gu, gv = t[tk], gu[tk], gv[tk]
    return _field(x, y, gu, gv, t, z, out_of_domain)


#: Depths (m) a ROMS field is interpolated to by default, down to its deepest bottom.
STANDARD_DEPTHS = (0, 2, 5, 10, 15, 20, 30, 40, 50, 75, 100, 125, 150, 200, 250, 300, 400, 500, 600, 750, 1000,
                   1250, 1500, 2000, 2500, 3000, 4000, 5000, 6000)


def _roms_depths(ds, s_dim: str, t_dim: Optional[str]) -> np.ndarray:
    """Depths (m, positive down) of the s-levels at the interior ρ-points, (t?, s, eta, xi), from
    h, hc, Cs_r, the s coordinate, zeta (0 when absent) and Vtransform (1 or 2)."""
    missing = [n for n in ("h", "hc", "Cs_r", "Vtransform") if n not in ds.variables]
    if s_dim not in ds.variables:
        missing.append(s_dim)
    if missing:
        raise ValueError(f"data: ROMS s-levels need {missing} to become depths; or pick one level with s_level=")
    h = np.asarray(ds["h"].values, float)[1:-1, 1:-1]
    hc = float(ds["hc"].values)
    cs = np.asarray(ds["Cs_r"].values, float)[:, None, None]
    sc = np.asarray(ds[s_dim].values, float)[:, None, None]
    zeta = np.asarray(ds["zeta"].values, float)[..., 1:-1, 1:-1] if "zeta" in ds.variables else np.zeros(h.shape)
    if t_dim is not None and zeta.ndim == 2:
        zeta = np.broadcast_to(zeta, (ds.sizes[t_dim],) + zeta.shape)
    zeta = zeta[..., None, :, :]  # (t?, 1, eta, xi)
    vt = int(ds["Vtransform"].values)
    if vt == 2:
        stretch = (hc * sc + h * cs) / (hc + h)
        z = zeta + (zeta + h) * stretch
    elif vt == 1:
        stretch = hc * sc + (h - hc) * cs
        z = stretch + zeta * (1.0 + stretch / h)
    else:
        raise ValueError(f"data: ROMS Vtransform = {vt}: 1 or 2 expected")
    return -z


def _depth_levels(depths: Optional[Sequence[float]], level_depths: np.ndarray) -> np.ndarray:
    if depths is None:
        bottom = float(np.nanmax(level_depths))
        z = np.array([d for d in STANDARD_DEPTHS if d < bottom] + [bottom], float)
    else:
        z = np.asarray(depths, float).ravel()
        if z.size == 0 or not np.all(np.isfinite(z)) or np.any(np.diff(z) <= 0):
            raise ValueError(f"depths = {depths!r}: must be finite and strictly increasing")
    return z


def _to_depths(values: np.ndarray, level_depths: np.ndarray, z: np.ndarray, axis: int) -> np.ndarray:
    """Profiles on s-levels (along `axis`) interpolated linearly to the depths z: the top level's
    value above it, NaN below the bottom (the sea floor)."""
    val = np.moveaxis(values, axis, -1)
    dep = np.moveaxis(np.broadcast_to(level_depths, values.shape), axis, -1)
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


def from_points(table: Union[str, Path, np.ndarray], *, resolution: float,
                out_of_domain: str = "clamp") -> "_core.GridCurrentField":
    """Scattered points (x, y, u, v), metres and m/s, as a CSV with a header naming those columns
    (any order, other columns ignored) or an (n, 4) array, linearly interpolated onto a regular
    grid of the given spacing over their extent; outside the points' hull the field is NaN
    (no data: forbidden)."""
    from scipy.interpolate import LinearNDInterpolator

    if isinstance(table, (str, Path)):
        path = Path(table)
        if not path.is_file():
            raise ValueError(f"table = {str(table)!r}: no such file")
        try:
            data = np.genfromtxt(path, delimiter=",", names=True, dtype=float, encoding="utf-8")
        except (ValueError, UnicodeDecodeError) as e:
            raise ValueError(f"table = {str(table)!r}: not a CSV of numbers ({e})") from None
        names = data.dtype.names or ()
        missing = [c for c in ("x", "y", "u", "v") if c not in names]
        if missing:
            raise ValueError(f"table = {str(table)!r}: needs columns x, y, u, v; missing {missing} (has {list(names)})")
        pts = np.column_stack([np.atleast_1d(data[c]) for c in ("x", "y", "u", "v")])
    else:
        pts = np.asarray(table, float)
        if pts.ndim != 2 or pts.shape[1] != 4:
            raise ValueError(f"table.shape = {pts.shape}: must be (n, 4) columns x, y, u, v")
    if len(pts) < 3:
        raise ValueError(f"table: {len(pts)} point(s); at least 3 not on one line are needed")
    if not np.all(np.isfinite(pts[:, :2])):
        raise ValueError("table: x and y must be finite")
    if np.isinf(pts[:, 2:]).any():
        raise ValueError("table: u and v must be finite (NaN marks missing data)")
    x, y = _target_axes(pts[:, 0:1].T, pts[:, 1:2].T, (2, 2), resolution, inside=False)
    tx, ty = np.meshgrid(x, y)
    try:
        f = LinearNDInterpolator(pts[:, :2], pts[:, 2:], fill_value=np.nan)(tx, ty)
    except Exception as e:  # qhull: all points on a line, or repeated
        raise ValueError(f"table: the points do not span an area ({type(e).__name__})") from None
    return _field(x, y, f[..., 0], f[..., 1], None, None, out_of_domain)
