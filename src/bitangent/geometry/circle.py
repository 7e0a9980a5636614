"""Minimum enclosing circle by Welzl's randomized incremental method (spec §3.4).

>>> c = min_enclosing_circle([(0, 0), (4, 0), (0, 3)])
>>> [round(v, 9) for v in (c.x, c.y, c.r)]
[2.0, 1.5, 2.5]
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..errors import GeometryError

__all__ = ["Circle", "min_enclosing_circle"]


class Circle(NamedTuple):
    x: float
    y: float
    r: float

    def contains(self, p, eps: float = 0.0) -> bool:
        return math.hypot(p[0] - self.x, p[1] - self.y) <= self.r + eps


def _diameter_circle(a, b) -> Circle:
    return Circle((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, math.dist(a, b) / 2)


def _circumcircle(a, b, c) -> Circle:
    bx, by = b[0] - a[0], b[1] - a[1]
    cx, cy = c[0] - a[0], c[1] - a[1]
    d = 2 * (bx * cy - by * cx)
    scale = max(abs(bx), abs(by), abs(cx), abs(cy), 1e-300)
    if abs(d) <= 1e-12 * scale * scale:
        # (nearly) collinear: the farthest pair's diameter circle encloses all three
        return max((_diameter_circle(p, q) for p, q in ((a, b), (a, c), (b, c))),
                   key=lambda k: k.r)
    ux = (cy * (bx * bx + by * by) - by * (cx * cx + cy * cy)) / d
    uy = (bx * (cx * cx + cy * cy) - cx * (bx * bx + by * by)) / d
    return Circle(a[0] + ux, a[1] + uy, math.hypot(ux, uy))


def _local(points) -> tuple[list[tuple[float, float]], tuple[float, float], float]:
    """(points less their box's low corner, that corner, the box's diagonal): the circle is
    computed where the coordinates are as small as the points' spread, wherever they lie."""
    xy = np.asarray(points, dtype=float).reshape(-1, 2)
    if not len(xy):
        raise GeometryError("min_enclosing_circle needs at least one point")
    lo = xy.min(axis=0)
    local = xy - lo
    return [tuple(p) for p in local.tolist()], (float(lo[0]), float(lo[1])), \
        float(np.hypot(*local.max(axis=0)))


def min_enclosing_circle(points, rng: np.random.Generator | None = None,
                         eps: float | None = None) -> Circle:
    """The smallest circle containing every point; unique, so `rng` affects only speed.

    `eps` (default 1e-12 of the points' spread) is how far outside a circle a point may lie
    and still count as inside it.
    """
    pts, (ox, oy), spread = _local(points)
    rng = rng if rng is not None else np.random.default_rng(0)
    pts = [pts[i] for i in rng.permutation(len(pts))]
    c = _welzl(pts, 1e-12 * spread if eps is None else eps)
    return Circle(c.x + ox, c.y + oy, c.r)


def _welzl(pts, eps: float) -> Circle:
    circle = Circle(pts[0][0], pts[0][1], 0.0)
    for i in range(1, len(pts)):
        if circle.contains(pts[i], eps):
            continue
        circle = Circle(pts[i][0], pts[i][1], 0.0)
        for j in range(i):
            if circle.contains(pts[j], eps):
                continue
            circle = _diameter_circle(pts[i], pts[j])
            for k in range(j):
                if not circle.contains(pts[k], eps):
                    circle = _circumcircle(pts[i], pts[j], pts[k])
    return circle

