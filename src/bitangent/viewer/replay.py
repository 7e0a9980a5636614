"""A simulated run as the page replays it: frames of the robot and the people, in seconds.

Frames fall on every robot step and on the moment of minimum clearance, so the slider can
stop exactly there. Each person comes with its predicted motion over the run (what the
timing policy planned against); an online run instead brings, for every step, the people as
the robot predicted them then: discs growing with look-ahead, sampled over its horizon.
"""

from __future__ import annotations

import numpy as np

from ..online import HORIZON
from ..run import SimulationResult, predicted_motion

__all__ = ["replay", "LOOK_AHEADS"]

LOOK_AHEADS = np.linspace(0.0, HORIZON, 7)  # seconds ahead at which a prediction is drawn


def _frame_times(result: SimulationResult) -> np.ndarray:
    """Seconds: every step from 0 to arrival, the arrival, and the closest approach."""
    end = result.arrival_time
    marks = [end] + ([result.clearance_time] if result.clearance_time is not None else [])
    return np.union1d(np.arange(0.0, end, result.dt), np.clip(marks, 0.0, end))


def _person(mover, steps: np.ndarray, arrival_steps: float, dt: float) -> dict:
    motion = predicted_motion(mover, arrival_steps)
    present = mover.present(steps)
    xy = mover.track(steps)
    return {"id": mover.id, "radius": mover.radius,
            "xy": [p.tolist() if here else None for p, here in zip(xy, present)],
            "predicted": [] if motion is None else motion.tolist()}


def _seen(predicted, now: float) -> list[dict]:
    """One step's predictions: each person's discs [x, y, r] at now + LOOK_AHEADS."""
    t = now + LOOK_AHEADS[None]
    centres, radii = predicted.centres(t), predicted.radii(t)
    return [{"id": pid, "discs": np.round(np.column_stack([c, r]), 4).tolist()}
            for pid, c, r in zip(predicted.ids, centres, radii)]


def replay(result: SimulationResult) -> dict:
    """{status, summary, ...}; with a run also {times, robot, people, clearance}."""
    out = {"status": result.status, "planner": result.planner, "policy": result.policy,
           "summary": result.summary(), "path": [list(p) for p in result.path]}
    if result.schedule is None:
        return out
    dt, times = result.dt, _frame_times(result)
    steps = times / dt
    trajectory = result.schedule.trajectory
    out |= {
        "times": times.tolist(),
        "robot": {"radius": result.scenario.robot.radius,
                  "xy": trajectory.position(steps).tolist()},
        "dt": dt,
        "people": [_person(m, steps, trajectory.arrival, dt) for m in result.movers],
        "clearance": {"gap": result.people_clearance, "time": result.clearance_time,
                      "mover": result.clearance_mover,
                      "frame": (int(np.argmin(np.abs(times - result.clearance_time)))
                                if result.clearance_time is not None else None)},
        "collided": result.collided, "arrival_time": result.arrival_time,
        "delay_time": result.delay_time,
    }
    if result.predictions:  # step k's predictions, made at k * dt
        out["predictions"] = [_seen(p, k * dt) for k, p in enumerate(result.predictions)]
        for person in out["people"]:
            person["predicted"] = []  # an online run has no one prediction over the run
    return out
