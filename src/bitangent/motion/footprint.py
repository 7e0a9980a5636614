"""The exact clearance between the robot's disc and a translating convex polygon.

In the polygon's frame (it translates, never turns) the robot's centre moves straight on each
piece between breakpoints, so the least signed distance from centre to polygon over a piece
is the signed distance between that segment and the polygon: closed form, never sampled.
Inside a convex polygon the signed distance is the largest of the edges' line distances (a
convex piecewise-linear function of the segment's parameter, least at an end or where a rising
and a falling edge line cross); outside, it is the distance between segment and boundary.
Minus the robot's radius, this is what `clearance` means for discs: the least signed
distance between the two shapes (negative: how deep they overlap).

>>> square = convex_shape([(-1, -1), (1, -1), (1, 1), (-1, 1)])
>>> rel = np.array([[0.0, 4.0], [4.0, 0.0]])  # passes its corner (1, 1) at (2, 2)
>>> d, s = signed_distance_on_pieces(rel, square)
>>> round(float(d[0]) ** 2, 12), float(s[0])  # sqrt(2) from it
(2.0, 0.5)
>>> d, s = signed_distance_on_pieces(np.array([[-3.0, 0.5], [3.0, 0.5]]), square)
>>> float(d[0])  # through it, 0.5 below the top at its deepest
-0.5
"""

from __future__ import annotations

import numpy as np

from ..errors import MotionError
from ..geometry import monotone_chain

__all__ = ["convex_shape", "signed_distance_on_pieces", "signed_distance_at"]


def convex_shape(vertices) -> np.ndarray:
    """The convex hull (counter-clockwise, frozen) of a footprint's vertices, relative to the
    point that moves: a non-convex footprint is planned and verified as its hull."""
    pts = np.asarray(vertices, dtype=float)
    if pts.ndim != 2 or pts.shape[1:] != (2,) or not np.all(np.isfinite(pts)):
        raise MotionError(f"a footprint must be finite (x, y) vertices, got {pts.tolist()}")
    hull = np.array(monotone_chain([tuple(p) for p in pts]), dtype=float).reshape(-1, 2)
    if len(hull) < 3:
        raise MotionError(f"a footprint needs an area: its hull has {len(hull)} vertices, "
                          f"from {pts.tolist()}")
    hull.flags.writeable = False
    return hull


def _edges(shape: np.ndarray):
    """Per edge: its start, its direction, and the unit outward normal with its offset."""
    start, end = shape, np.roll(shape, -1, axis=0)
    d = end - start
    normal = np.stack([d[:, 1], -d[:, 0]], axis=-1) / np.hypot(d[:, 0], d[:, 1])[:, None]
    return start, d, normal, np.einsum("ij,ij->i", normal, start)


def _point_segment(p, a, d):
    """Distance from points p (..., 2) to segments a + u d, u in [0, 1] (broadcast), and u."""
    dd = np.einsum("...i,...i->...", d, d)
    u = np.clip(np.divide(np.einsum("...i,...i->...", p - a, d), dd,
                          out=np.zeros(np.broadcast_shapes(p.shape, d.shape)[:-1]),
                          where=dd > 0), 0.0, 1.0)
    gap = p - a - u[..., None] * d
    return np.hypot(gap[..., 0], gap[..., 1]), u


def signed_distance_at(points, shape: np.ndarray) -> np.ndarray:
    """Signed distance from points (..., 2) to the convex polygon `shape` (negative inside)."""
    p = np.asarray(points, dtype=float)
    start, d, normal, offset = _edges(shape)
    inside = (p @ normal.T - offset).max(axis=-1)
    outside = _point_segment(p[..., None, :], start, d)[0].min(axis=-1)
    return np.where(inside <= 0, inside, outside)


def signed_distance_on_pieces(rel: np.ndarray, shape: np.ndarray):
    """Least signed distance to `shape` over each piece of a relative motion, and where.

    rel (..., p+1, 2): the robot's centre relative to the polygon's moving point at the
    pieces' ends. Returns (distance, s), both (..., p): s in [0, 1] along each piece.
    """
    a, e = rel[..., :-1, :], np.diff(rel, axis=-2)
    lead = a.shape[:-1]
    a, e = a.reshape(-1, 2), e.reshape(-1, 2)
    n = len(shape)
    block = max(1, _BLOCK // (n * n + 2) // n)  # bounds the candidates' memory
    parts = [_pieces(a[i:i + block], e[i:i + block], shape) for i in range(0, len(a), block)]
    if not parts:
        return np.zeros(lead), np.zeros(lead)
    dist, s = (np.concatenate(x) for x in zip(*parts))
    return dist.reshape(lead), s.reshape(lead)


_BLOCK = 1 << 21  # floats per block of candidate evaluations


def _pieces(a: np.ndarray, e: np.ndarray, shape: np.ndarray):
    start, d, normal, offset = _edges(shape)
    lift = a @ normal.T - offset  # (p, n): edge line distances at s = 0 ...
    slope = e @ normal.T          # ... and their rate along the piece
    inside, s_in = _least_of_largest(lift, slope)
    outside, s_out = _segment_polygon(a, e, start, d)
    deep = inside <= 0
    return np.where(deep, inside, outside), np.where(deep, s_in, s_out)


def _least_of_largest(lift: np.ndarray, slope: np.ndarray):
    """min over s in [0, 1] of max_i (lift_i + s slope_i): at an end, or where a rising and a
    falling line cross."""
    li, lj = lift[..., :, None], lift[..., None, :]
    si, sj = slope[..., :, None], slope[..., None, :]
    crossing = (si > 0) & (sj < 0)
    s = np.divide(lj - li, si - sj, out=np.zeros_like(li + lj), where=crossing)
    n = lift.shape[-1]
    candidates = np.concatenate([np.zeros(lift.shape[:-1] + (1,)), np.ones(lift.shape[:-1] + (1,)),
                                 np.clip(s, 0.0, 1.0).reshape(lift.shape[:-1] + (n * n,))],
                                axis=-1)  # (..., p, c)
    value = (lift[..., None, :] + candidates[..., :, None] * slope[..., None, :]).max(axis=-1)
    k = np.argmin(value, axis=-1)[..., None]
    return (np.take_along_axis(value, k, -1)[..., 0],
            np.take_along_axis(candidates, k, -1)[..., 0])


def _segment_polygon(a, e, start, d):
    """Distance between each segment a + s e and the polygon's boundary, when they do not
    cross: the least of its ends to the edges and the vertices to it."""
    ends = np.stack([a, a + e], axis=-2)  # (..., p, 2, 2)
    to_edges = _point_segment(ends[..., None, :], start, d)[0].min(axis=-1)  # (..., p, 2)
    to_vertices, u = _point_segment(start, a[..., None, :], e[..., None, :])  # (..., p, n)
    by_end = to_edges.min(axis=-1)
    k = np.argmin(to_vertices, axis=-1)[..., None]
    by_vertex = np.take_along_axis(to_vertices, k, -1)[..., 0]
    s_end = np.argmin(to_edges, axis=-1).astype(float)
    use_vertex = by_vertex < by_end
    return (np.where(use_vertex, by_vertex, by_end),
            np.where(use_vertex, np.take_along_axis(u, k, -1)[..., 0], s_end))
