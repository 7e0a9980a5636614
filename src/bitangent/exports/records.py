"""What an export holds, whatever its format: the obstacles, the plan, and timed samples of
the robot and of the people, in seconds and world coordinates.

For `plan` there is no run: the robot's samples are the path's waypoints, timed as if driven
at the robot's top speed without stopping. For `simulate` they are the run's trajectory (every
step, every turn between steps, the arrival) and the people are sampled at the same instants
(when present).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Record", "of_plan", "of_run"]


@dataclass(frozen=True)
class Record:
    scenario: object            # the Scenario
    plan: object                # the PlanResult
    robot: tuple                # ((t, x, y), ...)
    people: tuple = ()          # ((t, id, x, y), ...)
    run_status: str | None = None   # simulate's status ("arrived", ...), None for plan

    @property
    def status(self) -> str:
        return self.run_status or self.plan.status.value


def of_plan(scenario, plan) -> Record:
    speed = scenario.robot.max_speed
    t, rows = 0.0, []
    for i, p in enumerate(plan.path):
        t += math.dist(plan.path[i - 1], p) / speed if i else 0.0
        rows.append((t, float(p[0]), float(p[1])))
    return Record(scenario, plan, tuple(rows))


def of_run(result) -> Record:
    robot = tuple(tuple(row) for row in result.rows())
    times = np.array([row[0] for row in robot])
    people = []
    for mover in result.movers:
        at = mover.position(times / result.dt) if len(times) else np.empty((0, 2))
        people += [(float(t), mover.id, float(x), float(y))
                   for t, (x, y) in zip(times, at) if math.isfinite(x)]
    people.sort(key=lambda row: (row[0], row[1]))
    return Record(result.scenario, result.plan, robot, tuple(people), result.status)
