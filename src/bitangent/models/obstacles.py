"""Obstacle preprocessing (spec §3): hull, inflation by the robot radius, enclosing circles.

>>> from bitangent import Obstacle
>>> rec = prepare_obstacle(Obstacle("sq", ((0, 0), (2, 0), (2, 2), (0, 2))), clearance=1.0)
>>> round(rec.vct_circle.r, 6)
2.414214
>>> len(rec.hull), len(rec.inflated)   # the mitre corners are cut by VCT's 64-gon
(4, 20)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from shapely.geometry import Polygon as ShapelyPolygon

from ..geometry import Circle, chan_hull, min_enclosing_circle, monotone_chain
from ..scenario import Obstacle

__all__ = ["ObstacleRecord", "prepare_obstacle", "inflate_convex", "regular_ngon",
           "mitre_offset", "HULL_MODELS"]

MITRE_LIMIT = 2.0
# PST's inflated hull: cut by the 64-gon around the grown enclosing circle (the default), or
# the spec's plain mitre offset (§3.3), whose corners may poke out of VCT's circle
HULL_MODELS = ("hull_cut", "hull")

Polygon = tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class ObstacleRecord:
    id: str
    raw: Polygon
    hull: Polygon
    inflated: Polygon          # the convex polygon PST plans on
    mec_raw: Circle
    mec_inflated: Circle       # PST's broad-phase circle
    vct_circle: Circle         # (c, rho + clearance), the circle VCT plans around


def _as_tuple(points) -> Polygon:
    return tuple((float(x), float(y)) for x, y in points)


def mitre_offset(shape: ShapelyPolygon, distance: float):
    """The mitre offset (limit `MITRE_LIMIT`) of a shapely polygon by `distance` > 0.

    GEOS fails on distances below the coordinates' precision (a radius of 1e-16 m, say): it
    returns an empty polygon, or drops the holes. Below 1e-12 of the coordinates' magnitude
    the polygon is its own offset, far within every tolerance.
    """
    if distance <= 1e-12 * max(map(abs, shape.bounds)):
        return shape
    return shape.buffer(distance, join_style="mitre", mitre_limit=MITRE_LIMIT)


def inflate_convex(hull: Polygon, distance: float, clip: Circle | None = None) -> Polygon:
    """Mitre offset of a CCW convex polygon (shapely), CCW from the lexicographic minimum.

    With `clip`, the offset is cut by the regular 64-gon around that circle. The grown
    enclosing circle contains the exact offset (hull plus disc) too, so the cut stays
    conservative; it removes the mitre spikes that would otherwise poke out of VCT's circle,
    so PST's obstacle model lies inside VCT's, as the paper's comparison presumes.
    """
    if distance <= 0:
        return hull
    grown = mitre_offset(ShapelyPolygon(hull), distance)
    if clip is not None:
        grown = grown.intersection(ShapelyPolygon(regular_ngon(clip, 64)))
    return _as_tuple(monotone_chain(np.asarray(grown.exterior.coords)[:-1]))


def regular_ngon(circle: Circle, sides: int) -> Polygon:
    """The regular n-gon whose inscribed circle is `circle`; first vertex at angle 0."""
    big = circle.r / math.cos(math.pi / sides)
    return tuple((circle.x + big * math.cos(2 * math.pi * k / sides),
                  circle.y + big * math.sin(2 * math.pi * k / sides)) for k in range(sides))


def prepare_obstacle(obstacle: Obstacle, clearance: float,
                     rng: np.random.Generator | None = None,
                     model: str = "hull_cut") -> ObstacleRecord:
    """Everything the tangent planners need of one obstacle; `clearance` is the robot's,
    `model` one of HULL_MODELS (whether the mitre offset is cut by VCT's 64-gon).

    >>> sq = Obstacle("sq", ((0, 0), (2, 0), (2, 2), (0, 2)))
    >>> len(prepare_obstacle(sq, clearance=1.0, model="hull").inflated)  # the spec's mitre
    4
    """
    if model not in HULL_MODELS:
        raise ValueError(f"model {model!r}: expected one of {', '.join(HULL_MODELS)}")
    hull = _as_tuple(chan_hull(obstacle.polygon))
    mec_raw = min_enclosing_circle(hull, rng)
    vct_circle = Circle(mec_raw.x, mec_raw.y, mec_raw.r + clearance)
    inflated = inflate_convex(hull, clearance,
                              clip=vct_circle if model == "hull_cut" else None)
    return ObstacleRecord(
        id=obstacle.id,
        raw=obstacle.polygon,
        hull=hull,
        inflated=inflated,
        mec_raw=mec_raw,
        mec_inflated=min_enclosing_circle(inflated, rng) if clearance > 0 else mec_raw,
        vct_circle=vct_circle,
    )
