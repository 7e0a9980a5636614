"""Exact, vectorised test of a segment against a polygonal region (rings as edge arrays).

A segment lies in the closed region iff it properly crosses no boundary edge and every piece
between the boundary points it touches lies in the region: each piece is then entirely in one
face, so its midpoint decides. Grazing a vertex or running along an edge is allowed.
"""

from __future__ import annotations

import numpy as np

__all__ = ["EdgeSet"]


class EdgeSet:
    """The boundary edges of a region, with the region on the left of every edge."""

    def __init__(self, rings: list[np.ndarray], eps: float):
        starts = [r for r in rings]
        ends = [np.roll(r, -1, axis=0) for r in rings]
        self.a = np.concatenate(starts) if starts else np.zeros((0, 2))
        self.b = np.concatenate(ends) if ends else np.zeros((0, 2))
        self.eps = eps
        lo, hi = np.minimum(self.a, self.b), np.maximum(self.a, self.b)
        self.lo_x, self.lo_y, self.hi_x, self.hi_y = lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1]
        self.d = self.b - self.a

    def _near(self, p, q) -> np.ndarray:
        """Indices of edges whose bounding box meets the segment's (cheap prefilter)."""
        e = self.eps
        x0, x1 = min(p[0], q[0]) - e, max(p[0], q[0]) + e
        y0, y1 = min(p[1], q[1]) - e, max(p[1], q[1]) + e
        return np.flatnonzero((self.lo_x <= x1) & (self.hi_x >= x0)
                              & (self.lo_y <= y1) & (self.hi_y >= y0))

    def contains_point(self, p) -> bool:
        """p in the closed region (boundary counts as inside): even-odd rule."""
        a, b, d = self.a, self.b, self.d
        seg = np.maximum((d ** 2).sum(1), 1e-300)
        t = np.clip(((p[0] - a[:, 0]) * d[:, 0] + (p[1] - a[:, 1]) * d[:, 1]) / seg, 0, 1)
        dist2 = (a[:, 0] + t * d[:, 0] - p[0]) ** 2 + (a[:, 1] + t * d[:, 1] - p[1]) ** 2
        if dist2.size and dist2.min() <= self.eps ** 2:
            return True
        straddle = (a[:, 1] > p[1]) != (b[:, 1] > p[1])
        with np.errstate(divide="ignore", invalid="ignore"):
            x_cross = a[:, 0] + (p[1] - a[:, 1]) * d[:, 0] / d[:, 1]
        return bool(np.count_nonzero(straddle & (x_cross > p[0])) % 2)

    def segment_inside(self, p, q) -> bool:
        """True iff the closed segment p-q lies in the closed region."""
        idx = self._near(p, q)
        a, b = self.a[idx], self.b[idx]
        sx, sy = q[0] - p[0], q[1] - p[1]
        length = np.hypot(sx, sy)
        if length == 0:
            return self.contains_point(p)
        tol = self.eps * length
        # orientation of edge end points about the segment, and of p, q about each edge
        oa = sx * (a[:, 1] - p[1]) - sy * (a[:, 0] - p[0])
        ob = sx * (b[:, 1] - p[1]) - sy * (b[:, 0] - p[0])
        ex, ey = b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]
        elen = np.maximum(np.hypot(ex, ey), 1e-300)
        op = (ex * (p[1] - a[:, 1]) - ey * (p[0] - a[:, 0])) / elen
        oq = (ex * (q[1] - a[:, 1]) - ey * (q[0] - a[:, 0])) / elen
        proper = (((oa > tol) & (ob < -tol)) | ((oa < -tol) & (ob > tol))) & \
                 (((op > self.eps) & (oq < -self.eps)) | ((op < -self.eps) & (oq > self.eps)))
        if proper.any():
            return False
        cuts = [0.0, 1.0]
        for pts, o in ((a, oa), (b, ob)):  # edge end points lying on the segment
            on = np.abs(o) <= tol
            if on.any():
                t = ((pts[on, 0] - p[0]) * sx + (pts[on, 1] - p[1]) * sy) / (length ** 2)
                cuts.extend(t[(t > 0) & (t < 1)].tolist())
        # an edge crossed exactly at the segment's interior (p or q on the edge line handled
        # by the end-point pieces) needs no cut: it would be a proper crossing or a touch
        cuts = np.unique(cuts)
        mids = (cuts[:-1] + cuts[1:]) / 2
        return all(self.contains_point((p[0] + m * sx, p[1] + m * sy)) for m in mids)
