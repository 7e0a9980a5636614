"""A simulated run as the page replays it: frames of the robot and the people, in seconds.

Frames fall on every robot step and on the moment of minimum clearance, so the slider can
stop exactly there. Each person comes with its predicted motion over the run (what the
timing policy planned against).
"""

from __future__ import annotations

import numpy as np

from ..run import SimulationResult, predicted_motion

__all__ = ["replay"]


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
        "people": [_person(m, steps, trajectory.arrival, dt) for m in result.movers],
        "clearance": {"gap": result.people_clearance, "time": result.clearance_time,
                      "mover": result.clearance_mover,
                      "frame": (int(np.argmin(np.abs(times - result.clearance_time)))
                                if result.clearance_time is not None else None)},
        "collided": result.collided, "arrival_time": result.arrival_time,
        "delay_time": result.delay_time,
    }
    return out
