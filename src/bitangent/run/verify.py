"""Verifying a planned path against the static world: the exact smallest gap between the
robot's disc along the path and the raw obstacles (holes included) or the workspace border.

This is the run's own verdict, reported as `min_static_clearance` and folded into
`collided`; the tests judge it with an oracle of their own (`bitangent.testing`). It is
measured in the scene's local frame (`geometry.local_origin`), so that a map far from the
origin is judged as precisely as one at it.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon

from ..models import BORDER  # the one name for the border, in every output
from ..geometry import local_origin
from ..scenario import Scenario

__all__ = ["StaticClearance", "static_clearance"]


class StaticClearance(NamedTuple):
    """Smallest gap (negative: overlap depth) and what it is to: an obstacle id or BORDER."""
    gap: float
    to: str


def static_clearance(scenario: Scenario, path) -> StaticClearance:
    """Exact smallest gap between the robot's disc along the polyline and the static world
    (the box is convex, so its gap is least at a vertex)."""
    radius, ws = scenario.robot.radius, scenario.workspace
    xy = np.asarray(path, dtype=float).reshape(-1, 2)
    border = min((xy[:, 0] - ws.min[0]).min(), (ws.max[0] - xy[:, 0]).min(),
                 (xy[:, 1] - ws.min[1]).min(), (ws.max[1] - xy[:, 1]).min())
    best = StaticClearance(float(border) - radius, BORDER)
    if scenario.obstacles:
        origin = np.array(local_origin(ws.min, ws.max))
        local = xy - origin
        line = LineString(local) if len(local) > 1 else Point(local[0])
        polygons = [_polygon_from(o, origin) for o in scenario.obstacles]
        gaps = shapely.distance(line, polygons)
        k = int(np.argmin(gaps))
        if gaps[k] == 0 and line.relate_pattern(polygons[k], "T********"):
            gaps[k] = -_depth(line.intersection(polygons[k]), polygons[k])  # through it
        best = min(best, StaticClearance(float(gaps[k]) - radius, scenario.obstacles[k].id))
    return best


def _polygon_from(obstacle, origin: np.ndarray) -> Polygon:
    shape = Polygon(obstacle.polygon, obstacle.holes)
    return shapely.transform(shape, lambda c: c - origin) if origin.any() else shape


def _depth(inside, polygon) -> float:
    """How deep the part of the path inside a polygon goes (sampled; only reported when the
    path crosses an obstacle, which is a collision whatever the depth)."""
    pts = [inside.interpolate(f, normalized=True) for f in np.linspace(0, 1, 65)]
    return max(polygon.exterior.distance(p) for p in pts)
