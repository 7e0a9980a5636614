"""The collision oracle: is a path clear of the raw obstacles and inside the box?

One tolerance, a distance: `tol`, by default `RELATIVE_TOL` times the box's diagonal. A path
may touch an obstacle or a wall (shortest paths wrap round vertices and run along edges), but
not go deeper than `tol` into an obstacle or further than `tol` outside the box, and a disc of
`radius` keeps at least `radius - tol` from every obstacle. Obstacles are the raw polygons,
holes included (a hole is free space), never a planner's inflated model; touching or
overlapping obstacles count as their union, so a path along an edge two of them share is
inside.

Shares no code with the planners: standard library, numpy and shapely only.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon

__all__ = ["RELATIVE_TOL", "path_violations", "assert_collision_free", "obstacle_core",
           "obstacle_polygons", "raw_union", "polyline_length"]

RELATIVE_TOL = 1e-7  # the oracle's tolerance, relative to the box diagonal


def path_violations(path, box, obstacles, radius: float = 0.0,
                    tol: float | None = None) -> list[str]:
    """Why `path` is not collision free for a disc of `radius`; empty if it is.

    `box` is `(xmin, ymin, xmax, ymax)`; each obstacle is a shapely `Polygon` (with holes) or
    a sequence of `(x, y)` vertices. A one-point path is judged as a point.

    >>> square = [(4, -1), (6, -1), (6, 1), (4, 1)]
    >>> path_violations([(0, 0), (4, 1), (6, 1), (10, 0)], (0, -5, 10, 5), [square])
    []
    >>> path_violations([(0, 0), (11, 0)], (0, -5, 10, 5), [square])
    ['path leaves the box by 1 at vertex 1', 'path enters obstacle 0']
    """
    points = np.asarray(path, dtype=float)
    if points.size == 0:
        return ["empty path"]
    if points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"a path is a sequence of (x, y) points, got shape {points.shape}")
    if not np.isfinite(points).all():
        return ["path has a non-finite coordinate"]
    xmin, ymin, xmax, ymax = map(float, box)
    if tol is None:
        tol = RELATIVE_TOL * math.hypot(xmax - xmin, ymax - ymin)
    # Why relative to the box's corner: shapely then sees the same small numbers wherever the
    # scene sits (UTM metres, say), so the verdict cannot depend on the origin; the
    # difference of two nearby floats is exact, so nothing is lost.
    origin = np.array([xmin, ymin])
    local = points - origin
    polygons = [shapely.transform(_polygon(o), lambda xy: xy - origin) for o in obstacles]
    line = LineString(local) if len(local) > 1 else Point(local[0])
    return (_outside_box(local, (xmax - xmin, ymax - ymin), radius, tol)
            + _obstacle_problems(line, polygons, radius, tol))


def assert_collision_free(path, scenario, radius: float | None = None) -> None:
    """The path keeps `radius` (default: the robot's) from every raw obstacle and the walls.

    Raises AssertionError naming every violation and the path.
    """
    r = scenario.robot.radius if radius is None else radius
    assert len(path) >= 2, f"path too short: {path}"
    ws = scenario.workspace
    problems = path_violations(path, (*ws.min, *ws.max), obstacle_polygons(scenario), r)
    assert not problems, f"{'; '.join(problems)}: {path}"


def obstacle_core(polygons, tol: float):
    """The points deeper than `tol` inside the union of `polygons`, prepared for many tests.

    What the oracle counts as inside; sampling-based peers use it as their collision model so
    that they and the oracle agree.
    """
    shapes = [_polygon(p) for p in polygons]
    core = shapely.union_all(shapes).buffer(-tol) if shapes else Polygon()
    shapely.prepare(core)
    return core


def obstacle_polygons(scenario) -> list[Polygon]:
    """The scenario's raw static obstacles as shapely polygons, holes included."""
    return [Polygon(o.polygon, o.holes) for o in scenario.obstacles]


def raw_union(scenario):
    """The union of the scenario's raw static obstacles (empty if it has none)."""
    shapes = obstacle_polygons(scenario)
    return shapely.union_all(shapes) if shapes else Polygon()


def polyline_length(path) -> float:
    """Euclidean length of a polyline (inf for an empty path).

    >>> polyline_length([(0, 0), (3, 4), (3, 5)])
    6.0
    """
    if len(path) == 0:
        return math.inf
    return sum(math.dist(a, b) for a, b in zip(path[:-1], path[1:]))


def _polygon(obstacle) -> Polygon:
    return obstacle if isinstance(obstacle, Polygon) else Polygon(obstacle)


def _outside_box(points, size, radius, tol) -> list[str]:
    """The room is the box shrunk by `radius`; it is convex, so a polyline strays furthest
    from it at a vertex."""
    lo, hi = np.array([radius, radius]), np.asarray(size) - radius
    gap = np.maximum(np.maximum(lo - points, points - hi), 0.0)
    distance = np.hypot(gap[:, 0], gap[:, 1])
    worst = int(np.argmax(distance))
    if distance[worst] <= tol:
        return []
    room = f"the box shrunk by {radius:g}" if radius else "the box"
    return [f"path leaves {room} by {distance[worst]:.6g} at vertex {worst}"]


def _obstacle_problems(line, polygons, radius, tol) -> list[str]:
    if not polygons:
        return []
    shapes = np.array(polygons, dtype=object)
    problems = []
    if radius > 0:
        distance = shapely.distance(shapes, line)
        problems += [f"path comes within {distance[i]:.6g} of obstacle {i} (radius {radius:g})"
                     for i in np.flatnonzero(distance < radius - tol)]
    if obstacle_core(polygons, tol).intersects(line):
        entered = np.flatnonzero(shapely.intersects(shapely.buffer(shapes, -tol), line))
        problems += [f"path enters obstacle {i}" for i in entered] or [
            "path enters the union of touching obstacles (along an edge they share)"]
    return problems
