"""The binary tangent tree shared by PST and VCT (spec §4.3–§4.9, errata §12 E1–E5).

The tree is built over convex polygons, each with a broad-phase circle. From a point P it
asks which polygon first blocks P->G, takes that polygon's two tangent points, and resolves
each one (a tangent segment may itself be blocked) into children.
"""

from __future__ import annotations

import math

import numpy as np

from ..geometry.primitives import (angular_tangents, convex_halfplanes, perpendicular_tangents,
                        point_in_convex, segment_enters_halfplanes, swing_angle)

__all__ = ["TangentMap"]

Point = tuple[float, float]
_VECTOR_THRESHOLD = 24  # below this many polygons plain Python beats numpy's call overhead
_SEAM_PROBE = 4.0  # how far across a seam, in tolerances, the neighbour is looked for


def _segment_meets_box(p, q, box, eps: float) -> bool:
    """Slab test: does segment p-q meet the box (x0, y0, x1, y1), grown by eps?"""
    t0, t1 = 0.0, 1.0
    for axis in (0, 1):
        d = q[axis] - p[axis]
        lo, hi = box[axis] - eps, box[axis + 2] + eps
        if d == 0.0:
            if not lo <= p[axis] <= hi:
                return False
            continue
        a, b = (lo - p[axis]) / d, (hi - p[axis]) / d
        t0, t1 = max(t0, min(a, b)), min(t1, max(a, b))
        if t0 > t1:
            return False
    return True


class TangentMap:
    """Convex polygons behind broad-phase circles, made lazily: only the obstacles a search
    actually meets are hulled and inflated. `shape_of(i)` gives (polygon, a tighter circle or
    None); `centre_of(i)` the obstacle's reference point (its enclosing circle's centre)."""

    def __init__(self, circles, shape_of, centre_of, box, options: dict, eps: float,
                 n_vertices: int, boxes=None, seams_block: bool = True):
        self.n = len(circles)
        self._shape_of, self._centre_of = shape_of, centre_of
        self._shapes: dict[int, tuple] = {}
        self._centres: dict[int, Point] = {}
        self._memo: dict = {}
        self._boxes = boxes  # optional (x0, y0, x1, y1) per obstacle, checked before hulling
        self.box = box  # (xmin, ymin, xmax, ymax) the robot centre must stay in
        self.opt = options
        self.eps = eps
        self.seams_block = seams_block
        self.n_vertices = n_vertices
        self._cx = np.array([c[0] for c in circles], dtype=float)
        self._cy = np.array([c[1] for c in circles], dtype=float)
        self._cr = np.array([c[2] for c in circles], dtype=float) + eps
        self.repairs = 0  # paper-rule tangents that had to be repaired (§4.5)
        self.blocked: list[tuple[Point, Point]] = []  # segments found blocked, for pictures
        self._crowded: dict[int, bool] = {}  # does obstacle i's circle meet another's?
        self._circle_list = list(zip(self._cx.tolist(), self._cy.tolist(), self._cr.tolist()))
        self._all_shapes = False  # every shape made (the paper's line test needs each circle)

    def _shape(self, i: int):
        if i not in self._shapes:
            polygon, circle = self._shape_of(i)
            self._shapes[i] = (tuple(polygon), convex_halfplanes(polygon))
            if circle is not None:  # tighten the broad phase
                self._cx[i], self._cy[i], self._cr[i] = circle.x, circle.y, circle.r + self.eps
                self._circle_list[i] = (circle.x, circle.y, circle.r + self.eps)
        return self._shapes[i]

    def polygon(self, i: int):
        return self._shape(i)[0]

    def center(self, i: int) -> Point:
        if i not in self._centres:
            self._centres[i] = self._centre_of(i)
        return self._centres[i]

    # -- blocking (§4.3, §4.4) -------------------------------------------------------------
    def _broad(self, p: Point, q: Point):
        """Indices whose circle comes closer than its radius to segment p-q."""
        dx, dy = q[0] - p[0], q[1] - p[1]
        ll = dx * dx + dy * dy
        if self.n < _VECTOR_THRESHOLD:
            out = []
            px, py = p
            for i, (cx, cy, cr) in enumerate(self._circle_list):
                wx, wy = cx - px, cy - py
                along = wx * dx + wy * dy
                if along <= 0 or ll == 0:      # closest to p
                    d2 = wx * wx + wy * wy
                elif along >= ll:              # closest to q
                    d2 = (cx - q[0]) ** 2 + (cy - q[1]) ** 2
                else:                          # closest inside the segment
                    d2 = wx * wx + wy * wy - along * along / ll
                if d2 < cr * cr:
                    out.append(i)
            return out
        t = ((self._cx - p[0]) * dx + (self._cy - p[1]) * dy) / (ll or 1.0)
        t = np.minimum(np.maximum(t, 0.0), 1.0)
        ex, ey = p[0] + t * dx - self._cx, p[1] + t * dy - self._cy
        return np.flatnonzero(ex * ex + ey * ey < self._cr * self._cr).tolist()

    def _is_crowded(self, i: int) -> bool:
        """Does obstacle i's circle meet another one (so that a seam may run along it)?"""
        if i not in self._crowded:
            d = np.hypot(self._cx - self._cx[i], self._cy - self._cy[i])
            meet = d <= self._cr + self._cr[i]
            meet[i] = False
            self._crowded[i] = bool(meet.any())
        return self._crowded[i]

    def blockers(self, p: Point, q: Point):
        """(t_in, index) for every polygon whose interior the segment p->q enters.

        Polygons that touch along an edge form a seam. Where they are the obstacles
        themselves (`seams_block`: a point robot), running along it is inside their union,
        though it enters neither polygon, so it blocks too; grown by a disc's radius they
        touch only where the obstacles are exactly 2r apart, a corridor the disc may take.
        The map is static, so answers are remembered.
        """
        key = (p, q)
        if key not in self._memo:
            if len(self._memo) > 200_000:
                self._memo.clear()
            self._memo[key] = self._blockers(p, q)
        return self._memo[key]

    def segment_blockers(self, p: Point, q: Point):
        """`blockers` by the exact segment test, whichever test the search uses (§4.9)."""
        if self.opt.get("blocking", "segment") == "segment":
            return self.blockers(p, q)
        return self._segment_blockers(p, q)

    def _blockers(self, p: Point, q: Point):
        if self.opt.get("blocking", "segment") == "paper_line":
            return self._line_blockers(p, q)
        return self._segment_blockers(p, q)

    def _line_blockers(self, p: Point, q: Point):
        """Eqs. 1-4 as printed: (t, i) for every obstacle whose circle comes nearer than its
        radius to the infinite line through p and q (behind p and beyond q too), t where
        the line enters it; the circle alone decides. The circles are made on first use."""
        if not self._all_shapes:
            for i in range(self.n):
                self._shape(i)
            self._all_shapes = True
        dx, dy = q[0] - p[0], q[1] - p[1]
        length = math.hypot(dx, dy)
        if length == 0:
            return []
        hits = []
        for i, (cx, cy, cr) in enumerate(self._circle_list):
            h = abs(dx * (cy - p[1]) - dy * (cx - p[0])) / length
            if h < cr:
                along = ((cx - p[0]) * dx + (cy - p[1]) * dy) / length
                hits.append(((along - math.sqrt(cr * cr - h * h)) / length, i))
        return hits

    def _segment_blockers(self, p: Point, q: Point):
        hits = []
        near = self._broad(p, q)
        if self._boxes is not None:  # a cheap box test before the polygon's
            near = [i for i in near if _segment_meets_box(p, q, self._boxes[i], self.eps)]
        for i in near:
            t = segment_enters_halfplanes(p, q, self._shape(i)[1], self.eps)
            if t is not None:
                hits.append((t, i))
        if not hits and self.seams_block:
            hits = [h for i in near if self._is_crowded(i) for h in self._seam(p, q, i)]
        return hits

    def _seam(self, p, q, i):
        """[(t, j)] if p->q runs along an edge of polygon i with polygon j right across it."""
        dx, dy = q[0] - p[0], q[1] - p[1]
        length2 = dx * dx + dy * dy
        poly, planes = self._shape(i)
        for k, (a, b, c) in enumerate(planes):
            if abs(a * p[0] + b * p[1] + c) > self.eps or abs(a * q[0] + b * q[1] + c) > self.eps:
                continue
            v0, v1 = poly[k], poly[(k + 1) % len(poly)]
            s0 = ((v0[0] - p[0]) * dx + (v0[1] - p[1]) * dy) / length2
            s1 = ((v1[0] - p[0]) * dx + (v1[1] - p[1]) * dy) / length2
            lo, hi = max(0.0, min(s0, s1)), min(1.0, max(s0, s1))
            if (hi - lo) ** 2 * length2 <= self.eps ** 2:
                continue
            m = (lo + hi) / 2
            # a few tolerances across the edge: inside any neighbour thicker than that (a
            # thinner one is within the tolerance of the path, and not there to the oracle)
            step = _SEAM_PROBE * self.eps
            across = (p[0] + m * dx - step * a, p[1] + m * dy - step * b)
            for j in self._broad(across, across):
                if j != i and point_in_convex(across, self.polygon(j), self.eps):
                    return [(lo, j)]
        return []

    def first_blocking(self, p: Point, q: Point):
        hits = self.blockers(p, q)
        if not hits:
            return None

        def centre_distance(i):
            return math.dist(self.center(i), p)

        if self.opt["order"] == "paper_center":  # eq. 5: nearest reference point
            return min(hits, key=lambda h: (centre_distance(h[1]), h[0]))[1]
        first = min(t for t, _ in hits)
        tied = [i for t, i in hits if t - first <= self.eps]  # eq. 5 breaks first-hit ties
        return tied[0] if len(tied) == 1 else min(tied, key=centre_distance)

    def is_free(self, p: Point, q: Point) -> bool:
        return not self.blockers(p, q)

    def containing(self, v: Point) -> list[int]:
        """Every polygon v lies strictly inside (touching a boundary is allowed)."""
        return [i for i in self._broad(v, v) if point_in_convex(v, self.polygon(i), self.eps)]

    def in_box(self, v: Point) -> bool:
        e = self.eps
        return (self.box[0] - e <= v[0] <= self.box[2] + e
                and self.box[1] - e <= v[1] <= self.box[3] + e)

    # -- tangents and children (§4.5, §4.6) ------------------------------------------------
    def tangent_points(self, p: Point, g: Point, index: int):
        poly = self.polygon(index)
        if self.opt["tangent_rule"] in ("paper_perpendicular", "paper_printed"):
            sides = perpendicular_tangents(p, g, poly, self.eps)
        else:
            sides = angular_tangents(p, (g[0] - p[0], g[1] - p[1]), poly)
        return [(poly[k], s) for k, s in zip(sides, (1, -1)) if k is not None]

    def children(self, p: Point, g: Point) -> list[Point]:
        """Successors of p: [g] if p->g is free, else the resolved tangent points."""
        blocking = self.first_blocking(p, g)
        if blocking is None:
            return [g]
        self.blocked.append((p, g))
        if self.opt["tangent_rule"] == "paper_printed":  # as printed: no check, no repair
            return [t for t, _ in self.tangent_points(p, g, blocking)
                    if t != p and self.in_box(t)]
        paper = self.opt["tangent_rule"] == "paper_perpendicular"
        # angular tangents of a polygon from p are the same whatever ray they are measured
        # from, so each occluder needs expanding once per call
        expanded = set() if paper else {blocking}
        out: list[Point] = []
        for t, side in self.tangent_points(p, g, blocking):
            for c in self._resolve(p, g, t, side, expanded, count_repair=paper):
                if c not in out and c != p:
                    out.append(c)
        return out

    def _resolve(self, p, g, t, side, expanded, count_repair=False, depth=0, swung=None):
        """Valid children reached from the candidate tangent point t (§4.6, errata E3)."""
        hit = self.first_blocking(p, t)
        if hit is None:
            return [t] if self.in_box(t) else []
        self.blocked.append((p, t))
        self.repairs += count_repair
        policy = self.opt["blocked"]
        if policy == "drop" or depth > self.n:
            return []
        if policy == "wrap_cluster":
            return self._wrap(p, g, t, side, hit, expanded, depth, swung)
        if hit in expanded:
            return []
        expanded.add(hit)
        out = []
        for nt, nside in self._occluder_tangents(p, t, hit):
            out += self._resolve(p, g, nt, nside, expanded, depth=depth + 1)
        return out

    def _occluder_tangents(self, p, t, index):
        poly = self.polygon(index)
        left, right = angular_tangents(p, (t[0] - p[0], t[1] - p[1]), poly)
        return [(poly[k], s) for k, s in ((left, 1), (right, -1)) if k is not None]

    def _wrap(self, p, g, t, side, hit, expanded, depth, swung):
        """`wrap_cluster`: swing further out on the same side, angle unwrapped (errata E2)."""
        swung = swing_angle(p, (g[0] - p[0], g[1] - p[1]), t) if swung is None else swung
        poly = self.polygon(hit)
        angles = [side * swing_angle(p, (t[0] - p[0], t[1] - p[1]), v) for v in poly]
        k = int(np.argmax(angles))
        swung += side * angles[k]
        if angles[k] <= 0 or abs(swung) >= math.pi - 1e-12:
            return []
        return self._resolve(p, g, poly[k], side, expanded, depth=depth + 1, swung=swung)
