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

    @property
    def length(self) -> float:
        return path_length(self.path) if self.path else math.inf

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
        start, goal = tuple(map(float, start)), tuple(map(float, goal))
        back = self.origin
        to_local = (-back[0], -back[1])
        result = self._query(*shifted((start, goal), to_local))
        path, tree = result.path, result.tree
        if back != (0.0, 0.0):
            path = _path_in_world(path, back, start, goal)
            tree = tuple(shifted(edge, back) for edge in tree)
        cpu = time.process_time() - t0
        return PlanResult(result.status, self.planner_name, path, cpu,
                          result.nodes_expanded, tree,
                          {**result.info, "prepare_seconds": self.prepare_seconds,
                           "query_seconds": cpu})

    prepare_seconds: float = 0.0
    origin: Point = (0.0, 0.0)  # the local frame's origin, in the scene's coordinates


class Planner(ABC):
    name: str
    capabilities: Capabilities
    defaults: dict = {}

    def __init__(self, **options):
        unknown = set(options) - set(self.defaults)
        if unknown:
            raise PlannerError(f"planner {self.name!r}: unknown option(s) "
                               f"{', '.join(sorted(unknown))}; known: "
                               f"{', '.join(sorted(self.defaults)) or 'none'}")
        self.options = {**self.defaults, **options}
        self._check_options()

    def _check_options(self) -> None:
        """Subclasses raise PlannerError for out-of-range option values."""

    def _choice(self, key: str, allowed: tuple) -> None:
        if self.options[key] not in allowed:
            raise PlannerError(f"planner {self.name!r}: option {key}={self.options[key]!r} "
                               f"is not one of {', '.join(map(repr, allowed))}")

    @abstractmethod
    def _prepare(self, scenario: Scenario) -> PreparedMap: ...

    def prepare(self, scenario: Scenario) -> PreparedMap:
        t0 = time.process_time()
        origin, local = _local_frame(scenario)
        prepared = self._prepare(without_specks(local))
        prepared.planner_name = self.name
        prepared.origin = origin
        prepared.prepare_seconds = time.process_time() - t0
        return prepared

    def plan(self, scenario: Scenario) -> PlanResult:
        """One-shot planning: preparation plus one query, both counted in cpu_seconds."""
        prepared = self.prepare(scenario)
        result = prepared.query(scenario.robot.start, scenario.robot.goal)
        return replace(result, cpu_seconds=result.cpu_seconds + prepared.prepare_seconds)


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
