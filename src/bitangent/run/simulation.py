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
from dataclasses import dataclass, field, replace
from numbers import Real

import numpy as np

from ..errors import MotionError
from ..motion import POLICY_HELP as TIMING_HELP
from ..motion import Mover, ScheduleResult, check_timing, reverified, time_path
from ..planners import PlanResult, get_planner
from ..scenario import Scenario
from .crowd_metrics import crowd_metrics
from .online import ONLINE_PLANNER, REPLAN, drive_online
from .people import (check_footprints, disc_note, discs_for_footprints, movers_of, sparse_note,
                     start_note)
from .verify import StaticClearance, static_clearance

__all__ = ["SimulationResult", "simulate", "execute", "execute_online", "delay_cap",
           "DEFAULT_D_MAX",
           "POLICIES", "POLICY_HELP"]

DEFAULT_D_MAX = 2000  # the default cap on the start delay, in steps
POLICY_HELP = {**TIMING_HELP, REPLAN: "online: observe the past, predict people, replan the "
                                      "timing and the path every step (exact planner)"}
POLICIES = tuple(POLICY_HELP)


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
        None without a run."""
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
                "notes": self._notes()}

    def _notes(self) -> list[str]:
        online = sparse_note(self.scenario) if self.policy == REPLAN else None
        return [n for n in (self.plan.info.get("reason"), disc_note(self.scenario, self.movers),
                            start_note(self.scenario, self.movers), online) if n]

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
        return line + "".join(f"\nnote: {n}" for n in self._notes() if n != reason)

    @property
    def _head(self) -> str:
        return f"{self.planner} + {self.policy}: {self.status}"

    def _run_line(self) -> str:
        gap = ("no people" if self.people_clearance is None else
               f"min clearance {self.people_clearance:.4g} ({self.clearance_mover} "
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
        crowd = self.crowd
        appeared = set(crowd["appeared_into"])
        parts = [f"{kind} " + ", ".join(f"{i} (appeared at the robot)" if i in appeared else i
                                        for i in ids)
                 for kind, ids in (("caused", crowd["caused_by"]),
                                   ("suffered", crowd["suffered_from"])) if ids]
        if self.hit_static:
            parts.append(f"into {self.static.to}")
        return "COLLIDED" + (f": {'; '.join(parts)}" if parts else "")


def execute(scenario: Scenario, plan: PlanResult, policy: str = "delay", *,
            d_max: int | None = None, max_delay: float | None = None,
            people_margin: float | None = None, by_delay: ScheduleResult | None = None,
            static: StaticClearance | None = None, predictor: str = "smooth",
            truth: Scenario | None = None, footprints: str = "polygon") -> SimulationResult:
    """Time a planned path among the scenario's people by `policy`, and verify the run.

    `plan` must come from a planner run on this scenario's static obstacles. The start delay
    is capped by `d_max` steps or `max_delay` seconds (not both; default 2000 steps);
    `people_margin` defaults to the scenario's `robot.people_margin`. `by_delay` (the
    delay policy's schedule for the same inputs) lets `wait` start from it; `static` is the
    path's static clearance when the caller has it already (it depends on the path only).
    Policy `replan` ignores `plan` and drives online, people predicted by `predictor`.
    `truth` is the same scene with people as they really move (noisy observations, bounces):
    the policy times the path against `scenario`'s people, the run is verified against
    `truth`'s, and the result's movers are the true ones. `replan` sees only the past, so
    it is driven among `truth`'s people (its robot and walls still `scenario`'s): it senses
    where they really were, not the straight walk the offline policies are given.
    `footprints`: a polygon mover is timed and verified as its polygon, or as its enclosing
    disc ("disc"); the online policy predicts discs whatever it is, and is verified on the
    polygons.
    """
    d_max, people_margin = _timing(scenario, policy, d_max, max_delay, people_margin)
    check_footprints(footprints)
    if policy == REPLAN:
        world = scenario if truth is None else replace(scenario, moving=truth.moving)
        return execute_online(world, predictor, people_margin=people_margin)
    movers = movers_of(scenario, footprints)
    if not plan.path:
        return SimulationResult(plan.status.value, plan.planner, policy, plan, None, movers,
                                scenario)
    robot = scenario.robot
    timed = time_path(policy, np.asarray(plan.path, dtype=float), robot.speed, robot.radius,
                      movers, d_max=d_max, people_margin=float(people_margin), by_delay=by_delay)
    if truth is not None:
        movers = movers_of(truth, footprints)
        timed = reverified(timed, movers, robot.radius)
    static = static if static is not None else static_clearance(scenario, plan.path)
    return SimulationResult(timed.status, plan.planner, policy, plan, timed, movers, scenario,
                            static)


def execute_online(scenario: Scenario, predictor: str = "smooth", *,
                   people_margin: float | None = None, horizon: float | None = None,
                   record_predictions: bool = False) -> SimulationResult:
    """Drive online (policy `replan`): the exact planner replans the path and its timing
    every step among the people as `predictor` predicts them from their past; the run is
    verified against the true people. `record_predictions` keeps, in `trace`, what the
    robot predicted and chose at each step (`online.StepRecord`), for a replay."""
    fields = drive_online(scenario, predictor, people_margin=people_margin, horizon=horizon,
                          record_predictions=record_predictions)
    return SimulationResult(planner=ONLINE_PLANNER, policy=REPLAN, scenario=scenario, **fields)


def simulate(scenario: Scenario, planner: str = "pst", policy: str = "delay", *,
             d_max: int | None = None, max_delay: float | None = None,
             people_margin: float | None = None, margin: float | None = None,
             predictor: str = "smooth", footprints: str = "polygon",
             record_predictions: bool = False, **planner_options) -> SimulationResult:
    """Plan `scenario` with `planner`, time the path among its people by `policy`, verify it.

    `d_max` caps the start delay in steps, or `max_delay` in seconds (not both; default
    2000 steps; the wait policy gets the same time budget beyond the free run);
    `people_margin` is extra clearance demanded from people (default: the scenario's
    `robot.people_margin`); other options go to the planner. `margin` is the deprecated
    name of `people_margin`. Policy `replan` drives online (the exact planner replans
    every step, people predicted by `predictor`; `record_predictions` keeps its `trace`).
    `footprints="disc"` times and verifies a polygon mover as its enclosing disc (default:
    as its polygon).
    """
    if margin is not None:
        warnings.warn("simulate(margin=...) is deprecated; use people_margin=...",
                      DeprecationWarning, stacklevel=2)
        people_margin = margin
    d_max, people_margin = _timing(scenario, policy, d_max, max_delay, people_margin)
    if policy == REPLAN:
        return execute_online(scenario, predictor, people_margin=people_margin,
                              record_predictions=record_predictions)
    check_footprints(footprints)
    plan = get_planner(planner, **planner_options).plan(scenario)
    return execute(scenario, plan, policy, d_max=d_max, people_margin=people_margin,
                   footprints=footprints)


def _timing(scenario, policy, d_max, max_delay, people_margin) -> tuple[int, float]:
    """(delay cap in steps, people margin), checked: the defaults filled in from the
    scenario, refused before any work."""
    d_max = delay_cap(scenario.robot.dt, d_max, max_delay)
    people_margin = scenario.robot.people_margin if people_margin is None else people_margin
    if policy not in POLICIES:
        raise MotionError(f"unknown policy {policy!r}; choose one of {', '.join(POLICIES)}")
    check_timing("delay" if policy == REPLAN else policy, d_max, people_margin)
    if scenario.robot.max_accel is not None and policy != REPLAN:
        # the offline schedules start at full speed and turn corners at it: no ramp fixes that
        raise MotionError(f"robot.max_accel is {scenario.robot.max_accel:g}, but policy "
                          f"{policy!r} changes speed and direction at once; only policy "
                          f"'replan' (--online) honours an acceleration limit")
    return d_max, people_margin


def delay_cap(dt: float, d_max: int | None = None, max_delay: float | None = None) -> int:
    """The largest start delay in whole steps: `d_max` steps, or `max_delay` seconds rounded
    down to a whole step (not both); DEFAULT_D_MAX steps when neither is given.

    >>> delay_cap(0.1, max_delay=0.3), delay_cap(0.1, d_max=7), delay_cap(0.1)
    (3, 7, 2000)
    """
    if d_max is not None and max_delay is not None:
        raise MotionError("give d_max (steps) or max_delay (seconds), not both")
    if max_delay is None:
        return DEFAULT_D_MAX if d_max is None else d_max
    if (isinstance(max_delay, bool) or not isinstance(max_delay, Real)
            or not math.isfinite(max_delay) or max_delay < 0):
        raise MotionError(f"max_delay must be a finite number of seconds >= 0, "
                          f"got {max_delay!r}")
    return math.floor(max_delay / dt * (1 + 1e-12))  # 0.3 s of 0.1 s steps is 3, not 2
