"""Reading a ROS `map_server` map: a YAML file naming an image, with the keys

    image: floor.pgm           # relative to the YAML file's folder
    resolution: 0.05           # metres per cell
    origin: [-10.0, -5.0, 0.0] # x, y, yaw of the bottom-left corner of the image
    negate: 0                  # 0 or 1 (or false/true)
    occupied_thresh: 0.65
    free_thresh: 0.196
    mode: trinary              # trinary, scale or raw (optional)

A malformed file is refused with a `ScenarioError` naming the file and the key. Other keys
are ignored, as map_server ignores them, unless one is a near miss of a key above that the
file lacks (`free_tresh`, `negat`): that is surely a misspelling, and ignoring it would
change the map unseen.
"""

from __future__ import annotations

import difflib
import os

from ..errors import ScenarioError
from ..scenario import MAX_FILE_BYTES
from ..scenario.documents import DocumentError, parse_yaml
from .cells import MODES
from .occupancy import OccupancyMap, from_occupancy

__all__ = ["load_map", "read_map_yaml"]

REQUIRED = ("image", "resolution", "origin")
DEFAULTS = {"negate": False, "occupied_thresh": 0.65, "free_thresh": 0.196,
            "mode": "trinary"}


def read_map_yaml(path) -> dict:
    """The map's settings, checked for kind (values are checked by `from_occupancy`); the
    image's path is made absolute."""
    path = os.fspath(path)
    try:
        if os.path.getsize(path) > MAX_FILE_BYTES:
            raise ScenarioError(f"over the {MAX_FILE_BYTES}-byte limit", path)
        with open(path, encoding="utf-8") as f:
            data = parse_yaml(f.read())
    except OSError as e:
        raise ScenarioError(f"cannot read the map file ({e.strerror or e})", path) from None
    except UnicodeDecodeError:
        raise ScenarioError(f"not a text file: give the map's YAML (keys "
                            f"{', '.join(REQUIRED)}, ...), not its image", path) from None
    except DocumentError as e:
        raise ScenarioError(str(e), path) from None
    if not isinstance(data, dict):
        raise ScenarioError(f"expected a mapping of map keys ({', '.join(REQUIRED)}, ...), "
                            f"got {type(data).__name__}", path)
    missing = [key for key in REQUIRED if key not in data]
    if missing:
        raise ScenarioError(f"the key {missing[0]!r} is missing (a map_server map needs "
                            f"{', '.join(REQUIRED)})", path)
    known = (*REQUIRED, *DEFAULTS)
    for key in data:
        near = difflib.get_close_matches(str(key), known, n=1, cutoff=0.8)
        if key not in known and near and near[0] not in data:
            raise ScenarioError(f"{key!r} is not a map_server key; did you mean {near[0]!r}?",
                                path)
    settings = {**DEFAULTS, **{k: data[k] for k in known if k in data}}
    image = settings["image"]
    if not isinstance(image, str) or not image:
        raise ScenarioError(f"expected the image file's name, got {image!r:.60}",
                            f"{path}: image")
    settings["image"] = os.path.join(os.path.dirname(os.path.abspath(path)), image)
    negate = settings["negate"]
    if negate not in (0, 1) or isinstance(negate, float):
        raise ScenarioError(f"expected 0 or 1 (or false/true), got {negate!r}",
                            f"{path}: negate")
    settings["negate"] = bool(negate)
    if settings["mode"] not in MODES:
        raise ScenarioError(f"expected one of {', '.join(MODES)}, got {settings['mode']!r}",
                            f"{path}: mode")
    return settings


def load_map(path, *, unknown: str = "occupied", simplify: float | None = None,
             min_area: float = 0.0, tile: float = 0.0) -> OccupancyMap:
    """A map_server map (its YAML file) imported as polygons; see `from_occupancy`."""
    path = os.fspath(path)
    settings = read_map_yaml(path)
    name = os.path.splitext(os.path.basename(path))[0]
    try:
        if not os.path.isfile(settings["image"]):
            raise ScenarioError(f"the image file {settings['image']} does not exist", "image")
        return from_occupancy(settings.pop("image"), unknown=unknown, simplify=simplify,
                              min_area=min_area, tile=tile, name=name,
                              **settings)
    except ScenarioError as e:
        raise ScenarioError(e.problem, f"{path}: {e.where}" if e.where else path) from None
