"""Field checks shared by the scenario values: each returns the normalised value or raises a
`ScenarioError` naming the field (`where`) and the offending value."""

from __future__ import annotations

import math

from shapely.geometry import LinearRing, Polygon
from shapely.validation import explain_validity

from ..errors import ScenarioError

__all__ = ["MAX_MAGNITUDE", "is_number", "point", "sequence", "ring", "size", "holes_inside",
           "show"]

MAX_MAGNITUDE = 1e12  # beyond this, squared distances lose all precision (or overflow)

Point = tuple[float, float]


def show(v: float) -> str:
    """A number as JSON would spell it, so that NaN and infinities are named as in the file."""
    if math.isnan(v):
        return "NaN"
    return ("-Infinity" if v < 0 else "Infinity") if math.isinf(v) else repr(v)


def is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) or _is_numpy_number(v)


def _is_numpy_number(v) -> bool:
    kind = getattr(getattr(v, "dtype", None), "kind", None)
    return kind in ("i", "u", "f") and getattr(v, "ndim", 1) == 0


def point(value, where: str) -> Point:
    """[x, y] of two finite numbers within ±MAX_MAGNITUDE, as a tuple of floats."""
    try:
        pair = list(value) if not isinstance(value, (str, bytes, dict)) else None
    except TypeError:
        pair = None
    if pair is None or len(pair) != 2 or not all(map(is_number, pair)):
        shown = list(value) if isinstance(value, tuple) else value  # as a file spells it
        raise ScenarioError(f"expected a point [x, y] of two numbers, got {shown!r:.60}", where)
    x, y = (float(v) for v in pair)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ScenarioError(f"coordinates must be finite, got [{show(x)}, {show(y)}]", where)
    if max(abs(x), abs(y)) > MAX_MAGNITUDE:
        raise ScenarioError(f"coordinates must lie within ±{MAX_MAGNITUDE:g}, "
                            f"got [{x:g}, {y:g}]", where)
    return (x, y)


def sequence(value, where: str, what: str) -> list:
    """The items of a list-like value (a list, tuple or array; not a string or mapping)."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__"):
        raise ScenarioError(f"expected a list of {what}, got {value!r:.60}", where)
    return list(value)


def ring(value, where: str) -> tuple[Point, ...]:
    """A simple polygon ring of non-zero area, counter-clockwise, closing repeat dropped."""
    value = sequence(value, where, "points")
    pts = [point(p, f"{where}[{i}]") for i, p in enumerate(value)]
    while len(pts) > 1 and pts[0] == pts[-1]:
        pts.pop()  # a closing repeat of the first point is common and harmless
    if len(set(pts)) < 3:
        raise ScenarioError(f"needs at least 3 distinct points, got {len(set(pts))}", where)
    if _flat(pts):
        raise ScenarioError("the polygon has zero area (its points are collinear)", where)
    if not LinearRing(pts).is_simple:
        raise ScenarioError("the polygon's edges cross each other (self-intersection)", where)
    area2 = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1]))
    return tuple(pts if area2 > 0 else pts[::-1])


FLATNESS = 1e-12  # a ring thinner than this fraction of its own extent has zero area


def _flat(pts) -> bool:
    """All points on one line, within FLATNESS of the ring's own extent: a test that does not
    change when the ring is moved (the differences of nearby coordinates are exact) or scaled.
    """
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    extent2 = (max(xs) - min(xs)) ** 2 + (max(ys) - min(ys)) ** 2
    o = pts[0]
    return all(abs((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
               <= FLATNESS * extent2 for a, b in zip(pts[1:], pts[2:]))


def size(value, where: str, allow_zero: bool) -> float:
    """A finite, non-negative (or positive) number up to MAX_MAGNITUDE."""
    if not is_number(value):
        raise ScenarioError(f"expected a number, got {value!r:.60}", where)
    v = float(value)
    if not math.isfinite(v) or v < 0 or (v == 0 and not allow_zero) or v > MAX_MAGNITUDE:
        need = "non-negative" if allow_zero else "positive"
        raise ScenarioError(f"must be a finite {need} number up to {MAX_MAGNITUDE:g}, "
                            f"got {show(v)}", where)
    return v


def holes_inside(shell, holes, where: str) -> None:
    """Each hole inside the shell, and no two holes crossing or overlapping."""
    outer = Polygon(shell)
    for k, hole in enumerate(holes):
        if not outer.contains(Polygon(hole)):
            raise ScenarioError("the hole must lie inside the polygon", f"{where}[{k}]")
    whole = Polygon(shell, holes)
    if not whole.is_valid:
        raise ScenarioError(f"the holes overlap or cross each other "
                            f"({explain_validity(whole)})", where)

