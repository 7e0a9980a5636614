"""The delay policy (spec D7, §6.3): the smallest whole-step start delay d* whose whole
schedule, waiting at the start included, keeps clear of every mover.

>>> from bitangent.motion import Mover
>>> path = [(0.0, 0.0), (20.0, 0.0)]
>>> crossing = Mover.linear("p", 1.0, p0=(10.0, -10.0), velocity=(0.0, 1.0))
>>> r = plan_delay(path, speed=1.0, robot_radius=1.0, movers=[crossing])
>>> r.status, r.delay_steps, r.arrival_step, r.collided
('arrived', 3, 23, False)
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np

from .clearance import conflicts, gaps_on_pieces, scene_tolerance
from .movers import Mover, Trajectory, arc_lengths
from .schedule import ScheduleResult, check_inputs, verified

__all__ = ["plan_delay", "delay_gaps"]

TIE_SLACK = 1e-3  # within this fraction of the tolerance, the fast delay test asks the exact one


def _delay_chunks(d_max: int) -> Iterator[np.ndarray]:
    """0..d_max in growing chunks: d* is usually small, but a hopeless scene needs all of them."""
    start, size = 0, 16
    while start <= d_max:
        yield np.arange(start, min(start + size, d_max + 1))
        start, size = start + size, min(2 * size, 512)


def delay_gaps(pts: np.ndarray, speed: float, robot_radius: float, movers: Sequence[Mover],
               delays: np.ndarray) -> np.ndarray:
    """Exact minimum gap over [0, arrival] for each start delay, vectorised over the delays."""
    cum = arc_lengths(pts)
    d = delays.astype(float)[:, None]
    end = d + cum[-1] / speed
    # 0 and the arrival twice: a mover present at that instant only counts (as in clearance)
    robot_knots = np.concatenate([np.zeros_like(d), np.zeros_like(d), d + cum / speed, end],
                                 axis=1)
    gaps = np.full(len(delays), np.inf)
    for m in movers:
        knots = m.knots[(m.knots > 0) & (m.knots < end[-1, 0])]
        grid = np.sort(np.concatenate([robot_knots, np.minimum(knots, end)], axis=1), axis=1)
        arc = np.clip((grid - d) * speed, 0.0, cum[-1])
        robot = np.stack([np.interp(arc, cum, pts[:, i] - pts[0, i]) for i in (0, 1)], axis=-1)
        live = m.present(0.5 * (grid[:, 1:] + grid[:, :-1]))
        gap, _ = gaps_on_pieces(grid, robot - m.track(grid, pts[0]), live, m, robot_radius)
        gaps = np.minimum(gaps, gap)
    return gaps


def plan_delay(path, speed: float, robot_radius: float, movers: Sequence[Mover],
               d_max: int = 2000, margin: float = 0.0) -> ScheduleResult:
    """Smallest start delay d* in 0..d_max with no conflict anywhere (spec D7, D8).

    Feasibility is not monotone in d, so every delay is tested in order, many at once; a delay
    the vectorised test finds near the threshold is settled by the reference check.
    """
    pts = check_inputs(path, speed, robot_radius, d_max, "d_max")
    tol = scene_tolerance(pts, movers)
    seen = []
    for delays in _delay_chunks(int(d_max)):
        seen.append(delay_gaps(pts, speed, robot_radius, movers, delays))
        for d in delays[seen[-1] >= margin - tol * (1 + TIE_SLACK)]:
            traj = Trajectory.along(pts, speed, int(d))
            if not conflicts(traj, movers, robot_radius, margin):
                return verified("arrived", "delay", int(d), traj, movers, robot_radius)
    best_d = _least_bad(np.concatenate(seen), tol)
    traj = Trajectory.along(pts, speed, best_d)
    return verified("no_safe_schedule", "delay", best_d, traj, movers, robot_radius)


def _least_bad(gaps: np.ndarray, tol: float) -> int:
    """The delay with the largest clearance; among near-ties (rounding), the earliest."""
    return int(np.flatnonzero(gaps >= gaps.max() - tol)[0])

