"""The grid that `hindsight.py`'s searches move on: the scene's free cells, each one's
distance to the goal round the walls, and the cells each person's disc covers at a time.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from bitangent.motion import Trajectory
from bitangent.online.wavefront import static_test
from bitangent.planners import get_planner
from bitangent.run.people import movers_of

CELL = {None: 0.04, "limited": 0.02}  # metres between grid cells, without and with a limit
MARGIN = 0.04  # metres kept from each disc beyond touching (the motion between checks)
SNAP = math.sqrt(2.0)  # cells: a point and its cell's centre are at most half this apart
MAX_TIME = 60.0  # seconds


class Grid:
    """The scene's cells, which are free of the walls, and each one's distance to the goal
    round the walls (8-neighbour, metres)."""

    def __init__(self, scenario, cell: float, erode: float = 0.0):
        r, self.cell = scenario.robot, cell
        free = static_test(get_planner("visibility").prepare(scenario))
        (x0, y0), (x1, y1) = scenario.workspace.min, scenario.workspace.max
        start = np.asarray(r.start, float)  # a cell's centre: the way starts exactly there
        self.origin = start - cell * np.floor((start - [x0, y0]) / cell)
        self.shape = (int((x1 - x0) / cell) + 1, int((y1 - y0) / cell) + 1)
        ij = np.indices(self.shape).reshape(2, -1).T
        self.free = free(self.origin + ij * cell).reshape(self.shape)
        if erode > 0:  # cells this far inside the free space only
            k = int(math.ceil(erode / cell))
            di, dj = np.mgrid[-k:k + 1, -k:k + 1]
            self.free = ndimage.binary_erosion(self.free, np.hypot(di, dj) <= k,
                                               border_value=1)
        self.goal = np.asarray(r.goal, float)
        # the goal's cell counts as free: its centre may lie in a wall's grown outline when
        # the goal is next to it; a way then goes to the goal itself instead (`unlimited`)
        goal_cell = tuple(self.cell_of(self.goal[None])[0])
        self.goal_cell_free = bool(self.free[goal_cell])
        self.free[goal_cell] = True
        self.togo = _distance_field(self.free, goal_cell, cell)

    def cell_of(self, xy) -> np.ndarray:
        return np.rint((np.asarray(xy, float) - self.origin) / self.cell).astype(int)

    def inside(self, ij) -> np.ndarray:
        return (ij >= 0).all(axis=-1) & (ij < self.shape).all(axis=-1)


def _distance_field(free: np.ndarray, goal, cell: float) -> np.ndarray:
    """Metres from every free cell to `goal` (i, j) by 8-neighbour moves among free cells."""
    n = free.size
    idx = np.arange(n).reshape(free.shape)
    rows, cols, w = [], [], []
    for di, dj in ((0, 1), (1, 0), (1, 1), (1, -1)):
        a_, b_ = _shifted(idx, -di, -dj).ravel(), _shifted(idx, di, dj).ravel()
        both = free.ravel()[a_] & free.ravel()[b_]
        rows.append(a_[both])
        cols.append(b_[both])
        w.append(np.full(both.sum(), cell * math.hypot(di, dj)))
    graph = coo_matrix((np.concatenate(w), (np.concatenate(rows), np.concatenate(cols))),
                       shape=(n, n)).tocsr()
    dist = dijkstra(graph, directed=False, indices=int(idx[tuple(goal)]))
    return dist.reshape(free.shape)


def _shifted(a: np.ndarray, di: int, dj: int) -> np.ndarray:
    """`a` without its first di rows and dj columns (its last ones when negative), so that
    `_shifted(a, -di, -dj)` and `_shifted(a, di, dj)` hold each cell and its neighbour
    (di, dj) on, element for element."""
    n0, n1 = a.shape
    return a[max(0, di):n0 + min(0, di), max(0, dj):n1 + min(0, dj)]


class Crowd:
    """Which cells each person's disc, grown by the robot's radius and `grow` metres, covers
    at a time: a stencil stamped at each present person's centre (its cell's centre). The
    searches grow it by MARGIN and the snapping of both centres to cells, so a cell it leaves
    free is clear; `relaxed` shrinks it by that snapping, so a cell it covers is in contact
    wherever in it the robot is."""

    def __init__(self, scenario, grid: Grid, grow: float | None = None):
        self.movers, self.grid = movers_of(scenario), grid
        cell = grid.cell
        grow = MARGIN + SNAP * cell if grow is None else grow
        reach = scenario.robot.radius + max((m.radius for m in self.movers), default=0) + grow
        k = int(math.ceil(max(reach, 0.0) / cell))
        di, dj = np.mgrid[-k:k + 1, -k:k + 1]
        self.radii = {m.id: scenario.robot.radius + m.radius + grow for m in self.movers}
        self.stencils = {}
        for m in self.movers:
            keep = np.hypot(di, dj) * cell <= self.radii[m.id]
            self.stencils[m.id] = (di[keep], dj[keep])

    def blocked(self, step: float) -> np.ndarray:
        """Cells covered at time `step` (in robot steps)."""
        out = np.zeros(self.grid.shape, bool)
        t = np.array([step])
        for m in self.movers:
            if not m.present(t)[0]:
                continue
            c = self.grid.cell_of(m.track(t))[0]
            di, dj = self.stencils[m.id]
            i, j = c[0] + di, c[1] + dj
            ok = (i >= 0) & (j >= 0) & (i < out.shape[0]) & (j < out.shape[1])
            out[i[ok], j[ok]] = True
        return out

    def covers(self, step: float, ij) -> bool:
        """Whether cell `ij` is covered at time `step`: `blocked(step)[ij]`, for one cell."""
        t = np.array([step])
        for m in self.movers:
            if m.present(t)[0]:
                offset = np.asarray(ij) - self.grid.cell_of(m.track(t))[0]
                if np.hypot(*offset) * self.grid.cell <= self.radii[m.id]:
                    return True
        return False


def stood(robot) -> Trajectory:
    """The way of a search that found none: the robot stands at its start."""
    return Trajectory(np.array([0.0, 1.0]), np.array([robot.start, robot.start], float))
