"""The exact clearance between the robot's timed motion and the movers (spec §6.3).

Robot and movers are both piecewise linear in time, so between consecutive breakpoints their
squared distance is a quadratic in t whose minimum has a closed form: the clearance below is
exact over continuous time, never sampled. A gap is centre distance minus both radii; touching
(gap 0) is allowed, overlap is a conflict. A mover with a polygon shape is measured from its
outline (`footprint`): the least signed distance between the robot's disc and the polygon.

>>> person = Mover.linear("p", 1.0, p0=(10.0, 0.0), velocity=(-1.0, 0.0))
>>> robot = Trajectory.along([(0.0, 0.0), (10.0, 0.0)], speed=1.0)
>>> c = clearance(robot, [person], robot_radius=1.0)
>>> float(c.min_gap), float(c.time), c.mover_id
(-2.0, 5.0, 'p')
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import MotionError
from ..geometry import extent_tolerance
from .footprint import signed_distance_on_pieces
from .movers import Mover, Trajectory

__all__ = ["Clearance", "clearance", "conflicts", "scene_tolerance", "closest_on_pieces",
           "shape_on_pieces", "gaps_on_pieces", "least_on_pieces", "reach_of"]


@dataclass(frozen=True)
class Clearance:
    """Smallest gap (centre distance minus radii), when and with whom; inf/None without movers."""

    min_gap: float
    time: float
    mover_id: str | None


def scene_tolerance(points, movers: Sequence[Mover]) -> float:
    """The scene tolerance over everything the robot's and the movers' positions span."""
    own = np.asarray(points, dtype=float).reshape(-1, 2)
    return extent_tolerance(np.vstack([own] + [m.positions for m in movers]))


def closest_on_pieces(grid: np.ndarray, rel: np.ndarray, live: np.ndarray):
    """Closest approach of a relative position that is linear between grid times.

    grid (..., p+1) sorted times, rel (..., p+1, 2) relative positions at them, live (..., p)
    whether each piece counts. Returns (distance, time) of the minimum over live pieces.
    """
    a, e = rel[..., :-1, :], np.diff(rel, axis=-2)
    ee = np.einsum("...i,...i->...", e, e)
    ae = np.einsum("...i,...i->...", a, e)
    s = np.clip(np.divide(-ae, ee, out=np.zeros_like(ee), where=ee > 0), 0.0, 1.0)
    closest = a + s[..., None] * e
    return least_on_pieces(grid, np.sqrt(np.einsum("...i,...i->...", closest, closest)), s,
                           live)


def shape_on_pieces(grid: np.ndarray, rel: np.ndarray, live: np.ndarray, shape: np.ndarray):
    """As `closest_on_pieces`, the signed distance from the relative position to a convex
    polygon `shape` (the robot's centre relative to the polygon's moving point)."""
    d, s = signed_distance_on_pieces(rel, shape)
    return least_on_pieces(grid, d, s, live)


def least_on_pieces(grid: np.ndarray, d: np.ndarray, s: np.ndarray, live: np.ndarray):
    """(least d over live pieces, its time) from each piece's least d, at fraction s of it."""
    d = np.where(live, d, np.inf)
    k = np.argmin(d, axis=-1)[..., None]
    t0 = np.take_along_axis(grid[..., :-1], k, -1)
    dt = np.take_along_axis(np.diff(grid, axis=-1), k, -1)
    t = (t0 + np.take_along_axis(s, k, -1) * dt)[..., 0]
    d = np.take_along_axis(d, k, -1)[..., 0]
    return d, np.where(np.isfinite(d), t, np.nan)


def reach_of(m: Mover) -> float:
    """What a centre distance loses to the mover: its radius, or 0 for a polygon (measured
    from its outline)."""
    return 0.0 if m.shape is not None else m.radius


def gaps_on_pieces(grid: np.ndarray, rel: np.ndarray, live: np.ndarray, m: Mover,
                   robot_radius: float):
    """(least gap, its time) between the robot's disc and mover `m` over live pieces; rel is
    the robot's centre less the mover's moving point."""
    if m.shape is None:
        d, t = closest_on_pieces(grid, rel, live)
    else:
        d, t = shape_on_pieces(grid, rel, live, m.shape)
    return d - robot_radius - reach_of(m), t


def _grid(traj: Trajectory, mover: Mover, t0: float, t1: float, width: int) -> np.ndarray:
    """[t0, t0, the knots between, t1, t1, ...]: the zero-length pieces at t0 and t1 count a
    mover present at that instant only (its span is closed), such as a track ending at t0."""
    knots = np.concatenate([traj.times, mover.knots])
    inside = np.unique(knots[(knots > t0) & (knots < t1)])
    pad = np.full(width - len(inside) - 3, t1)  # zero-length pieces at t1 are harmless repeats
    return np.concatenate([[t0, t0], inside, [t1], pad])


def clearance(traj: Trajectory, movers: Sequence[Mover], robot_radius: float,
              t0: float = 0.0, t1: float | None = None) -> Clearance:
    """Exact minimum gap between the robot and any present mover over [t0, t1] (default arrival)."""
    t1 = traj.arrival if t1 is None else float(t1)
    if not t1 >= t0:
        raise MotionError(f"clearance needs t0 <= t1, got t0={t0}, t1={t1}")
    if not movers:
        return Clearance(math.inf, math.nan, None)
    width = len(traj.times) + max(len(m.knots) for m in movers) + 4
    grid = np.stack([_grid(traj, m, t0, t1, width) for m in movers])
    mid = 0.5 * (grid[:, :-1] + grid[:, 1:])
    here = traj.positions[0]  # both motions relative to a point near them: precise anywhere
    rel = traj.position(grid, here) - np.stack([m.track(g, here) for m, g in zip(movers, grid)])
    live = np.stack([m.present(c) for m, c in zip(movers, mid)])
    found = [gaps_on_pieces(g, r, lv, m, robot_radius)
             for g, r, lv, m in zip(grid, rel, live, movers)]
    gaps, when = (np.array(x, dtype=float) for x in zip(*found))
    j = int(np.argmin(gaps))
    if not np.isfinite(gaps[j]):
        return Clearance(math.inf, math.nan, None)
    return Clearance(float(gaps[j]), float(when[j]), movers[j].id)


def conflicts(traj: Trajectory, movers: Sequence[Mover], robot_radius: float,
              margin: float = 0.0, t1: float | None = None) -> bool:
    """True iff the gap falls below `margin` (beyond the scene tolerance) before t1."""
    tol = scene_tolerance(traj.positions, movers)
    return clearance(traj, movers, robot_radius, 0.0, t1).min_gap < margin - tol
