"""The acceleration limit of the online loop (`robot.max_accel`): a move only with room to brake.

The loop's plans assume the robot takes any velocity at once. With a limit, the velocity it
is given changes by at most `max_accel * dt` a step, towards the velocity the plan asks for,
and its speed is capped so that it can still stop at the goal. Standing still is no longer
instant, so a move is made only when the robot can brake to a stop after it: the step and
the braking that follows (straight on, the speed falling by `max_accel * dt` a step) must
keep clear of every predicted disc, each taken at its largest on each step (or, on a
piece, move strictly away from every centre the person may have, so the robot cannot move
into them there), and of the static obstacles (one straight segment, checked by the exact
map). Braking from the last move is always there as the fallback, as standing still is
without a limit: it is the braking checked clear one step earlier, against the predictions
of then.

When the plan cannot be followed, or is only a one-step move (the wavefront's or a sidestep)
or standing, or has yet to leave, the step is chosen by looking further than one step of
braking (`AccelLimit._evade`): each way of changing velocity is held for ROLLOUT seconds and
ranked by how clear it keeps, then by where its dodge (the same turn for DODGE_MOVE seconds,
then braking) leaves the robot standing. A robot that is slow to change velocity has to
start moving out of someone's way early; one step then braking sees no difference between
turning and braking. When stopping is itself predicted to be walked into, a step need only
brake clear of the discs grown for CORNERED_CAP seconds at most, nearly the mean prediction:
the full discs, grown for the second or so of braking, cover every spot near a crowd, so
that the robot stood where it was and was walked into (docs/crowds_log.md, "Cornered").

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
from .wavefront import static_test

__all__ = ["AccelLimit", "braking_distance", "stopping_speed", "brake_clear",
           "clip_length"]

ROLLOUT = 1.5  # seconds: how far ahead each way of changing velocity is judged (`_evade`)
ROLLOUT_CAP = 1.0  # seconds: its discs grow this far at most
_HEADINGS = 16  # directions at top speed that the robot may turn towards
DODGE = 3.0  # seconds: how far ahead each way's dodge (turn, brake, stand) is judged; 0: off
DODGE_MOVE = 1.0  # seconds: a dodge turns towards its aim this long, then brakes
DODGE_CAP = 0.25  # seconds: its discs grow this far at most (the mean prediction, nearly)
CORNERED_CAP = 0.25  # seconds: when stopping would be walked into, a step brakes clear of these
CLEAR_WAY_FIRST = True  # a way clear for ROLLOUT seconds ranks above a step that brakes clear
_TIE = 1e-6  # ways whose keys differ by less, of a step's length or of top speed, tie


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


def _braking_knots(velocities, max_accel: float, dt: float):
    """Positions from where the robot stands at every step of each move then braking
    (M, K + 1, 2), and which steps move (M, K): the robot stands from the first step with
    speed 0."""
    v = np.asarray(velocities, float).reshape(-1, 2)
    speed = np.linalg.norm(v, axis=1)
    steps = int(math.floor(speed.max(initial=0.0) / (max_accel * dt) + 1e-12)) + 1
    speeds = np.maximum(speed[:, None] - max_accel * dt * np.arange(steps), 0.0)  # (M, K)
    unit = v / np.where(speed > 0, speed, 1.0)[:, None]
    cum = np.concatenate([np.zeros((len(v), 1)), np.cumsum(speeds * dt, axis=1)], axis=1)
    return cum[..., None] * unit[:, None], speeds > 0


def brake_clear(here, velocities, people: Predicted, now: float, dt: float,
                robot_radius: float, max_accel: float, away: bool = False) -> np.ndarray:
    """For each velocity (M, 2) held for one step from `here` at `now`, then braked to a stop,
    the smallest predicted gap while the robot moves (inf for standing still, or without
    anyone near): each piece exact, the disc at its largest, the piece's end. With `away`, a
    piece on which the robot moves strictly away from every centre a person may have (as
    `gaps.step_allowed` asks of a step) counts as clear of them: the robot cannot move into
    them there."""
    here = np.asarray(here, float)
    knots, moving = _braking_knots(velocities, max_accel, dt)
    times = now + dt * np.arange(knots.shape[1])
    people = _near(people, here, knots, robot_radius, now, times[-1])
    if not len(people):
        return np.full(len(knots), np.inf)
    gaps = piece_gaps(knots, times, people, robot_radius, here)  # (N, M, K)
    if away:  # the heading is fixed while braking; rel . unit - doubt is linear on a piece
        v = np.asarray(velocities, float).reshape(-1, 2)
        unit = v / np.maximum(np.linalg.norm(v, axis=1), 1e-300)[:, None]
        doubt = np.maximum(times[None] - people.last_t[:, None], 0.0) * people.growth[:, None]
        rel = knots[None] - (people.centres(times[None]) - here)[:, None]  # (N, M, K + 1, 2)
        ahead = np.einsum("nmkd,md->nmk", rel, unit) > doubt[:, None, :]
        gaps = np.where(ahead[..., :-1] & ahead[..., 1:], np.inf, gaps)
    return np.where(moving[None], gaps, np.inf).min(axis=(0, 2))


class AccelLimit:
    """The robot's velocity between steps, and the rule for its next move (`step`)."""

    def __init__(self, prepared, goal, max_speed: float, max_accel: float, dt: float,
                 radius: float, free=None, tol: float = 1e-9):
        """`tol`: the scene's tolerance (`Scenario.tolerance`), within which it is at the goal."""
        self.prepared, self.goal, self.tol = prepared, np.asarray(goal, float), tol
        self.max_speed, self.max_accel, self.dt, self.radius = max_speed, max_accel, dt, radius
        self.velocity = np.zeros(2)
        self._free = static_test(prepared) if free is None else free

    @classmethod
    def of(cls, scenario, prepared, free=None) -> AccelLimit | None:
        """The limit of the scenario's robot, or None when it has none; `free` is the map's
        `static_test`, when the caller has one already."""
        robot = scenario.robot
        if robot.max_accel is None:
            return None
        return cls(prepared, robot.goal, robot.max_speed, robot.max_accel, robot.dt,
                   robot.radius, free, scenario.tolerance)

    def step(self, here, wanted, people: Predicted, now: float, evading: bool = False):
        """(where the robot is one step on, whether that is the goal, how it was decided),
        moving towards `wanted` (where the plan puts it) within the limit, if it can brake.
        A plan to the goal is followed when it can; `evading` (the plan is only a one-step
        move, the wavefront's or a sidestep, or stands, or waits to leave) or a plan that
        cannot be followed hands the step to `_evade`, which knows the robot cannot change
        velocity at once."""
        here = np.asarray(here, float)
        v0 = self.velocity
        cap = min(self.max_speed, stopping_speed(float(np.hypot(*(self.goal - here))),
                                                 self.max_accel, self.dt))
        wanted = np.asarray(wanted, float)
        aim = clip_length((wanted - here) / self.dt, cap)
        follow = self._towards(wanted - here, v0, cap)
        if not evading:
            if self._allowed(here, follow, people, now):
                return self._moved(here, follow, "followed")
            corner = self._first_corner(here, wanted)
            if corner is not None:  # the plan turns a corner within the step: aim along its leg
                lead = (corner - here) * (np.hypot(*(wanted - here)) / np.hypot(*(corner - here)))
                follow = self._towards(lead, v0, cap)
                onto = self._towards(corner - here, v0, cap)  # or stop on the corner: a 2r
                for v in (follow, onto):  # corridor's mouth has no room to overshoot it
                    if self._allowed(here, v, people, now):
                        return self._moved(here, v, "followed")
        return self._evade(here, aim, follow, people, now)

    def _evade(self, here, aim, follow, people, now):
        """The first step of the best way of changing velocity: towards `aim` (the plan's
        velocity), to a stop, or towards top speed in one of _HEADINGS directions, each
        held for ROLLOUT seconds within the limit (`_rollouts`); the best whose step misses
        the walls is taken. Ranked: first the ways that keep clear of the capped discs all
        along (CLEAR_WAY_FIRST: `brake_clear` checks the stop, not standing after it, so
        braking to keep room to stop in front of a faster walker got the robot walked
        into); among those, and then among the others, a step that can brake clear
        (`brake_clear`, or moving away; of the discs capped at CORNERED_CAP when stopping's
        way or dodge is not clear) before one that cannot; then the way that keeps the
        largest predicted gap (capped discs; clear counts as 0, a way through a wall the
        worst), then the one whose dodge does (`_rollouts` turning for DODGE_MOVE seconds,
        then braking, judged over DODGE seconds against discs capped at DODGE_CAP, ranked
        the same), then the one nearest `follow`, then the one whose way keeps widest of
        people (keys within _TIE of each other tie, at any scale and anywhere: rounding
        noise does not choose). So a robot about to be walked into starts moving out of the
        way, which one step of braking-then-turning cannot see; ranking the steps that
        cannot brake clear by braking's own gap did worse (docs/crowds_log.md)."""
        angles = np.arange(_HEADINGS) * 2 * math.pi / _HEADINGS
        aims = np.vstack([aim, np.zeros(2),
                          self.max_speed * np.column_stack([np.cos(angles), np.sin(angles)])])
        ways = self._rollouts(self.velocity, aims)
        firsts = ways[:, 1] / self.dt
        gap = self._gaps(ways, here, people.capped(ROLLOUT_CAP), now)
        score = np.minimum(gap, 0.0)
        dodge = np.zeros(len(aims))
        if DODGE > 0:  # where each way would leave the robot standing in a second or so
            dodges = self._rollouts(self.velocity, aims, DODGE, DODGE_MOVE)
            dodge = np.minimum(self._gaps(dodges, here, people.capped(DODGE_CAP), now), 0.0)
        cornered = min(score[1], dodge[1]) < 0  # stopping (way 1) would be walked into
        braking_against = people.capped(CORNERED_CAP) if cornered else people
        clear = brake_clear(here, firsts, braking_against, now, self.dt, self.radius,
                            self.max_accel, away=True)
        nearest = np.linalg.norm(firsts - follow, axis=1)
        length, speed = _TIE * self.max_speed * self.dt, _TIE * self.max_speed
        keys = (-np.round(gap / length), np.round(nearest / speed), -np.round(dodge / length),
                -np.round(score / length), clear < 0)
        keys += (score < 0,) if CLEAR_WAY_FIRST else ()
        for i in np.lexsort(keys):  # the last key first
            if self._static_free(here, firsts[i]):
                same = nearest[i] <= 1e-9 * self.max_speed
                how = "braked" if clear[i] < 0 else "followed" if same else "evaded"
                return self._moved(here, firsts[i], how)
        brake = self.velocity - clip_length(self.velocity, self.max_accel * self.dt)
        return self._moved(here, brake, "braked")  # its segment was checked one step ago

    def _gaps(self, ways, here, people: Predicted, now: float) -> np.ndarray:
        """Each way's smallest predicted gap (M,) from its knots (M, K + 1, 2, from `here`),
        a way through a wall the worst (-inf); ranked, a clear way counts as 0."""
        gaps = _rollout_gaps(ways, here, now, self.dt, people, self.radius)
        inside = self._free(here + ways.reshape(-1, 2)).reshape(ways.shape[:2]).all(axis=1)
        return np.where(inside, gaps, -np.inf)

    def _rollouts(self, v0, aims, seconds: float | None = None,
                  turning: float = math.inf) -> np.ndarray:
        """Positions from where the robot stands (M, K + 1, 2) at every step of `seconds`
        (ROLLOUT when None, read at the call, so that setting the constant takes effect),
        the velocity turning from v0 towards each aim (M, 2) by at most max_accel * dt a
        step for `turning` seconds, then towards a stop. From the robot, not the map's
        origin: far from 0 the steps keep their digits."""
        dv = self.max_accel * self.dt
        seconds = ROLLOUT if seconds is None else seconds
        v = np.broadcast_to(np.asarray(v0, float), aims.shape)
        out = [np.zeros(aims.shape)]
        for k in range(int(math.ceil(seconds / self.dt - 1e-9))):
            target = aims if k * self.dt < turning - 1e-9 else np.zeros_like(aims)
            v = _clip_rows(v + _clip_rows(target - v, dv), self.max_speed)
            out.append(out[-1] + v * self.dt)
        return np.stack(out, axis=1)

    def _towards(self, move, v0, cap: float) -> np.ndarray:
        """The velocity within the limit of v0 nearest to making `move` in a step (at most
        `cap` fast)."""
        change = clip_length(clip_length(move / self.dt, cap) - v0, self.max_accel * self.dt)
        return clip_length(v0 + change, self.max_speed)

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
        return bool(path.path) and path.length <= straight * (1 + 1e-9) + self.tol

    def _moved(self, here, velocity, how: str):
        nxt = here + velocity * self.dt
        arrived = float(np.hypot(*(nxt - self.goal))) <= self.tol
        self.velocity = np.asarray(velocity, float)
        return (self.goal.copy() if arrived else nxt), arrived, how


def _rollout_gaps(ways, here, now: float, dt: float, people: Predicted,
                  radius: float) -> np.ndarray:
    """The smallest predicted gap (each piece exact, its disc at its largest) along each
    rollout (M, K + 1, 2, from `here`) with knots every dt from now; inf without anyone
    near."""
    times = now + dt * np.arange(ways.shape[1])
    people = _near(people, here, ways, radius, now, times[-1])
    if not len(people):
        return np.full(len(ways), np.inf)
    return piece_gaps(ways, times, people, radius, here).min(axis=(0, 2))


def _near(people: Predicted, here, knots, radius: float, now: float, until: float):
    """The people who may come within `radius` of the knots' box (knots from `here`) by
    `until`."""
    flat = knots.reshape(-1, 2)
    lo, hi = here + flat.min(axis=0), here + flat.max(axis=0)
    return people.near(lo - radius, hi + radius, now, until)


def _clip_rows(v: np.ndarray, most: float) -> np.ndarray:
    """`clip_length` for the rollouts, by np.linalg.norm rather than np.hypot: they differ
    in the last bit, and merging the two moved the limited benchmark's figures (39 of its
    600 online runs, one success more)."""
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v * np.where(n > most, most / np.maximum(n, 1e-300), 1.0)


def clip_length(v, most: float) -> np.ndarray:
    """`v`, a vector (2,) or rows of them (..., 2), each shortened to length `most` if
    longer: a velocity within top speed, or a change of it within max_accel * dt.

    >>> clip_length(np.array([3.0, 4.0]), 1.0).round(9).tolist()
    [0.6, 0.8]
    >>> clip_length([[0.3, 0.4], [0.0, 0.0]], 1.0).tolist()
    [[0.3, 0.4], [0.0, 0.0]]
    """
    v = np.asarray(v, float)
    n = np.hypot(v[..., 0], v[..., 1])[..., None]
    return v * np.where(n > most, most / np.maximum(n, 1e-300), 1.0)
