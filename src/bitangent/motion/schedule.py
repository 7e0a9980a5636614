"""A timed schedule along a fixed path, packaged with its exact verification.

Every timing policy (delay, wait, the paper's rule) returns a `ScheduleResult` made by
`verified`, so no policy can report its own belief about collisions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import MotionError
from .clearance import clearance, scene_tolerance
from .movers import Mover, Trajectory, as_path

__all__ = ["ScheduleResult", "verified", "check_inputs"]


@dataclass(frozen=True, eq=False)
class ScheduleResult:
    """A timed schedule and its exact verification over [0, arrival].

    `delay_steps` is the time lost against leaving at once at full speed: the start delay d for
    the delay and paper policies, possibly fractional for `wait`. `collided` means a real
    overlap (gap below minus the tolerance), whatever the policy believed.
    """

    status: str  # "arrived" | "no_safe_schedule"
    policy: str  # "delay" | "wait" | "paper" | "paper_fixed" | "paper_straight"
    delay_steps: float
    trajectory: Trajectory
    arrival_time: float
    arrival_step: int
    min_clearance: float
    clearance_time: float
    clearance_mover: str | None
    collided: bool

    def to_rows(self, dt: float = 0.1) -> list[list[float]]:
        """[[t_seconds, x, y], ...] at every step, every turn between steps, and the arrival."""
        return self.trajectory.rows(dt)


def verified(status: str, policy: str, delay: float, traj: Trajectory,
             movers: Sequence[Mover], robot_radius: float) -> ScheduleResult:
    """Package a schedule with its exact clearance, so no policy can report its own belief."""
    c = clearance(traj, movers, robot_radius)
    tol = scene_tolerance(traj.positions, movers)
    arrival_step = math.ceil(round(traj.arrival, 9))  # 25.000000000004 is step 25
    return ScheduleResult(status, policy, delay, traj, traj.arrival, arrival_step,
                          c.min_gap, c.time, c.mover_id, bool(c.min_gap < -tol))


def reverified(result: ScheduleResult, movers: Sequence[Mover],
               robot_radius: float) -> ScheduleResult:
    """The same schedule verified against other movers: the true ones, when the policy
    timed it against predicted ones (spec D12, D13)."""
    return verified(result.status, result.policy, result.delay_steps, result.trajectory,
                    movers, robot_radius)


def check_inputs(path, speed: float, robot_radius: float, steps: float, what: str) -> np.ndarray:
    if not (math.isfinite(speed) and speed > 0):
        raise MotionError(f"speed must be finite and > 0, got {speed}")
    if not (math.isfinite(robot_radius) and robot_radius >= 0):
        raise MotionError(f"robot_radius must be finite and >= 0, got {robot_radius}")
    if not (math.isfinite(steps) and steps >= 0):
        raise MotionError(f"{what} must be finite and >= 0, got {steps}")
    return as_path(path)
