"""What a run among people did, the same fields for every way of moving (plan once, replan,
a straight drive, ORCA, social forces): judged against the true motion of the people.

Collisions are exact in continuous time (per piece between breakpoints, `closest_on_pieces`):
an overlap while the robot moves is *caused*, one while it stands still is *suffered*
(recorded people do not react). Each person counts once, as caused if any overlap with them
was. Personal-space time (someone within `PERSONAL` of the robot's disc) is measured on a
grid of `SAMPLE` seconds.
"""

from __future__ import annotations

import numpy as np

from ..motion import Mover, Trajectory
from ..motion.clearance import clearance, closest_on_pieces, scene_tolerance

__all__ = ["crowd_metrics", "PERSONAL", "SAMPLE"]

PERSONAL, SAMPLE = 0.5, 0.02  # metres; seconds


def _pieces(traj: Trajectory, movers, t1: float) -> np.ndarray:
    knots = np.concatenate([traj.times] + [m.knots for m in movers])
    return np.unique(np.concatenate([[0.0, t1], knots[(knots > 0) & (knots < t1)]]))


def collisions(traj: Trajectory, movers, radius: float) -> tuple[list[str], list[str]]:
    """(ids of people the robot ran into while moving, ids who walked into it standing)."""
    t1 = traj.arrival
    if not movers or t1 <= 0:
        return [], []
    grid = _pieces(traj, movers, t1)
    here = traj.positions[0]
    robot = traj.position(grid, here)
    moving = np.linalg.norm(np.diff(robot, axis=0), axis=1) > 0
    tol = scene_tolerance(traj.positions, movers)
    caused, suffered = [], []
    pieces = np.stack([grid[:-1], grid[1:]], axis=-1)
    for m in movers:
        rel = robot - m.track(grid, here)
        both = np.stack([rel[:-1], rel[1:]], axis=-2)
        live = m.present(0.5 * (grid[:-1] + grid[1:]))[:, None] | (
            m.present(grid[:-1]) & m.present(grid[1:]))[:, None]
        dist, _ = closest_on_pieces(pieces, both, live)
        hit = dist - radius - m.radius < -tol
        if (hit & moving).any():
            caused.append(m.id)
        elif hit.any():
            suffered.append(m.id)
    return caused, suffered


def personal_space_steps(traj: Trajectory, movers, radius: float, dt: float) -> float:
    """Steps with a person within PERSONAL of the robot's disc (grid of SAMPLE seconds)."""
    if not movers or traj.arrival <= 0:
        return 0.0
    h = SAMPLE / dt
    t = np.arange(0.0, traj.arrival, h) + h / 2
    xy = traj.position(t)
    near = np.zeros(len(t), bool)
    for m in movers:
        gap = np.linalg.norm(m.track(t) - xy, axis=1) - radius - m.radius
        near |= m.present(t) & (gap < PERSONAL)
    return float(near.sum() * h)


def crowd_metrics(traj: Trajectory, movers: tuple[Mover, ...], radius: float, dt: float,
                  arrived: bool, static_gap: float, planning_ms=()) -> dict:
    """The fields of a run among people; times in seconds (`traj` is in steps of dt)."""
    caused, suffered = collisions(traj, movers, radius)
    ms = np.asarray(planning_ms, float)
    length = float(np.linalg.norm(np.diff(traj.positions, axis=0), axis=1).sum())
    return {
        "arrived": bool(arrived), "time_to_goal": traj.arrival * dt if arrived else None,
        "path_length": length, "min_people_clearance": _finite(clearance(traj, movers, radius).min_gap),
        "min_static_clearance": static_gap,
        "caused_collisions": len(caused), "suffered_collisions": len(suffered),
        "caused_by": caused, "suffered_from": suffered,
        "personal_space_time": personal_space_steps(traj, movers, radius, dt) * dt,
        "planning_ms_median": float(np.median(ms)) if len(ms) else None,
        "planning_ms_p95": float(np.percentile(ms, 95)) if len(ms) else None,
    }


def _finite(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None
