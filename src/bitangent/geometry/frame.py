"""A local frame for a scene far from the origin: the point to subtract before computing.

A 10 m map at UTM northing 4.2e6 has coordinates whose last bit is about 1e-9 m, so every
product and GEOS offset computed on them is a million times coarser than on the same map at
0. Subtracting a reference point near the map first makes the two the same computation.

The reference is chosen so that the subtraction itself is exact for every point that can
matter: by Sterbenz's lemma `x - o` is exact when `o / 2 <= x <= 2 * o`, which holds across
the box (grown by half its width, the farthest an obstacle that can touch the robot's centre
lies) once the box is at least twice its width away from 0. A box nearer 0 keeps 0: its
coordinates are already as small as its extent, and subtracting a point of the same size
would only round the coordinates of points near 0.

>>> local_origin((500000.0, 4200000.0), (500010.0, 4200010.0))
(500000.0, 4200000.0)
>>> local_origin((-3.0, -1e6), (23.0, -1e6 + 20))
(0.0, -999980.0)
"""

from __future__ import annotations

__all__ = ["local_origin", "shifted"]

Point = tuple[float, float]


def _axis_origin(lo: float, hi: float) -> float:
    width = hi - lo
    if lo >= 2 * width:
        return lo
    if hi <= -2 * width:
        return hi
    return 0.0


def local_origin(lo: Point, hi: Point) -> Point:
    """The point to subtract from the coordinates of the box lo-hi (0 on an axis that needs
    no shift)."""
    return (_axis_origin(float(lo[0]), float(hi[0])), _axis_origin(float(lo[1]), float(hi[1])))


def shifted(points, by: Point) -> tuple[Point, ...]:
    """Every point plus `by`, as a tuple of float pairs."""
    bx, by_ = by
    return tuple((float(x) + bx, float(y) + by_) for x, y in points)
