"""The online run: replan every step among predicted people, then verify the run against the
true people exactly, as every other run is (`SimulationResult`)."""

from __future__ import annotations

import numpy as np

from ..errors import MotionError
from ..motion import Trajectory
from ..motion.movers import arc_lengths
from ..motion.schedule import verified
from ..online import PREDICTORS, run_online
from ..planners import PlanResult, Status, get_planner
from ..scenario import Scenario
from .people import movers_of
from .verify import static_clearance

__all__ = ["drive_online", "REPLAN", "ONLINE_PLANNER"]

REPLAN = "replan"
ONLINE_PLANNER = "visibility"  # the planner the online policy replans with, whatever was planned
PLAUSIBLE_SPEEDS = (0.01, 5.0)  # m/s: a robot among people outside these is in other units
PLAUSIBLE_ACCELS = (0.05, 20.0)  # m/s²: the same for its acceleration limit


def drive_online(scenario: Scenario, predictor: str = "smooth", *,
                 people_margin: float | None = None, horizon: float | None = None,
                 record_predictions: bool = False) -> dict:
    """Drive the robot by replanning every step (the exact planner's paths, the people
    predicted by `predictor`), and verify the driven motion against the true people: the
    fields of a `SimulationResult` (with `trace`, a `StepRecord` per step, when asked)."""
    if predictor not in PREDICTORS:
        raise MotionError(f"unknown predictor {predictor!r}; choose one of "
                          f"{', '.join(PREDICTORS)}")
    prepared = get_planner(ONLINE_PLANNER).prepare(scenario)
    options = {} if horizon is None else {"horizon": horizon}
    run = run_online(scenario, prepared, predictor, people_margin=people_margin,
                     record_predictions=record_predictions, **options)
    movers = movers_of(scenario)
    if len(run.times) < 2 and not run.arrived:
        plan = prepared.query(scenario.robot.start, scenario.robot.goal)
        return {"status": plan.status.value, "plan": plan, "schedule": None, "movers": movers}
    dt, robot = scenario.robot.dt, scenario.robot
    traj = Trajectory(np.asarray(run.times) / dt, np.asarray(run.xy))
    driven = _polyline(np.asarray(run.xy))
    info = {"predictor": predictor, "decisions": run.decisions}
    if not run.arrived:
        info["reason"] = (f"not at the goal after {run.max_time:.4g} s, the online mode's time "
                          f"limit (3 times the static shortest path at top speed, plus 60 s)")
    units = [w for w in (_unit_warning(scenario), _accel_warning(scenario)) if w]
    plan = PlanResult(Status.SOLVED, ONLINE_PLANNER, tuple(map(tuple, driven.tolist())),
                      info={**info, "warnings": units} if units else info)
    free_steps = float(arc_lengths(driven)[-1]) / robot.speed
    lost = traj.arrival - free_steps  # rounding noise of the sums, when no time was lost
    noise = 1e-9 * max(traj.arrival, 1.0) + len(driven) * scenario.tolerance / robot.speed
    lost = 0.0 if lost <= noise else lost  # is 0, not -1e-15 s (nor 6e-9 s at UTM's 5e5)
    schedule = verified("arrived" if run.arrived else "not_arrived", REPLAN, lost, traj,
                        movers, robot.radius)
    return {"status": schedule.status, "plan": plan, "schedule": schedule, "movers": movers,
            "static": static_clearance(scenario, driven), "planning_ms": tuple(run.planning_ms),
            "trace": tuple(run.trace or ())}


def _unit_warning(scenario: Scenario) -> str | None:
    """A warning when the units are left as metres but the robot's top speed says otherwise
    (the online mode's model of people is in metres: `workspace.metres_per_unit`)."""
    speed, (lo, hi) = scenario.robot.max_speed, PLAUSIBLE_SPEEDS
    if scenario.workspace.metres_per_unit != 1.0 or lo <= speed <= hi:
        return None
    return (f"the robot's top speed is {speed:.6g} units/s, read as metres per second; the "
            f"online mode models people in metres (walking at about 1.3 m/s), so if the "
            f"units are not metres give workspace.metres_per_unit (0.001 for millimetres); "
            f"if they are, give the robot's speed (without one it moves a unit a step, "
            f"{1 / scenario.robot.dt:g} units/s at dt {scenario.robot.dt:g} s)")


def _accel_warning(scenario: Scenario) -> str | None:
    """A warning when the acceleration limit, in metres, is no robot's: given in m/s² on a
    map in other units (it is in the scenario's units, as the speed is)."""
    accel, unit = scenario.robot.max_accel, scenario.workspace.metres_per_unit
    lo, hi = PLAUSIBLE_ACCELS
    if accel is None or lo <= accel * unit <= hi:
        return None
    return (f"robot.max_accel is {accel:.6g} units/s², {accel * unit:.3g} m/s² at "
            f"{unit:g} m a unit; a robot among people brakes at about 0.5 to 3 m/s², and "
            f"the limit is in the scenario's units, as its speed is")


def _polyline(xy: np.ndarray) -> np.ndarray:
    """The driven positions without repeats (standing still adds no length)."""
    keep = np.append(True, np.linalg.norm(np.diff(xy, axis=0), axis=1) > 0)
    out = xy[keep]
    return out if len(out) > 1 else np.vstack([out, out])
