"""Moving obstacles, the robot's timed motion, and the exact clearance between them (spec §6.3).

Time is counted in steps (floats); one step is the tick shared by the robot and every mover.
Robot and movers are both piecewise linear in time, so between consecutive breakpoints their
squared distance is a quadratic in t whose minimum has a closed form: the clearance below is
exact over continuous time, never sampled. A gap is centre distance minus both radii; touching
(gap 0) is allowed, overlap is a conflict.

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

__all__ = ["Mover", "Trajectory", "Clearance", "clearance", "conflicts", "scene_tolerance"]

REL_EPS = 1e-9  # spec §0: one absolute epsilon, 1e-9 times the scene's size


def _frozen(values, shape_tail: tuple, what: str) -> np.ndarray:
    arr = np.array(values, dtype=float)
    if arr.ndim != 1 + len(shape_tail) or arr.shape[1:] != shape_tail or len(arr) == 0:
        raise ValueError(f"{what} must have shape (k,{','.join(map(str, shape_tail))}) "
                         f"with k >= 1, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what} must be finite, got {arr.tolist()}")
    arr.flags.writeable = False  # values are immutable once checked
    return arr


def _check_times(times: np.ndarray, what: str) -> None:
    if np.any(np.diff(times) <= 0):
        raise ValueError(f"{what} must be strictly increasing, got {times.tolist()}")


@dataclass(frozen=True, eq=False)
class Mover:
    """A disc whose centre moves piecewise linearly through (times, positions).

    With `extrapolate` it keeps the first/last pair's velocity outside the samples; without it,
    it is absent (cannot collide) outside [times[0], times[-1]], like a recorded pedestrian.
    """

    id: str
    radius: float
    times: np.ndarray
    positions: np.ndarray
    extrapolate: bool = True

    def __post_init__(self):
        times = _frozen(self.times, (), f"Mover {self.id!r}: times")
        _check_times(times, f"Mover {self.id!r}: times")
        positions = _frozen(self.positions, (2,), f"Mover {self.id!r}: positions")
        if len(positions) != len(times):
            raise ValueError(f"Mover {self.id!r}: {len(times)} times "
                             f"but {len(positions)} positions")
        if not (math.isfinite(self.radius) and self.radius >= 0):
            raise ValueError(f"Mover {self.id!r}: radius must be finite and >= 0, "
                             f"got {self.radius}")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "positions", positions)

    @classmethod
    def linear(cls, id: str, radius: float, p0, velocity) -> Mover:
        """At `p0` at t = 0, moving `velocity` per step forever (both directions in time)."""
        p0 = np.asarray(p0, dtype=float)
        return cls(id, radius, np.array([0.0, 1.0]), np.stack([p0, p0 + velocity]), True)

    @classmethod
    def from_observed(cls, id: str, radius: float, p_prev, p_now) -> Mover:
        """Constant-velocity prediction from two observations, at t = -1 and t = 0 (spec eq. 6)."""
        return cls(id, radius, np.array([-1.0, 0.0]), np.stack([p_prev, p_now]), True)

    @property
    def span(self) -> tuple[float, float]:
        """The time interval in which the mover exists (closed)."""
        if self.extrapolate:
            return (-math.inf, math.inf)
        return (float(self.times[0]), float(self.times[-1]))

    @property
    def knots(self) -> np.ndarray:
        """Times where the motion may change velocity or the mover may appear or vanish."""
        return self.times[1:-1] if self.extrapolate else self.times

    @property
    def max_speed(self) -> float:
        if len(self.times) < 2:
            return 0.0
        return float(np.max(np.linalg.norm(self._piece_velocities(), axis=1)))

    def _piece_velocities(self) -> np.ndarray:
        return np.diff(self.positions, axis=0) / np.diff(self.times)[:, None]

    def present(self, t) -> np.ndarray:
        lo, hi = self.span
        t = np.asarray(t, dtype=float)
        return (t >= lo) & (t <= hi)

    def track(self, t) -> np.ndarray:
        """Position at times t (any shape -> shape + (2,)), ignoring absence (clamped then)."""
        t = np.asarray(t, dtype=float)
        xy = np.stack([np.interp(t, self.times, self.positions[:, i]) for i in (0, 1)], axis=-1)
        if self.extrapolate and len(self.times) >= 2:
            v = self._piece_velocities()
            before = np.minimum(t - self.times[0], 0.0)[..., None]
            after = np.maximum(t - self.times[-1], 0.0)[..., None]
            xy = xy + before * v[0] + after * v[-1]
        return xy

    def position(self, t) -> np.ndarray:
        """Position at times t; NaN where the mover is absent."""
        return np.where(self.present(t)[..., None], self.track(t), np.nan)

    def velocity(self, t) -> np.ndarray:
        """Velocity per step at times t (at a knot, of the piece starting there); NaN if absent."""
        t = np.asarray(t, dtype=float)
        if len(self.times) < 2:
            v = np.zeros(t.shape + (2,))
        else:
            piece = np.searchsorted(self.times, t, side="right") - 1
            piece = np.clip(piece, 0, len(self.times) - 2)
            v = self._piece_velocities()[piece]
        return np.where(self.present(t)[..., None], v, np.nan)


def as_path(path) -> np.ndarray:
    """The polyline without legs shorter than EPS, which add no motion but break timing."""
    pts = _frozen(path, (2,), "path")
    eps = REL_EPS * float(np.linalg.norm(np.ptp(pts, axis=0)))
    kept = [pts[0]]
    for p in pts[1:]:
        if np.linalg.norm(p - kept[-1]) > eps:
            kept.append(p)
    if len(kept) > 1:
        kept[-1] = pts[-1]  # keep the goal exact
    return np.array(kept)


def arc_lengths(path: np.ndarray) -> np.ndarray:
    """Cumulative arc length at each vertex of a polyline, starting at 0."""
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1))])


@dataclass(frozen=True, eq=False)
class Trajectory:
    """The robot's piecewise-linear motion: at positions[0] before times[0], at positions[-1] after.

    It counts for collisions until the `t1` a caller passes to `clearance` (default: arrival).
    """

    times: np.ndarray
    positions: np.ndarray

    def __post_init__(self):
        times = _frozen(self.times, (), "Trajectory times")
        _check_times(times, "Trajectory times")
        positions = _frozen(self.positions, (2,), "Trajectory positions")
        if len(positions) != len(times):
            raise ValueError(f"Trajectory: {len(times)} times but {len(positions)} positions")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "positions", positions)

    @classmethod
    def along(cls, path, speed: float, delay: float = 0.0) -> Trajectory:
        """Wait `delay` steps at the start, then follow `path` at full `speed` (spec D6, §6.3)."""
        if not (math.isfinite(speed) and speed > 0):
            raise ValueError(f"speed must be finite and > 0, got {speed}")
        if not (math.isfinite(delay) and delay >= 0):
            raise ValueError(f"delay must be finite and >= 0, got {delay}")
        pts = as_path(path)
        times = delay + arc_lengths(pts) / speed
        keep = np.append(np.diff(times) > 0, True)  # a leg too short to change a float time
        times, pts = times[keep], pts[keep]
        if delay > 0:
            times, pts = np.concatenate([[0.0], times]), np.vstack([pts[:1], pts])
        return cls(times, pts)

    @property
    def arrival(self) -> float:
        return float(self.times[-1])

    def position(self, t) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        return np.stack([np.interp(t, self.times, self.positions[:, i]) for i in (0, 1)], axis=-1)

    def row_times(self) -> np.ndarray:
        """Every integer step from 0 to arrival, every breakpoint between, and the arrival."""
        steps = np.arange(0.0, math.floor(self.arrival) + 1.0)
        inside = self.times[(self.times > 0) & (self.times <= self.arrival)]
        return np.unique(np.concatenate([steps, inside]))

    def rows(self, dt: float) -> list[list[float]]:
        """[[t_seconds, x, y], ...]; the motion is straight between consecutive rows."""
        t = self.row_times()
        xy = self.position(t)
        # seconds rounded to 1e-12 s, so step 3 at dt 0.4 reads 1.2, not 1.2000000000000002
        return [[round(float(ti * dt), 12), float(x), float(y)] for ti, (x, y) in zip(t, xy)]


@dataclass(frozen=True)
class Clearance:
    """Smallest gap (centre distance minus radii), when and with whom; inf/None without movers."""

    min_gap: float
    time: float
    mover_id: str | None


def scene_tolerance(points, movers: Sequence[Mover]) -> float:
    """EPS of spec §0: 1e-9 times the diagonal of everything the scene's positions span."""
    own = np.asarray(points, dtype=float).reshape(-1, 2)
    pts = np.vstack([own] + [m.positions for m in movers])
    return REL_EPS * float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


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
    d2 = np.where(live, np.einsum("...i,...i->...", closest, closest), np.inf)
    k = np.argmin(d2, axis=-1)[..., None]
    t0 = np.take_along_axis(grid[..., :-1], k, -1)
    dt = np.take_along_axis(np.diff(grid, axis=-1), k, -1)
    t = (t0 + np.take_along_axis(s, k, -1) * dt)[..., 0]
    d = np.sqrt(np.take_along_axis(d2, k, -1))[..., 0]
    return d, np.where(np.isfinite(d), t, np.nan)


def _grid(traj: Trajectory, mover: Mover, t0: float, t1: float, width: int) -> np.ndarray:
    knots = np.concatenate([traj.times, mover.knots])
    inside = np.unique(knots[(knots > t0) & (knots < t1)])
    pad = np.full(width - len(inside) - 2, t1)  # zero-length pieces at t1 are harmless repeats
    return np.concatenate([[t0], inside, [t1], pad])


def clearance(traj: Trajectory, movers: Sequence[Mover], robot_radius: float,
              t0: float = 0.0, t1: float | None = None) -> Clearance:
    """Exact minimum gap between the robot and any present mover over [t0, t1] (default arrival)."""
    t1 = traj.arrival if t1 is None else float(t1)
    if not t1 >= t0:
        raise ValueError(f"clearance needs t0 <= t1, got t0={t0}, t1={t1}")
    if not movers:
        return Clearance(math.inf, math.nan, None)
    width = len(traj.times) + max(len(m.knots) for m in movers) + 2
    grid = np.stack([_grid(traj, m, t0, t1, width) for m in movers])
    mid = 0.5 * (grid[:, :-1] + grid[:, 1:])
    rel = traj.position(grid) - np.stack([m.track(g) for m, g in zip(movers, grid)])
    live = np.stack([m.present(c) for m, c in zip(movers, mid)])
    dist, when = closest_on_pieces(grid, rel, live)
    gaps = dist - robot_radius - np.array([m.radius for m in movers])
    j = int(np.argmin(gaps))
    if not np.isfinite(gaps[j]):
        return Clearance(math.inf, math.nan, None)
    return Clearance(float(gaps[j]), float(when[j]), movers[j].id)


def conflicts(traj: Trajectory, movers: Sequence[Mover], robot_radius: float,
              margin: float = 0.0, t1: float | None = None) -> bool:
    """True iff the gap falls below `margin` (beyond the scene tolerance) before t1."""
    tol = scene_tolerance(traj.positions, movers)
    return clearance(traj, movers, robot_radius, 0.0, t1).min_gap < margin - tol
