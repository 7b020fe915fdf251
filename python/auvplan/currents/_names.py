"""Which variable and which dimension is what: CF standard names first, then each model's usual
names (Copernicus Marine, HYCOM/RTOFS, ROMS/CROCO, NEMO, MOM), then units and axis attributes."""

from __future__ import annotations

import re
from typing import Optional, Sequence, Tuple

import numpy as np

#: CF standard names of the eastward / grid-x component, in order of preference (full-depth fields
#: before surface ones). "x" names are grid-relative components (CF: along the grid's x axis).
EAST_STANDARD_NAMES = (
    "eastward_sea_water_velocity", "sea_water_x_velocity", "sea_water_x_velocity_at_u_location",
    "baroclinic_eastward_sea_water_velocity", "eastward_sea_water_velocity_assuming_no_tide",
    "surface_eastward_sea_water_velocity", "sea_water_surface_x_velocity", "surface_sea_water_x_velocity",
    "barotropic_eastward_sea_water_velocity", "barotropic_sea_water_x_velocity",
)
NORTH_STANDARD_NAMES = tuple(n.replace("eastward", "northward").replace("_x_", "_y_") for n in EAST_STANDARD_NAMES)
#: Usual variable names, in pairs: Copernicus, HYCOM, ROMS/CROCO (3-D, surface, barotropic), NEMO,
#: MOM, generic.
VELOCITY_PAIRS = (
    ("uo", "vo"), ("water_u", "water_v"), ("u", "v"), ("U", "V"), ("u_sur", "v_sur"), ("u_surf", "v_surf"),
    ("ubar", "vbar"), ("vozocrtx", "vomecrty"), ("uos", "vos"), ("usurf", "vsurf"), ("uvel", "vvel"),
    ("UVEL", "VVEL"), ("east_vel", "north_vel"), ("ucur", "vcur"), ("u_velocity", "v_velocity"),
)
LON_NAMES = ("longitude", "lon", "nav_lon", "long", "lon_rho", "glamt", "xu_ocean", "xt_ocean", "geolon",
             "geolon_c", "geolon_t", "lon_u", "lon_v")
LAT_NAMES = ("latitude", "lat", "nav_lat", "lat_rho", "gphit", "yu_ocean", "yt_ocean", "geolat", "geolat_c",
             "geolat_t", "lat_u", "lat_v")
DEPTH_NAMES = ("depth", "z", "lev", "level", "deptht", "depthu", "depthv", "st_ocean", "sw_ocean", "zlev", "z_t",
               "depth_below_sea")
TIME_NAMES = ("time", "t", "ocean_time", "time_counter", "mt", "valid_time", "times", "scrum_time")

_DEG_EAST = re.compile(r"deg(ree)?s?[ _]?e(ast)?")
_DEG_NORTH = re.compile(r"deg(ree)?s?[ _]?n(orth)?")


def is_lon_units(units: str) -> bool:
    return bool(_DEG_EAST.fullmatch(units.strip().lower()))


def is_lat_units(units: str) -> bool:
    return bool(_DEG_NORTH.fullmatch(units.strip().lower()))


def classify(name: str, var) -> str:
    """What a coordinate is: 'lon', 'lat', 'x', 'y', 'depth', 'time' or 'other'."""
    attrs = var.attrs if var is not None else {}
    standard = str(attrs.get("standard_name", ""))
    units = str(attrs.get("units", ""))
    axis = str(attrs.get("axis", "")).upper()
    low = name.lower()
    # Rotated-pole axes (CF grid_longitude / grid_latitude) are a projection's coordinates, in
    # degrees of the rotated sphere: x and y, placed by their grid_mapping.
    if standard == "grid_longitude" or low in ("rlon", "rotated_longitude"):
        return "x"
    if standard == "grid_latitude" or low in ("rlat", "rotated_latitude"):
        return "y"
    if standard == "longitude" or is_lon_units(units) or low in LON_NAMES:
        return "lon"
    if standard == "latitude" or is_lat_units(units) or low in LAT_NAMES:
        return "lat"
    if standard == "time" or axis == "T" or low in TIME_NAMES or " since " in units.lower() or (
            var is not None and (np.issubdtype(var.dtype, np.datetime64) or var.dtype == object)):
        return "time"
    if standard in ("depth", "height", "sea_floor_depth_below_sea_surface") or axis == "Z" or low in DEPTH_NAMES \
            or str(attrs.get("positive", "")).lower() in ("up", "down"):
        return "depth"
    if standard == "projection_x_coordinate" or axis == "X" or low in ("x", "easting", "xc"):
        return "x"
    if standard == "projection_y_coordinate" or axis == "Y" or low in ("y", "northing", "yc"):
        return "y"
    return "other"


def _by_standard_name(ds, names: Sequence[str]) -> Optional[str]:
    for wanted in names:
        for name, var in ds.data_vars.items():
            if var.attrs.get("standard_name") == wanted:
                return str(name)
    return None


def find_velocities(ds, u: Optional[str], v: Optional[str]) -> Tuple[str, str]:
    """The (east or grid-x, north or grid-y) velocity variables' names."""
    found = sorted(map(str, ds.data_vars))
    for given, which in ((u, "u"), (v, "v")):
        if given is not None and given not in ds.data_vars:
            raise ValueError(f"{which} = {given!r}: no such variable; the data has {found}")
    if u is None:
        u = _by_standard_name(ds, EAST_STANDARD_NAMES)
        if u is None:
            u = next((a for a, _ in VELOCITY_PAIRS if a in ds.data_vars), None)
    if v is None and u is not None:
        # The partner of u: by its standard name's counterpart, then by the usual pairs.
        sn = ds[u].attrs.get("standard_name")
        if sn in EAST_STANDARD_NAMES:
            partner = NORTH_STANDARD_NAMES[EAST_STANDARD_NAMES.index(sn)]
            v = next((str(n) for n, var in ds.data_vars.items() if var.attrs.get("standard_name") == partner), None)
        if v is None:
            v = next((b for a, b in VELOCITY_PAIRS if a == u and b in ds.data_vars), None)
        if v is None:
            v = _by_standard_name(ds, NORTH_STANDARD_NAMES)
    for name, which, standard, names in ((u, "u", EAST_STANDARD_NAMES, [a for a, _ in VELOCITY_PAIRS]),
                                         (v, "v", NORTH_STANDARD_NAMES, [b for _, b in VELOCITY_PAIRS])):
        if name is None:
            raise ValueError(f"data: no {which} velocity found (a CF standard_name such as {standard[0]!r} or "
                             f"{standard[1]!r}, or a variable named one of {names}); name it with {which}=...; "
                             f"the data has {found}")
    if u == v:
        raise ValueError(f"u = v = {u!r}: the two velocity components must be different variables")
    return u, v


def grid_relative(var) -> Optional[bool]:
    """True when a velocity's attributes say it is along the grid's axes, False when east/north,
    None when they do not say."""
    sn = str(var.attrs.get("standard_name", "")).lower()
    ln = str(var.attrs.get("long_name", "")).lower()
    if "eastward" in sn or "northward" in sn or "eastward" in ln or "northward" in ln:
        return False
    if "_x_velocity" in sn or "_y_velocity" in sn or "xi-" in ln or "eta-" in ln or "u-momentum" in ln \
            or "v-momentum" in ln:
        return True
    return None
