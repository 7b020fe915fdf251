"""Options set by name on the bound C++ option structs, with errors that name the option."""

from __future__ import annotations

import math
import operator
from typing import Any, Dict, Iterable, Mapping, Tuple

# Options whose values are not plain numbers; every other option takes the type of its default.
SPECIAL = {
    "initial_population": "array",
    "initial_point": "array",
    "initial_path": "array",
    "callback": "callable",
    "polish": "str",
}


def option_names(options: Any, exclude: Iterable[str] = ("seed",)) -> list:
    """The settable fields of a bound options object."""
    skip = set(exclude)
    return sorted(n for n in dir(options) if not n.startswith("_") and n not in skip)


def shown(value: Any, limit: int = 60) -> str:
    """repr(value), cut to `limit` characters: a message quotes a value, not a megabyte of it."""
    text = repr(value)
    return text if len(text) <= limit else text[:limit] + "..."


def coerce(name: str, value: Any, kind: str) -> Any:
    """value checked and converted to kind ("int", "float", "bool", "str", "callable", "array")."""
    if kind == "int":
        if isinstance(value, bool):
            raise ValueError(f"{name} = {shown(value)}: must be an integer")
        try:
            return operator.index(value)
        except TypeError:
            raise ValueError(f"{name} = {shown(value)}: must be an integer") from None
    if kind == "float":
        if isinstance(value, (bool, str)) or value is None:
            raise ValueError(f"{name} = {shown(value)}: must be a number")
        try:
            v = float(value)
        except (TypeError, ValueError, OverflowError):  # OverflowError: an int past the largest double
            raise ValueError(f"{name} = {shown(value)}: must be a number") from None
        if math.isnan(v):
            raise ValueError(f"{name} = {shown(value)}: must not be NaN")
        return v
    if kind == "bool":
        if not isinstance(value, bool):
            raise ValueError(f"{name} = {shown(value)}: must be True or False")
        return value
    if kind == "str":
        if value is None:
            return ""
        if not isinstance(value, str):
            raise ValueError(f"{name} = {shown(value)}: must be a string or None")
        return value
    if kind == "callable":
        if value is not None and not callable(value):
            raise ValueError(f"{name} = {shown(value)}: must be callable or None")
        return value
    return value  # arrays are checked by shape in the core


def kind_of(name: str, default: Any) -> str:
    if name in SPECIAL:
        return SPECIAL[name]
    if isinstance(default, bool):
        return "bool"
    if isinstance(default, int):
        return "int"
    if isinstance(default, str):
        return "str"
    return "float"


def seed_value(seed: Any) -> int:
    seed = coerce("seed", seed, "int")
    if seed < 0 or seed >= 2**64:
        raise ValueError(f"seed = {shown(seed)}: must lie in [0, 2**64)")
    return seed


def apply(options: Mapping[str, Any], targets: Dict[str, Tuple[Any, str]], context: str) -> None:
    """Sets each option on its target. targets maps an option name to (object, field name)."""
    for name, value in options.items():
        if name not in targets:
            valid = ", ".join(sorted(targets))
            raise ValueError(f"{name} = {shown(value)}: not an option of {context}; valid: {valid}")
        obj, field = targets[name]
        kind = kind_of(name, getattr(obj, field))
        value = coerce(name, value, kind)
        if kind == "int" and value < 0:
            raise ValueError(f"{name} = {shown(value)}: must be non-negative")
        try:
            setattr(obj, field, value)
        except TypeError:
            raise ValueError(f"{name} = {shown(value)}: out of range") from None


def fields(obj: Any, prefix: str = "", exclude: Iterable[str] = ("seed",)) -> Dict[str, Tuple[Any, str]]:
    """Every settable field of obj as an option named prefix + field."""
    return {prefix + n: (obj, n) for n in option_names(obj, exclude)}
