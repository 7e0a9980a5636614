"""When the robot moves along its fixed path: start delays (spec D7, §6.3) and free waiting.

Both policies are path-velocity decomposition: the path never changes, only the timing.
`plan_delay` finds d*, the smallest integer start delay whose whole schedule, waiting included,
keeps clear of every mover; `plan_wait` may also stop or slow down anywhere on the path, so it
never arrives later than `plan_delay`. Every result is verified with the exact clearance.

>>> from bitangent.dynamics import Mover
>>> path = [(0.0, 0.0), (20.0, 0.0)]
>>> crossing = Mover.linear("p", 1.0, p0=(10.0, -10.0), velocity=(0.0, 1.0))
>>> r = plan_delay(path, speed=1.0, robot_radius=1.0, movers=[crossing])
>>> r.status, r.delay_steps, r.arrival_step, r.collided
('arrived', 3, 23, False)
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace

import numpy as np

from .dynamics import (Mover, Trajectory, as_path, arc_lengths, clearance, closest_on_pieces,
                       conflicts, scene_tolerance)

__all__ = ["ScheduleResult", "plan_delay", "plan_wait"]

TIE_SLACK = 1e-3  # within this fraction of the tolerance, the fast delay test asks the exact one


@dataclass(frozen=True, eq=False)
class ScheduleResult:
    """A timed schedule and its exact verification over [0, arrival].

    `delay_steps` is the time lost against leaving at once at full speed: the start delay d for
    the delay and paper policies, possibly fractional for `wait`. `collided` means a real
    overlap (gap below minus the tolerance), whatever the policy believed.
    """

    status: str  # "arrived" | "no_safe_schedule"
    policy: str  # "delay" | "wait" | "paper" | "paper_fixed"
    delay_steps: float
    trajectory: Trajectory
    arrival_time: float
    arrival_step: int
    min_clearance: float
    clearance_time: float
    clearance_mover: str | None
    collided: bool

    def to_rows(self, dt: float = 0.1) -> list[list[float]]:
        """[[t_seconds, x, y], ...] at every step, every turn between steps, and the arrival."""
        return self.trajectory.rows(dt)


def verified(status: str, policy: str, delay: float, traj: Trajectory,
             movers: Sequence[Mover], robot_radius: float) -> ScheduleResult:
    """Package a schedule with its exact clearance, so no policy can report its own belief."""
    c = clearance(traj, movers, robot_radius)
    tol = scene_tolerance(traj.positions, movers)
    arrival_step = math.ceil(round(traj.arrival, 9))  # 25.000000000004 is step 25
    return ScheduleResult(status, policy, delay, traj, traj.arrival, arrival_step,
                          c.min_gap, c.time, c.mover_id, bool(c.min_gap < -tol))


def check_inputs(path, speed: float, robot_radius: float, steps: float, what: str) -> np.ndarray:
    if not (math.isfinite(speed) and speed > 0):
        raise ValueError(f"speed must be finite and > 0, got {speed}")
    if not (math.isfinite(robot_radius) and robot_radius >= 0):
        raise ValueError(f"robot_radius must be finite and >= 0, got {robot_radius}")
    if not (math.isfinite(steps) and steps >= 0):
        raise ValueError(f"{what} must be finite and >= 0, got {steps}")
    return as_path(path)


# --- delay policy ----------------------------------------------------------------------------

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
    robot_knots = np.concatenate([np.zeros_like(d), d + cum / speed], axis=1)
    gaps = np.full(len(delays), np.inf)
    for m in movers:
        knots = m.knots[(m.knots > 0) & (m.knots < end[-1, 0])]
        grid = np.sort(np.concatenate([robot_knots, np.minimum(knots, end)], axis=1), axis=1)
        arc = np.clip((grid - d) * speed, 0.0, cum[-1])
        robot = np.stack([np.interp(arc, cum, pts[:, i]) for i in (0, 1)], axis=-1)
        live = m.present(0.5 * (grid[:, 1:] + grid[:, :-1]))
        dist, _ = closest_on_pieces(grid, robot - m.track(grid), live)
        gaps = np.minimum(gaps, dist - robot_radius - m.radius)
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


def _plan_delay_bruteforce(path, speed: float, robot_radius: float, movers: Sequence[Mover],
                           d_max: int = 2000, margin: float = 0.0) -> ScheduleResult:
    """Reference for tests: one exact check per delay, in order (spec §6.3 'Delay search')."""
    pts = check_inputs(path, speed, robot_radius, d_max, "d_max")
    tol = scene_tolerance(pts, movers)
    gaps = []
    for d in range(int(d_max) + 1):
        traj = Trajectory.along(pts, speed, d)
        gaps.append(clearance(traj, movers, robot_radius).min_gap)
        if not gaps[-1] < margin - tol:
            return verified("arrived", "delay", d, traj, movers, robot_radius)
    best_d = _least_bad(np.array(gaps), tol)
    return verified("no_safe_schedule", "delay", best_d, Trajectory.along(pts, speed, best_d),
                    movers, robot_radius)


# --- wait policy: earliest arrival on a (time, arc length) grid ---------------------------------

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
        dist = np.hypot(centres[:, 0] - o[:, None, 0], centres[:, 1] - o[:, None, 1])
        slack = inflation * (grid.h / 2 + m.max_speed * grid.tau / 2)
        free &= (dist >= robot_radius + m.radius + need + slack) | ~present[:, None]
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
        raise ValueError(f"substeps and cells_per_substep must be integers >= 1, "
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
        if not conflicts(traj, movers, robot_radius, margin):
            if by_delay.status != "arrived" or traj.arrival < by_delay.arrival_time:
                return verified("arrived", "wait", traj.arrival - free_time, traj, movers,
                                robot_radius)
            break
    return by_delay
