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
from dataclasses import replace
from numbers import Real

import numpy as np

from ..errors import MotionError
from ..motion import POLICY_HELP as TIMING_HELP
from ..motion import ScheduleResult, check_timing, reverified, time_path
from ..planners import DEFAULT_PLANNER, PlanResult, get_planner
from ..scenario import Scenario
from ..scenario.model import scenario_given
from .online import ONLINE_PLANNER, REPLAN, drive_online
from .people import check_footprints, movers_of
from .result import SimulationResult
from .verify import StaticClearance, static_clearance

__all__ = ["SimulationResult", "simulate", "execute", "execute_online", "delay_cap",
           "DEFAULT_D_MAX",
           "POLICIES", "POLICY_HELP"]

DEFAULT_D_MAX = 2000  # the default cap on the start delay, in steps
POLICY_HELP = {**TIMING_HELP, REPLAN: "online: observe the past, predict people, replan the "
                                      "timing and the path every step (exact planner)"}
POLICIES = tuple(POLICY_HELP)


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
    scenario_given(scenario)
    d_max, people_margin = _timing(scenario, policy, d_max, max_delay, people_margin)
    check_footprints(footprints)
    if policy == REPLAN:
        world = scenario if truth is None else replace(scenario, moving=truth.moving)
        return execute_online(world, predictor, people_margin=people_margin)
    movers = movers_of(scenario, footprints)
    if not plan.path:
        return SimulationResult(plan.status.value, plan.planner, policy, plan, None, movers,
                                scenario)
    _check_ends(plan, scenario)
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
    scenario_given(scenario)
    fields = drive_online(scenario, predictor, people_margin=people_margin, horizon=horizon,
                          record_predictions=record_predictions)
    return SimulationResult(planner=ONLINE_PLANNER, policy=REPLAN, scenario=scenario, **fields)


def simulate(scenario: Scenario, planner: str | None = None, policy: str = "delay", *,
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
    as its polygon). `planner` defaults to "pst"; `replan` takes no planner, planner option,
    delay cap or footprints other than its own, and says so rather than ignore them.
    """
    scenario_given(scenario)
    if margin is not None:
        warnings.warn("simulate(margin=...) is deprecated; use people_margin=...",
                      DeprecationWarning, stacklevel=2)
        people_margin = margin
    if policy == REPLAN:
        _online_only(planner, planner_options, d_max, max_delay, footprints)
    d_max, people_margin = _timing(scenario, policy, d_max, max_delay, people_margin)
    if policy == REPLAN:
        return execute_online(scenario, predictor, people_margin=people_margin,
                              record_predictions=record_predictions)
    check_footprints(footprints)
    plan = get_planner(planner or DEFAULT_PLANNER, **planner_options).plan(scenario)
    return execute(scenario, plan, policy, d_max=d_max, people_margin=people_margin,
                   footprints=footprints)


def _check_ends(plan: PlanResult, scenario: Scenario) -> None:
    """Refuse a plan made for another scenario: its path must join this robot's start and
    goal (a path to elsewhere was timed and reported "arrived")."""
    robot, tol = scenario.robot, scenario.tolerance
    for verb, end, name, at in (("starts", plan.path[0], "start", robot.start),
                                ("ends", plan.path[-1], "goal", robot.goal)):
        if math.dist(end, at) > tol:
            raise MotionError(f"the plan's path {verb} at ({end[0]:.6g}, {end[1]:.6g}), but "
                              f"this scenario's robot {name} is ({at[0]:.6g}, {at[1]:.6g}): "
                              f"plan this scenario")


def _online_only(planner, options: dict, d_max, max_delay, footprints: str) -> None:
    """Refuse what the online policy would otherwise ignore: it replans with the exact
    planner every step, looks ahead its own horizon, and judges polygons as polygons."""
    given = [f"planner {planner!r}"] if planner not in (None, ONLINE_PLANNER) else []
    given += [f"planner option {key}" for key in options]
    given += [f"{name}, a start delay cap" for name, value in
              (("d_max (--d-max)", d_max), ("max_delay (--max-delay)", max_delay))
              if value is not None]
    given += [f"footprints {footprints!r}"] if footprints != "polygon" else []
    if given:
        hint = (" (an acceleration limit is the robot's: robot.max_accel, or "
                "scenario.with_robot(max_accel=...))" if "max_accel" in options else "")
        raise MotionError(f"policy {REPLAN!r} (--online) replans with the exact planner every "
                          f"step and would ignore {', '.join(given)}{hint}")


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
