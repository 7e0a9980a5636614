"""PST (Polygon Shape Tangents) and VCT (Virtual Circle Tangents): one tree, two models.

PST plans on each obstacle's convex hull inflated by the robot's clearance (spec §3–§4);
VCT on the regular n-gon circumscribing each obstacle's enclosing circle grown by the same
clearance (spec §5, errata E7).
"""

from __future__ import annotations

import numpy as np

from ..errors import PlannerError
from ..geometry import Circle, chan_hull, path_length
from ..models import prepare_obstacle, regular_ngon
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
    def __init__(self, tmap: TangentMap, options: dict):
        self.tmap, self.opt = tmap, options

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
    return path_length(path) if path else None


def _rough_bounds(scenario: Scenario, grow: float, scale: float = 1.0):
    """Cheap circles and boxes enclosing each obstacle's model, vectorised over all
    obstacles: circles centred on the bounding box with radius (farthest vertex * scale) +
    grow, boxes grown by `grow`. Only a broad phase."""
    if not scenario.obstacles:
        return [], []
    sizes = [len(o.polygon) for o in scenario.obstacles]
    xy = np.concatenate([np.asarray(o.polygon, dtype=float) for o in scenario.obstacles])
    starts = np.cumsum([0] + sizes[:-1])
    lo, hi = np.minimum.reduceat(xy, starts), np.maximum.reduceat(xy, starts)
    centre = (lo + hi) / 2
    owner = np.repeat(np.arange(len(sizes)), sizes)
    far = np.maximum.reduceat(np.hypot(*(xy - centre[owner]).T), starts)
    circles = [(x, y, r * scale + grow) for (x, y), r in zip(centre.tolist(), far.tolist())]
    return circles, np.column_stack([lo - grow, hi + grow]).tolist()


class _TreePlanner(Planner):
    defaults = _TREE_DEFAULTS

    def _check_options(self) -> None:
        for key, allowed in _CHOICES.items():
            self._choice(key, allowed)

    def _shape_of(self, obstacle, clearance, record):
        """(convex polygon planned on, a circle enclosing it or None) for one obstacle;
        `record()` gives its full ObstacleRecord (hull, circles), computed once."""
        raise NotImplementedError

    def _rough(self, scenario, clearance):
        raise NotImplementedError

    def _prepare(self, scenario: Scenario) -> TreeMap:
        clearance = scenario.robot.clearance if self.options["inflate"] else 0.0
        records: dict[int, object] = {}
        rng = np.random.default_rng(0)  # the circle is unique; the seed only orders the work

        def record(i):
            if i not in records:
                records[i] = prepare_obstacle(scenario.obstacles[i], clearance, rng)
            return records[i]

        def shape_of(i):
            return self._shape_of(scenario.obstacles[i], clearance, lambda: record(i))

        def centre_of(i):
            c = record(i).mec_raw
            return (c.x, c.y)

        box = scenario.workspace.shrunk(clearance)
        n_vertices = self._model_vertices(scenario)
        circles, boxes = self._rough(scenario, clearance)
        # grown by more than the tolerance, obstacles that touch overlap in the model: a seam
        # between two models is then a corridor exactly 2r wide, open (touching is allowed)
        tmap = TangentMap(circles, shape_of, centre_of, box, self.options,
                          eps=scenario.tolerance, n_vertices=n_vertices, boxes=boxes,
                          seams_block=clearance <= scenario.tolerance)
        return TreeMap(tmap, self.options)


class PSTPlanner(_TreePlanner):
    """The paper's planner: tangent tree on inflated convex hulls."""

    name = "pst"
    capabilities = Capabilities(exact=False, obstacle_model="convex hulls")

    def _model_vertices(self, scenario) -> int:
        return 2 * sum(len(o.polygon) for o in scenario.obstacles)  # a bevel adds one a corner

    def _rough(self, scenario, clearance):
        # a mitre offset with limit 2 stays within 2 * clearance of the hull
        return _rough_bounds(scenario, 2 * clearance)

    def _shape_of(self, obstacle, clearance, record):
        if clearance <= 0:  # the hull alone; its circle only if the order rule asks
            return [tuple(v) for v in chan_hull(obstacle.polygon).tolist()], None
        rec = record()
        return rec.inflated, rec.mec_inflated


class VCTPlanner(_TreePlanner):
    """The baseline: the same tree on each obstacle's (grown) enclosing circle, as an n-gon."""

    name = "vct"
    capabilities = Capabilities(exact=False, obstacle_model="enclosing circles")
    defaults = {**_TREE_DEFAULTS, "sides": 64}

    def _check_options(self) -> None:
        super()._check_options()
        if not isinstance(self.options["sides"], int) or self.options["sides"] < 8:
            raise PlannerError(f"planner 'vct': sides must be an integer >= 8, "
                               f"got {self.options['sides']!r}")

    def _model_vertices(self, scenario) -> int:
        return self.options["sides"] * len(scenario.obstacles)

    def _rough(self, scenario, clearance):
        # the enclosing circle lies within twice the farthest vertex of the box centre
        stretch = 1 / np.cos(np.pi / self.options["sides"])
        circles, _ = _rough_bounds(scenario, clearance, 2.0)
        return [(x, y, r * stretch) for x, y, r in circles], None

    def _shape_of(self, obstacle, clearance, record):
        n = self.options["sides"]
        rec = record()
        circle = rec.vct_circle if self.options["inflate"] else rec.mec_raw
        return regular_ngon(circle, n), Circle(circle.x, circle.y, circle.r / np.cos(np.pi / n))
