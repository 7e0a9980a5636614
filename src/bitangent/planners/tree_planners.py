"""PST (Polygon Shape Tangents) and VCT (Virtual Circle Tangents): one tree, two models.

PST plans on each obstacle's convex hull inflated by the robot's clearance (spec §3–§4);
VCT on the regular n-gon circumscribing each obstacle's enclosing circle grown by the same
clearance (spec §5, errata E7).
"""

from __future__ import annotations

import numpy as np

from ..circle import Circle, min_enclosing_circle
from ..obstacles import prepare_obstacle
from ..scenario import Scenario
from .base import Capabilities, Planner, PlanResult, PreparedMap, Status
from .tangent_tree import TangentMap
from .tree_search import search_tree, shortcut

__all__ = ["PSTPlanner", "VCTPlanner"]

_TREE_DEFAULTS = {
    "tangent_rule": "angular",   # or "paper_perpendicular" (§4.5)
    "order": "first_hit",        # or "paper_center" (eq. 5)
    "blocked": "branch",         # or "wrap_cluster" (§4.6), "drop"
    "search": "best_first",      # or "exhaustive"
    "closed_set": True,          # errata E1; False is the literal tree
    "shortcut": True,            # errata E5 string pulling
    "inflate": True,             # §3.3; False plans for a point robot
    "max_nodes": 50_000,
    "max_depth": None,           # default: total vertices + 2
    "time_limit_s": 2.0,
}
_CHOICES = {
    "tangent_rule": ("angular", "paper_perpendicular"),
    "order": ("first_hit", "paper_center"),
    "blocked": ("branch", "wrap_cluster", "drop"),
    "search": ("best_first", "exhaustive"),
}


class TreeMap(PreparedMap):
    def __init__(self, tmap: TangentMap, options: dict, records, scenario: Scenario):
        self.tmap, self.opt, self.records, self.scenario = tmap, options, records, scenario

    def _invalid(self, p) -> bool:
        return not self.tmap.in_box(p) or self.tmap.inside_any(p)

    def _query(self, start, goal) -> PlanResult:
        name = self.planner_name
        if self._invalid(start):
            return PlanResult(Status.INVALID_START, name)
        if self._invalid(goal):
            return PlanResult(Status.INVALID_GOAL, name)
        self.tmap.repairs = 0
        found = search_tree(self.tmap, start, goal, self.opt)
        path = found.path
        info = {"tree_length": _length(path), "paper_rule_repairs": self.tmap.repairs,
                "direct_blocked": not self.tmap.is_free(start, goal)}
        if path and self.opt["shortcut"]:
            path = shortcut(self.tmap, path)
        for a, b in zip(path, path[1:]):  # §4.9 self-check: a failure here is a bug
            if not self.tmap.is_free(a, b):
                raise RuntimeError(f"{name} produced a blocked segment {a} -> {b}")
        if found.exhausted:
            status = Status.BUDGET_EXHAUSTED
        else:
            status = Status.SOLVED if path else Status.NO_PATH
        return PlanResult(status, name, tuple(path), nodes_expanded=found.nodes_expanded,
                          tree=tuple(found.edges), info=info)


def _length(path) -> float | None:
    from ..geometry import path_length
    return path_length(path) if path else None


class _TreePlanner(Planner):
    defaults = _TREE_DEFAULTS

    def _check_options(self) -> None:
        for key, allowed in _CHOICES.items():
            self._choice(key, allowed)

    def _polygons_and_circles(self, records):
        raise NotImplementedError

    def _prepare(self, scenario: Scenario) -> TreeMap:
        r = scenario.robot
        clearance = r.radius + r.margin if self.options["inflate"] else 0.0
        rng = np.random.default_rng(0)  # the circle is unique; the seed only orders the work
        records = [prepare_obstacle(o, clearance, rng) for o in scenario.obstacles]
        polygons, circles = self._polygons_and_circles(records)
        ws = scenario.workspace
        box = (ws.min[0] + clearance, ws.min[1] + clearance,
               ws.max[0] - clearance, ws.max[1] - clearance)
        tmap = TangentMap(polygons, circles, box, self.options, eps=1e-9 * ws.diagonal)
        return TreeMap(tmap, self.options, records, scenario)


class PSTPlanner(_TreePlanner):
    """The paper's planner: tangent tree on inflated convex hulls."""

    name = "pst"
    capabilities = Capabilities(exact=False, obstacle_model="convex hulls")

    def _polygons_and_circles(self, records):
        polygons = [rec.inflated if self.options["inflate"] else rec.hull for rec in records]
        circles = [min_enclosing_circle(p) if not self.options["inflate"] else rec.mec_inflated
                   for p, rec in zip(polygons, records)]
        return polygons, circles


class VCTPlanner(_TreePlanner):
    """The baseline: the same tree on each obstacle's (grown) enclosing circle, as an n-gon."""

    name = "vct"
    capabilities = Capabilities(exact=False, obstacle_model="enclosing circles")
    defaults = {**_TREE_DEFAULTS, "sides": 64}

    def _check_options(self) -> None:
        super()._check_options()
        if not isinstance(self.options["sides"], int) or self.options["sides"] < 8:
            from ..errors import PlannerError
            raise PlannerError(f"planner 'vct': sides must be an integer >= 8, "
                               f"got {self.options['sides']!r}")

    def _polygons_and_circles(self, records):
        n = self.options["sides"]
        circles = [rec.vct_circle if self.options["inflate"] else rec.mec_raw
                   for rec in records]
        polygons = [_ngon(c, n) for c in circles]
        broad = [Circle(c.x, c.y, c.r / np.cos(np.pi / n)) for c in circles]
        return polygons, broad


def _ngon(circle, n):
    from ..obstacles import regular_ngon
    return regular_ngon(circle, n)
