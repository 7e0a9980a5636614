"""VCT with exact arcs (spec §5.4): the n-gon path's wraps redone on the circles themselves.

The tree runs on the n-gons as before; its taut path names, in order, the circles it wraps
and the side it wraps each on (left turns: the circle on the left). Those fix the exact path
of the same homotopy: point-to-circle and circle-to-circle tangents (signed radii: external
tangents for the same side, internal ones for opposite sides), joined by arcs on the
circles. Its length is exact; the path handed on is that path with each arc replaced by
its circumscribed polyline (pieces of at most `ARC_STEP` rad), which lies outside the circle,
so it stays as safe as the arc. Where the exact path would enter another circle or leave the
workspace, or a wrap is not one-sided, the n-gon path is kept and says why.

Over a unit circle from (-2, 0) to (2, 0): two tangents of length sqrt(3) and an arc of
pi/3 between them.

>>> from bitangent.geometry import Circle
>>> corner = (0.0, 1 / math.cos(math.pi / 16))  # the top corner of the circle's 16-gon
>>> exact = exact_arc_path([(-2, 0), corner, (2, 0)], [Circle(0, 0, 1)], sides=16)
>>> round(exact.length, 12) == round(2 * math.sqrt(3) + math.pi / 3, 12), exact.arcs[0][:2]
(True, (0, -1))
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..geometry import path_length

__all__ = ["ArcPath", "exact_arc_path", "wraps_of", "with_exact_arcs", "ARC_STEP"]

ARC_STEP = math.radians(1.0)  # the polyline is within tan(x)/x - 1 < 2.6e-5 of each arc


@dataclass(frozen=True)
class ArcPath:
    length: float          # exact: tangent segments plus R * swept angle
    polyline: tuple        # the same path, arcs as circumscribed polylines
    arcs: tuple            # (circle index, side, swept angle) per wrap
    segments: tuple        # the tangent segments ((x, y), (x, y))


def wraps_of(path, circles, sides: int, tol: float):
    """[(circle index, side)] for the path's inner vertices, consecutive ones on the same
    circle merged; side +1: the circle on the path's left (it turns left round it). A vertex
    where the path turns away from its circle is passed, not wrapped (the tree's path is not
    always taut there). None if a vertex is on no circle's n-gon corner or a wrap turns both
    ways."""
    wraps = []
    for a, v, b in zip(path, path[1:], path[2:]):
        i = _owner(v, circles, sides, tol)
        if i is None:
            return None
        turn = (v[0] - a[0]) * (b[1] - v[1]) - (v[1] - a[1]) * (b[0] - v[0])
        c = circles[i]
        left = (v[0] - a[0]) * (c.y - a[1]) - (v[1] - a[1]) * (c.x - a[0])
        if turn * left <= 0:
            continue
        side = 1 if turn > 0 else -1
        if wraps and wraps[-1][0] == i:
            if wraps[-1][1] != side:
                return None
            continue
        wraps.append((i, side))
    return wraps


def _owner(v, circles, sides: int, tol: float):
    """The circle whose n-gon has v as a corner: v lies outside it by the n-gon's excess
    r (1 / cos(pi / sides) - 1), the nearest such circle where n-gons overlap."""
    stretch = 1 / math.cos(math.pi / sides)
    best, best_miss = None, math.inf
    for i, c in enumerate(circles):
        miss = abs(math.hypot(v[0] - c.x, v[1] - c.y) - c.r * stretch)
        if miss < best_miss:
            best, best_miss = i, miss
    return best if best is not None and best_miss <= 1e-6 * circles[best].r + tol else None


def _tangent(c1, s1: int, c2, s2: int):
    """Contact points of the line leaving circle 1 (side s1) for circle 2 (side s2); a point
    is a circle of radius 0. None if that tangent does not exist (overlap)."""
    dx, dy = c2[0] - c1[0], c2[1] - c1[1]
    d = math.hypot(dx, dy)
    a = s2 * c2[2] - s1 * c1[2]  # the left normal n satisfies n . (c2 - c1) = a
    if d == 0 or abs(a) > d:
        return None
    phi = math.acos(a / d)
    ux, uy = dx / d, dy / d
    nx, ny = ux * math.cos(phi) - uy * math.sin(phi), ux * math.sin(phi) + uy * math.cos(phi)
    return ((c1[0] - s1 * c1[2] * nx, c1[1] - s1 * c1[2] * ny),
            (c2[0] - s2 * c2[2] * nx, c2[1] - s2 * c2[2] * ny))


def _sweep(c, side: int, p, q) -> float:
    """The angle from p to q round c, in the wrap's direction (left: counter-clockwise)."""
    a = math.atan2(p[1] - c[1], p[0] - c[0])
    b = math.atan2(q[1] - c[1], q[0] - c[0])
    return ((b - a) if side > 0 else (a - b)) % (2 * math.pi)


def _outer_polyline(c, side: int, p, sweep: float):
    """The arc's circumscribed polyline from p (on the circle), `sweep` rad in the wrap's
    direction: the corners where tangents at equal steps meet, then the arc's end."""
    k = max(1, math.ceil(sweep / ARC_STEP))
    step, a0 = sweep / k, math.atan2(p[1] - c[1], p[0] - c[0])
    far = c[2] / math.cos(step / 2)
    out = [(c[0] + far * math.cos(a0 + side * (j + 0.5) * step),
            c[1] + far * math.sin(a0 + side * (j + 0.5) * step)) for j in range(k)]
    end = a0 + side * sweep
    return out + [(c[0] + c[2] * math.cos(end), c[1] + c[2] * math.sin(end))]


def exact_arc_path(path, circles, sides: int = 64, tol: float = 1e-9) -> ArcPath | None:
    """The taut tangent-and-arc path in the homotopy of `path` among `circles` (the grown
    circles its n-gons circumscribe), or None if it cannot be had: a vertex on no n-gon
    corner, a tangent that does not exist, no settling within the step budget.

    The tree's path is not always taut, so its wraps are a first guess, relaxed until every
    leg is clear: a wrap whose arc would run backwards (the line clears the circle inside
    the n-gon) is dropped; a circle a leg cuts is wrapped on the side its centre lies."""
    path = [tuple(map(float, p)) for p in path]
    wraps = wraps_of(path, circles, sides, tol)
    for _ in range(4 * len(circles) + 4 if wraps is not None else 0):
        nodes = ([((*path[0], 0.0), 1)]
                 + [((circles[i].x, circles[i].y, circles[i].r), s) for i, s in wraps]
                 + [((*path[-1], 0.0), 1)])
        legs = [_tangent(c1, s1, c2, s2) for (c1, s1), (c2, s2) in zip(nodes, nodes[1:])]
        if None in legs:
            return None
        sweeps = [_sweep(c, side, legs[k][1], legs[k + 1][0])
                  for k, (c, side) in enumerate(nodes[1:-1])]
        backwards = [k for k, a in enumerate(sweeps) if a > math.pi + 1e-12]
        if backwards:
            del wraps[backwards[0]]
            continue
        cut = _first_cut(legs, circles, tol)
        if cut is None:
            return _assembled(path, nodes, legs, sweeps, wraps)
        wraps.insert(*cut)
    return None


def _first_cut(legs, circles, tol: float):
    """(leg index, (circle, side)) of the first leg that enters a circle, the one it enters
    deepest; None if every leg is clear."""
    for k, (p, q) in enumerate(legs):
        dx, dy = q[0] - p[0], q[1] - p[1]
        ll = dx * dx + dy * dy or 1e-300
        worst = None
        for i, c in enumerate(circles):
            t = min(1.0, max(0.0, ((c.x - p[0]) * dx + (c.y - p[1]) * dy) / ll))
            depth = c.r - math.hypot(p[0] + t * dx - c.x, p[1] + t * dy - c.y)
            if depth > max(tol, 1e-9 * c.r) and (worst is None or depth > worst[0]):
                side = 1 if dx * (c.y - p[1]) - dy * (c.x - p[0]) > 0 else -1
                worst = (depth, i, side)
        if worst is not None:
            return k, (worst[1], worst[2])
    return None


def _assembled(path, nodes, legs, sweeps, wraps) -> ArcPath:
    polyline, length = [path[0]], sum(math.dist(p, q) for p, q in legs)
    for k, sweep in enumerate(sweeps):
        (c, side), arrive, leave = nodes[k + 1], legs[k][1], legs[k + 1][0]
        length += c[2] * sweep
        corners = _outer_polyline(c, side, arrive, sweep)[:-1] if sweep > 1e-12 else []
        polyline += [arrive, *corners, leave]
    polyline.append(path[-1])
    polyline = [p for k, p in enumerate(polyline) if k == 0 or p != polyline[k - 1]]
    arcs = tuple((i, side, sweep) for (i, side), sweep in zip(wraps, sweeps))
    return ArcPath(length, tuple(polyline), arcs, tuple(legs))


def with_exact_arcs(path, circles, tmap, sides: int, origin=(0.0, 0.0)):
    """(path, info) for VCT with arcs=exact: the exact path's polyline and its exact length,
    or the n-gon path kept, with the reason, where the exact one cannot be had. The path is
    in the planner's local frame; the legs and circles in `info` are moved by `origin` to
    the scene's."""
    info, (ox, oy) = {"ngon_length": path_length(path)}, origin
    exact = exact_arc_path(path, circles, sides, tmap.eps)
    why = ("the wraps cannot be read off the n-gon path" if exact is None
           else _leaves_free_space(exact.polyline, circles, tmap.box, tmap.eps))
    if not why and exact.length > info["ngon_length"] + tmap.eps:  # never seen; a guard
        why = "the exact path is longer than the n-gon path: the wraps were misread"
    if why:
        return path, {**info, "arcs": "polygon", "arc_length": None, "arcs_kept_polygon": why}
    return list(exact.polyline), {
        **info, "arcs": "exact", "arc_length": exact.length,
        "arc_wraps": [list(a) for a in exact.arcs],  # (circle index, side, swept angle)
        "arc_circles": [[circles[i].x + ox, circles[i].y + oy, circles[i].r]
                        for i, _, _ in exact.arcs],
        "arc_legs": [[[x + ox, y + oy] for x, y in leg] for leg in exact.segments]}


def _leaves_free_space(polyline, circles, box, eps: float) -> str | None:
    """Why the polyline is not clear of every circle and inside the box, or None."""
    pts = np.asarray(polyline, dtype=float)
    if (pts.min(axis=0) < np.array(box[:2]) - eps).any() or \
            (pts.max(axis=0) > np.array(box[2:]) + eps).any():
        return "the exact path leaves the workspace"
    a, d = pts[:-1], np.diff(pts, axis=0)
    ll = np.maximum((d * d).sum(axis=1), 1e-300)
    for i, c in enumerate(circles):
        t = np.clip(((c.x - a[:, 0]) * d[:, 0] + (c.y - a[:, 1]) * d[:, 1]) / ll, 0.0, 1.0)
        gap = np.hypot(a[:, 0] + t * d[:, 0] - c.x, a[:, 1] + t * d[:, 1] - c.y) - c.r
        if gap.min() < -max(eps, 1e-9 * c.r):
            return f"the exact path enters circle {i}"
    return None
