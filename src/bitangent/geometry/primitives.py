"""Pure functions on points and convex polygons (spec §4.2, §4.3, §4.5).

Polygons are sequences of (x, y) vertices, counter-clockwise. "Left of a direction d" means
cross(d, v) > 0. Touching a boundary is allowed; only entering an interior counts. The tests
take `eps`, a distance: its default suits shapes of unit size (the doctests, the unit
tests); the planners always pass their scene's tolerance (`extent_tolerance`).

>>> signed_distance((0, 0), (0, 10), (-2, 5))   # a vertical line needs no slope
2.0
>>> segment_enters_convex((0, 0), (10, 0), [(4, -1), (6, -1), (6, 1), (4, 1)])
0.4
>>> segment_enters_convex((0, 1), (10, 1), [(4, -1), (6, -1), (6, 1), (4, 1)]) is None
True
"""

from __future__ import annotations

import math

__all__ = [
    "cross",
    "signed_distance",
    "segment_enters_convex",
    "convex_halfplanes",
    "segment_enters_halfplanes",
    "point_in_convex",
    "swing_angle",
    "angular_tangents",
    "perpendicular_tangents",
    "path_length",
    "REL_EPS",
    "extent_tolerance",
]

REL_EPS = 1e-9  # spec §0: one absolute tolerance per scene, this fraction of its extent


def extent_tolerance(points) -> float:
    """The scene tolerance: REL_EPS times the diagonal of the points' bounding box.

    It depends on the scene's extent only, never on where its origin is.

    >>> extent_tolerance([(5e5, 4.2e6), (5e5 + 3, 4.2e6 + 4)])
    5e-09
    """
    xs = [float(p[0]) for p in points]
    ys = [float(p[1]) for p in points]
    return REL_EPS * math.hypot(max(xs) - min(xs), max(ys) - min(ys))


def cross(ax: float, ay: float, bx: float, by: float) -> float:
    return ax * by - ay * bx


def signed_distance(p, g, v) -> float:
    """Signed distance of v from the line p->g, positive on the left (general form, §4.2)."""
    dx, dy = g[0] - p[0], g[1] - p[1]
    return cross(dx, dy, v[0] - p[0], v[1] - p[1]) / math.hypot(dx, dy)


def convex_halfplanes(polygon) -> tuple[tuple[float, float, float], ...]:
    """Each edge of a CCW convex polygon as (a, b, c): a*x + b*y + c is the signed distance
    inside that edge (unit normal), so the interior is where all are positive."""
    n = len(polygon)
    out = []
    for i in range(n):
        ax, ay = polygon[i]
        bx, by = polygon[(i + 1) % n]
        length = math.hypot(bx - ax, by - ay)
        a, b = -(by - ay) / length, (bx - ax) / length
        out.append((a, b, -(a * ax + b * ay)))
    return tuple(out)


def segment_enters_convex(p, q, polygon, eps: float = 1e-9) -> float | None:
    """First-hit parameter t_in if the open segment p->q meets the polygon's interior, else None.

    Cyrus–Beck clipping against the CCW half-planes; grazing a vertex or running along an edge
    is not entering.
    """
    return segment_enters_halfplanes(p, q, convex_halfplanes(polygon), eps)


def segment_enters_halfplanes(p, q, halfplanes, eps: float = 1e-9) -> float | None:
    """`segment_enters_convex` on precomputed `convex_halfplanes`."""
    dx, dy = q[0] - p[0], q[1] - p[1]
    length = math.hypot(dx, dy)
    if length == 0.0:
        return None
    t_in, t_out = 0.0, 1.0
    for a, b, c in halfplanes:
        num = a * p[0] + b * p[1] + c   # signed distance of p inside this edge
        den = a * dx + b * dy           # its rate along the segment
        if den == 0.0:  # parallel to this edge: inside it throughout, or never
            if num <= eps:
                return None
            continue
        t0 = -num / den
        if den > 0:
            t_in = max(t_in, t0)
        else:
            t_out = min(t_out, t0)
        if t_out - t_in <= eps / length:
            return None
    tm = (t_in + t_out) / 2
    mx, my = p[0] + dx * tm, p[1] + dy * tm
    if any(a * mx + b * my + c <= eps for a, b, c in halfplanes):
        return None
    return t_in


def point_in_convex(v, polygon, eps: float = 1e-9) -> bool:
    """True if v lies inside the CCW convex polygon by more than eps."""
    n = len(polygon)
    for i in range(n):
        ax, ay = polygon[i]
        bx, by = polygon[(i + 1) % n]
        ex, ey = bx - ax, by - ay
        if cross(ex, ey, v[0] - ax, v[1] - ay) <= eps * math.hypot(ex, ey):
            return False
    return True


def swing_angle(p, direction, v) -> float:
    """Signed angle at p from ray `direction` to ray p->v, in (-pi, pi]."""
    wx, wy = v[0] - p[0], v[1] - p[1]
    return math.atan2(cross(direction[0], direction[1], wx, wy),
                      direction[0] * wx + direction[1] * wy)


def angular_tangents(p, direction, polygon, eps_angle: float = 1e-12):
    """(left, right) vertex indices of the supporting lines from p, measured from `direction`.

    Left is the vertex of largest positive angle, right of most negative; ties go to the
    nearer vertex. A side with no vertex strictly on it is None.
    """
    left = right = None
    best_l, best_r = eps_angle, -eps_angle
    dist_l = dist_r = math.inf
    for i, v in enumerate(polygon):
        if v[0] == p[0] and v[1] == p[1]:
            continue
        a = swing_angle(p, direction, v)
        d = math.hypot(v[0] - p[0], v[1] - p[1])
        if a > best_l + eps_angle or (left is not None and abs(a - best_l) <= eps_angle
                                      and d < dist_l):
            left, best_l, dist_l = i, max(a, best_l), d
        if a < best_r - eps_angle or (right is not None and abs(a - best_r) <= eps_angle
                                       and d < dist_r):
            right, best_r, dist_r = i, min(a, best_r), d
    return left, right


def perpendicular_tangents(p, g, polygon, eps: float = 1e-9):
    """The paper's rule: vertices farthest from line p->g on each side (ties to the nearer)."""
    left = right = None
    best_l, best_r = eps, -eps
    for i, v in enumerate(polygon):
        if v[0] == p[0] and v[1] == p[1]:
            continue
        s = signed_distance(p, g, v)
        near = math.dist(p, v)
        if s > best_l + eps or (left is not None and abs(s - best_l) <= eps
                                and near < math.dist(p, polygon[left])):
            left, best_l = i, max(s, best_l)
        if s < best_r - eps or (right is not None and abs(s - best_r) <= eps
                                and near < math.dist(p, polygon[right])):
            right, best_r = i, min(s, best_r)
    return left, right


def path_length(path) -> float:
    return sum((math.dist(a, b) for a, b in zip(path, path[1:])), 0.0)
