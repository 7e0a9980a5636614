"""An occupancy grid as a scenario's static obstacles, in world coordinates.

The grid follows ROS `map_server`: row 0 of the image is the *top* of the map, `resolution`
is metres per cell, `origin` = (x, y, yaw) is the pose of the bottom-left corner of the
bottom-left cell, yaw turning the map counter-clockwise about that corner.

>>> import numpy as np
>>> grid = np.full((4, 6), 254, np.uint8)   # free (white), 4 rows, 6 columns
>>> grid[0, 0] = 0                          # the top-left cell is occupied (black)
>>> m = from_occupancy(grid, resolution=0.5, origin=(10, 20, 0), simplify=0)
>>> m.workspace
Workspace(min=(10.0, 20.0), max=(13.0, 22.0), metres_per_unit=1.0)
>>> Polygon(m.obstacles[0].polygon).bounds   # the top-left half-metre square
(10.0, 21.5, 10.5, 22.0)
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely import affinity
from shapely.geometry import Polygon, box

from ..errors import ScenarioError
from ..scenario import MAX_VERTICES, Obstacle, Robot, Scenario, Workspace
from ..scenario.checks import point, size
from .cells import MAX_CELLS, OCCUPIED, UNKNOWN, blocked, classify
from .polygons import BOUND, cell_union, polygons_of, simplified, tiled

__all__ = ["OccupancyMap", "from_occupancy", "MAX_CELLS"]

@dataclass(frozen=True, eq=False)
class OccupancyMap:
    """A grid imported as polygons: the cells (FREE/OCCUPIED/UNKNOWN, row 0 at the top, as in
    the image), where they are, the obstacles made of them, and what the import did."""
    cells: np.ndarray = field(repr=False)
    resolution: float
    origin: tuple[float, float, float]
    unknown: str
    workspace: Workspace
    obstacles: tuple[Obstacle, ...] = field(repr=False)
    stats: dict = field(default_factory=dict)
    name: str = "map"

    @property
    def blocked(self) -> np.ndarray:
        """The cells the robot may not enter (row 0 at the top)."""
        return blocked(self.cells, self.unknown)

    def cell_corners(self) -> np.ndarray:
        """The world coordinates of the grid's corners: bottom-left, bottom-right, top-right,
        top-left (for drawing the grid image where it lies)."""
        rows, cols = self.cells.shape
        return _to_world(np.array([[0, 0], [cols, 0], [cols, rows], [0, rows]], float),
                         self.resolution, self.origin)

    def scenario(self, start, goal, radius: float = 0.0, name: str | None = None,
                 **robot) -> Scenario:
        """The scenario of a robot going from `start` to `goal` (world coordinates) on this
        map; `robot` takes Robot's other fields (speed, dt, static_margin, ...)."""
        return Scenario(self.workspace, Robot(start, goal, radius, **robot), self.obstacles,
                        name=name or self.name)


def from_occupancy(image, resolution: float, origin=(0.0, 0.0, 0.0), *, negate: bool = False,
                   occupied_thresh: float = 0.65, free_thresh: float = 0.196,
                   mode: str = "trinary", unknown: str = "occupied",
                   simplify: float | None = None, min_area: float = 0.0,
                   tile: float = 0.0, name: str = "map") -> OccupancyMap:
    """Polygons holding every blocked cell of an occupancy grid, in world coordinates.

    `image` is an array of pixels (H x W grey, or H x W x C colour) or a path to an image
    file (PGM, PNG, ...; needs the `maps` extra). Cells are classified as map_server does
    (`bitangent.maps.cells`); unknown cells are obstacles unless `unknown="free"`, and so is
    the part of the workspace box that a turned map (yaw) does not cover.

    `simplify` (metres, default one cell): the polygons are simplified so that each still
    contains all its cells and lies within `simplify` of them (Hausdorff distance), which
    also closes gaps narrower than about 0.8 x `simplify`; 0 keeps the exact cell outlines.
    `min_area` (square metres): holes smaller than it are filled (a safe change), and
    obstacles smaller than it are dropped (specks of sensor noise; the one change that frees
    blocked cells, so it is off by default and the count is in `stats["dropped"]`).
    `tile` (metres, default 0: off): cut the obstacles along a square grid of that size, so
    that PST and VCT, which plan round each obstacle's convex hull (or enclosing circle),
    see walls rather than a building (the pieces cover exactly the same cells).
    """
    t0 = time.perf_counter()
    resolution = size(resolution, "resolution", allow_zero=False)
    origin = _origin(origin)
    tol = resolution if simplify is None else size(simplify, "simplify", allow_zero=True)
    min_area = size(min_area, "min_area", allow_zero=True)
    pixels = _pixels(image)
    cells = classify(pixels, mode, negate, occupied_thresh, free_thresh)
    mask = blocked(cells, unknown)[::-1]  # row 0 at the bottom, as y grows
    exact = cell_union(mask)
    simple, vertex_error = simplified(exact, tol / resolution)
    kept, dropped = _by_area(simple, min_area / resolution ** 2)
    kept = tiled(kept, size(tile, "tile", allow_zero=True) / resolution, resolution)
    world = _in_world(kept, resolution, origin)
    workspace, outside = _workspace(cells.shape, resolution, origin)
    if unknown == "occupied" and outside is not None:
        world = world + [outside] if tile else polygons_of(shapely.union_all(world + [outside]))
    obstacles = _obstacles(world)
    stats = {"cells": int(cells.size), "occupied": int((cells == OCCUPIED).sum()),
             "unknown": int((cells == UNKNOWN).sum()), "exact_polygons": len(exact),
             "exact_vertices": _vertices(exact), "polygons": len(obstacles),
             "vertices": sum(o.n_vertices for o in obstacles),
             "max_error": BOUND * tol if simple is not exact else 0.0,
             "max_vertex_error": vertex_error * resolution, "simplify": tol, "dropped": dropped,
             "seconds": time.perf_counter() - t0}
    return OccupancyMap(cells, resolution, origin, unknown, workspace, tuple(obstacles),
                        stats, name)


def _pixels(image) -> np.ndarray:
    if isinstance(image, np.ndarray):
        if image.size > MAX_CELLS:
            raise ScenarioError(f"{image.shape[0]} x {image.shape[1]} cells exceed the limit "
                                f"of {MAX_CELLS}; use a coarser map", "image")
        return image
    from .images import read_image  # Pillow: the maps extra

    return read_image(image)


def _origin(origin) -> tuple[float, float, float]:
    values = list(origin) if not isinstance(origin, (str, bytes, dict)) else []
    if len(values) == 2:
        values.append(0.0)
    if len(values) != 3:
        raise ScenarioError(f"expected [x, y, yaw], got {origin!r:.60}", "origin")
    x, y = point(values[:2], "origin")
    yaw = values[2]
    if isinstance(yaw, bool) or not isinstance(yaw, (int, float)) or not math.isfinite(yaw):
        raise ScenarioError(f"yaw must be a finite number (radians), got {yaw!r}", "origin[2]")
    return (x, y, float(yaw))


def _affine(resolution: float, origin) -> list[float]:
    """shapely's [a, b, d, e, xoff, yoff]: cell units to world (scale, turn, move)."""
    x, y, yaw = origin
    c, s = resolution * math.cos(yaw), resolution * math.sin(yaw)
    return [c, -s, s, c, x, y]


def _in_world(polygons: list[Polygon], resolution: float, origin) -> list[Polygon]:
    """The polygons moved to world coordinates; rounding may turn a near-touch of a ring with
    itself into a crossing, which `make_valid` splits (moving nothing by more than a
    rounding error)."""
    moved = [affinity.affine_transform(p, _affine(resolution, origin)) for p in polygons]
    if all(p.is_valid for p in moved):
        return moved
    return polygons_of(shapely.union_all(shapely.make_valid(moved)))


def _to_world(xy: np.ndarray, resolution: float, origin) -> np.ndarray:
    a, b, d, e, x, y = _affine(resolution, origin)
    return xy @ np.array([[a, d], [b, e]]) + (x, y)


def _workspace(shape, resolution: float, origin):
    """The box around the turned map, and the part of it the map does not cover (or None)."""
    rows, cols = shape
    corners = _to_world(np.array([[0, 0], [cols, 0], [cols, rows], [0, rows]], float),
                        resolution, origin)
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    workspace = Workspace(tuple(lo), tuple(hi))
    outside = box(*lo, *hi).difference(Polygon(corners))
    return workspace, (outside if outside.area > 1e-9 * (hi - lo).prod() else None)


def _by_area(polygons: list[Polygon], min_area: float) -> tuple[list[Polygon], int]:
    if min_area <= 0:
        return polygons, 0
    kept = [Polygon(p.exterior, [h for h in p.interiors if Polygon(h).area >= min_area])
            for p in polygons if p.area >= min_area]
    return kept, len(polygons) - len(kept)


def _obstacles(polygons: list[Polygon]) -> list[Obstacle]:
    n = sum(len(p.exterior.coords) + sum(len(h.coords) for h in p.interiors)
            for p in polygons)
    if n > MAX_VERTICES:
        raise ScenarioError(f"the map makes {n} polygon vertices, over the limit of "
                            f"{MAX_VERTICES}; simplify more (a larger simplify tolerance) "
                            f"or use a coarser map", "simplify")
    return [Obstacle(f"map-{i}", tuple(p.exterior.coords)[:-1],
                     tuple(tuple(h.coords)[:-1] for h in p.interiors))
            for i, p in enumerate(sorted(polygons, key=lambda p: p.bounds))]


def _vertices(polygons: list[Polygon]) -> int:
    """Vertices as an Obstacle counts them: a ring's closing repeat not counted."""
    return int(sum(shapely.get_num_coordinates(p) - 1 - len(p.interiors) for p in polygons))
