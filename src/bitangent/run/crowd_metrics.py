"""What a run among people did, the same fields for every way of moving (plan once, replan,
a straight drive, ORCA, social forces): judged against the true motion of the people.

Collisions are exact in continuous time, per piece between breakpoints (on which robot and
person both move linearly). An overlap is *caused* when at some instant of it the robot moves
into the person: the gap is closing and the robot's velocity has a positive component along
the line from its centre to theirs. Otherwise it is *suffered*: the person walked into a
robot that stood still or was moving away from them, or walked on past it (recorded people
do not react). Each person counts once, as caused if any overlap with them was. Both kinds
fail a run (`success` needs neither), so the split says who closed the gap, not whether the
run was safe. A polygon person's overlaps are exact too; who closed the gap is judged at
`OVERLAP_SAMPLES` instants of each. Personal-space time (someone within `PERSONAL` of the
robot's disc) is measured on a grid of `SAMPLE` seconds. A person *appeared into* when their
first overlap began within `APPEARED` seconds of their first recorded sample: their track
began at or next to the robot, which could not have seen them coming (a label; the
collision still counts).
"""

from __future__ import annotations

import numpy as np

from ..motion import Mover, Trajectory
from ..motion.clearance import clearance, scene_tolerance
from ..motion.footprint import signed_distance_at, signed_distance_on_pieces

__all__ = ["crowd_metrics", "appeared_into", "PERSONAL", "SAMPLE", "APPEARED"]

PERSONAL, SAMPLE = 0.5, 0.02  # metres; seconds
APPEARED = 0.2  # seconds: an overlap this soon after a person's first sample is unforeseeable
OVERLAP_SAMPLES = 33  # instants per overlapping piece at which a polygon's overlap is classed


def _pieces(traj: Trajectory, movers, t1: float) -> np.ndarray:
    knots = np.concatenate([traj.times] + [m.knots for m in movers])
    return np.unique(np.concatenate([[0.0, t1], knots[(knots > 0) & (knots < t1)]]))


def collisions(traj: Trajectory, movers, radius: float) -> tuple[list[str], list[str]]:
    """(ids of people the robot moved into, ids who walked into it while it stood or moved
    away)."""
    t1 = traj.arrival
    if not movers or t1 <= 0:
        return [], []
    grid = _pieces(traj, movers, t1)
    here = traj.positions[0]
    robot = traj.position(grid, here)
    velocity = np.diff(robot, axis=0) / np.maximum(np.diff(grid), 1e-300)[:, None]
    tol = scene_tolerance(traj.positions, movers)
    caused, suffered = [], []
    for m in movers:
        rel = m.track(grid, here) - robot  # from the robot to the person
        live = m.present(0.5 * (grid[:-1] + grid[1:])) | (
            m.present(grid[:-1]) & m.present(grid[1:]))
        if m.shape is not None:
            kind = _polygon_overlap(-rel, velocity, m, radius - tol, live)
            if kind is not None:
                (caused if kind == "caused" else suffered).append(m.id)
            continue
        towards = _overlap_towards(rel, velocity, radius + m.radius - tol)
        if (towards & live).any():
            caused.append(m.id)
        elif (_overlap_towards(rel, None, radius + m.radius - tol) & live).any():
            suffered.append(m.id)
    return caused, suffered


def _overlap_towards(rel: np.ndarray, velocity, reach: float) -> np.ndarray:
    """Per piece: the distance drops below `reach` somewhere on it and (with `velocity`, the
    robot's on each piece) at some instant of that overlap the gap closes while the robot
    moves towards the person. `rel` (p+1, 2) is linear on each piece, so the overlap is one
    interval of it, the gap closes on a sub-interval, and the robot's component towards the
    person is linear there: the sub-interval's ends decide."""
    a, e = rel[:-1], np.diff(rel, axis=0)
    ee, ae, aa = (e * e).sum(1), (a * e).sum(1), (a * a).sum(1)
    moving = ee > 0
    safe_ee = np.where(moving, ee, 1.0)
    root = np.sqrt(np.maximum(ae ** 2 - ee * (aa - reach ** 2), 0.0))  # |a + s e| = reach
    lo = np.clip(np.where(moving, (-ae - root) / safe_ee, 0.0), 0.0, 1.0)
    hi = np.clip(np.where(moving, (-ae + root) / safe_ee, 1.0), 0.0, 1.0)
    overlap = np.where(moving, hi > lo, aa < reach ** 2)
    if velocity is None:
        return overlap
    hi = np.minimum(hi, np.clip(np.where(moving, -ae / safe_ee, 0.0), 0.0, 1.0))  # closing
    va, ve = (velocity * a).sum(1), (velocity * e).sum(1)
    return overlap & (hi > lo) & (np.maximum(va + lo * ve, va + hi * ve) > 0)


def _polygon_overlap(rel: np.ndarray, velocity: np.ndarray, m: Mover, reach: float,
                     live: np.ndarray) -> str | None:
    """"caused", "suffered" or None for a polygon person; `rel` (p+1, 2) is the robot's
    centre in the polygon's frame. Which pieces overlap is exact; whether the robot moved
    into the polygon is judged at OVERLAP_SAMPLES instants of each, by the gradient g of the
    signed distance: the gap closes (g . relative velocity < 0) while the robot moves
    towards it (g . robot velocity < 0). The instants span the overlap on that piece."""
    depth, deepest = signed_distance_on_pieces(rel, m.shape)
    hit = np.flatnonzero(live & (depth < reach))
    if not len(hit):
        return None
    for k in hit:
        a, e = rel[k], rel[k + 1] - rel[k]
        def inside(u, a=a, e=e):
            return signed_distance_at(a + u * e, m.shape) < reach
        lo, hi = _edge_of(inside, deepest[k], 0.0), _edge_of(inside, deepest[k], 1.0)
        at = a + np.linspace(lo, hi, OVERLAP_SAMPLES)[:, None] * e
        h = 1e-6 * max(1.0, float(np.abs(at).max()))
        sd = signed_distance_at(at, m.shape)
        g = np.stack([signed_distance_at(at + (h, 0.0), m.shape) - sd,
                      signed_distance_at(at + (0.0, h), m.shape) - sd], axis=-1)
        closing = g @ (rel[k + 1] - rel[k]) < 0
        if np.any((sd < reach) & closing & (g @ velocity[k] < 0)):
            return "caused"
    return "suffered"


def _edge_of(inside, s: float, end: float) -> float:
    """Where the overlap around `s` ends towards `end`: it is one interval (the signed
    distance is convex along a segment), so bisection finds its edge."""
    if inside(end):
        return end
    out = end
    for _ in range(50):
        mid = 0.5 * (s + out)
        s, out = (mid, out) if inside(mid) else (s, mid)
    return s


def _gap_at(m: Mover, t: np.ndarray, xy: np.ndarray, radius: float) -> np.ndarray:
    """The gap between the robot's disc at xy (k, 2) and the person at times t (steps): to
    their disc, or to their polygon by its signed distance."""
    if m.shape is None:
        return np.linalg.norm(m.track(t) - xy, axis=1) - radius - m.radius
    return signed_distance_at(xy - m.track(t), m.shape) - radius


def appeared_into(traj: Trajectory, movers, ids, radius: float, dt: float) -> list[str]:
    """Of the people `ids` the robot overlapped, those whose first overlap began within
    APPEARED seconds of their first sample (sampled every 0.01 s of their recorded span)."""
    out = []
    for m in movers:
        if m.id not in ids or not np.isfinite(m.span[0]):
            continue
        t = np.arange(m.span[0], min(m.span[1], traj.arrival) + 1e-9, 0.01 / dt)  # steps
        inside = np.flatnonzero(_gap_at(m, t, traj.position(t), radius) < 0)
        if len(inside) and (t[inside[0]] - m.span[0]) * dt <= APPEARED:
            out.append(m.id)
    return out


def personal_space_steps(traj: Trajectory, movers, radius: float, dt: float,
                         metre: float = 1.0) -> float:
    """Steps with a person within PERSONAL metres (`metre`: one metre in the scene's units)
    of the robot's disc (grid of SAMPLE seconds)."""
    if not movers or traj.arrival <= 0:
        return 0.0
    h = SAMPLE / dt
    t = np.arange(0.0, traj.arrival, h) + h / 2
    xy = traj.position(t)
    near = np.zeros(len(t), bool)
    for m in movers:
        near |= m.present(t) & (_gap_at(m, t, xy, radius) < PERSONAL * metre)
    return float(near.sum() * h)


def crowd_metrics(traj: Trajectory, movers: tuple[Mover, ...], radius: float, dt: float,
                  arrived: bool, static_gap: float, planning_ms=(),
                  metre: float = 1.0) -> dict:
    """The fields of a run among people; times in seconds (`traj` is in steps of dt),
    `metre` one metre in the scene's units (`Workspace.metre`)."""
    caused, suffered = collisions(traj, movers, radius)
    ms = np.asarray(planning_ms, float)
    length = float(np.linalg.norm(np.diff(traj.positions, axis=0), axis=1).sum())
    return {
        "arrived": bool(arrived), "time_to_goal": traj.arrival * dt if arrived else None,
        "path_length": length, "min_people_clearance": _finite(clearance(traj, movers, radius).min_gap),
        "min_static_clearance": static_gap,
        "caused_collisions": len(caused), "suffered_collisions": len(suffered),
        "caused_by": caused, "suffered_from": suffered,
        "personal_space_time": personal_space_steps(traj, movers, radius, dt, metre) * dt,
        "planning_ms_median": float(np.median(ms)) if len(ms) else None,
        "planning_ms_p95": float(np.percentile(ms, 95)) if len(ms) else None,
        "appeared_into": appeared_into(traj, movers, caused + suffered, radius, dt),
    }


def _finite(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None
