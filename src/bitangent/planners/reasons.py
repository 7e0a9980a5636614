"""Why a plan failed, in words and in fields: each planner's account of its own model.

Every function returns the `info` entries of a PlanResult that is not simply solved:
`reason`, one sentence a person reads, and beside it `cause` and the structured fields a
program reads (`point`, `obstacles`, `model`, `budgets`, `walls`, `gaps`, ...). The numbers in
the sentence are those fields, rounded for reading.

>>> import textwrap
>>> from bitangent import Scenario
>>> s = Scenario.from_dict({"workspace": {"min": [0, 0], "max": [10, 10]},
...     "robot": {"start": [1, 1], "goal": [9.8, 5], "radius": 0.5, "static_margin": 0.1}})
>>> why = outside_workspace(Model("pst", s, 0.6), "goal", (9.8, 5))
>>> print(textwrap.fill(why["reason"], 90))
goal lies 0.2 from the workspace border, closer than the robot's radius 0.5 plus static
margin 0.1 (0.6): outside the workspace shrunk by 0.6, by 0.4
>>> why["cause"], round(why["outside_by"], 9), round(why["border_distance"], 9)
('outside_workspace', 0.4, 0.2)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from shapely.geometry import Point, Polygon

from ..models import BORDER, Separation, inflated_obstacle
from ..scenario import Scenario

__all__ = ["Model", "outside_workspace", "outside_free_space", "inside_obstacles",
           "budget_ran_out", "separated", "tree_incomplete", "search_failed"]

EXACT = "visibility"
_LABELS = {"pst": "PST", "vct": "VCT", EXACT: "the exact planner `visibility`"}
_SHAPES = {  # one obstacle's model, and what the clearance does to it
    "pst": ("convex hull", "inflated"),
    "vct": ("enclosing circle", "grown"),
    EXACT: ("polygon", "inflated"),
}
_SHOWN_IDS = 6  # a sentence names this many obstacles, then counts the rest


def _num(x: float) -> str:
    return f"{x:.4g}"


def _apart(x: float, y: float) -> tuple[str, str]:
    """x and y with as many digits as it takes to tell them apart (4 at least): a gap 1e-6
    narrower than the robot read "1 wide, narrower than the 1"."""
    for digits in range(4, 18):
        a, b = f"{x:.{digits}g}", f"{y:.{digits}g}"
        if a != b or x == y:
            return a, b
    return a, b


@dataclass(frozen=True)
class Model:
    """What one prepared planner plans on: enough to name it in a reason."""
    planner: str
    scenario: Scenario
    clearance: float            # what the obstacles were grown by (0 with inflate=false)
    hull_model: str = "hull_cut"  # PST's and the exact planner's `model` (VCT: the default)

    @property
    def label(self) -> str:
        return _LABELS.get(self.planner, self.planner)

    @property
    def shape(self) -> str:
        """One obstacle's model, e.g. "inflated convex hull"."""
        bare, verb = _SHAPES[self.planner]
        return f"{verb} {bare}" if self.clearance > 0 else bare

    def all_shapes(self, whose: bool = True) -> str:
        """Every obstacle's model, e.g. "PST's convex hulls inflated by the robot's ..."."""
        bare, verb = _SHAPES[self.planner]
        who = ("the obstacles" if self.exact else
               f"{self.label}'s {bare}s" if whose else f"{bare}s")
        if self.clearance > 0:
            return f"{who} {verb} by {self.grown_by}"
        return who + (f", {self.grown_by}" if self.scenario.robot.clearance > 0 else "")

    @property
    def exact(self) -> bool:
        return self.planner == EXACT

    @property
    def grown_by(self) -> str:
        """What the obstacles were grown by, in words: "the robot's radius 0.5 plus ..."."""
        robot = self.scenario.robot
        if self.clearance <= 0:
            return ("not inflated (inflate=false plans for a point robot)" if robot.clearance > 0
                    else "not inflated (a point robot)")
        if robot.static_margin == 0:
            return f"the robot's radius {_num(robot.radius)}"
        return (f"the robot's radius {_num(robot.radius)} plus static margin "
                f"{_num(robot.static_margin)}")

    @property
    def grown_note(self) -> str:
        """" (the robot's radius 0.5 ...)" after a model's name; nothing for a point robot."""
        if self.clearance <= 0 and self.scenario.robot.clearance <= 0:
            return ""
        return f" ({self.grown_by})"

    @property
    def needed_width(self) -> float:
        """The narrowest opening the robot's centre passes: the clearance on either side."""
        return 2 * self.clearance


def _ids(ids, conjunction: str = "") -> str:
    """'a', 'b' and 'c' (with a conjunction), or 'a', 'b', 'c'; past a few, "and 9 more"."""
    names = [repr(i) for i in ids[:_SHOWN_IDS]]
    if len(ids) > _SHOWN_IDS:
        return ", ".join(names) + f" and {len(ids) - _SHOWN_IDS} more"
    if conjunction and len(names) > 1:
        return ", ".join(names[:-1]) + f" {conjunction} {names[-1]}"
    return ", ".join(names)


# -- invalid start or goal -----------------------------------------------------------------

def outside_workspace(model: Model, which: str, p) -> dict:
    """`which` ("start"/"goal") lies outside the box the robot's centre must stay in."""
    ws, c = model.scenario.workspace, model.clearance
    x0, y0, x1, y1 = ws.shrunk(c)
    fields = {"cause": "outside_workspace", "point": which, "clearance": c}
    if x0 > x1 or y0 > y1:
        size = f"{_num(ws.max[0] - ws.min[0])} x {_num(ws.max[1] - ws.min[1])}"
        return {"reason": f"{which} has no room: the workspace ({size}) shrunk by "
                          f"{model.grown_by} on every side is empty", **fields,
                "outside_by": None}
    outside_by = math.hypot(max(x0 - p[0], 0.0, p[0] - x1), max(y0 - p[1], 0.0, p[1] - y1))
    beyond = math.hypot(max(ws.min[0] - p[0], 0.0, p[0] - ws.max[0]),
                        max(ws.min[1] - p[1], 0.0, p[1] - ws.max[1]))
    to_border = min(p[0] - ws.min[0], ws.max[0] - p[0], p[1] - ws.min[1], ws.max[1] - p[1])
    fields |= {"outside_by": outside_by, "border_distance": to_border if beyond == 0 else -beyond}
    if beyond > 0:
        reason = (f"{which} lies outside the workspace by {_num(beyond)} (by {_num(outside_by)} "
                  f"outside the workspace shrunk by {_num(c)}, where the robot's centre stays)")
    else:
        total = f" ({_num(c)})" if model.scenario.robot.static_margin else ""
        reason = (f"{which} lies {_num(to_border)} from the workspace border, closer than "
                  f"{model.grown_by}{total}: outside the workspace shrunk by {_num(c)}, "
                  f"by {_num(outside_by)}")
    return {"reason": reason, **fields}


def inside_obstacles(model: Model, which: str, p, indices: list[int]) -> dict:
    """`which` lies inside the model of the obstacles `indices` (the deepest first)."""
    obstacles = [model.scenario.obstacles[i] for i in indices]
    first, pt = obstacles[0], Point(p)
    raw = Polygon(first.polygon, first.holes)
    inside, distance = raw.contains(pt), float(raw.distance(pt))
    ids = _ids([o.id for o in obstacles], conjunction="and")
    itself = f"{first.id!r} itself" if len(obstacles) > 1 else "the polygon itself"
    fields = {"cause": "inside_obstacle", "point": which, "obstacles": [o.id for o in obstacles],
              "model": model.shape, "hull_model": model.hull_model,
              "clearance": model.clearance, "inside_polygon": inside,
              "polygon_distance": distance}
    if model.exact:
        plural = "s" if len(obstacles) > 1 else ""
        head = (f"{which} lies inside obstacle{plural} {ids} itself" if inside else
                f"{which} lies inside obstacle{plural} {ids} grown by {model.grown_by}, "
                f"{_num(distance)} from {itself}")
        return {"reason": head, **fields}
    shapes = model.shape + ("s" if len(obstacles) > 1 else "")
    head = f"{which} lies inside {model.label}'s {shapes} of {ids}{model.grown_note}"
    if inside:
        return {"reason": f"{head}; it is inside {first.id!r} itself", **fields,
                "exact_accepts": False}
    # the exact planner on the same hull model, as the study pairs them
    exact_holds = any(inflated_obstacle(o, model.clearance, model.hull_model).contains(pt)
                      for o in obstacles)
    if exact_holds:
        tail = f"{_num(distance)} from {itself}, so the exact planner refuses it too"
    else:
        grown = " (grown by the same clearance)" if model.clearance > 0 else ""
        tail = (f"{_num(distance)} from {itself}; the exact planner `{EXACT}` "
                f"(model={model.hull_model}) plans on the polygon{grown} and accepts it")
    return {"reason": f"{head}, {tail}", **fields, "exact_accepts": not exact_holds}


def outside_free_space(model: Model, which: str) -> dict:
    """`which` lies in no piece of free space, yet no grown obstacle holds it: it is within
    the scene tolerance of their boundaries, or in a sliver of free space too thin to keep."""
    return {"reason": f"{which} lies in no piece of {model.label}'s free space, though no "
                      f"grown obstacle holds it: it is within the scene tolerance of their "
                      f"boundaries, or in a sliver of free space thinner than that",
            "cause": "outside_free_space", "point": which, "clearance": model.clearance}


# -- budgets -------------------------------------------------------------------------------

def _budget_words(b: dict) -> str:
    if b["budget"] == "nodes":
        return f"the node budget ran out ({b['count']} nodes expanded, max_nodes={b['limit']})"
    if b["budget"] == "time":
        return (f"the time budget ran out ({_num(b['count'])} s of search, "
                f"time_limit_s={_num(b['limit'])}, after {b['nodes']} nodes)")
    default = " (the default: the model's vertices + 2)" if b.get("default") else ""
    plural = "branch" if b["count"] == 1 else "branches"
    return f"the depth budget cut {b['count']} {plural} at max_depth={b['limit']}{default}"


def budget_ran_out(model: Model, budgets: list[dict], found_path: bool) -> dict:
    """A search budget stopped the tree search; `budgets` as `SearchOutcome.budgets`."""
    words = "; ".join(_budget_words(b) for b in budgets)
    options = " or ".join(b["option"] for b in budgets)
    if found_path:
        tail = (f": the path returned is the best complete one found before then, and may not "
                f"be the tree's best (raise {options} to search further)")
    else:
        tail = (f" before a path was found (raise {options}, or use the exact planner "
                f"`{EXACT}`)")
    return {"reason": f"{model.label}: {words}{tail}", "cause": "budget", "budgets": budgets,
            "fallback_path": found_path}


# -- no path -------------------------------------------------------------------------------

def separated(model: Model, sep: Separation) -> dict:
    """Start and goal lie in different pieces of the model's free space."""
    walls = _ids(list(sep.walls)) if sep.walls else ""
    if sep.border:
        walls = f"{walls} and the workspace border" if walls else "the workspace border"
    what = f" ({model.all_shapes()})" if model.grown_note or not model.exact else ""
    reason = (f"start and goal lie in different pieces of free space: the {sep.enclosed}'s "
              f"piece (area {_num(sep.area)}) is walled in by {walls}{what}")
    if sep.gaps:
        reason += "; " + _gap_words(model, sep)
    gaps = [{"between": list(g.between), "width": g.width} for g in sep.gaps]
    return {"reason": reason, "cause": "disconnected", "enclosed": sep.enclosed,
            "walls": list(sep.walls), "border": sep.border, "area": sep.area, "gaps": gaps,
            "needed_width": model.needed_width, "model": model.shape}


def _gap_words(model: Model, sep: Separation) -> str:
    gap, need = sep.gaps[0], model.needed_width
    width, needed = _apart(gap.width, need)
    a, b = (x if x == BORDER else repr(x) for x in gap.between)
    head = (f"the widest opening they close is {width} wide, between {a} and {b}"
            if len(sep.gaps) > 1 else f"the opening they close is {width} wide, "
                                      f"between {a} and {b}")
    if gap.width < need:
        return (f"{head}, narrower than the {needed} the robot needs (twice its clearance "
                f"{_num(need / 2)})")
    if model.exact:
        return f"{head}: wide enough for the robot ({needed}), closed by the mitred corners"
    return (f"{head}: wide enough for the robot ({needed}), closed by {model.label}'s "
            f"{model.shape}s; the exact planner `{EXACT}` plans on the polygons themselves")


def tree_incomplete(model: Model, options: dict, direct_blockers=()) -> dict:
    """The tree found nothing though its model's free space joins start and goal;
    `direct_blockers`: the ids the search's own test finds in the way of start-goal."""
    hint = ""
    if options.get("blocking") == "paper_line":
        behind = (f"the circle of {_ids(direct_blockers)} comes nearer than its radius to the "
                  f"infinite line through start and goal (beyond either end too), so the "
                  f"straight way counts as blocked; and " if direct_blockers else "")
        hint = (f" (blocking=paper_line, eqs. 1-4 as printed: {behind}the infinite line from "
                f"a corner of an obstacle always meets that obstacle's own circle, so no branch "
                f"that turns at an obstacle ever sees the goal)")
    elif options.get("blocked") == "drop":
        hint = " (blocked=drop drops tangent points that are themselves blocked)"
    elif options.get("blocked") == "wrap_cluster":
        hint = " (blocked=wrap_cluster swings round a blocking cluster on one side only)"
    reason = (f"{model.label}'s tangent tree found no path, though its model "
              f"({model.all_shapes(whose=False)}) leaves start and goal connected: the tree "
              f"does not try every way round{hint}; the exact planner `{EXACT}` finds a path "
              f"whenever one exists")
    return {"reason": reason, "cause": "tree_incomplete", "model": model.shape,
            "blocked": options.get("blocked"), "blocking": options.get("blocking"),
            "direct_blockers": list(direct_blockers)}


def search_failed(model: Model) -> dict:
    """No path inside one piece of free space: a planner bug, reported rather than hidden."""
    return {"reason": f"{model.label} found no path though start and goal lie in the same "
                      f"piece of free space (a bug: please report it with the input file)",
            "cause": "search_failed"}
