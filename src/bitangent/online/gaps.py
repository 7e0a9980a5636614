"""The smallest gap between candidate robot motions and the predicted discs, over a horizon.

The robot follows a polyline at full speed after a start delay; each predicted person moves
linearly, so on every piece between breakpoints their distance has a closed-form minimum
(`motion.clearance.closest_on_pieces`). The disc grows with look-ahead; on each piece it is
taken at its largest, the piece's end, so the test is conservative, never sampled. Pieces
are at most `PIECE` seconds long. Vectorised over people and start delays at once.

>>> from .sightings import Sighting, predict_people
>>> s = Sighting("p", 0.5, np.array([-0.1, 0.0]), np.array([[5.1, 0.0], [5.0, 0.0]]))
>>> people = predict_people([s], 0.0)
>>> gaps = delay_gaps([(0, 0), (10, 0)], 1.0, 0.5, people, 0.0, np.array([0, 10]), 0.1, 3.0)
>>> bool(gaps[0] < 0), bool(gaps[1] > 0)
(True, False)
"""

from __future__ import annotations

import math

import numpy as np

from ..motion.clearance import closest_on_pieces
from ..motion.movers import arc_lengths
from .sightings import Predicted

__all__ = ["delay_gaps", "sidestep_gaps", "step_allowed", "piece_gaps", "PIECE"]

PIECE = 0.25  # seconds: the longest piece on which a disc is taken at its largest


def delay_gaps(path, speed: float, robot_radius: float, people: Predicted, now: float,
               delays: np.ndarray, dt: float, horizon: float, stays: bool = False) -> np.ndarray:
    """Smallest predicted gap over [now, min(now + horizon, arrival)] for each start delay
    (in steps of `dt`), leaving `path[0]` at `speed` (m/s) after it; inf without people.
    With `stays`, the robot stays at the path's end to the horizon rather than arriving."""
    pts = np.asarray(path, float).reshape(-1, 2)
    cum = arc_lengths(pts)
    reach = _prefix(pts, cum, speed * horizon)  # where the robot can be within the horizon
    people = people.near(reach.min(axis=0) - robot_radius, reach.max(axis=0) + robot_radius,
                         now, now + horizon)
    start = now + np.asarray(delays, float)[:, None] * dt  # (D, 1)
    end = np.full_like(start, now + horizon)
    if not stays:
        end = np.minimum(end, start + cum[-1] / speed)
    steps = np.arange(math.ceil(horizon / PIECE - 1e-9) + 1)
    bounds = np.broadcast_to(now + PIECE * steps, (len(start), len(steps)))
    grid = np.sort(np.minimum(np.concatenate([np.full_like(start, now), bounds,
                                              start + cum / speed], axis=1), end), axis=1)
    if not len(people):
        return np.full(len(start), np.inf)
    arc = np.clip((grid - start) * speed, 0.0, cum[-1])
    robot = np.stack([np.interp(arc, cum, pts[:, i] - pts[0, i]) for i in (0, 1)], axis=-1)
    return piece_gaps(robot, grid, people, robot_radius, pts[0]).min(axis=(0, 2))


def piece_gaps(robot: np.ndarray, times: np.ndarray, people: Predicted,
               robot_radius: float, origin=(0.0, 0.0)) -> np.ndarray:
    """The least gap on each piece between the robot's knots (..., G, 2), linear between
    them, at `times` ((G,) or the knots' own shape (..., G)), and each predicted person, the
    disc taken at its largest (the piece's end): shape (N, ..., G - 1). The knots may be
    given relative to `origin` (far from 0, differences keep their digits)."""
    times = np.asarray(times, float)
    lead = (1,) * (robot.ndim - 1 - times.ndim)  # the robot's axes the times do not have
    centres = people.centres(times[None])
    radii = people.radii(times[None])[..., 1:]
    rel = robot[None] - (centres - np.asarray(origin, float)).reshape(
        len(people), *lead, *centres.shape[1:])
    return _piece_distances(rel) - robot_radius - radii.reshape(len(people), *lead,
                                                                 *radii.shape[1:])


def _piece_distances(rel: np.ndarray) -> np.ndarray:
    """The least distance on each piece of a relative position linear between its samples
    (..., g, 2): shape (..., g - 1)."""
    a, e = rel[..., :-1, :], np.diff(rel, axis=-2)
    ee = np.einsum("...i,...i->...", e, e)
    ae = np.einsum("...i,...i->...", a, e)
    s = np.clip(-ae / np.where(ee > 0, ee, 1.0), 0.0, 1.0)
    closest = a + s[..., None] * e
    return np.sqrt(np.einsum("...i,...i->...", closest, closest))


def _prefix(pts: np.ndarray, cum: np.ndarray, length: float) -> np.ndarray:
    """The vertices of the path's first `length` metres (its end cut there)."""
    inside = pts[cum < length]
    cut = np.array([np.interp(min(length, cum[-1]), cum, pts[:, i]) for i in (0, 1)])
    return np.vstack([inside, cut])


def sidestep_gaps(here, targets, people: Predicted, now: float, dt: float,
                  robot_radius: float, horizon: float, keep_going: bool = False) -> np.ndarray:
    """Smallest predicted gap from now + dt to now + horizon for each one-step move (targets
    (m, 2)): at `here` at now, at the target at now + dt, standing there from then on (or,
    with `keep_going`, moving on at the same velocity). The step itself is left to
    `step_allowed` (every move shares its start, which would tie them all). Standing still is
    a target at `here`; inf without people."""
    targets = np.asarray(targets, float).reshape(-1, 2)
    if not len(people):
        return np.full(len(targets), np.inf)
    grid = np.unique(np.concatenate([[now, now + dt], now + PIECE * np.arange(
        1, math.ceil(horizon / PIECE - 1e-9) + 1)]))
    grid = grid[grid <= now + horizon + 1e-9]
    if keep_going:
        robot = here + (targets - here)[:, None] * ((grid - now) / dt)[None, :, None]
    else:
        robot = np.broadcast_to(targets[:, None], (len(targets), len(grid), 2)).copy()
        robot[:, 0] = here
    after = piece_gaps(robot[:, 1:], grid[1:], people, robot_radius)  # from now + dt on
    return after.min(axis=(0, 2))


def step_allowed(here, targets, people: Predicted, now: float, dt: float,
                 robot_radius: float) -> np.ndarray:
    """For each straight one-step move (targets (m, 2), reached at now + dt), whether it keeps
    clear of every predicted disc, taken at its largest (at now + dt) over the whole step, or
    else moves away from that person wherever inside their uncertainty they truly are (the
    robot's velocity points strictly away from every centre within `growth * tau` of the
    predicted one, at both ends of the step, so throughout it). Standing still (a target at `here`) is always allowed."""
    here, targets = np.asarray(here, float), np.asarray(targets, float).reshape(-1, 2)
    if not len(people):
        return np.ones(len(targets), bool)
    ends = np.array([now, now + dt])
    centres = people.centres(ends[None])  # (N, 2, 2)
    start = np.broadcast_to((here - centres[:, 0])[:, None], (len(people), len(targets), 2))
    rel = np.stack([start, targets[None] - centres[:, 1, None]], axis=2)  # (N, M, 2, 2)
    grid = np.broadcast_to(ends, rel.shape[:2] + (2,))
    dist, _ = closest_on_pieces(grid, rel, np.ones(rel.shape[:2] + (1,), bool))
    clear = dist >= robot_radius + people.radii(ends[None, 1:])  # (N, M)
    step = targets - here  # (M, 2)
    length = np.linalg.norm(step, axis=1)
    unit = step / np.where(length > 0, length, 1.0)[:, None]
    doubt = np.maximum(ends[None] - people.last_t[:, None], 0.0) * people.growth[:, None]
    away = np.einsum("nmtk,mk->nmt", rel, unit) > doubt[:, None, :]  # (N, M, 2 ends)
    return (clear | away.all(axis=2)).all(axis=0) | (length == 0)
