"""One run's result: the plan, its timing, the movers, the static clearance, and what is
reported from them (`collided`, the clearances, the crowd fields, the JSON and the summary
line). Made by `run.simulation` (`execute`, `execute_online`); `collided` and `min_clearance`
are the exact verification's, never a policy's own belief."""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from functools import cached_property

from ..motion import Mover, ScheduleResult
from ..planners import PlanResult
from ..scenario import Scenario
from .crowd_metrics import crowd_metrics
from .online import REPLAN
from .people import disc_note, discs_for_footprints, ended_note, sparse_note, start_note
from .verify import StaticClearance

__all__ = ["SimulationResult"]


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
    planning_ms: tuple[float, ...] = ()  # per control step, online runs only
    trace: tuple = ()  # online runs asked to record it: a `online.StepRecord` per step

    @property
    def crowd(self) -> dict | None:
        """The fields of a run among people (`run.crowd_metrics`), the same for every policy;
        None without a run. A copy of what was computed once for the run."""
        return copy.deepcopy(self._crowd)

    @cached_property
    def _crowd(self) -> dict | None:
        if self.schedule is None:
            return None
        return crowd_metrics(self.schedule.trajectory, self.movers, self.scenario.robot.radius,
                             self.dt, self.status == "arrived", self.static.gap,
                             self.planning_ms, self.scenario.workspace.metre)

    @property
    def predictions(self) -> tuple:
        """The people as predicted at each step (`online.Predicted`), from `trace`."""
        return tuple(step.people for step in self.trace)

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
        """Seconds from t = 0 until the robot is at the goal (not rounded to a step), rounded
        to 1e-12 s as `Trajectory.rows` rounds its seconds: the last row's time, to the bit."""
        return round(self.schedule.arrival_time * self.dt, 12) if self.schedule else None

    @property
    def collided(self) -> bool:
        """The robot's disc overlapped a person, a static obstacle or the border (touching
        is allowed)."""
        return self.schedule is not None and (bool(self.schedule.collided) or self.hit_static)

    @property
    def hit_static(self) -> bool:
        """The robot's disc overlapped a static obstacle or the border (touching is allowed)."""
        return self.schedule is not None and bool(self.static.gap < -self.scenario.tolerance)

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

    @property
    def info(self) -> dict:
        """What to know beside the numbers: `movers_as_discs`, the polygon movers checked as
        their enclosing discs, and `notes`, sentences saying so and why planning failed or
        a budget ran out (the planner's own fields are in `plan.info`)."""
        return {"movers_as_discs": discs_for_footprints(self.scenario, self.movers),
                "notes": list(self._notes)}

    @cached_property
    def _notes(self) -> tuple[str, ...]:
        online = sparse_note(self.scenario) if self.policy == REPLAN else None
        notes = (self.plan.info.get("reason"), self._unsafe_note(),
                 disc_note(self.scenario, self.movers),
                 start_note(self.scenario, self.movers), online,
                 ended_note(self.scenario, self.arrival_time))
        return tuple(n for n in notes if n)

    def _unsafe_note(self) -> str | None:
        """Why a timing policy gave up: what it tried, whom the least bad timing meets."""
        if self.status != "no_safe_schedule":
            return None
        return (f"no timing the {self.policy} policy tries keeps this path clear of the "
                f"people: the least bad one, shown, meets {self.clearance_mover} at "
                f"{self.clearance_time:.2f} s. The path was planned round the static "
                f"obstacles only; --online (policy replan) replans it round the people")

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
            "plan_info": self.plan.info, "info": self.info, "crowd": self.crowd,
            **({"warnings": self.plan.info["warnings"]} if self.plan.info.get("warnings")
               else {}),
        }

    def summary(self) -> str:
        """One line for the run; then a line for a budget that ran out and for each note."""
        reason = self.plan.info.get("reason")
        if self.schedule is None:
            line = f"{self._head}: {reason}" if reason else self._head
        else:
            line = self._run_line() + (f"\nwarning: {reason}" if reason else "")
        return line + "".join(f"\nnote: {n}" for n in self._notes if n != reason)

    @property
    def _head(self) -> str:
        return f"{self.planner} + {self.policy}: {self.status}"

    def _run_line(self) -> str:
        gap = ("no people" if self.people_clearance is None else
               f"min clearance to people {self.people_clearance:.4g} ({self.clearance_mover} "
               f"at {self.clearance_time:.2f} s)")
        return (f"{self._head} at step {self.arrival_step} ({self.arrival_time:.2f} s), "
                f"path {self.length:.7g}, delay {self.delay_time:.4g} s, {gap}, "
                f"{self._collisions_text()}")

    def _collisions_text(self) -> str:
        """The run's verdict: "no collision", or "COLLIDED" and with whom: the people it
        moved into (caused), those who walked into it (suffered, `run.crowd_metrics`), each
        marked when their track began at the robot, and the obstacle or border it
        overlapped."""
        if not self.collided:
            return "no collision"
        crowd = self._crowd
        appeared = set(crowd["appeared_into"])
        parts = [f"{kind} " + ", ".join(f"{i} (appeared at the robot)" if i in appeared else i
                                        for i in ids)
                 for kind, ids in (("caused", crowd["caused_by"]),
                                   ("suffered", crowd["suffered_from"])) if ids]
        if self.hit_static:
            parts.append(f"into {self.static.to}")
        return "COLLIDED" + (f": {'; '.join(parts)}" if parts else "")
