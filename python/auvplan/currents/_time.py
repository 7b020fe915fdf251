"""Time axes in seconds of mission time: numpy datetimes, cftime dates of any CF calendar
(``noleap``, ``365_day``, ``360_day``, ``julian``, ``gregorian``/``standard``, ...), and undecoded
numbers with CF units ("hours since 2024-01-01")."""

from __future__ import annotations

import re
from typing import Any

import numpy as np

_UNIT_SECONDS = {"second": 1.0, "sec": 1.0, "s": 1.0, "minute": 60.0, "min": 60.0, "hour": 3600.0, "hr": 3600.0,
                 "h": 3600.0, "day": 86400.0, "d": 86400.0}


def _unit_seconds(units: str, name: str) -> float:
    m = re.match(r"\s*([a-zA-Z]+?)s?\s+since\s+", units)
    if not m or m.group(1).lower() not in _UNIT_SECONDS:
        raise ValueError(f"data: time axis {name!r} has units {units!r}; '<seconds|minutes|hours|days> since "
                         "<date>' expected")
    return _UNIT_SECONDS[m.group(1).lower()]


def _cftime_origin(time_origin: Any, like) -> Any:
    """time_origin as a date of the calendar of `like` (a cftime date)."""
    import cftime

    if isinstance(time_origin, cftime.datetime):
        return time_origin
    try:
        stamp = np.datetime64(time_origin, "s").astype(object)  # datetime.datetime
        return cftime.datetime(stamp.year, stamp.month, stamp.day, stamp.hour, stamp.minute, stamp.second,
                               calendar=like.calendar)
    except (ValueError, TypeError) as e:
        raise ValueError(f"time_origin = {time_origin!r}: not a date of the data's {like.calendar!r} calendar "
                         f"({e})") from None


def seconds(coord, time_origin: Any, name: str) -> np.ndarray:
    """The axis in seconds since time_origin (a date, or a number in the axis's own unit; default
    its first time)."""
    values = np.asarray(coord.values)
    if np.issubdtype(values.dtype, np.datetime64):
        try:
            origin = values.flat[0] if time_origin is None else np.datetime64(time_origin)
        except ValueError:
            raise ValueError(f"time_origin = {time_origin!r}: not a date") from None
        return ((values - origin) / np.timedelta64(1, "s")).astype(float)
    if values.dtype == object and values.size and hasattr(values.flat[0], "calendar"):  # cftime dates
        first = values.flat[0]
        origin = first if time_origin is None else _cftime_origin(time_origin, first)
        try:
            return np.array([(v - origin).total_seconds() for v in values.ravel()], float).reshape(values.shape)
        except TypeError as e:
            raise ValueError(f"data: time axis {name!r} mixes calendars ({e})") from None
    try:
        numbers = values.astype(float)
    except (TypeError, ValueError):
        raise ValueError(f"data: time axis {name!r} holds {values.dtype} values, not times") from None
    if numbers.size and not np.all(np.isfinite(numbers)):
        raise ValueError(f"data: axis {name!r} has non-finite values")
    units = str(coord.attrs.get("units", ""))
    factor = _unit_seconds(units, name) if "since" in units else 1.0
    if time_origin is None:
        return (numbers - numbers.flat[0]) * factor
    if isinstance(time_origin, (int, float, np.integer, np.floating)) and not isinstance(time_origin, bool):
        return (numbers - float(time_origin)) * factor
    if "since" not in units:
        raise ValueError(f"time_origin = {time_origin!r}: the axis {name!r} has no date units, give a number")
    import cftime

    calendar = str(coord.attrs.get("calendar", "standard"))
    first = cftime.num2date(numbers.flat[0], units, calendar=calendar)
    origin = cftime.date2num(_cftime_origin(time_origin, first), units, calendar=calendar)
    return (numbers - float(origin)) * factor
