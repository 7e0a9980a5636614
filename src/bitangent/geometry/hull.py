"""Convex hulls: Chan's algorithm as the paper names it (spec §3.2), and a reference.

All hulls are returned counter-clockwise with duplicate and collinear points removed:
`chan_hull` and `monotone_chain` as arrays from the lexicographic minimum, `graham_scan` as a
list from its pivot (lowest y, then lowest x).

>>> chan_hull([(0, 0), (2, 0), (1, 1), (2, 2), (0, 2), (1, 0)]).tolist()
[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["chan_hull", "graham_scan", "monotone_chain"]


def _cross(o, a, b) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _unique(points) -> list[tuple[float, float]]:
    return sorted({(float(x), float(y)) for x, y in points})


def _start_at_lexicographic_min(hull: list) -> np.ndarray:
    k = min(range(len(hull)), key=lambda i: hull[i])
    return np.array(hull[k:] + hull[:k], dtype=float).reshape(-1, 2)


def monotone_chain(points, eps: float = 0.0) -> np.ndarray:
    """Andrew's monotone chain: the reference hull the tests compare Chan's against."""
    pts = _unique(points)
    if len(pts) <= 2:
        return np.array(pts, dtype=float).reshape(-1, 2)

    def half(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= eps:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(reversed(pts))
    return _start_at_lexicographic_min(lower[:-1] + upper[:-1])


def graham_scan(points, eps: float = 0.0) -> list[tuple[float, float]]:
    """Graham scan: pivot = lowest y then lowest x; polar sort, ties by distance."""
    return _graham(_unique(points), eps)


def _graham(pts: list, eps: float) -> list[tuple[float, float]]:
    """Graham scan of distinct points."""
    if len(pts) <= 2:
        return pts
    pivot = min(pts, key=lambda p: (p[1], p[0]))
    rest = [p for p in pts if p != pivot]
    rest.sort(key=lambda p: (math.atan2(p[1] - pivot[1], p[0] - pivot[0]),
                             (p[0] - pivot[0]) ** 2 + (p[1] - pivot[1]) ** 2))
    stack = [pivot]
    for p in rest:
        while len(stack) >= 2 and _cross(stack[-2], stack[-1], p) <= eps:
            stack.pop()
        stack.append(p)
    if len(stack) >= 3 and _cross(stack[-2], stack[-1], pivot) <= eps:
        stack.pop()
    return stack


def _extreme_from(cur, subhull, eps: float):
    """The point q of `subhull` with no point strictly right of cur->q (farthest on ties)."""
    best = None
    cx, cy = cur
    for q in subhull:
        if q == cur:
            continue
        if best is None:
            best, bx, by = q, q[0] - cx, q[1] - cy
            continue
        qx, qy = q[0] - cx, q[1] - cy
        turn = bx * qy - by * qx
        if turn < -eps or (abs(turn) <= eps and qx * qx + qy * qy > bx * bx + by * by):
            best, bx, by = q, qx, qy
    return best


def chan_hull(points, eps: float = 0.0) -> np.ndarray:
    """Chan's algorithm: Graham sub-hulls of size m, a Jarvis merge capped at m steps."""
    pts = _unique(points)
    n = len(pts)
    if n <= 2:
        return np.array(pts, dtype=float).reshape(-1, 2)
    p0 = pts[0]
    t = 1
    while True:
        m = min(2 ** (2 ** t), n)
        subhulls = [_graham(pts[i:i + m], eps) for i in range(0, n, m)]
        if len(subhulls) == 1:  # one group: the merge would just walk its hull from p0
            return _start_at_lexicographic_min(subhulls[0])
        hull = [p0]
        for _ in range(m):
            cands = [q for q in (_extreme_from(hull[-1], h, eps) for h in subhulls) if q]
            nxt = _extreme_from(hull[-1], cands, eps)
            if nxt == p0 or nxt is None:
                return _start_at_lexicographic_min(hull)
            hull.append(nxt)
        t += 1
