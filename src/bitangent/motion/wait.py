"""The wait policy: the earliest safe schedule that may stop or slow down anywhere on the
path (never backwards), by a breadth-first search on a (time, arc length) grid. It starts from
the delay policy's answer and returns its own only when that arrives earlier, so `wait` never
arrives later than `delay`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ..errors import MotionError
from .clearance import conflicts, scene_tolerance
from .delay import plan_delay
from .footprint import signed_distance_at
from .movers import Mover, Trajectory, arc_lengths
from .schedule import ScheduleResult, check_inputs, verified

__all__ = ["plan_wait"]


@dataclass(frozen=True)
class _Grid:
    tau: float  # steps per time layer
    h: float  # arc length per cell
    reach: int  # cells the robot may advance per layer at full speed
    cells: int


def _free_blocks(grid: _Grid, layers: np.ndarray, centres: np.ndarray, movers: Sequence[Mover],
                 robot_radius: float, need: float, inflation: float) -> np.ndarray:
    """free[i, c]: no mover comes within `need` of the robot anywhere in block (layer i, cell c).

    Conservative: within a block the robot stays within h/2 of the cell centre (arc >= chord)
    and a mover within max_speed * tau/2 of its mid-block position.
    """
    lo = layers * grid.tau
    free = np.ones((len(layers), len(centres)), dtype=bool)
    for m in movers:
        first, last = m.span
        present = (lo <= last) & (lo + grid.tau >= first)
        o = m.track(lo + grid.tau / 2)
        rel = centres[None, :, :] - o[:, None, :]
        slack = inflation * (grid.h / 2 + m.max_speed * grid.tau / 2)
        clear = np.hypot(rel[..., 0], rel[..., 1]) >= robot_radius + m.radius + need + slack
        if m.shape is not None:  # it translates: the same bound holds from its outline
            near = ~clear & present[:, None]
            clear[near] = signed_distance_at(rel[near], m.shape) >= robot_radius + need + slack
        free &= clear | ~present[:, None]
    return free


def _advance(reach: np.ndarray, free: np.ndarray, max_cells: int):
    """One layer of the breadth-first search; step[c] = cells advanced to reach node c, or -1."""
    n = len(free)
    waiting_ok = np.zeros(n + 1, dtype=bool)
    waiting_ok[:n] |= free
    waiting_ok[1:] |= free  # a node lies on two blocks; either one being free covers it
    new = reach & waiting_ok
    step = np.where(new, 0, -1).astype(np.int16)
    run = reach[:n]
    for delta in range(1, max_cells + 1):
        run = run[: n - delta + 1] & free[delta - 1:]  # every block crossed must be free
        new[delta:] |= run
        step[delta:][run] = delta  # prefer moving on: any parent gives the same arrival layer
    return new, step


def _search(grid: _Grid, n_layers: int, centres, movers, robot_radius, need, inflation):
    """Nodes (cell indices) at each layer of an earliest-arriving schedule, or None."""
    reach = np.zeros(grid.cells + 1, dtype=bool)
    reach[0] = True
    steps, chunk = [], 64
    for start in range(0, n_layers, chunk):
        layers = np.arange(start, min(start + chunk, n_layers))
        idx = np.flatnonzero(reach)
        lo, hi = max(idx[0] - 1, 0), min(idx[-1] + chunk * grid.reach, grid.cells)
        free = np.zeros((len(layers), grid.cells), dtype=bool)
        free[:, lo:hi] = _free_blocks(grid, layers, centres[lo:hi], movers, robot_radius, need,
                                      inflation)
        for row in free:
            reach, step = _advance(reach, row, grid.reach)
            steps.append(step)
            if reach[-1]:
                return _backtrack(steps, grid.cells)
            if not reach.any():
                return None
    return None


def _backtrack(steps: list[np.ndarray], goal: int) -> np.ndarray:
    nodes = [goal]
    for step in reversed(steps):
        nodes.append(nodes[-1] - int(step[nodes[-1]]))
    return np.array(nodes[::-1])


def _timed_path(nodes: np.ndarray, grid: _Grid, pts: np.ndarray, speed: float) -> Trajectory:
    """Turn grid nodes into a trajectory, breaking only where the speed changes."""
    t = np.arange(len(nodes)) * grid.tau
    t[-1] = t[-2] + (nodes[-1] - nodes[-2]) * grid.h / speed  # the last leg at full speed
    v = np.diff(nodes)
    keep = np.ones(len(nodes), dtype=bool)
    keep[1:-1] = v[1:] != v[:-1]
    t, s = t[keep], nodes[keep] * grid.h
    cum = arc_lengths(pts)
    s[-1] = cum[-1]  # the goal exactly, whatever the rounding of cells * h
    t, s = _with_corners(t, s, cum)
    return Trajectory(t, np.stack([np.interp(s, cum, pts[:, k]) for k in (0, 1)], axis=-1))


def _with_corners(t: np.ndarray, s: np.ndarray, cum: np.ndarray):
    """Add the times the robot passes path vertices, so legs between rows stay on the path."""
    corners = cum[1:-1]
    i = np.searchsorted(s, corners, side="left")  # s[i-1] < corner <= s[i]
    cut = s[i] > corners
    i, corners = i[cut], corners[cut]
    tc = t[i - 1] + (corners - s[i - 1]) / (s[i] - s[i - 1]) * (t[i] - t[i - 1])
    order = np.argsort(np.concatenate([t, tc]), kind="stable")
    t, s = np.concatenate([t, tc])[order], np.concatenate([s, corners])[order]
    ok = np.concatenate([[True], np.diff(t) > 0])  # a corner rounding onto a node adds nothing
    return t[ok], s[ok]


def _make_grid(pts: np.ndarray, speed: float, substeps: int, cells_per_substep: int):
    """Layers of 1/substeps step; cells so that cells_per_substep of them take one layer."""
    if not (isinstance(substeps, int) and isinstance(cells_per_substep, int)
            and substeps >= 1 and cells_per_substep >= 1):
        raise MotionError(f"substeps and cells_per_substep must be integers >= 1, "
                         f"got {substeps!r} and {cells_per_substep!r}")
    cum = arc_lengths(pts)
    tau = 1.0 / substeps
    cells = max(1, math.ceil(cum[-1] / (speed * tau / cells_per_substep)))
    grid = _Grid(tau, cum[-1] / cells, cells_per_substep, cells)
    centres = np.stack([np.interp((np.arange(cells) + 0.5) * grid.h, cum, pts[:, k])
                        for k in (0, 1)], axis=-1)
    return grid, centres


def plan_wait(path, speed: float, robot_radius: float, movers: Sequence[Mover], t_max: float,
              margin: float = 0.0, *, substeps: int = 2,
              cells_per_substep: int = 2, by_delay: ScheduleResult | None = None) -> ScheduleResult:
    """Earliest safe schedule that may stop or slow down anywhere on the path (never backwards).

    A breadth-first search over (time layer, arc-length node) avoids conservatively forbidden
    blocks; its schedule is verified exactly and returned only if it beats `plan_delay`'s, so
    `wait` never arrives later than `delay`. Resolution: `substeps` layers per step and
    `cells_per_substep` cells covered per layer at full speed. `by_delay`: `plan_delay`'s
    result for the same inputs and budget, when the caller has it already.
    """
    pts = check_inputs(path, speed, robot_radius, t_max, "t_max")
    grid, centres = _make_grid(pts, speed, substeps, cells_per_substep)
    free_time = arc_lengths(pts)[-1] / speed
    d_max = max(0, math.floor(t_max - free_time))
    if by_delay is None:
        by_delay = plan_delay(pts, speed, robot_radius, movers, d_max, margin)
    by_delay = replace(by_delay, policy="wait")
    if free_time == 0 or (by_delay.status == "arrived" and by_delay.delay_steps == 0):
        return by_delay  # nothing arrives earlier than leaving at once
    horizon = by_delay.arrival_time if by_delay.status == "arrived" else t_max
    need = margin + 2 * scene_tolerance(pts, movers)
    for inflation in (1.0, 2.0, 4.0):  # the bound is already conservative; retries are a backstop
        nodes = _search(grid, math.ceil(horizon / grid.tau), centres, movers, robot_radius, need,
                        inflation)
        if nodes is None:
            break
        traj = _timed_path(nodes, grid, pts, speed)
        if traj.arrival > t_max + 1e-9 * max(t_max, 1.0):
            break  # its last layer ends up to a layer past the budget: none arrives within it
        if not conflicts(traj, movers, robot_radius, margin):
            if by_delay.status != "arrived" or traj.arrival < by_delay.arrival_time:
                return verified("arrived", "wait", traj.arrival - free_time, traj, movers,
                                robot_radius)
            break
    return by_delay
