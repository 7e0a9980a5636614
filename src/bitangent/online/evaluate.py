"""ADE/FDE of the predictors on a recording: the community's split of 8 observed and 12
predicted steps of 0.4 s (3.2 s seen, 4.8 s ahead), every window of 20 consecutive samples.

>>> t = np.arange(25) * 0.4
>>> rows = np.column_stack([t, np.ones(25), 1.2 * t, np.zeros(25)])
>>> r = evaluate_predictors(rows)
>>> r["windows"], r["predictors"]["last2"]["ade"]
(6, 0.0)
"""

from __future__ import annotations

import numpy as np

from .predict import PREDICTORS, Predictor

__all__ = ["evaluate_predictors", "windows", "fit_sigma", "OBSERVED", "PREDICTED", "STEP"]

OBSERVED, PREDICTED, STEP = 8, 12, 0.4
_COVER = 95.0  # percent of windows whose truth lies inside the grown disc


def windows(rows: np.ndarray, step: float = STEP) -> tuple[np.ndarray, np.ndarray]:
    """(times, positions) of every run of OBSERVED + PREDICTED samples `step` apart of one
    person: shapes (w, 20) and (w, 20, 2). A person sampled k times as often (a 10 Hz
    recording: k = 4) gives the runs of every k-th sample, from each of the k phases."""
    n = OBSERVED + PREDICTED
    ts, ps = [], []
    for pid in np.unique(rows[:, 1]):
        mine = rows[rows[:, 1] == pid]
        gaps = np.diff(mine[:, 0])
        own = float(np.median(gaps)) if len(gaps) else step
        k = max(1, round(step / own)) if own > 0 else 1
        for phase in range(k):
            every = mine[phase::k]
            regular = np.abs(np.diff(every[:, 0]) - step) < 0.25 * step
            for start in range(len(every) - n + 1):
                if regular[start:start + n - 1].all():
                    ts.append(every[start:start + n, 0])
                    ps.append(every[start:start + n, 2:4])
    return np.array(ts).reshape(-1, n), np.array(ps).reshape(-1, n, 2)


def _errors(predictor: Predictor, ts: np.ndarray, ps: np.ndarray) -> np.ndarray:
    """Displacement error (w, PREDICTED) of predicting each window's last 12 samples."""
    seen_t, seen_p = ts[:, :OBSERVED], ps[:, :OBSERVED]
    v = np.array([predictor.velocity(t, p) for t, p in zip(seen_t, seen_p)]).reshape(-1, 2)
    ahead = ts[:, OBSERVED:] - seen_t[:, -1:]
    guess = seen_p[:, -1:, :] + ahead[..., None] * v[:, None, :]
    return np.linalg.norm(guess - ps[:, OBSERVED:], axis=-1)


def fit_sigma(errors: np.ndarray, ahead: np.ndarray) -> float:
    """The least growth rate (m/s) whose disc holds the truth in 95 % of windows at every
    look-ahead."""
    return float(np.max(np.percentile(errors / ahead, _COVER, axis=0))) if len(errors) else 0.0


def evaluate_predictors(rows: np.ndarray) -> dict:
    """Each predictor's ADE, FDE and fitted sigma over every window of the recording."""
    ts, ps = windows(rows)
    ahead = (np.arange(PREDICTED) + 1) * STEP
    report = {"windows": len(ts), "observed": OBSERVED, "predicted": PREDICTED, "step": STEP,
              "predictors": {}}
    for name, predictor in PREDICTORS.items():
        err = _errors(predictor, ts, ps) if len(ts) else np.zeros((0, PREDICTED))
        report["predictors"][name] = {
            "ade": round(float(err.mean()), 4) if len(err) else None,
            "fde": round(float(err[:, -1].mean()), 4) if len(err) else None,
            "sigma": round(fit_sigma(err, ahead), 4)}
    return report
