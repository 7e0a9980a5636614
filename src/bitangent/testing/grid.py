"""A path against the raw grid: does it enter a blocked cell, or come closer to one than the
robot's radius? Judged cell by cell with shapely, on cell squares placed here (not by
`bitangent.maps`, which this checks), as ROS places them: row 0 at the top, `origin` =
(x, y, yaw) the bottom-left corner, yaw turning about it.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import LineString, Point

__all__ = ["grid_violations", "cell_squares"]


def cell_squares(blocked, resolution: float, origin=(0.0, 0.0, 0.0)) -> np.ndarray:
    """The world squares (shapely polygons) of the True cells of `blocked` (row 0 at the top)."""
    blocked = np.asarray(blocked, bool)
    rows, cols = np.nonzero(blocked)
    y0 = blocked.shape[0] - 1 - rows  # cells counted from the bottom
    corners = np.stack([np.column_stack([cols + dx, y0 + dy])
                        for dx, dy in ((0, 0), (1, 0), (1, 1), (0, 1))], axis=1) * resolution
    x, y, yaw = (*origin, 0.0)[:3] if len(origin) == 2 else origin
    turn = np.array([[math.cos(yaw), math.sin(yaw)], [-math.sin(yaw), math.cos(yaw)]])
    return shapely.polygons(corners @ turn + (x, y))


def grid_violations(path, blocked, resolution: float, origin=(0.0, 0.0, 0.0),
                    radius: float = 0.0, tol: float | None = None) -> list[str]:
    """Why the disc of `radius` following `path` touches a blocked cell more than `tol`
    allows (default 1e-7 of the grid's diagonal); empty if it does not."""
    squares = cell_squares(blocked, resolution, origin)
    if tol is None:
        tol = 1e-7 * resolution * math.hypot(*np.shape(blocked))
    line = LineString(path) if len(path) > 1 else Point(path[0])
    inner = shapely.buffer(squares, -tol, join_style="mitre")  # grazing a cell is allowed
    reach = max(radius - 2 * tol, 0.0)
    hit = shapely.STRtree(inner).query(line, predicate="dwithin", distance=reach) \
        if reach > 0 else shapely.STRtree(inner).query(line, predicate="intersects")
    rows, cols = np.nonzero(np.asarray(blocked, bool))
    return [f"path comes within {shapely.distance(line, squares[i]):.3g} of the blocked "
            f"cell (row {rows[i]}, column {cols[i]}); the radius is {radius:g}"
            for i in sorted(hit)[:5]]
