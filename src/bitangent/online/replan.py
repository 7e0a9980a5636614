"""The online loop: at every step observe the past, predict, replan timing and path, act.

At time t the robot knows each person's samples up to t (`sightings`), predicts them as
growing discs (`predict`), and picks the plan that arrives first among candidates that keep
clear over the horizon of the discs capped at FAR_CAP seconds of growth (the robot replans
every step, so the far future need not be certain), static obstacles always (the exact
planner's paths): the remaining plan, if still clear, which a new plan replaces only when it
arrives SWITCH seconds sooner (so a detour chosen once is left when the way clears, without
dithering between near-equal plans); the exact shortest path from here; and detours through
the tangent points of the disc that blocks it (the paper's tangent idea applied to predicted
moving discs). Each candidate path is tried with every start delay up to the horizon
(waiting where the robot stands), vectorised. The robot then moves one step of the chosen
plan (standing still if it starts later; through the plan's corners within the step, each a
knot at its own time, so it never cuts a corner of a wall's grown outline) and repeats;
that step must be allowed against the full discs (`gaps.step_allowed`: clear of every
predicted disc over the step, or moving away from that person).

When the best candidate has to wait, or none passes, the wavefront (`wavefront`, a search
over space and time on a grid around the robot, its discs kept WAVE_BUFFER wider) looks for
a way on that arrives SWITCH seconds sooner: walking up to a crossing stream, following
behind. Under an acceleration limit its moves, which change velocity at once, are aims for
the limit's look-ahead (`AccelLimit.step`), and its discs are kept WAVE_BUFFER_LIMITED wider:
a robot that cannot stop at once keeps farther from people. The look-ahead also makes the
step while a plan waits to leave: standing where someone may walk is what gets a robot
slow to move aside walked into (docs/crowds_log.md). When no
candidate passes and the wavefront finds nothing, the evasion scores standing and one-step
moves over the next EVADE seconds and takes the best allowed one (`Chooser._evade`): a
robot about to be walked into steps aside. So without a limit the robot never moves into a
full predicted disc (under one, a move leaves room to brake: `accel`). Limits, stated:
safety is as good as the predicted discs (95 % coverage each, fitted on UCY), people beyond
the horizon are ignored, and with instant stops the robot commits to one step at a time
only.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from .accel import AccelLimit
from .chooser import FAR_CAP, HORIZON, Chooser, Plan
from .predict import PREDICTORS
from .sightings import sightings_of
from .trace import StepRecord
from .wavefront import static_test

__all__ = ["OnlineRun", "run_online", "HORIZON"]


@dataclass
class OnlineRun:
    """The executed motion: knot times (s) and positions, whether it arrived, planning
    milliseconds per step, how each step was decided, and (when asked) what the robot
    predicted and chose at each step (`StepRecord`, one per step); the time limit it ran
    under (s)."""
    times: list = field(default_factory=list)
    xy: list = field(default_factory=list)
    arrived: bool = False
    planning_ms: list = field(default_factory=list)
    decisions: dict = field(default_factory=dict)
    trace: list | None = None
    max_time: float = math.inf


def run_online(scenario, prepared, predictor: str = "smooth", *, horizon: float = HORIZON,
               people_margin: float | None = None, max_time: float | None = None,
               record_predictions: bool = False) -> OnlineRun:
    """Drive the scenario's robot from start to goal by replanning every step; `prepared` is
    the exact planner's map of its static obstacles (`VisibilityPlanner().prepare`).
    `record_predictions` keeps what the robot predicted and chose at each step (`run.trace`)."""
    robot = scenario.robot
    dt, speed, radius = robot.dt, robot.max_speed, robot.radius
    margin = robot.people_margin if people_margin is None else people_margin
    goal = np.asarray(robot.goal, float)
    first = prepared.query(robot.start, robot.goal)
    run = OnlineRun([0.0], [np.asarray(robot.start, float)],
                    trace=[] if record_predictions else None)
    if not first.path:
        return run
    if np.hypot(*(goal - run.xy[0])) <= scenario.tolerance:  # already there: step 0
        run.arrived = True
        return run
    max_time = max_time if max_time is not None else 3 * first.length / speed + 60.0
    run.max_time = max_time
    sightings = sightings_of(scenario, max_time + dt)
    free = static_test(prepared)  # the map's point test, built once for the chooser and limit
    limit = AccelLimit.of(scenario, prepared, free)
    choose = Chooser(prepared, goal, speed, radius, dt, horizon, PREDICTORS[predictor], margin,
                     free, limited=limit is not None, metre=scenario.workspace.metre,
                     tol=scenario.tolerance)
    plan, k = Plan(np.asarray(first.path, float), 0.0, speed), 0
    while k * dt < max_time:
        now, here = k * dt, run.xy[-1]
        clock = time.process_time()  # CPU time: the machine may be shared
        plan, how = choose(sightings, now, here, plan)
        if limit is not None:  # the limit makes the move; off the plan, replan from there
            wanted = plan.at(now + dt) if plan else here
            xy, run.arrived, moved = limit.step(here, wanted, choose.people, now,
                                                evading=_look_ahead_decides(plan, now))
            plan = plan if np.hypot(*(xy - wanted)) <= scenario.tolerance else None
            how = f"{how}, {moved}"
        run.planning_ms.append((time.process_time() - clock) * 1e3)
        if run.trace is not None:  # references only: nothing the robot decides on changes
            run.trace.append(StepRecord(now, choose.people, how, plan.path if plan else None,
                                        plan.leave if plan else math.nan, FAR_CAP,
                                        plan.speed if plan else math.nan))
        run.decisions[how] = run.decisions.get(how, 0) + 1
        if limit is not None:
            run.times.append(now + dt)
            run.xy.append(xy)
            if run.arrived:
                return run
            k += 1
            continue
        arrive = plan.arrival() if plan else math.inf
        for t, corner in plan.corners(now, min(now + dt, arrive)) if plan else ():
            run.times.append(t)  # the robot follows the plan round its corners, not the chord
            run.xy.append(corner)
        if arrive <= now + dt:
            run.times.append(arrive)
            run.xy.append(goal.copy())
            run.arrived = True
            return run
        run.times.append(now + dt)
        run.xy.append(plan.at(now + dt) if plan else here)
        k += 1
    return run


def _look_ahead_decides(plan, now: float) -> bool:
    """Under a limit, whether the limit's look-ahead makes the step (`AccelLimit._evade`)
    rather than following the plan: standing (no plan), a one-step move (the wavefront's or
    a sidestep), or a plan that has yet to leave. A robot slow to move aside that stands
    where someone may walk is walked into; the look-ahead moves it early (docs/crowds_log.md)."""
    return plan is None or not plan.to_goal or plan.leave > now + 1e-9
