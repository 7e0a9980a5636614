"""`hindsight.py`'s search under an acceleration limit: a beam of ways over position and
velocity against the true recording (described in `hindsight.py`'s docstring).
"""

from __future__ import annotations

import math

import numpy as np

from bitangent.motion import Trajectory
from hindsight_grid import CELL, MAX_TIME, Crowd, Grid, stood

BEAM = 6000  # ways kept at each step under a limit
# one way kept per square of position and of velocity (metres, m/s): fine velocities keep
# the first second's ways apart (all within millimetres of the start), coarse ones keep the
# beam spread later; each is tried in turn until one finds a way
KEYS = ((0.12, 0.05), (0.12, 0.2), (0.24, 0.1))
ARRIVE, ARRIVE_SPEED = 0.15, 0.3  # metres, m/s: where a limited way may end its run
_TRIED = 20  # ways within ARRIVE whose approach is tried at each step
WALL_MARGIN = 0.04  # metres: a limited way's cells keep this far inside the free space


def limited(scenario):
    """A beam of ways that keep their velocity within the limit: (trajectory, arrived), the
    first way found by the beam of each of KEYS in turn."""
    grid = Grid(scenario, CELL["limited"], erode=WALL_MARGIN)
    crowd = Crowd(scenario, grid)
    for key in KEYS:
        traj, arrived = _beam(scenario, grid, crowd, *key)
        if arrived:
            break
    return traj, arrived


def _beam(scenario, grid, crowd, key_size: float, key_speed: float):
    r = scenario.robot
    dv, dt = r.max_accel * r.dt, r.dt
    angles = np.arange(8) * math.pi / 4
    turns = dv * np.column_stack([np.cos(angles), np.sin(angles)])
    xy, v = np.array([r.start], float), np.zeros((1, 2))
    history = []
    for step in range(1, int(MAX_TIME / dt) + 1):
        n = np.linalg.norm(v, axis=1, keepdims=True)
        brake = -v * np.minimum(1.0, dv / np.maximum(n, 1e-300))
        changes = np.concatenate([np.zeros((len(v), 1, 2)), brake[:, None],
                                  np.broadcast_to(turns, (len(v), 8, 2))], axis=1)
        nv = v[:, None] + changes
        speed = np.linalg.norm(nv, axis=-1, keepdims=True)
        nv = nv * np.where(speed > r.max_speed, r.max_speed / np.maximum(speed, 1e-300), 1.0)
        nv = nv.reshape(-1, 2)
        parent = np.repeat(np.arange(len(v)), changes.shape[1])
        nxy = xy[parent] + nv * dt
        mid = grid.cell_of(xy[parent] + nv * dt / 2)
        end = grid.cell_of(nxy)
        ok = grid.inside(mid) & grid.inside(end)
        mid, end = mid[ok], end[ok]
        half, full = crowd.blocked(step - 0.5), crowd.blocked(step)
        good = grid.free[mid[:, 0], mid[:, 1]] & grid.free[end[:, 0], end[:, 1]] & \
            ~half[mid[:, 0], mid[:, 1]] & ~full[end[:, 0], end[:, 1]]
        rows = np.flatnonzero(ok)[good]
        if not len(rows):
            break
        nxy, nv, parent, end = nxy[rows], nv[rows], parent[rows], end[good]
        togo = grid.togo[end[:, 0], end[:, 1]]
        done = np.flatnonzero((np.hypot(*(nxy - grid.goal).T) <= ARRIVE) &
                              (np.linalg.norm(nv, axis=1) <= ARRIVE_SPEED))
        history.append((nxy, parent))
        for row in done[:_TRIED]:
            if _approach_clear(nxy[row], grid, crowd, step, dt):
                return _limited_way(history, int(row), r, grid.goal, dt), True
        order = np.argsort(togo, kind="stable")
        vk = np.floor(nv[order] / key_speed).astype(np.int64) + 64
        pk = end[order] // max(1, round(key_size / grid.cell))
        key = ((pk[:, 0].astype(np.int64) * grid.shape[1] + pk[:, 1]) * 128 +
               vk[:, 0]) * 128 + vk[:, 1]
        _, first = np.unique(key, return_index=True)
        keep = order[np.sort(first)][:BEAM]
        keep = keep[np.isfinite(togo[keep])]
        history[-1] = (nxy[keep], parent[keep])
        xy, v = nxy[keep], nv[keep]
    return stood(r), False


def _approach_clear(xy, grid, crowd, step: int, dt: float) -> bool:
    """Whether the straight approach from xy to the goal at ARRIVE_SPEED, which a way that
    arrives ends with, keeps clear: its cells at every half step."""
    length = float(np.hypot(*(grid.goal - xy)))
    halves = max(1, int(math.ceil(2 * length / (ARRIVE_SPEED * dt))))
    for h in range(1, halves + 1):
        c = grid.cell_of(xy + (grid.goal - xy) * min(1.0, h * ARRIVE_SPEED * dt / 2 / length))
        if crowd.covers(step + h / 2, c):
            return False
    return True


def _limited_way(history, row, robot, goal, dt):
    points = []
    for positions, parents in reversed(history):
        points.append(positions[row])
        row = parents[row]
    points = [np.asarray(robot.start, float)] + points[::-1]
    last = float(np.hypot(*(goal - points[-1])))
    knots = list(np.arange(len(points), dtype=float))
    knots.append(knots[-1] + last / ARRIVE_SPEED / dt)
    points.append(goal)
    return Trajectory(np.array(knots), np.array(points))
