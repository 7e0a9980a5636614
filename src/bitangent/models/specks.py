"""Obstacles smaller than the scene tolerance, planned as a square of the tolerance's size.

A polygon is accepted whatever its size (its zero-area test is relative to its own extent),
so a map may hold a speck a billion times smaller than the robot. Grown by the robot's radius
it is numerically a point, and offsetting it strains GEOS; in its place the planners use the
square of side twice the tolerance around it, which contains it and is no bigger than the
tolerance the path is judged by.

>>> from bitangent.scenario import Scenario
>>> s = Scenario.from_dict({"workspace": {"min": [0, 0], "max": [10, 10]},
...                         "robot": {"start": [1, 1], "goal": [9, 9], "radius": 0.3},
...                         "obstacles": [{"polygon": [[1e-20, 0], [2e-20, 0], [1e-20, 1e-20]]}]})
>>> [f"{x:.4g}" for x in without_specks(s).obstacles[0].polygon[2]]   # tolerance 1.414e-08
['1.414e-08', '1.414e-08']
"""

from __future__ import annotations

import math
from dataclasses import replace

from ..scenario import Obstacle, Scenario

__all__ = ["without_specks"]


def _box(polygon) -> tuple[float, float, float, float]:
    xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
    return min(xs), min(ys), max(xs), max(ys)


def _stand_in(obstacle: Obstacle, tol: float) -> Obstacle:
    x0, y0, x1, y1 = _box(obstacle.polygon)
    if (x1 - x0) ** 2 + (y1 - y0) ** 2 >= tol * tol:
        return obstacle
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    h = max(tol, 8 * math.ulp(max(abs(cx), abs(cy))))  # four distinct corners however far out
    return Obstacle(obstacle.id, ((cx - h, cy - h), (cx + h, cy - h), (cx + h, cy + h),
                                  (cx - h, cy + h)))


def without_specks(scenario: Scenario) -> Scenario:
    """`scenario` with each obstacle smaller than its tolerance replaced by a square of
    side twice the tolerance around it (the same scenario if there is none)."""
    tol = scenario.tolerance
    obstacles = tuple(_stand_in(o, tol) for o in scenario.obstacles)
    if all(a is b for a, b in zip(obstacles, scenario.obstacles)):
        return scenario
    return replace(scenario, obstacles=obstacles)
