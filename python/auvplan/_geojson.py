"""Reading a GeoJSON FeatureCollection from a file or a dict, with errors that name the source."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Dict, Union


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
    if not isinstance(data, dict) or data.get("type") != "FeatureCollection" or not isinstance(data.get("features"), list):
        raise ValueError(f"{source}: must be a GeoJSON FeatureCollection")
    return data
