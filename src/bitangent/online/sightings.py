"""What the robot sees of each person, and what it predicts from that, at a given time.

A recorded person (a `track`) is seen at the recording's own samples, only those at or before
now: the robot never interpolates towards a later sample, so its motion up to T cannot depend
on the recording after T. A person who moves at constant velocity forever (the paper's
people) is seen at every robot step. A person not yet seen is unknown; one unseen for longer
than `FORGET` seconds is forgotten (the robot does not know a track ends: it keeps predicting
from the last sighting, its disc growing, until then).

>>> s = Sighting("p", 0.25, np.array([0.0, 0.4, 0.8]), np.array([[0.0, 0], [0.4, 0], [0.8, 0]]))
>>> people = predict_people([s], 0.5, PREDICTORS["last2"])
>>> people.last_xy.tolist(), people.velocity.tolist(), people.last_t.tolist()
([[0.4, 0.0]], [[1.0, 0.0]], [0.4])
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .predict import PREDICTORS, UNKNOWN_SPEED, Predictor

__all__ = ["Sighting", "Predicted", "sightings_of", "predict_people", "FORGET"]

FORGET = 2.0  # seconds without a sighting after which a person is no longer predicted
_EPS = 1e-9


@dataclass(frozen=True, eq=False)
class Sighting:
    """The samples (seconds, centre) at which the robot can see one person."""
    id: str
    radius: float
    times: np.ndarray
    xy: np.ndarray

    def seen_by(self, now: float) -> int:
        """How many samples have been seen at time `now`."""
        return int(np.searchsorted(self.times, now + _EPS, side="right"))

    def velocity(self, predictor: Predictor, n: int) -> np.ndarray:
        """The predictor's velocity from the first `n` samples (n >= 2), remembered: a
        person's estimate changes only when a new sample is seen."""
        memo = self.__dict__.setdefault("_memo", {})
        key = (predictor.name, n)
        if key not in memo:
            memo[key] = predictor.velocity(self.times[:n], self.xy[:n])
        return memo[key]


@dataclass(frozen=True, eq=False)
class Predicted:
    """Each predicted person (arrays over people): at `last_xy` at `last_t`, moving at
    `velocity`, a disc of `radius + growth * min(t - last_t, cap)` (`capped` sets the cap)."""
    ids: tuple[str, ...]
    last_t: np.ndarray
    last_xy: np.ndarray
    velocity: np.ndarray
    radius: np.ndarray
    growth: np.ndarray
    cap: float = math.inf

    def __len__(self) -> int:
        return len(self.ids)

    def centres(self, t) -> np.ndarray:
        """Predicted centres at times t (people first): shape (n,) + t.shape[1:] + (2,)."""
        t = np.asarray(t, float)
        ahead = t - self.last_t.reshape((-1,) + (1,) * (t.ndim - 1))
        shape = (-1,) + (1,) * (t.ndim - 1) + (2,)
        return self.last_xy.reshape(shape) + ahead[..., None] * self.velocity.reshape(shape)

    def subset(self, keep: np.ndarray) -> Predicted:
        """Only the people where `keep` (a mask over people) is true."""
        return Predicted(tuple(np.asarray(self.ids, object)[keep]), self.last_t[keep],
                         self.last_xy[keep], self.velocity[keep], self.radius[keep],
                         self.growth[keep], self.cap)

    def capped(self, cap: float) -> Predicted:
        """The same people whose discs stop growing `cap` seconds after the last sighting:
        for planning far ahead (the robot replans every step; only its next step must keep
        clear of the full disc)."""
        return replace(self, cap=cap)

    def near(self, lo, hi, now: float, until: float) -> Predicted:
        """The people whose predicted disc over [now, until] may touch the box lo..hi: each
        one's swept box (its centre's segment, grown by its largest radius) against it."""
        ends = self.centres(np.array([[now, until]]))  # (n, 2, 2)
        grow = self.radii(np.array([[until]]))[:, 0, None]
        keep = ((ends.min(axis=1) - grow <= hi) & (ends.max(axis=1) + grow >= lo)).all(axis=1)
        return self if keep.all() else self.subset(keep)

    def radii(self, t) -> np.ndarray:
        t = np.asarray(t, float)
        lead = (-1,) + (1,) * (t.ndim - 1)
        ahead = np.clip(t - self.last_t.reshape(lead), 0.0, self.cap)
        return self.radius.reshape(lead) + self.growth.reshape(lead) * ahead


def sightings_of(scenario, until: float) -> list[Sighting]:
    """What the robot can see of the scenario's people up to time `until` (seconds)."""
    dt = scenario.robot.dt
    out = []
    for m in scenario.moving:
        offset = np.asarray(m.offset, float)
        if m.extrapolate:  # constant velocity forever: sensed at every robot step
            times = np.arange(0.0, until + dt, dt)
            xy = _linear(m, times) + offset
        else:
            times = np.asarray(m.times, float)
            xy = np.asarray(m.positions, float) + offset
        out.append(Sighting(m.id, m.radius, times, xy))
    return Sightings(out)


def _linear(m, times: np.ndarray) -> np.ndarray:
    (t0, t1), (p0, p1) = m.times[:2], np.asarray(m.positions[:2], float)
    return p0 + (times[:, None] - t0) * (p1 - p0) / (t1 - t0)


def predict_people(sightings, now: float, predictor: Predictor = PREDICTORS["smooth"],
                   margin: float = 0.0, metre: float = 1.0) -> Predicted:
    """Everyone seen by `now` and not forgotten, predicted from their samples so far; the
    model's speeds (metres per second) are scaled by `metre`, one metre in the scene's units."""
    ids, rows = [], []
    for s in _in_view(sightings, now):
        n = s.seen_by(now)
        if n == 0 or now - s.times[n - 1] > FORGET:
            continue
        if n == 1:
            v, growth = np.zeros(2), UNKNOWN_SPEED * metre
        else:
            v, growth = s.velocity(predictor, n), predictor.sigma * metre
        ids.append(s.id)
        rows.append((s.times[n - 1], *s.xy[n - 1], *v, s.radius + margin, growth))
    a = np.array(rows, float).reshape(-1, 7)
    return Predicted(tuple(ids), a[:, 0], a[:, 1:3], a[:, 3:5], a[:, 5], a[:, 6])


def _in_view(sightings, now: float):
    """The sightings whose first sample is seen and whose last is not yet forgotten: a cheap
    filter over the whole recording (its first and last times, kept per list)."""
    if not isinstance(sightings, Sightings):
        return sightings
    keep = (sightings.first <= now + _EPS) & (sightings.last >= now - FORGET - _EPS)
    return [sightings[i] for i in np.flatnonzero(keep)]


class Sightings(list):
    """A list of sightings that knows each one's first and last sample time."""

    def __init__(self, items):
        super().__init__(items)
        self.first = np.array([s.times[0] for s in self], float)
        self.last = np.array([s.times[-1] for s in self], float)


def no_people() -> Predicted:
    return predict_people([], -math.inf)
