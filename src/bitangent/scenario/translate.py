"""The same scene in another frame: every coordinate plus an offset.

The copy is built by the values' constructors, so it is checked like any other scene: an
offset that rounds a polygon into a degenerate one raises `ScenarioError`.

>>> from bitangent.scenario import Scenario
>>> s = Scenario.from_dict({"workspace": {"min": [500000, 4200000], "max": [500010, 4200010]},
...                         "robot": {"start": [500001, 4200001], "goal": [500009, 4200009]}})
>>> translated(s, (-500000.0, -4200000.0)).robot.goal
(9.0, 9.0)
"""

from __future__ import annotations

from dataclasses import replace

from ..geometry.frame import shifted
from .model import Obstacle, Scenario
from .moving import MovingObstacle

__all__ = ["translated"]

Point = tuple[float, float]


def translated(scenario: Scenario, by: Point) -> Scenario:
    """`scenario` with every point moved by `by`; sizes, times and footprints unchanged."""
    if by == (0.0, 0.0):
        return scenario
    ws, robot = scenario.workspace, scenario.robot
    lo, hi = shifted((ws.min, ws.max), by)
    start, goal = shifted((robot.start, robot.goal), by)
    return replace(
        scenario,
        workspace=replace(ws, min=lo, max=hi),
        robot=replace(robot, start=start, goal=goal),
        obstacles=tuple(Obstacle(o.id, shifted(o.polygon, by),
                                 tuple(shifted(h, by) for h in o.holes))
                        for o in scenario.obstacles),
        moving=tuple(_moved(m, by) for m in scenario.moving))


def _moved(m: MovingObstacle, by: Point) -> MovingObstacle:
    return MovingObstacle(m.id, m.radius, m.times, shifted(m.positions, by), m.extrapolate,
                          m.footprint, m.offset, m.form)
