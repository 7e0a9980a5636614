"""What the online robot knew and chose at each step, kept for pictures and replays.

A step's record holds only what the robot had at that step: the people as it predicted them
from their samples up to `now` (`Predicted`: last sighting, velocity, radius, growth σ), the
cap on growth its plans kept clear of, and the plan it chose (None: it stood still).

>>> s = Sighting("p", 0.25, np.array([0.0, 0.4]), np.array([[0.0, 0.0], [0.4, 0.0]]))
>>> step = StepRecord(0.4, predict_people([s], 0.4, PREDICTORS["last2"]), "stand")
>>> centres, radii = step.discs([0.0, 1.0])
>>> centres.round(9).tolist(), (radii - 0.25).round(9).tolist()
([[[0.4, 0.0], [1.4, 0.0]]], [[0.0, 0.79]])
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .predict import PREDICTORS  # noqa: F401 (the doctest's)
from .sightings import Predicted, Sighting, predict_people  # noqa: F401 (the doctest's)

__all__ = ["StepRecord"]


@dataclass(frozen=True, eq=False)
class StepRecord:
    """One step of an online run: made at `now` (s), the people as predicted then (full
    discs), how the plan was chosen ("kept", "replanned", "detour", "sidestep", "stand"),
    the plan's path from where the robot stood and when it leaves path[0] (None and nan when
    it stood), `cap`, the seconds of growth its plans kept clear of, and the plan's speed
    (m/s; nan when it stood)."""
    now: float
    people: Predicted
    how: str
    path: np.ndarray | None = None
    leave: float = math.nan
    cap: float = math.inf
    speed: float = math.nan

    def discs(self, look_aheads, capped: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """(centres (n, k, 2), radii (n, k)): each person's predicted disc `look_aheads`
        seconds after `now`, grown at most `cap` seconds when `capped` (as planned)."""
        people = self.people.capped(self.cap) if capped else self.people
        t = self.now + np.asarray(look_aheads, float)[None]
        return people.centres(t), people.radii(t)
