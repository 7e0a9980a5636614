"""Searching the tangent tree for its shortest root-to-goal path (spec §4.7–§4.8, errata E1, E5).

`best_first` with a closed set over points is the default: a node's children depend only on
its point, so each point is expanded once and the first goal popped is the tree optimum.
`closed_set=False` is the literal tree (no revisits along a branch); `exhaustive` is the
depth-first reference.
"""

from __future__ import annotations

import heapq
import math
import time
from dataclasses import dataclass, field

__all__ = ["SearchOutcome", "search_tree", "shortcut"]

Point = tuple[float, float]


@dataclass
class SearchOutcome:
    path: list[Point] = field(default_factory=list)
    exhausted: bool = False           # a budget stopped the search early
    nodes_expanded: int = 0
    edges: list[tuple[Point, Point]] = field(default_factory=list)  # the explored tree
    budgets: list[dict] = field(default_factory=list)  # each budget that ran out, and how


class _Budget:
    """The node and time budgets of one search, and the branches the depth budget cut."""

    def __init__(self, max_nodes: int, time_limit: float, max_depth: int):
        self.max_nodes, self.time_limit, self.max_depth = max_nodes, time_limit, max_depth
        self.started = time.perf_counter()
        self.nodes, self.depth_cuts = 0, 0
        self.ran_out: str | None = None  # "nodes" or "time", once one is used up
        self.elapsed = 0.0

    def spent(self) -> bool:
        """Count one expansion; True (and from then on) once a budget is used up."""
        if self.ran_out:
            return True
        self.nodes += 1
        if self.nodes > self.max_nodes:
            self.ran_out = "nodes"
        elif self.nodes % 64 == 0:
            elapsed = time.perf_counter() - self.started
            if elapsed > self.time_limit:
                self.ran_out, self.elapsed = "time", elapsed
        return self.ran_out is not None

    def cut(self) -> None:
        """A branch reached the depth budget and was not expanded."""
        self.depth_cuts += 1

    def report(self, expanded: int, default_depth: bool) -> list[dict]:
        """Each budget that ran out: its option, its limit, and the count that reached it."""
        out = []
        if self.ran_out == "nodes":
            out.append({"budget": "nodes", "option": "max_nodes", "limit": self.max_nodes,
                        "count": expanded})
        if self.ran_out == "time":
            out.append({"budget": "time", "option": "time_limit_s", "limit": self.time_limit,
                        "count": round(self.elapsed, 6), "nodes": expanded})
        if self.depth_cuts:
            out.append({"budget": "depth", "option": "max_depth", "limit": self.max_depth,
                        "count": self.depth_cuts, "default": default_depth})
        return out


def search_tree(tmap, start: Point, goal: Point, opt: dict) -> SearchOutcome:
    max_depth = opt["max_depth"] or tmap.n_vertices + 2
    budget = _Budget(opt["max_nodes"], opt["time_limit_s"], max_depth)
    if opt["search"] == "exhaustive":
        out = _exhaustive(tmap, start, goal, budget, max_depth)
    else:
        out = _best_first(tmap, start, goal, budget, max_depth, opt["closed_set"])
    out.budgets = budget.report(out.nodes_expanded, default_depth=not opt["max_depth"])
    out.exhausted = bool(out.budgets)
    return out


def _path(parents: list, k: int) -> list[Point]:
    out = []
    while k >= 0:
        point, k = parents[k]
        out.append(point)
    return out[::-1]


def _best_first(tmap, start, goal, budget, max_depth, closed_set) -> SearchOutcome:
    out = SearchOutcome()
    nodes = [(start, -1)]                       # (point, parent index)
    depth = [0]
    heap = [(math.dist(start, goal), 0.0, 0, 0)]  # (f, g, tie counter, node index)
    closed: set[Point] = set()
    best_goal, counter = None, 1
    while heap:
        f, g, _, k = heapq.heappop(heap)
        point = nodes[k][0]
        if point == goal:
            out.path = _path(nodes, k)
            return out
        if closed_set and point in closed:
            continue
        if budget.spent():
            break
        closed.add(point)
        out.nodes_expanded += 1
        if depth[k] >= max_depth:
            budget.cut()
            continue
        on_branch = None if closed_set else set(_path(nodes, k))
        for child in tmap.children(point, goal):
            if (closed_set and child in closed) or (on_branch and child in on_branch):
                continue
            out.edges.append((point, child))
            cg = g + math.dist(point, child)
            nodes.append((child, k))
            depth.append(depth[k] + 1)
            if child == goal and (best_goal is None or cg < best_goal[0]):
                best_goal = (cg, len(nodes) - 1)
            heapq.heappush(heap, (cg + math.dist(child, goal), cg, counter, len(nodes) - 1))
            counter += 1
    if best_goal is not None:  # budget ran out: the best complete path generated so far
        out.path = _path(nodes, best_goal[1])
    return out


def _exhaustive(tmap, start, goal, budget, max_depth) -> SearchOutcome:
    out = SearchOutcome()
    best = [math.inf, None]
    children_of: dict[Point, list[Point]] = {}  # children depend only on the point

    def visit(branch: list[Point], g: float) -> None:
        point = branch[-1]
        if point == goal:
            if g < best[0]:
                best[:] = [g, list(branch)]
            return
        if len(branch) > max_depth:
            budget.cut()
            return
        if budget.spent():
            return
        out.nodes_expanded += 1
        if point not in children_of:
            children_of[point] = tmap.children(point, goal)
        for child in children_of[point]:
            if child in branch:
                continue
            out.edges.append((point, child))
            branch.append(child)
            visit(branch, g + math.dist(point, child))
            branch.pop()

    visit([start], 0.0)
    out.path = best[1] or []
    return out


def shortcut(tmap, path: list[Point]) -> list[Point]:
    """String-pulling (errata E5): drop a waypoint whose neighbours see each other; repeat
    until none can go."""
    out = list(path)
    dropped = True
    while dropped and len(out) > 2:
        dropped, i = False, 1
        while i < len(out) - 1:
            if tmap.is_free(out[i - 1], out[i + 1]):
                del out[i]
                dropped = True
            else:
                i += 1
    return out
