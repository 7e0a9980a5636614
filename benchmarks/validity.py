"""Independent check that a planned path is collision free.

Shared by every peer and by the project's own planners, so it deliberately uses
nothing but shapely: a bug in a planner's geometry cannot hide itself here.

Touching an obstacle boundary is allowed (shortest paths wrap around obstacle
vertices and run along edges).  Entering the interior is not.  Exact predicates
would flag a path that grazes a vertex because of round-off, so each polygon is
eroded by a tiny distance ``tol`` (default ``1e-7`` times the box diagonal) and
the path must not meet the eroded polygons.  Likewise the box is grown by
``tol`` before testing containment.
"""

from __future__ import annotations

import math

import shapely
from shapely.geometry import LineString, Point, Polygon, box as shapely_box
from shapely.ops import unary_union

RELATIVE_TOL = 1e-7


def default_tol(box) -> float:
    """Erosion distance that scales with the workspace size."""
    xmin, ymin, xmax, ymax = box
    return RELATIVE_TOL * math.hypot(xmax - xmin, ymax - ymin)


def path_is_valid(path, box, holes, tol: float | None = None) -> bool:
    """True if the polyline stays in the box and avoids every polygon's interior."""
    return not path_violations(path, box, holes, tol)


def path_violations(path, box, holes, tol: float | None = None) -> list[str]:
    """Human-readable reasons why ``path`` is invalid; empty if it is valid."""
    if tol is None:
        tol = default_tol(box)
    points = [tuple(map(float, p)) for p in path]
    if not points:
        return ["empty path"]
    line = LineString(points) if len(points) > 1 else Point(points[0])
    problems = []
    if not shapely_box(*box).buffer(tol, join_style="mitre").covers(line):
        problems.append("path leaves the box")
    for index, eroded in enumerate(_eroded_polygons(holes, tol)):
        if eroded.intersects(line):
            problems.append(f"path enters the interior of polygon {index}")
    return problems


def eroded_obstacle_union(holes, tol: float):
    """Union of the polygons shrunk by ``tol``, prepared for fast repeated tests.

    Used by the sampling-based peers (OMPL) as their collision model, so they and
    this checker agree on what "inside" means.
    """
    union = unary_union(_eroded_polygons(holes, tol))
    shapely.prepare(union)
    return union


def _eroded_polygons(holes, tol: float) -> list:
    eroded = []
    for hole in holes:
        shrunk = Polygon(hole).buffer(-tol, join_style="mitre")
        if not shrunk.is_empty:  # a sliver thinner than 2*tol has no interior to enter
            eroded.append(shrunk)
    return eroded


def polyline_length(path) -> float:
    """Euclidean length of a polyline (inf for an empty path)."""
    if not path:
        return math.inf
    return sum(math.dist(a, b) for a, b in zip(path[:-1], path[1:]))
