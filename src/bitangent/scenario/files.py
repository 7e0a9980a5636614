"""Reading scenario files: JSON or YAML (a strict safe loader, see `documents`), with a
size cap; a GeoJSON FeatureCollection (any of them, .geojson by custom) is mapped onto a
scenario document first (`geojson`)."""

from __future__ import annotations

import os

from ..errors import ScenarioError
from .documents import DocumentError, RepeatedKeyError, parse_json, parse_yaml
from .geojson import geojson_document, is_geojson
from .model import Scenario

__all__ = ["load", "loads", "MAX_FILE_BYTES"]

MAX_FILE_BYTES = 50 * 1024 * 1024


def _parse(text: str, source: str, yaml_first: bool):
    """JSON, else YAML (a .json file is JSON only); strict about repeated keys."""
    if not yaml_first:
        try:
            return parse_json(text)
        except RepeatedKeyError as e:  # valid JSON: reading it as YAML would not help
            raise ScenarioError(str(e), source) from None
        except DocumentError as e:
            if source.lower().endswith(".json"):
                raise ScenarioError(str(e), source) from None
    try:
        return parse_yaml(text)
    except DocumentError as e:
        raise ScenarioError(str(e) if yaml_first else f"not valid YAML or JSON: {e.problem}",
                            source) from None


def loads(text: str, source: str = "<string>") -> Scenario:
    """Parse a scenario from JSON or YAML text."""
    if len(text) > MAX_FILE_BYTES:
        raise ScenarioError(f"{len(text)} characters is over the {MAX_FILE_BYTES}-byte limit",
                            source)
    data = _parse(text, source, yaml_first=source.lower().endswith((".yaml", ".yml")))
    if data is None:
        raise ScenarioError("the file is empty (a scenario needs workspace and robot)", source)
    if not isinstance(data, dict):
        raise ScenarioError(f"expected a mapping at the top level, got {type(data).__name__}",
                            source)
    if is_geojson(data):
        try:
            data = geojson_document(data)
        except ScenarioError as e:
            raise ScenarioError(e.problem, f"{source}: {e.where}" if e.where else source) \
                from None
    elif source.lower().endswith(".geojson"):
        raise ScenarioError(f"expected a GeoJSON FeatureCollection, got type "
                            f"{data.get('type')!r}", source)
    return Scenario.from_dict(data, source)  # a refused value is located in `source`


def load(path: str | os.PathLike) -> Scenario:
    """Read a scenario file (.json, .yaml or .yml, or a .geojson FeatureCollection)."""
    path = os.fspath(path)
    try:
        size = os.path.getsize(path)
        if size > MAX_FILE_BYTES:
            raise ScenarioError(f"{size} bytes is over the {MAX_FILE_BYTES}-byte limit", path)
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise ScenarioError(f"cannot read the file ({e.strerror or e})", path) from None
    except UnicodeDecodeError:
        raise ScenarioError("not a text file (UTF-8 expected)", path) from None
    return loads(text, path)
