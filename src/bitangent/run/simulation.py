"""Running a scenario through time: plan the path, time it among the people, verify it.

The planner fixes *where* the robot goes (static obstacles only); a policy fixes *when*
(spec §6, path-velocity decomposition). Whatever the policy believed, the run is verified with
the exact continuous clearance, so a collision is always reported, never hidden.

This is the one run path: `simulate` (and so `bitangent simulate`) is `plan` then `execute`,
and the study calls `execute` on its own plans, so both report the same quantities with the
same meaning. Seconds outside, steps inside (the motion layer); `*_steps` fields say so.

>>> import bitangent
>>> s = bitangent.Scenario.from_dict({"workspace": {"min": [-2, -10], "max": [22, 10]},
...     "robot": {"start": [0, 0], "goal": [20, 0], "radius": 1.0, "speed": 1.0, "dt": 0.5},
...     "moving": [{"id": "p", "radius": 1.0, "start": [10, -10], "velocity": [0, 1]}]})
>>> r = simulate(s, policy="delay")
>>> r.status, r.delay_steps, r.delay_time, r.arrival_step, r.arrival_time, r.collided
('arrived', 3, 1.5, 23, 11.5, False)
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..motion import Mover, ScheduleResult, check_timing, time_path
from ..planners import PlanResult, get_planner
from ..scenario import Scenario
from .people import movers_of
from .verify import StaticClearance, static_clearance

__all__ = ["SimulationResult", "simulate", "execute"]


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """One run: the static plan, its timing (None when planning failed), the movers used, and
    the path's static clearance (computed once, when the run is made).

    `status` is "arrived", "no_safe_schedule", or the planner's failure ("no_path",
    "invalid_start", ...). `collided` is the exact verdict; `ok` means arrived without collision.
    """

    status: str
    planner: str
    policy: str
    plan: PlanResult
    schedule: ScheduleResult | None
    movers: tuple[Mover, ...]
    scenario: Scenario = field(repr=False)
    static: StaticClearance | None = None

    @property
    def dt(self) -> float:
        return self.scenario.robot.dt

    @property
    def path(self) -> tuple:
        return self.plan.path

    @property
    def length(self) -> float | None:
        return self.plan.length if self.plan.path else None

    @property
    def delay_steps(self) -> float | None:
        """Time lost against leaving at once at full speed, in steps."""
        return self.schedule.delay_steps if self.schedule else None

    @property
    def delay_time(self) -> float | None:
        """Time lost against leaving at once at full speed, in seconds."""
        return self.schedule.delay_steps * self.dt if self.schedule else None

    @property
    def arrival_step(self) -> int | None:
        """The first whole step at which the robot is at the goal."""
        return self.schedule.arrival_step if self.schedule else None

    @property
    def arrival_time(self) -> float | None:
        """Seconds from t = 0 until the robot is at the goal (exact, not rounded to a step)."""
        return self.schedule.arrival_time * self.dt if self.schedule else None

    @property
    def collided(self) -> bool:
        """The robot's disc overlapped a person, a static obstacle or the border (touching
        is allowed)."""
        if self.schedule is None:
            return False
        return bool(self.schedule.collided or self.static.gap < -self.scenario.tolerance)

    @property
    def people_clearance(self) -> float | None:
        """Smallest gap to any person over the whole run, exact in continuous time; None
        without people (or without a run)."""
        if self.schedule is None or not math.isfinite(self.schedule.min_clearance):
            return None
        return self.schedule.min_clearance

    @property
    def clearance_time(self) -> float | None:
        """When (seconds) the smallest gap to a person occurred; None without one."""
        return None if self.people_clearance is None else self.schedule.clearance_time * self.dt

    @property
    def clearance_mover(self) -> str | None:
        return None if self.people_clearance is None else self.schedule.clearance_mover

    @property
    def static_clearance(self) -> StaticClearance | None:
        """(smallest gap, to what) between the robot's disc anywhere on its path and the
        static obstacles or the workspace border; None without a run."""
        return self.static if self.schedule is not None else None

    @property
    def min_clearance(self) -> float | None:
        """Smallest gap to anything (people, static obstacles, border) over the whole run."""
        gaps = [g for g in (self.people_clearance,
                            self.static_clearance.gap if self.static_clearance else None)
                if g is not None]
        return min(gaps) if gaps else None

    @property
    def ok(self) -> bool:
        return self.status == "arrived" and not self.collided

    def rows(self) -> list[list[float]]:
        """[[t_seconds, x, y], ...] at every step and every turn between steps, to arrival."""
        return self.schedule.to_rows(self.dt) if self.schedule else []

    def to_json(self) -> dict:
        static = self.static_clearance
        return {
            "status": self.status, "planner": self.planner, "policy": self.policy,
            "plan_status": self.plan.status.value,
            "path": [list(p) for p in self.path], "length": self.length,
            "delay_steps": self.delay_steps, "delay_time": self.delay_time,
            "arrival_step": self.arrival_step, "arrival_time": self.arrival_time,
            "dt": self.dt, "collided": self.collided, "min_clearance": self.min_clearance,
            "min_people_clearance": self.people_clearance,
            "clearance_time": self.clearance_time, "clearance_mover": self.clearance_mover,
            "min_static_clearance": static.gap if static else None,
            "static_clearance_to": static.to if static else None,
            "trajectory": self.rows(),
        }

    def summary(self) -> str:
        head = f"{self.planner} + {self.policy}: {self.status}"
        if self.schedule is None:
            return head
        gap = ("no people" if self.people_clearance is None else
               f"min clearance {self.people_clearance:.4g} ({self.clearance_mover} "
               f"at {self.clearance_time:.2f} s)")
        return (f"{head} at step {self.arrival_step} ({self.arrival_time:.2f} s), "
                f"path {self.length:.7g}, delay {self.delay_time:.4g} s, {gap}, "
                f"{'COLLIDED' if self.collided else 'no collision'}")


def execute(scenario: Scenario, plan: PlanResult, policy: str = "delay", *, d_max: int = 2000,
            people_margin: float = 0.0, by_delay: ScheduleResult | None = None,
            static: StaticClearance | None = None) -> SimulationResult:
    """Time a planned path among the scenario's people by `policy`, and verify the run.

    `plan` must come from a planner run on this scenario's static obstacles. `by_delay` (the
    delay policy's schedule for the same inputs) lets `wait` start from it; `static` is the
    path's static clearance when the caller has it already (it depends on the path only).
    """
    check_timing(policy, d_max)
    movers = movers_of(scenario)
    if not plan.path:
        return SimulationResult(plan.status.value, plan.planner, policy, plan, None, movers,
                                scenario)
    robot = scenario.robot
    timed = time_path(policy, np.asarray(plan.path, dtype=float), robot.speed, robot.radius,
                      movers, d_max=d_max, people_margin=float(people_margin), by_delay=by_delay)
    static = static if static is not None else static_clearance(scenario, plan.path)
    return SimulationResult(timed.status, plan.planner, policy, plan, timed, movers, scenario,
                            static)


def simulate(scenario: Scenario, planner: str = "pst", policy: str = "delay", *,
             d_max: int = 2000, people_margin: float = 0.0, margin: float | None = None,
             **planner_options) -> SimulationResult:
    """Plan `scenario` with `planner`, time the path among its people by `policy`, verify it.

    `d_max` caps the start delay in steps (and the wait policy's time budget beyond the free
    run); `people_margin` is extra clearance demanded from people; other options go to the
    planner. `margin` is the deprecated name of `people_margin`.
    """
    if margin is not None:
        warnings.warn("simulate(margin=...) is deprecated; use people_margin=...",
                      DeprecationWarning, stacklevel=2)
        people_margin = margin
    check_timing(policy, d_max)
    plan = get_planner(planner, **planner_options).plan(scenario)
    return execute(scenario, plan, policy, d_max=d_max, people_margin=people_margin)
