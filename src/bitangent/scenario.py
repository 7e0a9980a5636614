"""Scenario, Obstacle, MovingObstacle, Robot: immutable values, valid once they exist.

>>> s = Scenario.from_dict({"workspace": {"min": [0, 0], "max": [10, 10]},
...                         "robot": {"start": [1, 1], "goal": [9, 9]},
...                         "obstacles": [{"polygon": [[4, 4], [6, 4], [5, 6]]}]})
>>> s.obstacles[0].id, s.robot.radius
('obstacle-0', 0.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .errors import ScenarioError
from .schema import structure_errors

__all__ = ["Workspace", "Robot", "Obstacle", "MovingObstacle", "Scenario", "MAX_VERTICES"]

MAX_VERTICES = 200_000  # all polygons together; larger maps are refused, not left to hang

Point = tuple[float, float]


@dataclass(frozen=True)
class Workspace:
    min: Point
    max: Point

    @property
    def diagonal(self) -> float:
        return math.dist(self.min, self.max)

    def contains(self, p: Point, margin: float = 0.0) -> bool:
        return (self.min[0] + margin <= p[0] <= self.max[0] - margin
                and self.min[1] + margin <= p[1] <= self.max[1] - margin)


@dataclass(frozen=True)
class Robot:
    start: Point
    goal: Point
    radius: float = 0.0
    speed: float = 1.0   # distance per step
    dt: float = 0.1      # seconds per step
    margin: float = 0.0  # extra clearance added to the radius when planning


@dataclass(frozen=True)
class Obstacle:
    id: str
    polygon: tuple[Point, ...]
    holes: tuple[tuple[Point, ...], ...] = ()


@dataclass(frozen=True)
class MovingObstacle:
    """A shape translating along a piecewise-linear motion of its reference point.

    `times` are seconds; the collision disc (radius `radius`) is centred at the position plus
    `offset` (the footprint's enclosing-circle centre). With `extrapolate` the motion goes on
    at constant velocity beyond the samples; otherwise the obstacle is absent outside them.
    """
    id: str
    radius: float
    times: tuple[float, ...]
    positions: tuple[Point, ...]
    extrapolate: bool = True
    footprint: tuple[Point, ...] | None = None
    offset: Point = (0.0, 0.0)
    form: str = "velocity"


@dataclass(frozen=True)
class Scenario:
    workspace: Workspace
    robot: Robot
    obstacles: tuple[Obstacle, ...] = ()
    moving: tuple[MovingObstacle, ...] = ()
    name: str = "scenario"
    source: str = field(default="", compare=False)

    @classmethod
    def from_dict(cls, data, source: str = "") -> "Scenario":
        from .validation import scenario_from_dict
        return scenario_from_dict(data, source)

    def to_dict(self) -> dict:
        from .validation import scenario_to_dict
        return scenario_to_dict(self)

    def with_robot(self, **changes) -> "Scenario":
        from dataclasses import replace
        return replace(self, robot=replace(self.robot, **changes))


def check_structure(data, source: str) -> None:
    errors = structure_errors(data)
    if errors:
        more = f" (and {len(errors) - 3} more)" if len(errors) > 3 else ""
        raise ScenarioError(f"{source or 'scenario'}: {'; '.join(errors[:3])}{more}")
