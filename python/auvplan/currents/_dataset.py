"""from_dataset: any common ocean-model current file as a field on the data's own grid."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Optional, Sequence, Tuple

import numpy as np

from .. import _core
from . import _geometry as geo
from . import _roms
from ._names import classify, find_velocities, grid_relative
from ._time import seconds
from ._values import land_masks, unpacked

POLICIES = ("error", "clamp", "zero")
COMPONENTS = ("auto", "east_north", "grid")
#: Resampled grids (resolution=...) are capped at this many points per snapshot.
MAX_RESAMPLED_POINTS = 4_000_000


def _xarray():
    try:
        import xarray
    except ImportError:  # pragma: no cover - depends on the installation
        raise ImportError("current data need xarray: pip install 'auvplan[data]'") from None
    return xarray


def _open_one(data: Any, which: str):
    """A Dataset, opened lazily (Dask chunks when Dask is there): only what is indexed is read."""
    xr = _xarray()
    if isinstance(data, xr.Dataset):
        return data, False
    if isinstance(data, (str, Path)):
        path = Path(data)
        if not path.is_file():
            raise ValueError(f"{which} = {str(data)!r}: no such file")
        try:
            import dask  # noqa: F401

            chunks: Any = {}
        except ImportError:  # pragma: no cover - dask comes with the data extra
            chunks = None
        try:
            return xr.open_dataset(path, chunks=chunks), True
        except Exception as e:  # netCDF4, h5py and xarray raise many kinds for a corrupt file
            raise ValueError(f"{which} = {str(data)!r}: not a readable current data file "
                             f"({type(e).__name__}: {e})") from None
    raise ValueError(f"{which} = {type(data).__name__}: must be an xarray.Dataset or a path to a file")


#: The dimension of an ensemble forecast's members (CF's realization, ECMWF's number, ...).
MEMBER_DIMS = ("member", "members", "realization", "ensemble", "ensemble_member", "number", "member_id")


def _member_dim(ds) -> Optional[str]:
    found = [d for d in ds.dims if str(d).lower() in MEMBER_DIMS]
    return str(found[0]) if found else None


def _select_member(ds, member):
    """The dataset of one ensemble member: a members dimension must be chosen from, never averaged
    or read as another axis; a dimension of one member is taken as it is."""
    dim = _member_dim(ds)
    if dim is None:
        if member is not None:
            raise ValueError(f"member = {member!r}: the data have no ensemble members (no dimension named one "
                             f"of {list(MEMBER_DIMS)})")
        return ds
    n = int(ds.sizes[dim])
    if member is None:
        if n == 1:
            return ds.isel({dim: 0})
        raise ValueError(f"data: {n} ensemble members (dimension {dim!r}): pass member=k (0 to {n - 1}), or read "
                         "them all with auvplan.currents.ensemble_members")
    if isinstance(member, bool) or not isinstance(member, (int, np.integer)) or not 0 <= member < n:
        raise ValueError(f"member = {member!r}: must be an integer from 0 to {n - 1} (dimension {dim!r})")
    return ds.isel({dim: int(member)})


def ensemble_members(data: Any, **options: Any) -> list:
    """Every member of an ensemble forecast file (a dimension named member, realization, number,
    ...; MEMBER_DIMS) as its own field, read as from_dataset(data, member=k, **options) reads one:
    the robust policy's forecast members (MissionSupervisor(..., forecast_members=...))."""
    if "member" in options:
        raise ValueError("member: ensemble_members reads every member; from_dataset(..., member=k) reads one")
    ds, opened = _open_one(data, "data")
    try:
        dim = _member_dim(ds)
        if dim is None:
            raise ValueError(f"data: no ensemble members (no dimension named one of {list(MEMBER_DIMS)})")
        return [from_dataset(ds, member=k, **options) for k in range(int(ds.sizes[dim]))]
    finally:
        if opened:
            ds.close()


def _check_policy(out_of_domain: str) -> None:
    if out_of_domain not in POLICIES:
        raise ValueError(f"out_of_domain = {out_of_domain!r}: must be one of {list(POLICIES)}")


def _index_window(inside: np.ndarray, margin: int = 2) -> Tuple[slice, slice]:
    """The index box (rows, cols) of True nodes, widened by `margin` nodes."""
    rows, cols = np.nonzero(inside)
    if rows.size == 0:
        raise ValueError("bbox: no data inside the requested box")
    return (slice(max(0, rows.min() - margin), rows.max() + margin + 1),
            slice(max(0, cols.min() - margin), cols.max() + margin + 1))


def _bbox_mask(bbox, a: np.ndarray, b: np.ndarray, geographic: bool) -> np.ndarray:
    if bbox is None:
        return None
    try:
        x0, y0, x1, y1 = (float(v) for v in bbox)
    except (TypeError, ValueError):
        raise ValueError(f"bbox = {bbox!r}: must be (lon_min, lat_min, lon_max, lat_max) in degrees "
                         "(x/y in metres for data in metres)") from None
    if not (x1 > x0 and y1 > y0) or not all(map(math.isfinite, (x0, y0, x1, y1))):
        raise ValueError(f"bbox = {bbox!r}: needs finite min < max")
    if geographic:
        a = (a - x0 + 180.0) % 360.0 + x0 - 180.0  # longitudes near the box, whichever convention
    return (a >= x0) & (a <= x1) & (b >= y0) & (b <= y1)


def _axis_window(values: np.ndarray, lo_hi, name: str) -> slice:
    """Indices of an axis that bracket [lo, hi]: those inside, and the nearest outside on a side
    where no value falls exactly on the bound."""
    if lo_hi is None:
        return slice(None)
    try:
        lo, hi = (float(v) for v in lo_hi)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {lo_hi!r}: must be (start, end)") from None
    if not hi >= lo:
        raise ValueError(f"{name} = {lo_hi!r}: needs start <= end")
    inside = np.nonzero((values >= lo) & (values <= hi))[0]
    below = np.nonzero(values < lo)[0]
    above = np.nonzero(values > hi)[0]
    ks = list(inside)
    if below.size and not np.any(values == lo):
        ks.append(below[np.argmax(values[below])])
    if above.size and not np.any(values == hi):
        ks.append(above[np.argmin(values[above])])
    if not ks:
        raise ValueError(f"{name} = {lo_hi!r}: no data there")
    return slice(int(min(ks)), int(max(ks)) + 1)


def _lead_dims(ds, var, horizontal: Sequence[str], time_origin, depth_range, time_range, s_level):
    """Time and depth dimensions of a velocity (others of size 1 dropped): (var, t_dim, z_dim,
    s_dim, t seconds, z depths, the selection made, to make on its partner too)."""
    t_dim = z_dim = s_dim = None
    selection = {}
    for d in var.dims:  # an empty axis (a file cut to no times, say) has nothing to read
        if var.sizes[d] == 0:
            raise ValueError(f"data: {var.name!r} has no values along {d!r} (the axis has length 0)")
    for d in [d for d in var.dims if d not in horizontal]:
        coord = ds[d] if d in ds.variables else None
        kind = classify(d, coord) if coord is not None else classify(d, None)
        if d.startswith("s_") and (coord is None or kind in ("other", "depth")):
            n = var.sizes[d]
            if s_level is not None:
                if isinstance(s_level, bool) or not isinstance(s_level, (int, np.integer)) or not -n <= s_level < n:
                    raise ValueError(f"s_level = {s_level!r}: the data have {n} s-levels (0 .. {n - 1}, -1 the top)")
                selection[d] = int(s_level)
            else:
                s_dim = d
        elif kind == "time" and t_dim is None:
            t_dim = d
        elif kind == "depth" and z_dim is None:
            z_dim = d
        elif var.sizes[d] == 1:
            selection[d] = 0
        else:
            raise ValueError(f"data: {var.name!r} has a dimension {d!r} of size {var.sizes[d]} that is not "
                             "longitude/latitude, x/y, depth or time; select one with ds.isel() first")
    t = z = None
    var = var.isel(selection)
    if t_dim is not None:
        if t_dim not in ds.variables:
            raise ValueError(f"data: time dimension {t_dim!r} has no coordinate values")
        t = seconds(ds[t_dim], time_origin, t_dim)
        window = _axis_window(t, time_range, "time_range")
        var, t, selection[t_dim] = var.isel({t_dim: window}), t[window], window
    if z_dim is not None:
        if z_dim not in ds.variables:
            raise ValueError(f"data: depth dimension {z_dim!r} has no coordinate values")
        z = np.asarray(ds[z_dim].values, float)
        geo.check_finite(z_dim, z)
        if str(ds[z_dim].attrs.get("positive", "down")).lower() == "up" or (z.size and np.all(z <= 0) and z.min() < 0):
            z = -z  # heights (positive up) into depths
        window = _axis_window(z, depth_range, "depth_range")
        var, z, selection[z_dim] = var.isel({z_dim: window}), z[window], window
    return var, t_dim, z_dim, s_dim, t, z, selection


def _same_selection(var, selection):
    return var.isel({d: k for d, k in selection.items() if d in var.dims})


def _sorted_axis(values: Optional[np.ndarray], name: str):
    if values is None:
        return None
    geo.check_finite(name, values)
    order = np.argsort(values, kind="stable")
    if np.any(np.diff(values[order]) <= 0):
        raise ValueError(f"data: axis {name!r} repeats a value; its values must be distinct")
    return order


def from_dataset(data: Any, *, u: Optional[str] = None, v: Optional[str] = None,
                 origin: Optional[Tuple[float, float]] = None, resolution: Optional[float] = None,
                 time_origin: Any = None, depths: Optional[Sequence[float]] = None,
                 s_level: Optional[int] = None, out_of_domain: str = "error", grid: Any = None,
                 components: str = "auto", bbox: Optional[Sequence[float]] = None,
                 time_range: Optional[Sequence[float]] = None,
                 depth_range: Optional[Sequence[float]] = None, member: Optional[int] = None) -> _core.CurrentField:
    """The current field of a dataset or file (see auvplan.currents).

    u, v: the velocity variables (found when omitted). origin: (lat, lon) of the local frame for
    georeferenced data (default the data's centre); refused for data in metres with no geographic
    reference. resolution: None (default) keeps the data's own grid (a CurvilinearCurrentField, or
    a GridCurrentField for regular x/y grids in metres); a spacing in metres resamples onto a
    regular GridCurrentField. time_origin: mission time 0 (a date in the data's calendar, or a
    number in its time unit; default the first time). depths / s_level: ROMS/CROCO s-levels
    interpolated to these depths (default standard depths to the bottom) or one level taken.
    out_of_domain: "error" (default: no data outside the grid, an error past the data's times),
    "clamp" or "zero". grid: a grid file (or Dataset) whose variables (masks, positions, angle,
    h, ...) complete the data, as ROMS/CROCO often split them. components: "auto" (from the
    variables' attributes), "east_north" or "grid" (along the grid's own axes, turned by its
    angle). bbox: (lon_min, lat_min, lon_max, lat_max) in degrees (x/y in metres for data in
    metres), time_range: (start, end) in seconds of mission time, depth_range: (top, bottom) m:
    only that window is read (the nodes inside plus two on each side, the times and levels that
    bracket the ranges), so a file of tens of GB can be used lazily. member: the ensemble member
    to read from data that carry several (a dimension named member, realization, number, ...);
    such data are an error without it (ensemble_members reads them all).
    """
    _check_policy(out_of_domain)
    if components not in COMPONENTS:
        raise ValueError(f"components = {components!r}: must be one of {list(COMPONENTS)}")
    ds, opened = _open_one(data, "data")
    try:
        if grid is not None:
            ds = _with_grid(ds, grid)
        ds = _select_member(ds, member)
        return _read(ds, u, v, origin, resolution, time_origin, depths, s_level, out_of_domain, components, bbox,
                     time_range, depth_range)
    finally:
        if opened:
            ds.close()


def _with_grid(ds, grid):
    """The data completed by the grid file's variables that it lacks (read now: they are small)."""
    gds, opened = _open_one(grid, "grid")
    try:
        extra = {}
        for name in gds.variables:
            if name in ds.variables:
                continue
            var = gds[name]
            for d in var.dims:
                if d in ds.dims and ds.sizes[d] != var.sizes[d]:
                    raise ValueError(f"grid: {name!r} has {d} = {var.sizes[d]} but the data have {ds.sizes[d]}; "
                                     "the grid file must be the data's own grid")
            extra[name] = (var.dims, np.asarray(var.values), dict(var.attrs))
        return ds.assign(extra) if extra else ds
    finally:
        if opened:
            gds.close()


def _read(ds, u, v, origin, resolution, time_origin, depths, s_level, out_of_domain, components, bbox,
          time_range, depth_range):
    u_name, v_name = find_velocities(ds, u, v)
    uvar, vvar = ds[u_name], ds[v_name]
    relative = {"east_north": False, "grid": True, "auto": grid_relative(uvar)}[components]
    if _roms.is_c_grid(uvar, vvar):
        return _read_c_grid(ds, uvar, vvar, origin, resolution, time_origin, depths, s_level, out_of_domain,
                            relative, bbox, time_range, depth_range)
    return _read_collocated(ds, uvar, vvar, origin, resolution, time_origin, out_of_domain, relative, bbox,
                            time_range, depth_range)


def _horizontal(ds, var) -> Tuple[str, str]:
    """The (y, x) horizontal dimensions of a velocity on a collocated grid."""
    kinds = {d: classify(d, ds[d] if d in ds.variables else None) for d in var.dims}
    lon = [d for d, k in kinds.items() if k == "lon"]
    lat = [d for d, k in kinds.items() if k == "lat"]
    xs = [d for d, k in kinds.items() if k == "x"]
    ys = [d for d, k in kinds.items() if k == "y"]
    if lon and lat:
        return lat[0], lon[0]
    if xs and ys:
        return ys[0], xs[0]
    # Dimensions without coordinates (NEMO's x, y; MOM's indices): the last two, when 2-D
    # longitude/latitude lie over them.
    rest = [d for d, k in kinds.items() if k in ("other", "x", "y")]
    if len(rest) >= 2 and geo.auxiliary_lonlat(ds, var, rest[-2], rest[-1]):
        return rest[-2], rest[-1]
    raise ValueError(f"data: {var.name!r} has dimensions {tuple(var.dims)}: it needs longitude and latitude "
                     "(1-D axes or 2-D coordinates), or x and y in metres (with a grid_mapping to place them); "
                     f"variables found: {sorted(map(str, ds.variables))}")


def _read_collocated(ds, uvar, vvar, origin, resolution, time_origin, out_of_domain, relative, bbox, time_range,
                     depth_range):
    hy, hx = _horizontal(ds, uvar)
    if set(uvar.dims) != set(vvar.dims):
        raise ValueError(f"data: {uvar.name!r} has dimensions {uvar.dims} but {vvar.name!r} has {vvar.dims}; "
                         "they must share a grid")
    vvar = vvar.transpose(*uvar.dims)  # the same grid, possibly stored in another order
    # Positions of the nodes: lon/lat (2-D) for georeferenced grids, else metres.
    cy = ds[hy] if hy in ds.variables else None
    cx = ds[hx] if hx in ds.variables else None
    ky, kx = classify(hy, cy), classify(hx, cx)
    crs = geo.crs_of(ds, uvar)
    aux = geo.auxiliary_lonlat(ds, uvar, hy, hx)
    regular_metric = False
    # 2-D positions the variable itself names are its true positions (CF auxiliary coordinates):
    # they win over 1-D axes, which on tripolar or rotated grids are only nominal.
    aux_named = aux is not None and aux[0] in geo.named_coordinates(uvar) and aux[1] in geo.named_coordinates(uvar)
    if kx == "lon" and ky == "lat" and cx is not None and cy is not None and not aux_named:
        lon1, lat1 = np.asarray(cx.values, float), np.asarray(cy.values, float)
        geo.check_finite(hx, lon1)
        geo.check_finite(hy, lat1)
        geo.check_lat(hy, lat1)
        lon1 = geo.wrap_longitudes(lon1)
        # Axes in increasing order (a subset across Greenwich from a 0..360 grid comes in two pieces).
        xk, yk = _sorted_axis(lon1, hx), _sorted_axis(lat1, hy)
        if np.any(xk != np.arange(xk.size)) or np.any(yk != np.arange(yk.size)):
            uvar, vvar = uvar.isel({hx: xk, hy: yk}), vvar.isel({hx: xk, hy: yk})
            ds = ds.isel({hx: xk, hy: yk})
        lon, lat = np.meshgrid(lon1[xk], lat1[yk])
    elif aux is not None:
        lon = np.asarray(ds[aux[0]].transpose(hy, hx).values, float)
        lat = np.asarray(ds[aux[1]].transpose(hy, hx).values, float)
        geo.check_lat(aux[1], lat)
        lon = geo.wrap_longitudes(lon)
    elif crs is not None:
        if cx is None or cy is None:
            raise ValueError(f"data: axes {hx!r}/{hy!r} have no coordinate values (positions are needed)")
        angular = crs.is_geographic  # a rotated pole: its axes are degrees
        x1 = np.asarray(cx.values, float) * geo.length_factor(cx, hx, angular)
        y1 = np.asarray(cy.values, float) * geo.length_factor(cy, hy, angular)
        geo.check_finite(hx, x1)
        geo.check_finite(hy, y1)
        gx, gy = np.meshgrid(x1, y1)
        lon, lat = geo.projected_to_lonlat(crs, gx, gy)
        lon = geo.wrap_longitudes(lon)
    else:
        for name, c in ((hx, cx), (hy, cy)):
            if c is None:
                raise ValueError(f"data: axis {name!r} has no coordinate values (positions are needed, not indices)")
        if origin is not None:
            raise ValueError(f"origin = {origin!r}: the data are in metres with no geographic reference (no "
                             "longitude/latitude, no grid_mapping), so they cannot be placed about an origin; "
                             "omit origin (the data's x/y are the frame)")
        regular_metric = True
        x1 = np.asarray(cx.values, float) * geo.length_factor(cx, hx)
        y1 = np.asarray(cy.values, float) * geo.length_factor(cy, hy)
        geo.check_finite(hx, x1)
        geo.check_finite(hy, y1)
        lon, lat = np.meshgrid(x1, y1)  # metres here, not degrees
    if lon.shape[0] < 2 or lon.shape[1] < 2:
        raise ValueError(f"data: the grid is {lon.shape[0]} x {lon.shape[1]}; at least 2 x 2 points are needed")

    # The window, then the values (only the window is read from the file).
    inside = _bbox_mask(bbox, lon, lat, geographic=not regular_metric)
    rows, cols = _index_window(inside) if inside is not None else (slice(None), slice(None))
    lon, lat = lon[rows, cols], lat[rows, cols]
    uvar, vvar = uvar.isel({hy: rows, hx: cols}), vvar.isel({hy: rows, hx: cols})
    for mask, _ in land_masks(ds, (hy, hx)):
        if set(mask.dims) <= set(uvar.dims):
            mask = mask.isel({hy: rows, hx: cols})
            uvar, vvar = uvar.where(~mask), vvar.where(~mask)
    uvar, t_dim, z_dim, _, t, z, selection = _lead_dims(ds, uvar, (hy, hx), time_origin, depth_range, time_range,
                                                        None)
    vvar = _same_selection(vvar, selection)
    order = [d for d in (t_dim, z_dim) if d is not None] + [hy, hx]
    uu, vv = unpacked(uvar.transpose(*order)), unpacked(vvar.transpose(*order))
    uu, vv, t, z = _sort_lead(uu, vv, t, z)

    if regular_metric:
        xk, yk = _sorted_axis(lon[0], hx), _sorted_axis(lat[:, 0], hy)
        x, y = lon[0][xk], lat[:, 0][yk]
        uu, vv = uu[..., yk, :][..., xk], vv[..., yk, :][..., xk]
        field = _core.GridCurrentField(x, y, uu, vv, t, z=z, out_of_domain=out_of_domain)
        return _resampled(field, resolution, x, y, t, z, out_of_domain) if resolution is not None else field

    frame = geo.frame_for(origin, lon, lat)
    if relative is None:  # nothing said: east/north on lon/lat axes, grid-relative on other grids
        relative = not (kx == "lon" and ky == "lat")
    if relative:
        uu, vv = geo.rotate(uu, vv, geo.grid_angle(lon, lat))
    fu, fv = geo.to_frame_components(frame, lon, lat, uu, vv)
    px, py = frame.to_xy(lon, lat)
    return _native(px, py, fu, fv, t, z, out_of_domain, resolution)


def _sort_lead(uu, vv, t, z):
    """Time and depth axes increasing (values reordered to match)."""
    if t is not None:
        k = _sorted_axis(t, "time")
        t, uu, vv = t[k], uu[k], vv[k]
    if z is not None:
        k = _sorted_axis(z, "depth")
        axis = 1 if t is not None else 0
        z, uu, vv = z[k], np.take(uu, k, axis=axis), np.take(vv, k, axis=axis)
    return uu, vv, t, z


def _native(px, py, fu, fv, t, z, out_of_domain, resolution):
    geo.check_finite("node positions", px[np.isfinite(py)])
    field = _core.CurvilinearCurrentField(px, py, fu, fv, t, z=z, out_of_domain=out_of_domain)
    if resolution is None:
        return field
    x0, x1, y0, y1 = np.nanmin(px), np.nanmax(px), np.nanmin(py), np.nanmax(py)
    return _resampled(field, resolution, np.array([x0, x1]), np.array([y0, y1]), t, z, out_of_domain)


def _resampled(field, resolution, xs, ys, t, z, out_of_domain):
    """The field sampled on a regular grid of the given spacing over the box of xs, ys."""
    if isinstance(resolution, bool) or not (isinstance(resolution, (int, float)) and math.isfinite(resolution)
                                            and resolution > 0):
        raise ValueError(f"resolution = {resolution!r}: must be a positive number of metres")
    x0, x1, y0, y1 = float(np.min(xs)), float(np.max(xs)), float(np.min(ys)), float(np.max(ys))
    nx, ny = int(math.ceil((x1 - x0) / resolution)) + 1, int(math.ceil((y1 - y0) / resolution)) + 1
    if nx * ny > MAX_RESAMPLED_POINTS:
        raise ValueError(f"resolution = {resolution}: a {ny} x {nx} grid is too large "
                         f"(at most {MAX_RESAMPLED_POINTS} points)")
    x, y = np.linspace(x0, x1, max(nx, 2)), np.linspace(y0, y1, max(ny, 2))
    gx, gy = np.meshgrid(x, y)
    times = [0.0] if t is None else list(t)
    levels = [0.0] if z is None else list(z)
    out_u, out_v = [], []
    for tk in times:
        for zk in levels:
            uv = field.sample(np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, zk)]), t=tk)
            out_u.append(uv[:, 0].reshape(gx.shape))
            out_v.append(uv[:, 1].reshape(gx.shape))
    shape = ((len(times),) if t is not None else ()) + ((len(levels),) if z is not None else ()) + gx.shape
    return _core.GridCurrentField(x, y, np.array(out_u).reshape(shape), np.array(out_v).reshape(shape), t, z=z,
                                  out_of_domain=out_of_domain)


def _read_c_grid(ds, uvar, vvar, origin, resolution, time_origin, depths, s_level, out_of_domain, relative, bbox,
                 time_range, depth_range):
    """ROMS/CROCO: velocities averaged to the interior ρ-points under the masks, turned by the grid
    angle to east/north, kept on the ρ-grid."""
    (eu, xu), (ev, xv) = uvar.dims[-2:], vvar.dims[-2:]
    if not (xu.startswith("xi_") and eu.startswith("eta_") and xv.startswith("xi_") and ev.startswith("eta_")):
        raise ValueError(f"data: a ROMS/CROCO velocity must end in (eta_*, xi_*) dimensions, got u {uvar.dims} "
                         f"and v {vvar.dims}")
    nrho = (uvar.sizes[eu], vvar.sizes[xv])
    if "lon_rho" in ds.variables and "lat_rho" in ds.variables:
        lon = np.asarray(ds["lon_rho"].values, float)
        lat = np.asarray(ds["lat_rho"].values, float)
        geo.check_finite("lon_rho", lon)
        geo.check_finite("lat_rho", lat)
        geo.check_lat("lat_rho", lat)
        lon = geo.wrap_longitudes(lon)
        geographic = True
    elif "x_rho" in ds.variables and "y_rho" in ds.variables:
        if origin is not None:
            raise ValueError(f"origin = {origin!r}: the ROMS grid has x_rho/y_rho in metres but no lon_rho/lat_rho, "
                             "so it cannot be placed about an origin; omit origin")
        lon = np.asarray(ds["x_rho"].values, float)
        lat = np.asarray(ds["y_rho"].values, float)
        geo.check_finite("x_rho", lon)
        geo.check_finite("y_rho", lat)
        geographic = False
    else:
        raise ValueError("data: a ROMS/CROCO grid needs lon_rho/lat_rho or x_rho/y_rho (pass the grid file with "
                         "grid=... when the history file does not carry them)")
    if lon.shape != nrho:
        raise ValueError(f"data: the ρ-grid positions are {lon.shape} but the velocities need {nrho}")
    # Window on the ρ-grid; u and v take the matching faces.
    inside = _bbox_mask(bbox, lon, lat, geographic)
    if inside is not None:
        rows, cols = _index_window(inside, margin=3)
        r0, r1 = rows.start, min(rows.stop, nrho[0])
        c0, c1 = cols.start, min(cols.stop, nrho[1])
        ds = ds.isel({d: slice(r0, r1) for d in ds.dims if d.startswith("eta_rho")} |
                     {d: slice(c0, c1) for d in ds.dims if d.startswith("xi_rho")} |
                     {d: slice(r0, r1 - 1) for d in ds.dims if d == "eta_v" or d == "eta_psi"} |
                     {d: slice(c0, c1 - 1) for d in ds.dims if d == "xi_u" or d == "xi_psi"} |
                     {d: slice(r0, r1) for d in ds.dims if d == "eta_u"} |
                     {d: slice(c0, c1) for d in ds.dims if d == "xi_v"})
        uvar, vvar = ds[uvar.name], ds[vvar.name]
        lon, lat = lon[r0:r1, c0:c1], lat[r0:r1, c0:c1]
    uvar, t_dim, _, s_dim, t, _, selection = _lead_dims(ds, uvar, (eu, xu), time_origin, None, time_range, s_level)
    vvar = _same_selection(vvar, selection)
    if t_dim is not None:  # masks and surface heights over time: the same times
        ds = ds.isel({t_dim: selection[t_dim]})
    order = [d for d in (t_dim, s_dim) if d is not None]
    u = unpacked(uvar.transpose(*order, eu, xu))
    v = unpacked(vvar.transpose(*order, ev, xv))
    ur, vr = _roms.to_rho(ds, u, v, t_dim)
    lon_i, lat_i = lon[1:-1, 1:-1], lat[1:-1, 1:-1]
    if "angle" in ds.variables:
        angle = np.asarray(ds["angle"].values, float)[1:-1, 1:-1]
        if str(ds["angle"].attrs.get("units", "radians")).lower().startswith("deg"):
            angle = np.radians(angle)
    elif geographic:
        angle = geo.grid_angle(lon, lat)[1:-1, 1:-1]
    else:
        angle = np.arctan2(np.gradient(lat, axis=1), np.gradient(lon, axis=1))[1:-1, 1:-1]
    if relative is False:
        ue, vn = ur, vr
    else:
        ue, vn = geo.rotate(ur, vr, angle)
    z = None
    if s_dim is not None:  # terrain-following s-levels into fixed depths
        levels = _roms.level_depths(ds, s_dim, t_dim)
        z = _roms.depth_levels(depths, levels)
        if depth_range is not None:
            z = z[_axis_window(z, depth_range, "depth_range")]
        axis = 1 if t_dim else 0
        ue, vn = (_roms.to_depths(a, levels, z, axis=axis) for a in (ue, vn))
    if geographic:
        frame = geo.frame_for(origin, lon_i, lat_i)
        fu, fv = geo.to_frame_components(frame, lon_i, lat_i, ue, vn)
        px, py = frame.to_xy(lon_i, lat_i)
    else:
        fu, fv, px, py = ue, vn, lon_i, lat_i
    if t is not None:
        k = _sorted_axis(t, "time")
        t, fu, fv = t[k], fu[k], fv[k]
    return _native(np.asarray(px, float), np.asarray(py, float), fu, fv, t, z, out_of_domain, resolution)
