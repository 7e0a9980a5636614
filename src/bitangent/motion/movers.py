"""Moving obstacles and the robot's timed motion, both piecewise linear in time (spec §6.3).

Time is counted in steps (floats); one step is the tick shared by the robot and every mover.
Steps are the unit inside the motion layer only: the run layer converts to seconds.

>>> person = Mover.linear("p", 1.0, p0=(10.0, 0.0), velocity=(-1.0, 0.0))
>>> robot = Trajectory.along([(0.0, 0.0), (10.0, 0.0)], speed=1.0)
>>> robot.arrival, person.track(5.0).tolist()
(10.0, [5.0, 0.0])
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import MotionError
from ..geometry import extent_tolerance
from .footprint import convex_shape

__all__ = ["Mover", "Trajectory", "as_path", "arc_lengths"]

def _frozen(values, shape_tail: tuple, what: str) -> np.ndarray:
    arr = np.array(values, dtype=float)
    if arr.ndim != 1 + len(shape_tail) or arr.shape[1:] != shape_tail or len(arr) == 0:
        raise MotionError(f"{what} must have shape (k,{','.join(map(str, shape_tail))}) "
                         f"with k >= 1, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise MotionError(f"{what} must be finite, got {arr.tolist()}")
    arr.flags.writeable = False  # values are immutable once checked
    return arr


def _check_times(times: np.ndarray, what: str) -> None:
    if np.any(np.diff(times) <= 0):
        raise MotionError(f"{what} must be strictly increasing, got {times.tolist()}")


@dataclass(frozen=True, eq=False)
class Mover:
    """A disc whose centre moves piecewise linearly through (times, positions).

    With `extrapolate` it keeps the first/last pair's velocity outside the samples; without it,
    it is absent (cannot collide) outside [times[0], times[-1]], like a recorded pedestrian.
    With a `shape` (polygon vertices relative to the moving point), it is that polygon's
    convex hull, translating without turning, and its disc of `radius` (which must cover the
    hull) is only a bound, for the searches that test blocks conservatively.
    """

    id: str
    radius: float
    times: np.ndarray
    positions: np.ndarray
    extrapolate: bool = True
    shape: np.ndarray | None = None

    def __post_init__(self):
        times = _frozen(self.times, (), f"Mover {self.id!r}: times")
        _check_times(times, f"Mover {self.id!r}: times")
        positions = _frozen(self.positions, (2,), f"Mover {self.id!r}: positions")
        if len(positions) != len(times):
            raise MotionError(f"Mover {self.id!r}: {len(times)} times "
                             f"but {len(positions)} positions")
        if not (math.isfinite(self.radius) and self.radius >= 0):
            raise MotionError(f"Mover {self.id!r}: radius must be finite and >= 0, "
                             f"got {self.radius}")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "positions", positions)
        if self.shape is not None:
            self._check_shape()

    def _check_shape(self) -> None:
        hull = convex_shape(self.shape)
        reach = float(np.hypot(hull[:, 0], hull[:, 1]).max())
        if self.radius < reach * (1 - 1e-9):
            raise MotionError(f"Mover {self.id!r}: radius {self.radius} does not cover its "
                              f"shape (a vertex at {reach} from the moving point)")
        object.__setattr__(self, "shape", hull)

    @classmethod
    def linear(cls, id: str, radius: float, p0, velocity, shape=None) -> Mover:
        """At `p0` at t = 0, moving `velocity` per step forever (both directions in time)."""
        p0 = np.asarray(p0, dtype=float)
        return cls(id, radius, np.array([0.0, 1.0]), np.stack([p0, p0 + velocity]), True,
                   shape)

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

    def track(self, t, origin=None) -> np.ndarray:
        """Position at times t (any shape -> shape + (2,)), ignoring absence (clamped then);
        relative to `origin` if given, interpolated there (precise far from 0)."""
        t = np.asarray(t, dtype=float)
        xy = _interpolated(t, self.times, self.positions, origin)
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


def _interpolated(t: np.ndarray, times: np.ndarray, positions: np.ndarray, origin):
    """Positions linear between samples at times t; with `origin`, the positions less it: the
    difference of two nearby coordinates is exact, so a gap between two motions far from 0
    is then as precise as near it."""
    pts = positions if origin is None else positions - np.asarray(origin, dtype=float)
    return np.stack([np.interp(t, times, pts[:, i]) for i in (0, 1)], axis=-1)


def as_path(path) -> np.ndarray:
    """The polyline without legs shorter than EPS, which add no motion but break timing."""
    pts = _frozen(path, (2,), "path")
    eps = extent_tolerance(pts)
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
            raise MotionError(f"Trajectory: {len(times)} times but {len(positions)} positions")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "positions", positions)

    @classmethod
    def along(cls, path, speed: float, delay: float = 0.0) -> Trajectory:
        """Wait `delay` steps at the start, then follow `path` at full `speed` (spec D6, §6.3)."""
        if not (math.isfinite(speed) and speed > 0):
            raise MotionError(f"speed must be finite and > 0, got {speed}")
        if not (math.isfinite(delay) and delay >= 0):
            raise MotionError(f"delay must be finite and >= 0, got {delay}")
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

    def position(self, t, origin=None) -> np.ndarray:
        """Position at times t; relative to `origin` if given, as `Mover.track`."""
        return _interpolated(np.asarray(t, dtype=float), self.times, self.positions, origin)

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
