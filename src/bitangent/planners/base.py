"""One planner interface and one result type, shared by every planner.

A planner is configured once (its options go to the constructor), prepared once per static
map (`prepare`), and queried many times (`query`). Failure is a status, not an exception.

Every planner computes in a local frame: `prepare` moves a map far from the origin next to
it (`geometry.local_origin`, an exact subtraction), and `query` moves the path and the tree
back, so a 10 m map at UTM coordinates is planned as precisely as the same map at 0. Lengths
do not change with the frame; the path's ends are the caller's start and goal, bit for bit.
"""

from __future__ import annotations

import math
import time
from abc import ABC, abstractmethod
from dataclasses import dataclass, field, replace
from enum import Enum

from ..errors import PlannerError, ScenarioError
from ..geometry import local_origin, path_length, shifted
from ..models import without_specks
from ..scenario import Scenario, translated
from ..scenario.checks import point
from ..scenario.model import scenario_given
from .options import Option

__all__ = ["Status", "PlanResult", "Planner", "PreparedMap", "Capabilities"]

Point = tuple[float, float]


class Status(str, Enum):
    SOLVED = "solved"
    NO_PATH = "no_path"
    INVALID_START = "invalid_start"
    INVALID_GOAL = "invalid_goal"
    BUDGET_EXHAUSTED = "budget_exhausted"

    def __str__(self) -> str:
        return self.value


@dataclass(frozen=True)
class PlanResult:
    status: Status
    planner: str
    path: tuple[Point, ...] = ()
    cpu_seconds: float = 0.0
    nodes_expanded: int = 0
    tree: tuple[tuple[Point, Point], ...] = field(default=(), repr=False, compare=False)
    info: dict = field(default_factory=dict, compare=False)
    # for pictures of the tree: the tangents found blocked, and the branch the tree chose
    # (before any shortcut); PST and VCT fill them in
    blocked: tuple[tuple[Point, Point], ...] = field(default=(), repr=False, compare=False)
    tree_path: tuple[Point, ...] = field(default=(), repr=False, compare=False)

    @property
    def length(self) -> float:
        return path_length(self.path) if self.path else math.inf

    @property
    def geometry(self):
        """The path as a shapely LineString (an empty one when there is no path)."""
        from shapely.geometry import LineString

        if len(self.path) == 1:
            return LineString([self.path[0], self.path[0]])
        return LineString(self.path)

    @property
    def ok(self) -> bool:
        """A usable path came back (solved, or the best found before a budget ran out)."""
        return bool(self.path)

    def to_json(self) -> dict:
        return {
            "status": self.status.value,
            "planner": self.planner,
            "path": [list(p) for p in self.path],
            "length": self.length if self.path else None,
            "cpu_seconds": self.cpu_seconds,
            "nodes_expanded": self.nodes_expanded,
            **({"info": self.info} if self.info else {}),
        }


@dataclass(frozen=True)
class Capabilities:
    exact: bool               # returns the shortest path on its obstacle model
    obstacle_model: str       # "convex hulls", "enclosing circles", "polygons"


class PreparedMap(ABC):
    """A static map made ready for queries by one planner."""

    planner_name: str

    @abstractmethod
    def _query(self, start: Point, goal: Point) -> PlanResult: ...

    def query(self, start: Point, goal: Point) -> PlanResult:
        t0 = time.process_time()
        try:
            start, goal = tuple(map(float, start)), tuple(map(float, goal))
            bad = len(start) != 2 or len(goal) != 2 or not all(map(math.isfinite, start + goal))
        except (TypeError, ValueError):
            bad = True
        if bad:  # cheap in the loop; only then does `point` find and name what is wrong
            start, goal = point(start, "start"), point(goal, "goal")
        back = self.origin
        to_local = (-back[0], -back[1])
        result = self._query(*shifted((start, goal), to_local))
        path, tree, blocked, tree_path = (result.path, result.tree, result.blocked,
                                          result.tree_path)
        if len(path) == 1:  # start on the goal: the two, as every planner gives it
            path = (start, goal)
        elif back != (0.0, 0.0):
            path = _path_in_world(path, back, start, goal)
            tree, blocked = ([shifted(edge, back) for edge in edges] for edges in (tree, blocked))
            tree_path = _path_in_world(tree_path, back, start, goal)
        cpu = time.process_time() - t0
        return PlanResult(result.status, self.planner_name, path, cpu,
                          result.nodes_expanded, tuple(tree),
                          {**result.info, "prepare_seconds": self.prepare_seconds,
                           "query_seconds": cpu,
                           **_warnings_of(self.warnings, result.info)},
                          tuple(blocked), tuple(tree_path))

    prepare_seconds: float = 0.0
    warnings: tuple[str, ...] = ()
    origin: Point = (0.0, 0.0)  # the local frame's origin, in the scene's coordinates


class Planner(ABC):
    """A planner: its name, what it can do (`capabilities`) and the options it takes
    (`option_specs`: each with a type, a range or choices, a default and a line of help)."""

    name: str
    capabilities: Capabilities
    option_specs: tuple[Option, ...] = ()

    def __init__(self, **options):
        specs = self.specs()
        unknown = sorted(set(options) - set(specs))
        if unknown:
            raise PlannerError(f"planner {self.name!r}: unknown option "
                               f"{', '.join(map(repr, unknown))}; valid: "
                               f"{', '.join(sorted(specs)) or 'none'}")
        self.options = {key: spec.check(options[key], self.name) if key in options
                        else spec.default for key, spec in specs.items()}

    @classmethod
    def specs(cls) -> dict[str, Option]:
        return {spec.name: spec for spec in cls.option_specs}

    @classmethod
    def read_options(cls, texts: dict[str, str]) -> dict:
        """Options as typed on a command line (`{"max_nodes": "500"}`), each read by its
        option's type; the constructor then checks them as it checks values from code."""
        specs = cls.specs()
        return {key: specs[key].read(text) if key in specs else text
                for key, text in texts.items()}

    def _warnings(self, scenario: Scenario) -> tuple[str, ...]:
        """What the caller must know about a result that the status does not say."""
        clearance = scenario.robot.clearance
        if self.options.get("inflate", True) or clearance == 0:
            return ()
        return (f"inflate=false plans for a point robot: the path may pass within the "
                f"robot's clearance ({clearance:g}: radius plus static margin) of obstacles "
                f"and walls, so it is not safe for the robot's disc",)

    @abstractmethod
    def _prepare(self, scenario: Scenario) -> PreparedMap: ...

    def prepare(self, scenario: Scenario) -> PreparedMap:
        scenario_given(scenario)
        t0 = time.process_time()
        origin, local = _local_frame(scenario)
        prepared = self._prepare(without_specks(local))
        prepared.planner_name = self.name
        prepared.warnings = self._warnings(scenario)
        prepared.origin = origin
        prepared.prepare_seconds = time.process_time() - t0
        return prepared

    def plan(self, scenario: Scenario) -> PlanResult:
        """One-shot planning: preparation plus one query, both counted in cpu_seconds."""
        prepared = self.prepare(scenario)
        result = prepared.query(scenario.robot.start, scenario.robot.goal)
        return replace(result, cpu_seconds=result.cpu_seconds + prepared.prepare_seconds)


def _warnings_of(prepared: tuple[str, ...], info: dict) -> dict:
    """The map's warnings and the query's own, under one key (none: no key)."""
    warnings = list(prepared) + list(info.get("warnings", ()))
    return {"warnings": warnings} if warnings else {}


def _path_in_world(path, back: Point, start: Point, goal: Point) -> tuple[Point, ...]:
    """A local path moved back; its ends are the query's own points, not their round trip."""
    if len(path) <= 1:
        return (start,) * len(path)
    return (start, *shifted(path[1:-1], back), goal)


def _local_frame(scenario: Scenario) -> tuple[Point, Scenario]:
    """(origin, the scenario moved so that origin is at 0). The move is exact wherever the
    robot can be; should it round a far-away polygon into a degenerate one, the scene is
    planned where it is."""
    ox, oy = local_origin(scenario.workspace.min, scenario.workspace.max)
    try:
        return (ox, oy), translated(scenario, (-ox, -oy))
    except ScenarioError:
        return (0.0, 0.0), scenario
