"""Pixels to cells: free, occupied or unknown, as ROS `map_server` reads an image.

The three modes of map_server (its YAML key `mode`):

* `trinary` (the default): p = (255 - v) / 255 (v / 255 with `negate`); p > occupied_thresh
  is occupied, p < free_thresh is free, anything between is unknown;
* `scale`: the same thresholds; map_server grades the cells between them as costs, which a
  planner of hard obstacles cannot use, so here they are unknown too. A transparent pixel
  (alpha 0) is unknown;
* `raw`: the pixel is the occupancy itself, 0..100 (p = v / 100, then the same thresholds);
  any value above 100 (255, ROS's -1 read as a byte) or below 0 (-1 in an int8
  `OccupancyGrid.data`) is unknown.

v is the mean of the colour channels, as map_server takes it. A boolean grid is the
occupancy itself (True occupied, whatever the mode). Image pixels run 0..255, so a grid whose
pixels all lie within 0..1 (a float image, or a 0/1 grid) is refused with the way to say it.

>>> import numpy as np
>>> classify(np.array([[0, 128, 254, 205]], np.uint8)).tolist()
[[1, 2, 0, 2]]
"""

from __future__ import annotations

import numpy as np

from ..errors import ScenarioError

__all__ = ["FREE", "OCCUPIED", "UNKNOWN", "MODES", "MAX_CELLS", "classify", "blocked"]

MAX_CELLS = 25_000_000  # 5000 x 5000: a larger image is refused before it is decoded

FREE, OCCUPIED, UNKNOWN = 0, 1, 2
MODES = ("trinary", "scale", "raw")
UNKNOWN_CHOICES = ("occupied", "free")


def classify(pixels, mode: str = "trinary", negate: bool = False,
             occupied_thresh: float = 0.65, free_thresh: float = 0.196) -> np.ndarray:
    """Each pixel's cell (FREE, OCCUPIED or UNKNOWN) from an (H, W) grey or (H, W, C) colour
    array; a fourth channel is alpha."""
    if mode not in MODES:
        raise ScenarioError(f"expected one of {', '.join(MODES)}, got {mode!r}", "mode")
    _thresholds(occupied_thresh, free_thresh)
    pixels = np.asarray(pixels)
    if pixels.ndim not in (2, 3) or 0 in pixels.shape[:2]:
        raise ScenarioError(f"expected a 2-d grid of pixels (rows, columns[, channels]), "
                            f"got shape {pixels.shape}", "image")
    if pixels.dtype == bool and pixels.ndim == 2:
        return np.where(pixels, OCCUPIED, FREE).astype(np.uint8)
    if not np.issubdtype(pixels.dtype, np.number) or np.issubdtype(pixels.dtype, np.complexfloating):
        raise ScenarioError(f"expected numeric pixels, got dtype {pixels.dtype}", "image")
    value, transparent = _value_and_alpha(pixels.astype(float))
    if mode != "raw" and 0 < np.nanmax(value) <= 1 and np.nanmin(value) >= 0:
        raise ScenarioError("every pixel lies within 0..1, but image pixels run 0..255 (0 "
                            "black, occupied); pass a 0/1 occupancy grid as bool (True "
                            "occupied), or a float image times 255", "image")
    if mode == "raw":
        p, unknown = value / 100.0, (value > 100) | (value < 0)
    else:
        p, unknown = (value / 255.0 if negate else (255.0 - value) / 255.0), transparent
    cells = np.full(value.shape, UNKNOWN, np.uint8)
    cells[p > occupied_thresh] = OCCUPIED
    cells[p < free_thresh] = FREE
    cells[unknown | ~np.isfinite(value)] = UNKNOWN
    return cells


def blocked(cells: np.ndarray, unknown: str = "occupied") -> np.ndarray:
    """The cells a robot may not enter: the occupied ones, and the unknown ones unless
    `unknown` is "free"."""
    if unknown not in UNKNOWN_CHOICES:
        raise ScenarioError(f"expected 'occupied' or 'free', got {unknown!r}", "unknown")
    return (cells == OCCUPIED) | ((cells == UNKNOWN) & (unknown == "occupied"))


def _value_and_alpha(pixels: np.ndarray):
    if pixels.ndim == 2:
        return pixels, np.zeros(pixels.shape, bool)
    channels = pixels.shape[2]
    if channels in (2, 4):  # grey+alpha, RGBA
        return pixels[..., :channels - 1].mean(axis=2), pixels[..., -1] == 0
    return pixels.mean(axis=2), np.zeros(pixels.shape[:2], bool)


def _thresholds(occupied: float, free: float) -> None:
    for key, value in (("occupied_thresh", occupied), ("free_thresh", free)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not 0.0 <= value <= 1.0:
            raise ScenarioError(f"expected a number from 0 to 1, got {value!r}", key)
    if not free < occupied:
        raise ScenarioError(f"must be below occupied_thresh ({occupied!r}), got {free!r}",
                            "free_thresh")
