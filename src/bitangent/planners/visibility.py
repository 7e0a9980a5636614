"""The exact Euclidean shortest path among inflated polygons: the optimality reference.

A shortest path bends only at free-space vertices that are reflex (obstacle corners), and
each of its edges is tangent at both ends (a bitangent). The search is a lazy A*: expanding a
vertex filters every candidate edge in one vectorised pass (tangent at the far end, taut at
the near end), pushes them unvalidated, and validates an edge exactly only when it is popped.
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from ..geometry import EdgeSet
from ..models import free_space, holding, separation
from ..scenario import Scenario
from . import reasons
from .base import Capabilities, Planner, PlanResult, PreparedMap, Status
from .options import HULL_MODEL, INFLATE

__all__ = ["VisibilityPlanner"]


class _Component:
    """One connected piece of free space: its edges and its reflex vertices."""

    def __init__(self, rings, eps: float):
        self.edges = edges = EdgeSet(rings, eps)
        before, here, after = edges.prev, edges.a, edges.b
        turn = ((here[:, 0] - before[:, 0]) * (after[:, 1] - here[:, 1])
                - (here[:, 1] - before[:, 1]) * (after[:, 0] - here[:, 0]))
        reflex = turn < -eps * eps  # free space on the left: a right turn is an obstacle corner
        self.xy, self.prev, self.next = here[reflex], before[reflex], after[reflex]
        # cross(v - u, w - u) = cross(v, w) - cross(v, u) - cross(u, w), for w = prev, next:
        # rows [vx, vy, wx, wy, cross(v, w)] against [-uy, ux, uy, -ux, 1]
        self.neighbour_terms = np.concatenate(
            [np.column_stack([self.xy, w, self.xy[:, 0] * w[:, 1] - self.xy[:, 1] * w[:, 0]])
             for w in (self.prev, self.next)])


def _side(o, tol):
    """-1, 0 or 1 per entry: right of, on (within tol), or left of a line."""
    return (o > tol).view(np.int8) - (o < -tol).view(np.int8)


class VisibilityMap(PreparedMap):
    def __init__(self, space, components, eps, model: reasons.Model):
        self.space, self.components, self.eps, self.model = space, components, eps, model

    def _in_box(self, p) -> bool:
        box, e = self.space.box, self.eps
        return box[0] - e <= p[0] <= box[2] + e and box[1] - e <= p[1] <= box[3] + e

    def _locate(self, p):
        """(index of the component holding p or None, whether p lies on its boundary)."""
        if not self._in_box(p):
            return None, False
        for k, comp in enumerate(self.components):
            where = comp.edges.locate(p)
            if where != "outside":
                return k, where == "boundary"
        return None, False

    def _query(self, start, goal) -> PlanResult:
        name = self.planner_name
        (k, start_edge), (goal_k, goal_edge) = self._locate(start), self._locate(goal)
        if k is None:
            return PlanResult(Status.INVALID_START, name, info=self._why_invalid("start", start))
        if goal_k is None:
            return PlanResult(Status.INVALID_GOAL, name, info=self._why_invalid("goal", goal))
        if goal_k != k:
            return PlanResult(Status.NO_PATH, name, info=self._why_apart(k, goal_k))
        interior = not (start_edge or goal_edge)
        path, expanded, validated = _lazy_astar(self.components[k], start, goal, self.eps,
                                                interior)
        info = {"edges_validated": validated}
        if not path:
            info |= reasons.search_failed(self.model)
        status = Status.SOLVED if path else Status.NO_PATH
        return PlanResult(status, name, tuple(path), nodes_expanded=expanded, info=info)

    def _why_invalid(self, which: str, p) -> dict:
        if not self._in_box(p):
            return reasons.outside_workspace(self.model, which, p)
        inside = holding(self.space.shapes, p, self.eps)
        if not inside:  # within the tolerance of free space, yet outside it: say where
            return reasons.outside_free_space(self.model, which)
        return reasons.inside_obstacles(self.model, which, p, inside)

    def _why_apart(self, start_k: int, goal_k: int) -> dict:
        sep = separation(self.model.scenario, self.model.clearance, self.space.shapes,
                         self.space.parts, start_k, goal_k)
        return reasons.separated(self.model, sep)


def _candidates(comp, u, parent, u_index, eps):
    """Indices of reflex vertices v such that u->v could be an edge of a shortest path."""
    dx, dy = comp.xy[:, 0] - u[0], comp.xy[:, 1] - u[1]
    # a point within eps of the line u-v is on it: cross(v - u, w - u) = |v - u| * distance
    # (|dx| + |dy| bounds |v - u| from above, by at most a factor sqrt(2))
    tol = eps * (np.abs(dx) + np.abs(dy))
    # tangent at v: v's two boundary neighbours do not lie on opposite sides of line u-v;
    # both sides from one product: cross(v - u, w - u) is linear in (u, 1)
    o = comp.neighbour_terms @ np.array([-u[1], u[0], u[1], -u[0], 1.0])
    k = len(dx)
    sp, sn = _side(o[:k], tol), _side(o[k:], tol)
    ok = (sp * sn >= 0) & ((dx != 0) | (dy != 0))
    if u_index is None:
        return np.flatnonzero(ok)
    ok[u_index] = False
    pu, nu = comp.prev[u_index], comp.next[u_index]
    # tangent at u, and taut: u's obstacle corner lies inside the turn parent->u->v
    a = _side(dx * (pu[1] - u[1]) - dy * (pu[0] - u[0]), tol)
    b = _side(dx * (nu[1] - u[1]) - dy * (nu[0] - u[0]), tol)
    ok &= a * b >= 0
    if parent is not None:
        ix, iy = u[0] - parent[0], u[1] - parent[1]
        turn = _side(ix * dy - iy * dx, tol)
        ok &= (turn != 0) & (a * turn >= 0) & (b * turn >= 0)
        tol_in = eps * (abs(ix) + abs(iy))
        for w in (pu, nu):  # u's corner on the turn's inner side of the incoming line too
            side_in = ix * (w[1] - parent[1]) - iy * (w[0] - parent[0])
            sign = 1 if side_in > tol_in else (-1 if side_in < -tol_in else 0)
            ok &= turn * sign >= 0
    return np.flatnonzero(ok)


def _lazy_astar(comp, start, goal, eps, ends_free):
    """Lazy A* over bitangent edges; returns (path, vertices expanded, edges validated).

    An expanded vertex's candidate edges are sorted by f once and enter the heap as one
    cursor: only the edges actually reached are popped, validated and advanced past.
    """
    xy = comp.xy
    goal_id, start_id = -2, -1
    h = np.hypot(xy[:, 0] - goal[0], xy[:, 1] - goal[1])
    fans: dict = {}       # node id -> (candidate ids, their g, their f), sorted by f
    closed: dict = {}     # node id -> (point, parent id, g)
    recent: dict = {}     # node id -> edges that lately blocked segments from it
    recent_anywhere: list = []  # and those that lately blocked any segment
    heap = [(math.dist(start, goal), 0, start_id, None, 0.0)]  # (f, tie, node, parent, g)
    counter, expanded, validated = 1, 0, 0
    while heap:
        f, _, node, parent, g = heapq.heappop(heap)
        if parent is not None and node is None:   # a cursor into parent's fan
            ids, gs, fs = fans[parent]
            k = int(g)
            if k + 1 < len(ids):
                counter += 1
                heapq.heappush(heap, (fs[k + 1], counter, None, parent, k + 1))
            node, g = ids[k], gs[k]
        if node in closed:
            continue
        point = start if node == start_id else (goal if node == goal_id else tuple(xy[node]))
        if parent is not None:
            validated += 1
            if not _edge_is_free(comp.edges, closed[parent][0], point, ends_free,
                                 recent.setdefault(parent, []), recent_anywhere):
                continue
        closed[node] = (point, parent, g)
        if node == goal_id:
            return _unwind(closed, node), expanded, validated
        expanded += 1
        if goal_id not in closed:
            counter += 1
            to_goal = g + math.dist(point, goal)
            heapq.heappush(heap, (to_goal, counter, goal_id, node, to_goal))
        parent_point = None if parent is None else closed[parent][0]
        cand = _candidates(comp, point, parent_point, None if node == start_id else node, eps)
        if cand.size:
            gs = g + np.hypot(xy[cand, 0] - point[0], xy[cand, 1] - point[1])
            fs = gs + h[cand]
            order = np.argsort(fs, kind="stable")
            fans[node] = (cand[order].tolist(), gs[order].tolist(), fs[order].tolist())
            counter += 1
            heapq.heappush(heap, (fans[node][2][0], counter, None, node, 0))
    return [], expanded, validated


def _edge_is_free(edges, p, q, ends_free, recent: list, recent_anywhere: list) -> bool:
    """Exact test of p-q, trying first the few edges that blocked p's last segments (segments
    fanning out of one vertex are mostly stopped by the same nearby walls), then those that
    blocked any segment lately."""
    if recent and edges.crosses(p, q, recent):
        return False
    if recent_anywhere and edges.crosses(p, q, recent_anywhere):
        return False
    blocker = edges.blocking_edge(p, q, ends_free)
    if blocker is None:
        return True
    if blocker >= 0:
        for cache, size in ((recent, 6), (recent_anywhere, 8)):
            cache.insert(0, blocker)
            del cache[size:]
    return False


def _unwind(closed, node):
    out = []
    while node is not None:
        point, node, _ = closed[node]
        out.append((float(point[0]), float(point[1])))
    return out[::-1]


class VisibilityPlanner(Planner):
    """Exact shortest paths on the inflated obstacles (non-convex, touching, with holes)."""

    name = "visibility"
    capabilities = Capabilities(exact=True, obstacle_model="polygons")
    # the exact model is the polygon's mitre offset cut by PST's model: `model` says which
    # of PST's, so that a gap to the optimum is measured on the model PST planned on
    option_specs = (INFLATE, HULL_MODEL)

    def _prepare(self, scenario: Scenario) -> VisibilityMap:
        clearance = scenario.robot.clearance if self.options["inflate"] else 0.0
        space = free_space(scenario, clearance, self.options["model"])
        comps = [_Component(rings, space.eps) for rings in space.component_rings]
        return VisibilityMap(space, comps, space.eps,
                             reasons.Model(self.name, scenario, clearance,
                                           self.options["model"]))
