"""bitangent: tangent-based path planning among polygons and moving obstacles.

Plan a path with `plan`, time it among moving obstacles with `simulate`.

>>> import bitangent
>>> s = bitangent.Scenario.from_dict({"workspace": {"min": [0, 0], "max": [10, 10]},
...     "robot": {"start": [1, 5], "goal": [9, 5]},
...     "obstacles": [{"polygon": [[4, 4], [6, 4], [6, 6], [4, 6]]}]})
>>> r = bitangent.plan(s, planner="visibility")
>>> r.status.value, round(r.length, 6)
('solved', 8.324555)
"""

from __future__ import annotations

__version__ = "0.1.0"

from .errors import (BitangentError, ConfigError, GeometryError, MissingExtraError, MotionError,
                     OutputError, PlannerError, ScenarioError)
from .maps import OccupancyMap, from_occupancy, load_map
from .planners import PLANNERS, PlanResult, Status, get_planner
from .run import POLICIES, SimulationResult, execute, simulate
from .scenario import MovingObstacle, Obstacle, Robot, Scenario, Workspace, load, loads

__all__ = [
    "load", "loads", "plan", "simulate", "execute", "SimulationResult", "POLICIES",
    "Scenario", "Workspace", "Robot", "Obstacle", "MovingObstacle",
    "PlanResult", "Status", "PLANNERS", "get_planner",
    "from_occupancy", "load_map", "OccupancyMap",
    "BitangentError", "ScenarioError", "PlannerError", "MotionError", "GeometryError",
    "ConfigError", "OutputError", "MissingExtraError",
]


def plan(scenario: Scenario, planner: str = "pst", **options) -> PlanResult:
    """Plan from the scenario's start to its goal around its static obstacles."""
    return get_planner(planner, **options).plan(scenario)
