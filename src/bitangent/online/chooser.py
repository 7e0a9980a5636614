"""What the online robot does next, chosen afresh at every step (`replan.run_online` calls it).

The candidates are the remaining plan (kept unless a new one arrives SWITCH seconds sooner),
the exact shortest path from here, and detours through the tangent points of the predicted
disc that blocks it (grown for at most DETOUR_CAP seconds); each is tried with every start
delay up to the horizon against the discs capped at FAR_CAP seconds of growth. When the
best has to wait, or none passes, the wavefront looks for a way on; when that finds nothing,
the evasion (`Chooser._evade`) ranks standing and one-step moves. Every plan's next step
must be allowed against the full discs (`gaps.step_allowed`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..motion.movers import arc_lengths
from .gaps import delay_gaps, sidestep_gaps, step_allowed
from .sightings import predict_people
from .wavefront import wavefront

__all__ = ["Chooser", "Plan", "HORIZON", "FAR_CAP", "DETOUR_CAP", "SWITCH", "WAVE_BUFFER",
           "WAVE_BUFFER_LIMITED"]

HORIZON = 3.0  # seconds of look-ahead
FAR_CAP = 0.5  # seconds: plans keep clear of discs grown at most this far (see `capped`)
EVADE = 1.5  # seconds of look-ahead of the one-step evasion
EVADE_CAP = 1.0  # seconds: its discs grow this far at most (docs/crowds_log.md: 0.5 s and 1 s)
_SIDESTEPS = 16  # directions of the one-step evasion
_REMEMBERED = 64  # static paths kept between steps
WAVE = 2.0  # seconds of look-ahead of the space-time grid search (`wavefront`)
WAVE_BUFFER = 0.6  # metres kept from its discs beyond touching
WAVE_BUFFER_LIMITED = 1.0  # metres, under an acceleration limit (docs/crowds_log.md: 0.6, 1.4)
WAVE_CAP = 0.5  # seconds: its discs grow this far at most (it goes near people: kept wider)
DETOUR_CAP = 1.0  # seconds: detours pass the blocking disc grown at most this far
SWITCH = 0.5  # seconds: a new plan replaces a still clear one only when it arrives this sooner


@dataclass
class Plan:
    """What the robot follows until it replans: a way to the goal, or a one-step move."""
    path: np.ndarray  # from where the robot stood when it was made
    leave: float  # seconds: when the robot leaves path[0] at `speed`
    speed: float  # distance per second
    to_goal: bool = True  # a sidestep ends short of the goal, and is never kept

    def at(self, t: float) -> np.ndarray:
        cum = arc_lengths(self.path)
        s = np.clip((t - self.leave) * self.speed, 0.0, cum[-1])
        return np.array([np.interp(s, cum, self.path[:, i]) for i in (0, 1)])

    def rest(self, t: float) -> np.ndarray:
        """The path still ahead at time t."""
        cum = arc_lengths(self.path)
        s = max(0.0, (t - self.leave) * self.speed)
        return np.vstack([self.at(t), self.path[1:][cum[1:] > s]])

    def corners(self, t0: float, t1: float):
        """(time, vertex) of each corner of the path passed strictly between t0 and t1."""
        cum = arc_lengths(self.path)
        s0, s1 = (t0 - self.leave) * self.speed, (t1 - self.leave) * self.speed
        tiny = 1e-9 * cum[-1]
        inner = np.flatnonzero((cum[1:-1] > s0 + tiny) & (cum[1:-1] < s1 - tiny)) + 1
        return [(self.leave + cum[i] / self.speed, self.path[i].copy()) for i in inner]

    def arrival(self) -> float:
        return self.leave + arc_lengths(self.path)[-1] / self.speed if self.to_goal else math.inf


class Chooser:
    def __init__(self, prepared, goal, speed, radius, dt, horizon, predictor, margin, free,
                 limited: bool = False, metre: float = 1.0, tol: float = 1e-9):
        """`limited`: the robot has an acceleration limit (its wavefront keeps farther from
        people); `metre`: one metre in the scene's units (the model of people is in metres);
        `tol`: the scene's tolerance (`Scenario.tolerance`)."""
        self.prepared, self.goal, self.speed, self.radius = prepared, goal, speed, radius
        self.dt, self.horizon, self.predictor, self.margin = dt, horizon, predictor, margin
        self.delays = np.arange(0, int(round(horizon / dt)) + 1)
        self.people = None  # the last call's predictions
        self._paths = {}
        self.wave_buffer = (WAVE_BUFFER_LIMITED if limited else WAVE_BUFFER) * metre
        self.metre, self.tol, self._open = metre, tol, free

    def __call__(self, sightings, now, here, plan):
        """(the plan to follow from now, or None to stand still; how it was chosen)."""
        people = self.people = predict_people(sightings, now, self.predictor, self.margin,
                                              self.metre)
        far = people.capped(FAR_CAP)
        best, how = None, "stand"
        if plan is not None and plan.to_goal:
            path = plan.rest(now)
            wait = max(0, math.ceil((plan.leave - now) / self.dt - 1e-9))
            kept = Plan(path, now + wait * self.dt, plan.speed)
            if self._gaps(path, far, now, np.array([wait]), plan.speed)[0] >= 0 and \
                    self._step_ok(kept, people, now, here):
                # kept unless a new plan arrives SWITCH seconds sooner (no dithering)
                best, how = (kept.arrival() - now - SWITCH, kept), "kept"
        for kind, path in self._candidates(people, now, here):
            drive = arc_lengths(path)[-1] / self.speed
            if best is not None and drive >= best[0]:
                continue  # cannot beat the best even without waiting
            gaps = self._gaps(path, far, now, self.delays, self.speed)
            safe = np.flatnonzero(gaps >= 0)
            if len(safe) and (best is None or safe[0] * self.dt + drive < best[0]):
                new = Plan(path, now + safe[0] * self.dt, self.speed)
                if self._step_ok(new, people, now, here):
                    best, how = (safe[0] * self.dt + drive, new), kind
        if best is None or best[1].leave > now + 1e-9:  # a way on?
            way = self._way(far, people, now, here, best[0] if best else math.inf)
            if way is not None:
                return way, "wavefront"
        if best is not None:
            return best[1], how
        return self._evade(people, far, now, here)

    def _way(self, far, people, now, here, to_beat: float):
        """The first move of the wavefront's way on (`wavefront`) when it arrives SWITCH
        seconds sooner than `to_beat` (seconds from now), by the exact static distance from
        where it ends, and its first step is allowed; else None."""
        direct = self._static(here, self.goal)
        if direct is None:
            return None
        corners, cum = direct[1:], arc_lengths(direct)
        rest = cum[-1] - cum[1:]

        def cost_to_go(points):
            return (np.linalg.norm(points[:, None] - corners[None], axis=-1) + rest).min(axis=1)
        way = wavefront(here, people.capped(WAVE_CAP), now, self.dt, self.speed, self.radius,
                        WAVE, self._open, cost_to_go, self.wave_buffer)
        if way is None or np.hypot(*(way.cells[1] - here)) <= self.tol:
            return None
        end = self._static(way.cells[-1], self.goal)
        if end is None or WAVE + arc_lengths(end)[-1] / self.speed >= to_beat - SWITCH:
            return None
        path = self._static(here, way.cells[1])
        length = arc_lengths(path)[-1] if path is not None else math.inf
        if length > self.speed * self.dt * 1.0001:
            return None  # a corner in the way
        plan = Plan(path, now, length / self.dt, to_goal=False)
        return plan if self._step_ok(plan, people, now, here) else None

    def _step_ok(self, plan, people, now, here) -> bool:
        """Whether the plan's next step keeps clear of the full predicted discs, or moves
        away (`step_allowed`): the one step the robot commits to."""
        target = plan.at(now + self.dt)
        return bool(step_allowed(here, target[None], people, now, self.dt, self.radius)[0])

    def _gaps(self, path, people, now, delays, speed):
        return delay_gaps(path, speed, self.radius, people, now, delays, self.dt, self.horizon)

    def _static(self, a, b):
        """The exact shortest path from a to b among the static obstacles, or None; the last
        few are remembered (a robot standing still asks the same again)."""
        key = (*map(float, a), *map(float, b))
        if key not in self._paths:
            if len(self._paths) > _REMEMBERED:
                self._paths.clear()
            result = self.prepared.query(tuple(a), tuple(b))
            self._paths[key] = np.asarray(result.path, float) if result.path else None
        return self._paths[key]

    def _candidates(self, people, now, here):
        """The shortest static path from here, then detours past the disc that blocks it."""
        direct = self._static(here, self.goal)
        if direct is None:
            return
        yield "replanned", direct
        if not len(people):
            return
        around = people.capped(DETOUR_CAP)
        for waypoint in _tangent_waypoints(direct, around, now, here, self.speed, self.radius):
            first, rest = self._static(here, waypoint), self._static(waypoint, self.goal)
            if first is not None and rest is not None:
                yield "detour", np.vstack([first, rest[1:]])

    def _evade(self, people, far, now, here):
        """Stand still, or take the allowed one-step move (`step_allowed`: clear of every
        predicted disc, or moving away from it) that keeps the largest predicted gap over
        the next EVADE seconds (capped discs), standing after the step or going on, whichever
        is larger; moves that keep every gap non-negative are ranked by progress towards the
        next corner of the static path. So a robot about to be walked into steps aside, and
        one blocked far ahead creeps on while the near future is clear."""
        step = self.speed * self.dt
        angles = np.arange(_SIDESTEPS) * 2 * math.pi / _SIDESTEPS
        ring = np.column_stack([np.cos(angles), np.sin(angles)])
        targets = np.vstack([here, here + step * ring])
        reach = self.speed * EVADE + self.radius
        far = people.capped(EVADE_CAP).near(here - reach, here + reach, now, now + EVADE)
        gaps = sidestep_gaps(here, targets, far, now, self.dt, self.radius, EVADE)
        going = sidestep_gaps(here, targets, far, now, self.dt, self.radius, EVADE, True)
        allowed = step_allowed(here, targets[1:], people.near(here - reach, here + reach, now,
                                                                 now + self.dt),
                               now, self.dt, self.radius)
        direct = self._static(here, self.goal)
        corner = direct[1] if direct is not None else self.goal
        progress = np.linalg.norm(corner - here) - np.linalg.norm(corner - targets, axis=1)
        score = np.minimum(gaps, 0.0)
        better = np.flatnonzero(going > gaps)
        for i in better[better > 0]:  # going on counts only where no wall is in the way
            if self._free(here, here + self.speed * EVADE * ring[i - 1]):
                score[i] = min(going[i], 0.0)
        for i in np.lexsort((-progress, -score)):
            if i == 0:
                break
            path = self._static(here, targets[i]) if allowed[i - 1] else None
            if path is not None and arc_lengths(path)[-1] <= step * 1.01:  # no wall in the way
                return Plan(path, now, self.speed, to_goal=False), "sidestep"
        return None, "stand"

    def _free(self, a, b) -> bool:
        """Whether the segment a-b is clear of the static obstacles (not remembered: these
        segments rarely repeat)."""
        path = self.prepared.query(tuple(a), tuple(b)).path
        return bool(path) and arc_lengths(np.asarray(path))[-1] <= np.linalg.norm(b - a) * 1.01

def _tangent_waypoints(path, people, now, here, speed, radius, spread: float = 1.2):
    """Two points beside the predicted disc nearest to the robot's path at the moment the
    robot would pass it: the tangent points from here, pushed out by `spread`. The chooser
    gives discs capped at DETOUR_CAP: a full disc 3 s ahead is 2 m wider than the person, so
    the detours went that far round them (docs/crowds_log.md, "Detours")."""
    cum = arc_lengths(path)
    ts = now + np.linspace(0, min(cum[-1] / speed, HORIZON), 16)
    s = (ts - now) * speed
    robot = np.stack([np.interp(s, cum, path[:, i]) for i in (0, 1)], axis=-1)
    centres = people.centres(ts[None])  # (N, T, 2)
    gaps = np.linalg.norm(centres - robot[None], axis=-1) - radius - people.radii(ts[None])
    n, j = np.unravel_index(int(np.argmin(gaps)), gaps.shape)
    c, r = centres[n, j], radius + people.radii(ts[None, j:j + 1])[n, 0]
    away = here - c
    d = float(np.hypot(*away))
    if d <= r:  # inside the disc already: step out sideways
        unit = away / d if d > 0 else np.array([1.0, 0.0])
        return [c + spread * r * np.array([-unit[1], unit[0]]),
                c + spread * r * np.array([unit[1], -unit[0]])]
    base = math.atan2(*away[::-1])
    half = math.acos(r / d)
    return [c + spread * r * np.array([math.cos(base + s * half), math.sin(base + s * half)])
            for s in (1, -1)]
