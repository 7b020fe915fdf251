"""Reading a GeoJSON FeatureCollection from a file or a dict, with errors that name the source."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Dict, Iterator, Tuple, Union


def feature_collection(path_or_data: Union[str, Path, Dict[str, Any]], which: str) -> Dict[str, Any]:
    """The collection, checked to be one; `which` names the argument in messages."""
    source = which
    data = path_or_data
    if isinstance(path_or_data, (str, Path)):
        p = Path(path_or_data)
        source = f"{which} = {str(path_or_data)!r}"
        if not p.is_file():
            raise ValueError(f"{source}: no such file")
        try:
            data = json.loads(p.read_text(encoding="utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            raise ValueError(f"{source}: not JSON ({e})") from None
        except RecursionError:  # arrays nested thousands deep: no GeoJSON has them
            raise ValueError(f"{source}: not GeoJSON (values nested too deeply)") from None
    if not isinstance(data, dict) or data.get("type") != "FeatureCollection" or not isinstance(data.get("features"), list):
        raise ValueError(f"{source}: must be a GeoJSON FeatureCollection")
    return data


def features(data: Dict[str, Any], which: str) -> Iterator[Tuple[int, str, Dict[str, Any], Dict[str, Any]]]:
    """(index, geometry type, geometry, properties) of each feature of a checked collection, each
    checked to be a JSON object (a feature without properties has {})."""
    for k, feature in enumerate(data["features"]):
        where = f"{which}.features[{k}]"
        if not isinstance(feature, dict):
            raise ValueError(f"{where}: must be a Feature object, not {type(feature).__name__}")
        geometry = feature.get("geometry")
        if not isinstance(geometry, dict):
            raise ValueError(f"{where}: has no geometry object")
        props = feature.get("properties")
        if props is None:
            props = {}
        if not isinstance(props, dict):
            raise ValueError(f"{where}.properties: must be an object, not {type(props).__name__}")
        yield k, str(geometry.get("type")), geometry, props


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "NaN" if value != value else "an infinite number or one past the range of a double"
    return {str: "a string", list: "an array", dict: "an object"}.get(type(value), type(value).__name__)


def is_number(value: Any) -> bool:
    """A JSON number (not a boolean) that a double holds finitely."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    try:
        return math.isfinite(value)
    except OverflowError:  # an int past the largest double
        return False


def number_property(props: Dict[str, Any], key: str, default: float, where: str, what: str) -> float:
    """props[key] as a finite number (default when absent or null); what says its unit."""
    value = props.get(key)
    if value is None:
        return default
    if not is_number(value):
        # the type, not the value: an error quotes no more of a data file than its names
        raise ValueError(f"{where}.properties.{key}: must be {what}, not {_kind(value)}")
    return float(value)


def text_property(props: Dict[str, Any], key: str, default: str, where: str) -> str:
    """props[key] as a name: a string, or an integer written out."""
    value = props.get(key)
    if value is None:
        return default
    if isinstance(value, bool) or not isinstance(value, (str, int)):
        raise ValueError(f"{where}.properties.{key}: must be a string, not {_kind(value)}")
    return str(value)
