"""The paper's own delay rule (§III.F, eqs. 8-15), kept for fidelity ablations (spec §6.4).

It tests each path segment against each mover at a single instant: the step when the mover
reaches X, the crossing of the two motion lines. `dyn_check="paper"` is literal (unsigned step
count, threshold = robot diameter, X anywhere on the lines); `"paper_fixed"` applies D2-D5.
Whatever delay either picks, the result is verified with the exact continuous check.

>>> from bitangent.motion import Mover
>>> path = [(0.0, 0.0), (20.0, 0.0)]
>>> head_on = Mover.linear("p", 1.0, p0=(20.0, 0.0), velocity=(-1.0, 0.0))
>>> r = plan_paper(path, speed=1.0, robot_radius=1.0, movers=[head_on])
>>> r.delay_steps, r.collided  # collinear lines are parallel: the paper never sees this person
(0, True)
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..errors import MotionError
from .clearance import scene_tolerance
from .movers import Mover, Trajectory, arc_lengths
from .schedule import ScheduleResult, check_inputs, verified

__all__ = ["plan_paper"]

PARALLEL_EPS = 1e-9  # D3: |den| below this times |dr| |do| counts as parallel


def _crossing(p1, p2, o, v) -> np.ndarray | None:
    """X of eqs. 8-9: the two-line determinant formula, None for (near-)parallel lines."""
    q = o + v
    den = (p1[0] - p2[0]) * (o[1] - q[1]) - (p1[1] - p2[1]) * (o[0] - q[0])
    if abs(den) <= PARALLEL_EPS * np.linalg.norm(p2 - p1) * np.linalg.norm(v):
        return None
    a, b = p1[0] * p2[1] - p1[1] * p2[0], o[0] * q[1] - o[1] * q[0]
    return np.array([a * (o[0] - q[0]) - (p1[0] - p2[0]) * b,
                     a * (o[1] - q[1]) - (p1[1] - p2[1]) * b]) / den


def _literal(x, o, v, p1, p2, robot_radius, mover, margin):
    """Eqs. 10-11 and 15: unsigned step count, rounded half up, robot diameter, X anywhere."""
    return [(x, math.floor(np.linalg.norm(x - o) / np.linalg.norm(v) + 0.5), 2 * robot_radius)]


def _fixed(x, o, v, p1, p2, robot_radius, mover, margin):
    """D2-D5: signed count (walking away is ignored), X on the segment, floor and ceil."""
    n = float(np.dot(x - o, v) / np.dot(v, v))
    u = float(np.dot(x - p1, p2 - p1) / np.dot(p2 - p1, p2 - p1))
    if n < 0 or not 0 <= u <= 1:
        return []
    threshold = robot_radius + mover.radius + margin
    return [(x, k, threshold) for k in sorted({math.floor(n), math.ceil(n)})]


def _tests(pts, movers, robot_radius, margin, rule):
    """One (X, step index, threshold) per checked instant, from each mover's motion at t = 0."""
    found = []
    for m in movers:
        o, v = m.position(0.0), m.velocity(0.0)
        if not m.present(0.0) or not np.any(v):  # unseen at t = 0, or no step length L_j
            continue
        for p1, p2 in zip(pts[:-1], pts[1:]):
            x = _crossing(p1, p2, o, v)
            if x is not None:
                found += rule(x, o, v, p1, p2, robot_radius, m, margin)
    return found


def _margins(steps: np.ndarray, tests, delays: np.ndarray) -> np.ndarray:
    """(delay, test) distance minus threshold; the delayed array is padded with start copies."""
    x = np.array([t[0] for t in tests]).reshape(-1, 2)
    idx = np.array([t[1] for t in tests], dtype=int)
    threshold = np.array([t[2] for t in tests], dtype=float)
    entry = np.clip(idx[None, :] - delays[:, None], 0, len(steps) - 1)  # after arrival: at G
    return np.linalg.norm(steps[entry] - x, axis=-1) - threshold


def plan_paper(path, speed: float, robot_radius: float, movers: Sequence[Mover],
               d_max: int = 2000, margin: float = 0.0, dyn_check: str = "paper",
               line: str = "path") -> ScheduleResult:
    """Smallest d in 0..d_max passing the paper's single-instant test; exact verification after.

    `line="path"` (D6) takes the robot's steps and the crossings along the planned polyline;
    `line="straight"` as §III prints it, along the straight line from start to goal (eqs.
    12-14 aim at the target), whatever the path; the delay found is then run on the path.
    """
    if dyn_check not in ("paper", "paper_fixed"):
        raise MotionError(f"dyn_check must be 'paper' or 'paper_fixed', got {dyn_check!r}")
    if line not in ("path", "straight"):
        raise MotionError(f"line must be 'path' or 'straight', got {line!r}")
    pts = check_inputs(path, speed, robot_radius, d_max, "d_max")
    seen = pts[[0, -1]] if line == "straight" and len(pts) > 1 else pts
    cum = arc_lengths(seen)
    arcs = np.minimum(np.arange(math.ceil(round(cum[-1] / speed, 9)) + 1) * speed, cum[-1])
    steps = np.stack([np.interp(arcs, cum, seen[:, k]) for k in (0, 1)], axis=-1)  # eqs. 12-14
    rule = _fixed if dyn_check == "paper_fixed" else _literal
    tests = _tests(seen, movers, robot_radius, margin, rule)
    delays = np.arange(int(d_max) + 1)
    worst = _margins(steps, tests, delays).min(axis=1, initial=np.inf)
    tol = scene_tolerance(pts, movers)
    ok = np.flatnonzero(worst >= -tol)  # the paper's "<" makes touching allowed here too
    status, d = ("arrived", int(ok[0])) if len(ok) else ("no_safe_schedule", int(np.argmax(worst)))
    name = dyn_check if line == "path" else f"{dyn_check}_straight"
    return verified(status, name, d, Trajectory.along(pts, speed, d), movers, robot_radius)
