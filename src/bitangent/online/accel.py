"""The acceleration limit of the online loop (`robot.max_accel`): a move only with room to brake.

The loop's plans assume the robot takes any velocity at once. With a limit, the velocity it
is given changes by at most `max_accel * dt` a step, towards the velocity the plan asks for,
and its speed is capped so that it can still stop at the goal. Standing still is no longer
instant, so a move is made only when the robot can brake to a stop after it: the step and
the braking that follows (straight on, the speed falling by `max_accel * dt` a step) must
keep clear of every predicted disc, each taken at its largest on each step (or, on a
piece, move strictly away from every centre the person may have, so the robot cannot move
into them there), and of the static obstacles (one straight segment, checked by the exact map). Braking from the last
move is always there as the fallback, as standing still is without a limit: it is the
braking checked clear one step earlier, against the predictions of then.

>>> round(braking_distance(1.2, 1.0, 0.1), 9), round(braking_distance(1.25, 1.0, 0.1), 9)
(0.78, 0.845)
>>> round(stopping_speed(0.8, 1.0, 0.1), 9), braking_distance(1.2149, 1.0, 0.1) <= 0.8
(1.214911064, True)
"""

from __future__ import annotations

import math

import numpy as np

from .gaps import piece_gaps
from .sightings import Predicted

__all__ = ["AccelLimit", "braking_distance", "stopping_speed", "brake_clear"]

_EVASIONS = 8  # directions tried when even braking is not clear


def braking_distance(speed: float, max_accel: float, dt: float) -> float:
    """How far a robot goes from a step at `speed` until it stands, braking at the limit one
    step at a time (speeds v, v - a dt, ... down to 0): at most v²/2a + v dt/2 + a dt²/8."""
    n = math.floor(speed / (max_accel * dt) + 1e-12)
    return dt * ((n + 1) * speed - max_accel * dt * n * (n + 1) / 2)


def stopping_speed(distance: float, max_accel: float, dt: float) -> float:
    """The top speed from which braking at the limit stops within `distance`: the root of
    the bound v²/2a + v dt/2 + a dt²/8 = distance, sqrt(2 a distance) - a dt / 2; or, so
    close that this is too slow to get there, the speed that lands on it in one step and
    can stop in the next."""
    reach = max(distance, 0.0)
    slow = min(reach / dt, max_accel * dt)
    return max(math.sqrt(2 * max_accel * reach) - max_accel * dt / 2, slow)


def _braking_knots(here, velocities, max_accel: float, dt: float):
    """Positions at every step of each move then braking (M, K + 1, 2), and which steps
    move (M, K): the robot stands from the first step with speed 0."""
    v = np.asarray(velocities, float).reshape(-1, 2)
    speed = np.linalg.norm(v, axis=1)
    steps = int(math.floor(speed.max(initial=0.0) / (max_accel * dt) + 1e-12)) + 1
    speeds = np.maximum(speed[:, None] - max_accel * dt * np.arange(steps), 0.0)  # (M, K)
    unit = v / np.where(speed > 0, speed, 1.0)[:, None]
    cum = np.concatenate([np.zeros((len(v), 1)), np.cumsum(speeds * dt, axis=1)], axis=1)
    return np.asarray(here, float) + cum[..., None] * unit[:, None], speeds > 0


def brake_clear(here, velocities, people: Predicted, now: float, dt: float,
                robot_radius: float, max_accel: float, until: float | None = None,
                away: bool = False) -> np.ndarray:
    """For each velocity (M, 2) held for one step from `here` at `now`, then braked to a stop,
    the smallest predicted gap while the robot moves (inf for standing still, or without
    anyone near): each piece exact, the disc at its largest, the piece's end. With `until`,
    the gap to that time, standing where it stopped counted too. With `away`, a piece on
    which the robot moves strictly away from every centre a person may have (as
    `gaps.step_allowed` asks of a step) counts as clear of them: the robot cannot move into
    them there."""
    knots, moving = _braking_knots(here, velocities, max_accel, dt)
    times = now + dt * np.arange(knots.shape[1])
    if until is not None:
        moving[:] = True
        if until > times[-1]:
            knots, times = np.concatenate([knots, knots[:, -1:]], axis=1), np.append(times, until)
            moving = np.ones(knots.shape[:2], bool)[:, 1:]
    lo, hi = knots.reshape(-1, 2).min(axis=0), knots.reshape(-1, 2).max(axis=0)
    people = people.near(lo - robot_radius, hi + robot_radius, now, times[-1])
    if not len(people):
        return np.full(len(knots), np.inf)
    gaps = piece_gaps(knots, times, people, robot_radius)  # (N, M, K)
    if away:  # the heading is fixed while braking; rel . unit - doubt is linear on a piece
        v = np.asarray(velocities, float).reshape(-1, 2)
        unit = v / np.maximum(np.linalg.norm(v, axis=1), 1e-300)[:, None]
        doubt = np.maximum(times[None] - people.last_t[:, None], 0.0) * people.growth[:, None]
        rel = knots[None] - people.centres(times[None])[:, None]  # (N, M, K + 1, 2)
        ahead = np.einsum("nmkd,md->nmk", rel, unit) > doubt[:, None, :]
        gaps = np.where(ahead[..., :-1] & ahead[..., 1:], np.inf, gaps)
    return np.where(moving[None], gaps, np.inf).min(axis=(0, 2))


class AccelLimit:
    """The robot's velocity between steps, and the rule for its next move (`step`)."""

    def __init__(self, prepared, goal, max_speed: float, max_accel: float, dt: float,
                 radius: float, horizon: float):
        self.prepared, self.goal = prepared, np.asarray(goal, float)
        self.max_speed, self.max_accel, self.dt, self.radius = max_speed, max_accel, dt, radius
        self.horizon, self.velocity = horizon, np.zeros(2)

    @classmethod
    def of(cls, robot, prepared, horizon: float) -> AccelLimit | None:
        """The limit of the scenario's robot (`horizon`: seconds of look-ahead when it
        cannot follow its plan), or None when it has none."""
        if robot.max_accel is None:
            return None
        return cls(prepared, robot.goal, robot.max_speed, robot.max_accel, robot.dt,
                   robot.radius, horizon)

    def step(self, here, wanted, people: Predicted, now: float):
        """(where the robot is one step on, whether that is the goal, how it was decided),
        moving towards `wanted` (where the plan puts it) within the limit, if it can brake."""
        here = np.asarray(here, float)
        dv = self.max_accel * self.dt
        v0 = self.velocity
        cap = min(self.max_speed, stopping_speed(float(np.hypot(*(self.goal - here))),
                                                 self.max_accel, self.dt))
        wanted = np.asarray(wanted, float)
        follow = self._towards(wanted - here, v0, cap)
        if self._allowed(here, follow, people, now):
            return self._moved(here, follow, "followed")
        corner = self._first_corner(here, wanted)
        if corner is not None:  # the plan turns a corner within the step: aim along its leg
            lead = (corner - here) * (np.hypot(*(wanted - here)) / np.hypot(*(corner - here)))
            follow = self._towards(lead, v0, cap)
            if self._allowed(here, follow, people, now):
                return self._moved(here, follow, "followed")
        brake = v0 - _clip(v0, dv)
        # else brake, or turn, whichever can brake clear and keeps the largest predicted gap
        # to the horizon, standing where it stops (people walk into a robot that stops in
        # their way); when none can (someone seen first too close), the least bad
        angles = np.arange(_EVASIONS) * 2 * math.pi / _EVASIONS
        options = [brake] + [_clip(v0 + dv * np.array([math.cos(t), math.sin(t)]),
                                   self.max_speed) for t in angles]
        clear = brake_clear(here, options, people, now, self.dt, self.radius, self.max_accel,
                            away=True)
        lasting = brake_clear(here, options, people, now, self.dt, self.radius,
                              self.max_accel, until=now + self.horizon)
        for i in np.argsort(-np.where(clear >= 0, lasting, clear - 1e12), kind="stable"):
            if self._static_free(here, options[i]):
                return self._moved(here, options[i], "braked" if i == 0 else "turned")
        return self._moved(here, brake, "braked")  # its segment was checked one step ago

    def _towards(self, move, v0, cap: float) -> np.ndarray:
        """The velocity within the limit of v0 nearest to making `move` in a step (at most
        `cap` fast)."""
        change = _clip(_clip(move / self.dt, cap) - v0, self.max_accel * self.dt)
        return _clip(v0 + change, self.max_speed)

    def _first_corner(self, here, wanted):
        """The first corner of the exact static path from here to `wanted`, if it has one."""
        path = self.prepared.query(tuple(here), tuple(wanted)).path
        return np.asarray(path[1], float) if len(path) > 2 else None

    def _allowed(self, here, velocity, people, now) -> bool:
        gap = brake_clear(here, [velocity], people, now, self.dt, self.radius, self.max_accel,
                          away=True)
        return bool(gap[0] >= 0) and self._static_free(here, velocity)

    def _static_free(self, here, velocity) -> bool:
        """The straight segment of the step and the braking after it misses every static
        obstacle: the exact shortest path to its end is the segment itself."""
        speed = float(np.hypot(*velocity))
        if speed == 0:
            return True
        end = here + velocity / speed * braking_distance(speed, self.max_accel, self.dt)
        path = self.prepared.query(tuple(here), tuple(end))
        straight = float(np.hypot(*(end - here)))
        return bool(path.path) and path.length <= straight * (1 + 1e-9) + 1e-12

    def _moved(self, here, velocity, how: str):
        nxt = here + velocity * self.dt
        arrived = float(np.hypot(*(nxt - self.goal))) <= 1e-9 * (1 + float(np.abs(self.goal).max()))
        self.velocity = np.asarray(velocity, float)
        return (self.goal.copy() if arrived else nxt), arrived, how


def _clip(v: np.ndarray, most: float) -> np.ndarray:
    """`v` shortened to length `most` if longer."""
    n = float(np.hypot(*v))
    return v * (most / n) if n > most else v
