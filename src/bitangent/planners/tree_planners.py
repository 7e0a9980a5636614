"""PST (Polygon Shape Tangents) and VCT (Virtual Circle Tangents): one tree, two models.

PST plans on each obstacle's convex hull inflated by the robot's clearance (spec §3–§4);
VCT on the regular n-gon circumscribing each obstacle's enclosing circle grown by the same
clearance (spec §5, errata E7).
"""

from __future__ import annotations

import numpy as np

from ..geometry import Circle, chan_hull, path_length
from ..models import as_shapes, free_parts, part_of, prepare_obstacle, regular_ngon, separation
from ..scenario import Scenario
from . import reasons
from .base import Capabilities, Planner, PlanResult, PreparedMap, Status
from .options import HULL_MODEL, INFLATE, Option
from .arcs import with_exact_arcs
from .tangent_tree import TangentMap
from .tree_search import search_tree, shortcut

__all__ = ["PSTPlanner", "VCTPlanner"]

_TREE_OPTIONS = (
    Option("tangent_rule", str, "angular", "which tangent points a branch aims at (§4.5): "
           "paper_perpendicular is the paper's rule, its blocked picks repaired; "
           "paper_printed takes them as printed, unrepaired (a path may cross an obstacle, "
           "and says so)", choices=("angular", "paper_perpendicular", "paper_printed")),
    Option("blocking", str, "segment", "which obstacles block P->Q (§4.3): segment is the "
           "exact test on the polygon; paper_line is eqs. 1-4 as printed, any circle nearer "
           "than its radius to the infinite line P-Q", choices=("segment", "paper_line")),
    Option("order", str, "first_hit", "which blocking obstacle is turned around (eq. 5)",
           choices=("first_hit", "paper_center")),
    Option("blocked", str, "branch", "what a blocked tangent does (§4.6)",
           choices=("branch", "wrap_cluster", "drop")),
    Option("search", str, "best_first", "how the tree is searched",
           choices=("best_first", "exhaustive")),
    Option("closed_set", bool, True, "expand each point once (errata E1); false is the "
                                     "literal tree"),
    Option("shortcut", bool, True, "pull the path taut afterwards (errata E5)"),
    INFLATE,
    Option("max_nodes", int, 50_000, "node budget: expansions before the search stops",
           low=1, high=10**9),
    Option("max_depth", int, None, "depth budget: the most nodes on one branch", low=1,
           high=10**9, none="the model's vertices + 2"),
    Option("time_limit_s", float, 2.0, "time budget, in seconds of wall clock",
           low=0, high=86_400, low_open=True),
)


class TreeMap(PreparedMap):
    finish = None  # path -> (path, info) after the shortcut: VCT's exact arcs

    def __init__(self, tmap: TangentMap, options: dict, model: reasons.Model):
        self.tmap, self.opt, self.model = tmap, options, model

    def _why_invalid(self, which: str, p) -> dict | None:
        """None if p is a valid start or goal, else the reason it is not."""
        if not self.tmap.in_box(p):
            return reasons.outside_workspace(self.model, which, p)
        inside = self.tmap.containing(p)
        return reasons.inside_obstacles(self.model, which, p, inside) if inside else None

    def _query(self, start, goal) -> PlanResult:
        name = self.planner_name
        for which, p, status in (("start", start, Status.INVALID_START),
                                 ("goal", goal, Status.INVALID_GOAL)):
            why = self._why_invalid(which, p)
            if why:
                return PlanResult(status, name, info=why)
        self.tmap.repairs, self.tmap.blocked = 0, []
        found = search_tree(self.tmap, start, goal, self.opt)
        path = tree_path = found.path
        info = {"tree_length": _length(path), "paper_rule_repairs": self.tmap.repairs,
                "direct_blocked": bool(self.tmap.segment_blockers(start, goal))}
        if path and self.opt["shortcut"]:
            path = shortcut(self.tmap, path)
        info |= self._self_check(path)
        if path and self.finish is not None:
            path, more = self.finish(path)
            info |= more
        if found.exhausted:
            status = Status.BUDGET_EXHAUSTED
            info |= reasons.budget_ran_out(self.model, found.budgets, bool(path))
        elif path:
            status = Status.SOLVED
        else:
            status = Status.NO_PATH
            info |= self._why_no_path(start, goal)
        return PlanResult(status, name, tuple(path), nodes_expanded=found.nodes_expanded,
                          tree=tuple(found.edges), info=info, blocked=tuple(self.tmap.blocked),
                          tree_path=tuple(tree_path))

    def _self_check(self, path) -> dict:
        """§4.9: every segment passes the exact test. A failure is a bug, except under the
        paper's tangent rule as printed, whose crossings are the result: named, and warned."""
        crossings = [{"segment": k, "obstacle": self.model.scenario.obstacles[i].id}
                     for k, (a, b) in enumerate(zip(path, path[1:]))
                     for _, i in self.tmap.segment_blockers(a, b)]
        if not crossings:
            return {}
        if self.opt["tangent_rule"] != "paper_printed":
            raise RuntimeError(f"{self.planner_name} produced a blocked segment: {crossings}")
        names = sorted({c["obstacle"] for c in crossings})
        return {"crossings": crossings, "warnings": [
            f"tangent_rule=paper_printed: the path crosses the {self.model.shape} of "
            f"obstacle(s) {', '.join(names)}, which it plans on (and may enter the obstacle "
            f"itself): the paper's tangent point, taken as printed, is not always visible "
            f"from P (§4.5)"]}

    def _why_no_path(self, start, goal) -> dict:
        """The model's free space cut in two, or the tree's own incompleteness."""
        tmap, tol = self.tmap, self.model.scenario.tolerance
        shapes = as_shapes([tmap.polygon(i) for i in range(tmap.n)])
        parts = free_parts(tmap.box, shapes)
        where = [part_of(parts, p, max(tmap.eps, tol)) for p in (start, goal)]
        if None in where or where[0] == where[1]:
            on_line = [self.model.scenario.obstacles[i].id  # the search's own test
                       for _, i in self.tmap.blockers(start, goal)]
            return reasons.tree_incomplete(self.model, self.opt, on_line)
        return reasons.separated(self.model, separation(self.model.scenario,
                                                        self.model.clearance, shapes, parts,
                                                        *where))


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
    option_specs = _TREE_OPTIONS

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
                records[i] = prepare_obstacle(scenario.obstacles[i], clearance, rng,
                                              self.options.get("model", "hull_cut"))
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
        prepared = TreeMap(tmap, self.options, reasons.Model(
            self.name, scenario, clearance, self.options.get("model", "hull_cut")))
        self._finishing(prepared, record)
        return prepared

    def _finishing(self, prepared: TreeMap, record) -> None:
        """Set `prepared.finish`, if this planner redoes the path after the tree."""


class PSTPlanner(_TreePlanner):
    """The paper's planner: tangent tree on inflated convex hulls."""

    name = "pst"
    capabilities = Capabilities(exact=False, obstacle_model="convex hulls")
    option_specs = _TREE_OPTIONS + (HULL_MODEL,)

    def _model_vertices(self, scenario) -> int:
        return 2 * sum(len(o.polygon) for o in scenario.obstacles)  # a bevel adds one a corner

    def _rough(self, scenario, clearance):
        # a mitre offset with limit 2 stays within 2 * clearance of the hull
        return _rough_bounds(scenario, 2 * clearance)

    def _shape_of(self, obstacle, clearance, record):
        if clearance <= 0:  # the hull alone; its circle only if a paper rule asks
            hull = [tuple(v) for v in chan_hull(obstacle.polygon).tolist()]
            paper = self.options["blocking"] == "paper_line"
            return hull, record().mec_raw if paper else None
        rec = record()
        return rec.inflated, rec.mec_inflated


class VCTPlanner(_TreePlanner):
    """The baseline: the same tree on each obstacle's (grown) enclosing circle, as an n-gon."""

    name = "vct"
    capabilities = Capabilities(exact=False, obstacle_model="enclosing circles")
    option_specs = _TREE_OPTIONS + (
        Option("sides", int, 64, "sides of the n-gon each grown circle is planned as",
               low=8, high=1024),
        Option("arcs", str, "polygon", "the path's wraps: round the n-gon (polygon), or on "
               "the circles themselves, tangents and arcs (exact, §5.4: exact length in "
               "info.arc_length, arcs drawn as circumscribed polylines)",
               choices=("polygon", "exact")))

    def _finishing(self, prepared: TreeMap, record) -> None:
        if self.options["arcs"] != "exact":
            return
        raw, circles = not self.options["inflate"], []

        def finish(path):
            if not circles:  # every circle, once: the exact path is checked against them all
                circles.extend(record(i).mec_raw if raw else record(i).vct_circle
                               for i in range(prepared.tmap.n))
            return with_exact_arcs(path, circles, prepared.tmap, self.options["sides"],
                                   prepared.origin)
        prepared.finish = finish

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
