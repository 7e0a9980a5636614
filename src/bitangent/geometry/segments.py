"""Exact, vectorised test of a segment against a polygonal region given by its rings.

A segment lies in the closed region iff it properly crosses no boundary edge and every piece
between the boundary points it touches lies in the region: each piece is then entirely in one
face, so one interior point decides. Grazing a vertex or running along an edge is allowed.

Rings are first culled by an exact segment-versus-box (slab) test, so a long segment only
looks at the edges of the rings it actually passes.
"""

from __future__ import annotations

import numpy as np

__all__ = ["EdgeSet"]


class EdgeSet:
    """The boundary edges of a region, with the region on the left of every edge."""

    def __init__(self, rings: list[np.ndarray], eps: float):
        self.eps = eps
        rings = [r for r in rings if len(r)]
        sizes = [len(r) for r in rings]
        self.a = np.concatenate(rings) if rings else np.zeros((0, 2))
        nxt = np.arange(len(self.a)) + 1
        ends = np.cumsum(sizes, dtype=int)
        nxt[ends - 1] = ends - np.array(sizes)       # each ring closes on its first vertex
        self.b = self.a[nxt] if len(self.a) else self.a
        prv = np.empty_like(nxt)
        prv[nxt] = np.arange(len(nxt))
        self.prev = self.a[prv] if len(self.a) else self.a   # each vertex's predecessor
        d = self.b - self.a
        self.length = np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-300)
        self.ux, self.uy = d[:, 0] / self.length, d[:, 1] / self.length
        self.k = (d[:, 0] * self.a[:, 1] - d[:, 1] * self.a[:, 0]) / self.length
        n = len(self.a)
        # the four orientation tests of every edge against a segment as two matrix products:
        # [x, y, 1] of each edge end point, and each edge's unit line [-uy, ux, -k]
        self.ends = np.concatenate([np.column_stack([self.a, np.ones(n)]),
                                    np.column_stack([self.b, np.ones(n)])])
        self.lines = np.column_stack([-self.uy, self.ux, -self.k])
        self._scalar = None  # per-edge tuples for `crosses`, built on first use

    def _distance2(self, p) -> np.ndarray:
        a = self.a
        along = np.clip((p[0] - a[:, 0]) * self.ux + (p[1] - a[:, 1]) * self.uy, 0, self.length)
        dx = a[:, 0] + along * self.ux - p[0]
        dy = a[:, 1] + along * self.uy - p[1]
        return dx * dx + dy * dy

    def on_boundary(self, p) -> bool:
        d2 = self._distance2(p)
        return bool(d2.size) and d2.min() <= self.eps ** 2

    def locate(self, p) -> str:
        """'boundary', 'inside' or 'outside' the closed region."""
        if self.on_boundary(p):
            return "boundary"
        return "inside" if self._odd_crossings(p) else "outside"

    def contains_point(self, p) -> bool:
        """p in the closed region (boundary counts as inside): even-odd rule."""
        return self.on_boundary(p) or self._odd_crossings(p)

    def _odd_crossings(self, p) -> bool:
        a, b = self.a, self.b
        straddle = (a[:, 1] > p[1]) != (b[:, 1] > p[1])
        with np.errstate(divide="ignore", invalid="ignore"):
            x_cross = a[:, 0] + (p[1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        return bool(np.count_nonzero(straddle & (x_cross > p[0])) % 2)

    def crosses(self, p, q, edges) -> bool:
        """Does p-q properly cross one of the few `edges` (indices)? Plain Python, for a cache
        of recent blockers; the same test as `segment_inside`'s vectorised one."""
        if self._scalar is None:
            self._scalar = np.column_stack([self.a, self.b, self.ux, self.uy, self.k]).tolist()
        sx, sy = q[0] - p[0], q[1] - p[1]
        c = sx * p[1] - sy * p[0]
        tol = self.eps * (sx * sx + sy * sy) ** 0.5
        eps = self.eps
        for i in edges:
            ax, ay, bx, by, ux, uy, k = self._scalar[i]
            oa, ob = sx * ay - sy * ax - c, sx * by - sy * bx - c
            if oa * ob < 0 and abs(oa) > tol and abs(ob) > tol:
                op, oq = ux * p[1] - uy * p[0] - k, ux * q[1] - uy * q[0] - k
                if op * oq < 0 and abs(op) > eps and abs(oq) > eps:
                    return True
        return False

    def segment_inside(self, p, q, ends_free: bool = False) -> bool:
        """True iff the closed segment p-q lies in the closed region."""
        return self.blocking_edge(p, q, ends_free) is None

    def blocking_edge(self, p, q, ends_free: bool = False):
        """None if the closed segment p-q lies in the closed region; else the index of an edge
        it properly crosses, or -1 when it leaves the region through a touch point.

        `ends_free`: the caller knows the segment leaves p and enters q through free space
        (p and q are tangent vertices or interior points), so with no crossing and no touch in
        between, the segment is free without a point-in-region test.
        """
        sx, sy = q[0] - p[0], q[1] - p[1]
        length2 = sx * sx + sy * sy
        if length2 == 0:
            return None if self.contains_point(p) else -1
        n = len(self.a)
        tol = self.eps * np.sqrt(length2)
        o_ends = self.ends @ np.array([-sy, sx, -(sx * p[1] - sy * p[0])])  # ends vs segment
        side_ends = (o_ends > tol).view(np.int8) - (o_ends < -tol).view(np.int8)
        o_pq = self.lines @ np.array([[p[0], q[0]], [p[1], q[1]], [1.0, 1.0]])  # p, q vs edges
        side_pq = (o_pq > self.eps).view(np.int8) - (o_pq < -self.eps).view(np.int8)
        proper = (side_ends[:n] * side_ends[n:] < 0) & (side_pq[:, 0] * side_pq[:, 1] < 0)
        if proper.any():
            return int(proper.argmax())
        on = np.flatnonzero(side_ends[:n] == 0)   # edge start points lying on the line
        t = ((self.a[on, 0] - p[0]) * sx + (self.a[on, 1] - p[1]) * sy) / length2
        cuts = t[(t > 1e-12) & (t < 1 - 1e-12)]
        if ends_free and cuts.size == 0:
            return None
        cuts = np.unique(np.concatenate(([0.0, 1.0], cuts)))
        mids = (cuts[:-1] + cuts[1:]) / 2
        inside = all(self.contains_point((p[0] + m * sx, p[1] + m * sy)) for m in mids)
        return None if inside else -1
