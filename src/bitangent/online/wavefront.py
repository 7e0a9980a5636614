"""A space-time search on a grid around the robot: the earliest way on past predicted people.

When every candidate path of the loop (`replan`) has to wait, the robot may still make
progress by stepping aside, letting someone pass or following behind. The wavefront finds
such a way. Cells lie `step / sqrt(2)` apart around the robot, so a diagonal move is one step
at top speed. At step k of the horizon the robot can be in any cell reachable from a cell of
step k - 1 by standing or by moving to one of its 8 neighbours, clear of the static obstacles
and of every predicted disc at time now + k dt. Each cell reached at the horizon's end is
scored by that time plus its cost to go. The best cell's moves are read backwards, keeping
close to where it ends, so the robot goes first and waits later. The grid is sampled at steps,
not exact: the one step the robot commits to is still checked exactly
(`gaps.step_allowed`), as every plan's first step is.

>>> from .sightings import Predicted
>>> ahead = Predicted(("p",), np.zeros(1), np.array([[1.0, 0.0]]), np.zeros((1, 2)),
...                   np.array([0.5]), np.zeros(1))  # someone standing 1 m ahead
>>> way = wavefront((0, 0), ahead, 0.0, 0.1, 1.2, 0.3, 1.0, lambda p: np.ones(len(p), bool),
...                 lambda p: np.hypot(*(np.array([3.0, 0]) - p).T))
>>> bool(np.all(np.hypot(*(way.cells - [1.0, 0]).T) >= 0.8)), way.cells.shape
(True, (11, 2))
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from .sightings import Predicted

__all__ = ["Way", "wavefront", "static_test"]


@dataclass(frozen=True)
class Way:
    """The robot's cell at each step from now (K + 1, 2; the first is where it stands) and
    the score of the last: seconds to the horizon plus its cost to go."""
    cells: np.ndarray
    score: float


def wavefront(here, people: Predicted, now: float, dt: float, speed: float, radius: float,
              horizon: float, free, cost_to_go, buffer: float = 0.0) -> Way | None:
    """The best way over `horizon` seconds (None when the robot cannot stay clear that long):
    `free(points)` says which points (n, 2) the robot's centre may occupy among the static
    obstacles, `cost_to_go(points)` the metres from each to the goal; `buffer` metres more
    are kept from every disc."""
    here = np.asarray(here, float)
    steps = max(1, int(round(horizon / dt)))
    cell = speed * dt / math.sqrt(2.0)
    offsets = cell * np.arange(-steps, steps + 1)
    grid = np.stack(np.meshgrid(here[0] + offsets, here[1] + offsets, indexing="ij"), axis=-1)
    side = len(offsets)
    points = grid.reshape(-1, 2)
    static = free(points).reshape(side, side)
    reach = steps * cell * math.sqrt(2.0) + radius
    people = people.near(here - reach, here + reach, now, now + horizon)
    times = now + dt * np.arange(1, steps + 1)
    centres, radii = people.centres(times[None]), people.radii(times[None])  # (N, K, 2), (N, K)
    reached = np.zeros((steps + 1, side, side), bool)
    reached[0, steps, steps] = True
    for k in range(1, steps + 1):
        grown = _dilated(reached[k - 1]) & static
        idx = np.flatnonzero(grown)
        if len(people) and len(idx):
            gap = np.linalg.norm(points[idx][None] - centres[:, k - 1, None], axis=-1)
            idx = idx[(gap >= radius + buffer + radii[:, k - 1, None]).all(axis=0)]
        if not len(idx):
            return None
        reached[k].flat[idx] = True
    last = np.flatnonzero(reached[steps])
    score = steps * dt + cost_to_go(points[last]) / speed
    end = int(last[np.argmin(score)])
    return Way(_backwards(reached, grid, end), float(score.min()))


def _dilated(mask: np.ndarray) -> np.ndarray:
    """The cells within one king's move of a True cell."""
    out = mask.copy()
    out[1:] |= mask[:-1]
    out[:-1] |= mask[1:]
    rows = out.copy()
    out[:, 1:] |= rows[:, :-1]
    out[:, :-1] |= rows[:, 1:]
    return out


def _backwards(reached, grid, end: int) -> np.ndarray:
    """The cells from the start to `end` (a flat index at the last step), each step's cell a
    reached neighbour of the next one's, the nearest to `end` (standing when it can)."""
    side = reached.shape[1]
    i, j = divmod(end, side)
    goal = grid[i, j]
    tie = 1e-9 * float(np.hypot(*(grid[1, 1] - grid[0, 0])))  # of a cell's size: any scale
    path = [(i, j)]
    for k in range(reached.shape[0] - 2, -1, -1):
        best = None
        for di in (0, -1, 1):
            for dj in (0, -1, 1):
                a, b = i + di, j + dj
                if 0 <= a < side and 0 <= b < side and reached[k, a, b]:
                    d = float(np.hypot(*(grid[a, b] - goal)))
                    if best is None or d < best[0] - tie:
                        best = (d, a, b)
        _, i, j = best  # reached[k] holds a neighbour: it is how (i, j) was reached
        path.append((i, j))
    return np.array([grid[a, b] for a, b in path[::-1]])


def static_test(prepared):
    """`free(points)` for the exact planner's prepared map: inside its free space's box and
    outside every inflated obstacle (a point on an obstacle's boundary counts as free, as in
    the map). The map is kept in its local frame (`prepared.origin`, far from 0), so the
    points are taken there first."""
    space, origin = prepared.space, np.asarray(prepared.origin, float)
    shapes = list(space.shapes)
    union = shapely.union_all(shapes) if shapes else None
    if union is not None:
        shapely.prepare(union)
    x0, y0, x1, y1 = space.box

    def free(points: np.ndarray) -> np.ndarray:
        local = np.asarray(points, float) - origin
        x, y = local[:, 0], local[:, 1]
        ok = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
        if union is not None and ok.any():
            ok[ok] = ~shapely.contains_xy(union, x[ok], y[ok])
        return ok
    return free
