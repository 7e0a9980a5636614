"""Predicting people from their observed past: a velocity, and a disc that grows with look-ahead.

A prediction is linear from the last observed position, at a velocity estimated from the
samples seen so far; its uncertainty is a radius `sigma * tau` added to the person's own,
tau seconds after the last observation. `sigma` is fitted on the UCY recordings
(`bitangent predict-eval`, `evaluate.fit_sigma`): the truth falls inside the grown disc in 95 %
of the 8-observed/12-predicted windows at every look-ahead up to 4.8 s.

>>> t = np.array([0.0, 0.4, 0.8]); xy = np.array([[0.0, 0], [0.4, 0], [1.0, 0]])
>>> [PREDICTORS[k].velocity(t, xy).round(9).tolist() for k in ("last2", "smooth")]
[[1.5, 0.0], [1.25, 0.0]]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Predictor", "PREDICTORS", "UNKNOWN_SPEED"]

UNKNOWN_SPEED = 1.6  # m/s: a person seen once may walk anywhere at up to this speed


@dataclass(frozen=True)
class Predictor:
    """Constant velocity from the last `window` samples (a least-squares slope; 2 is the
    paper's last-two-positions rule), with a disc growing `sigma` metres per second."""
    name: str
    window: int
    sigma: float
    description: str

    def velocity(self, times: np.ndarray, xy: np.ndarray) -> np.ndarray:
        """Velocity (m/s) from samples (times sorted) of one person; needs two samples."""
        t, p = times[-self.window:], xy[-self.window:]
        centred = t - t.mean()
        return (centred @ (p - p.mean(axis=0))) / (centred @ centred)


# sigma: the largest of the 95 % fits on zara01, zara02 and students03 (docs/crowds.md:
# last2 0.57 / 0.60 / 0.79, smooth 0.66 / 0.63 / 0.72 m/s)
# (`bitangent predict-eval` prints it for a recording); refit when the window changes
PREDICTORS = {
    "last2": Predictor("last2", 2, 0.79, "the paper's: constant velocity from the last two "
                                         "positions"),
    "smooth": Predictor("smooth", 4, 0.72, "constant velocity, least squares over the last 4 "
                                           "samples (1.2 s): less noise, same lag on turns"),
}
