"""The tests' own judges: what bitangent computes, recomputed from the raw inputs with plain
numpy and shapely, sharing no code with what they judge.

* Timed runs: nothing here calls bitangent's `Trajectory`, `Mover.track`, `clearance`,
  `_least_bad` or `run.verify`. A timed robot is its knots `(times, xy)`, straight between
  them; a person is a `Walk` built from its samples as a scenario file writes them (or as a
  `Mover` stores them); the smallest gap between two piecewise-linear motions has a closed
  form on each piece, and fine sampling bounds it from above. A person with an `outline`
  (a polygon footprint, relative to the point that moves) is its shapely convex hull,
  translating: on each piece the robot's centre moves straight in its frame, so shapely's
  segment-to-polygon distance is the gap, and where they overlap a brute-force depth over
  `DEPTH_SAMPLES` points of the segment inside it.
* Circles: `reference_circle`, the smallest enclosing circle by brute force over the circles
  through two or three hull points, without `bitangent.geometry`.
"""

from __future__ import annotations

import itertools
import math
from typing import NamedTuple

import numpy as np
import shapely
import shapely.ops
from shapely.geometry import LineString, MultiPoint, Point, Polygon

__all__ = ["Walk", "walks_of_document", "walk_of_mover", "timed_path", "robot_at", "walk_at",
           "exact_gap", "sampled_gap", "signed_distances", "DEPTH_SAMPLES", "static_gap",
           "polyline_length", "tolerance_of", "reference_circle"]


class Walk(NamedTuple):
    """A disc whose centre moves straight between samples; with `extrapolate` it goes on at
    its first and last velocities, without it it is absent outside [times[0], times[-1]]."""
    id: str
    radius: float
    times: np.ndarray
    positions: np.ndarray
    extrapolate: bool
    outline: tuple | None = None  # polygon vertices relative to the moving point


DEPTH_SAMPLES = 4001  # points per overlapping piece: the depth is within |piece| / 8000


def walks_of_document(doc: dict) -> list[Walk]:
    """The people of a scenario document, timed in seconds, read from the file's own keys."""
    dt = doc["robot"].get("dt", 0.1)
    out = []
    for k, m in enumerate(doc.get("moving", [])):
        if "start" in m:
            p = np.array(m["start"], float)
            times, xy, ext = [0.0, dt], [p, p + np.array(m["velocity"], float)], True
        elif "observed" in m:
            times, xy, ext = [-dt, 0.0], m["observed"], True
        else:
            times, xy, ext = [r[0] for r in m["track"]], [r[1:] for r in m["track"]], False
        out.append(Walk(m.get("id", f"moving-{k}"), float(m.get("radius", 0.0)),
                        np.array(times, float), np.array(xy, float), ext,
                        tuple(map(tuple, m["polygon"])) if "polygon" in m else None))
    return out


def walk_of_mover(m) -> Walk:
    """A motion-layer `Mover`'s samples (its data, not its methods), timed in steps."""
    shape = None if m.shape is None else tuple(map(tuple, np.array(m.shape, float)))
    return Walk(m.id, float(m.radius), np.array(m.times, float), np.array(m.positions, float),
                bool(m.extrapolate), shape)


def timed_path(path, speed: float, delay: float = 0.0):
    """Knots of a robot that waits `delay` at the start, then follows `path` at `speed`."""
    pts = np.asarray(path, float)
    legs = np.hypot(*np.diff(pts, axis=0).T)
    times = delay + np.concatenate([[0.0], np.cumsum(legs)]) / speed
    if delay > 0:
        times, pts = np.concatenate([[0.0], times]), np.vstack([pts[:1], pts])
    return times, pts


def robot_at(times, xy, t) -> np.ndarray:
    """Where the robot is at times t: at the first knot before it, at the last one after."""
    t = np.asarray(t, float)
    return np.stack([np.interp(t, times, xy[:, k]) for k in (0, 1)], axis=-1)


def walk_at(w: Walk, t) -> np.ndarray:
    """Where a person is at times t; NaN where absent."""
    t = np.asarray(t, float)
    xy = np.stack([np.interp(t, w.times, w.positions[:, k]) for k in (0, 1)], axis=-1)
    if w.extrapolate and len(w.times) >= 2:
        first = (w.positions[1] - w.positions[0]) / (w.times[1] - w.times[0])
        last = (w.positions[-1] - w.positions[-2]) / (w.times[-1] - w.times[-2])
        xy = xy + (np.minimum(t - w.times[0], 0.0)[..., None] * first
                   + np.maximum(t - w.times[-1], 0.0)[..., None] * last)
    if not w.extrapolate:
        absent = (t < w.times[0]) | (t > w.times[-1])
        xy = np.where(absent[..., None], np.nan, xy)
    return xy


def _closest(a, b) -> tuple[np.ndarray, np.ndarray]:
    """Per piece, the smallest |a + s (b - a)| over s in [0, 1], and that s."""
    e = b - a
    ee = np.einsum("ij,ij->i", e, e)
    s = np.clip(np.divide(-np.einsum("ij,ij->i", a, e), ee, out=np.zeros_like(ee),
                          where=ee > 0), 0.0, 1.0)
    return np.hypot(*(a + s[:, None] * e).T), s


def exact_gap(times, xy, walks, robot_radius: float, t0: float = 0.0, t1: float | None = None):
    """(smallest gap, when, to whom) between the robot and any present person over [t0, t1]
    (default: the last knot); (inf, nan, None) if nobody is ever there."""
    t1 = float(times[-1]) if t1 is None else t1
    best = (math.inf, math.nan, None)
    for w in walks:
        lo, hi = (t0, t1) if w.extrapolate else (max(t0, w.times[0]), min(t1, w.times[-1]))
        if lo > hi:
            continue
        knots = np.concatenate([times, w.times])
        grid = np.unique(np.concatenate([[lo, hi], knots[(knots > lo) & (knots < hi)]]))
        rel = robot_at(times, xy, grid) - walk_at(w, grid)
        if w.outline is not None:
            gap, when = _outline_gap(grid, rel, w, robot_radius)
            if gap < best[0]:
                best = (gap, when, w.id)
            continue
        if len(grid) == 1:
            dist, when = np.hypot(*rel.T), grid
        else:
            dist, s = _closest(rel[:-1], rel[1:])
            when = grid[:-1] + s * np.diff(grid)
        k = int(np.argmin(dist))
        gap = float(dist[k]) - robot_radius - w.radius
        if gap < best[0]:
            best = (gap, float(when[k]), w.id)
    return best


def _hull(w: Walk) -> Polygon:
    return MultiPoint(w.outline).convex_hull


def _outline_gap(grid, rel, w: Walk, robot_radius: float):
    """(least gap, when) between the robot's disc and a walking polygon, piece by piece in
    the polygon's frame: shapely's distance, or the sampled depth where they overlap."""
    shape = _hull(w)
    best = (math.inf, math.nan)
    for k in range(max(len(grid) - 1, 1)):
        a, b = rel[k], rel[min(k + 1, len(rel) - 1)]
        seg = LineString([a, b]) if np.any(a != b) else Point(a)
        if seg.intersects(shape):
            s = np.linspace(0.0, 1.0, DEPTH_SAMPLES)
            pts = a + s[:, None] * (b - a)
            inside = shapely.contains_xy(shape, pts[:, 0], pts[:, 1])
            depth = np.where(inside, shapely.distance(shape.exterior, shapely.points(pts)), 0.0)
            j = int(np.argmax(depth))
            d, u = -float(depth[j]), float(s[j])
        else:
            d = float(seg.distance(shape))
            near = shapely.ops.nearest_points(seg, shape)[0]
            u = float(seg.project(near, normalized=True)) if isinstance(seg, LineString) else 0.0
        if d < best[0]:
            best = (d, float(grid[k] + u * (grid[min(k + 1, len(grid) - 1)] - grid[k])))
    return best[0] - robot_radius, best[1]


def signed_distances(w: Walk, pts) -> np.ndarray:
    """Signed distance from points in the polygon's frame to its hull (negative inside)."""
    shape = _hull(w)
    p = shapely.points(np.asarray(pts, float))
    inside = shapely.contains_xy(shape, *np.asarray(pts, float).T)
    return np.where(inside, -shapely.distance(shape.exterior, p), shapely.distance(shape, p))


def sampled_gap(times, xy, walks, robot_radius: float, spacing: float):
    """(smallest sampled gap, how far below it the true one may lie): samples every `spacing`
    over [0, last knot], the knots included."""
    t = np.union1d(times, np.arange(0.0, times[-1], spacing))
    here = robot_at(times, xy, t)
    best, fastest = math.inf, 0.0
    for w in walks:
        rel = here - walk_at(w, t)
        if w.outline is None:
            gaps = np.hypot(*rel.T) - robot_radius - w.radius
        else:
            seen = np.isfinite(rel).all(axis=1)
            gaps = np.full(len(t), np.nan)
            gaps[seen] = signed_distances(w, rel[seen]) - robot_radius
        if np.isfinite(gaps).any():
            best = min(best, float(np.nanmin(gaps)))
        if len(w.times) >= 2:
            speeds = np.hypot(*np.diff(w.positions, axis=0).T) / np.diff(w.times)
            fastest = max(fastest, float(speeds.max()))
    legs = np.hypot(*np.diff(xy, axis=0).T)
    dts = np.diff(times)
    own = float(np.max(np.divide(legs, dts, out=np.zeros_like(legs), where=dts > 0),
                       initial=0.0))
    return best, (own + fastest) * spacing / 2


def static_gap(path, doc: dict) -> tuple[float, bool]:
    """(smallest gap between the robot's disc along `path` and the raw polygons or the box's
    border, whether the centre's path enters an obstacle's interior)."""
    radius, ws = doc["robot"]["radius"], doc["workspace"]
    pts = np.asarray(path, float)
    line = LineString(pts) if len(pts) > 1 else Point(pts[0])
    (x0, y0), (x1, y1) = ws["min"], ws["max"]
    border = float(np.min([pts[:, 0] - x0, x1 - pts[:, 0], pts[:, 1] - y0, y1 - pts[:, 1]]))
    gaps, enters = [border], False
    for o in doc.get("obstacles", []):
        shape = Polygon(o["polygon"], o.get("holes", ()))
        gaps.append(line.distance(shape))
        enters |= line.relate_pattern(shape, "T********")
    return min(gaps) - radius, enters


def polyline_length(path) -> float:
    return float(sum(math.dist(a, b) for a, b in zip(path[:-1], path[1:])))


def tolerance_of(*point_sets) -> float:
    """1e-9 of the diagonal of everything's bounding box, as the scene tolerance is defined."""
    pts = np.vstack([np.asarray(p, float).reshape(-1, 2) for p in point_sets])
    return 1e-9 * float(np.hypot(*(pts.max(axis=0) - pts.min(axis=0))))


def reference_circle(points) -> tuple[float, float, float]:
    """(x, y, r) of the smallest circle enclosing `points`: the smallest of the circles on two
    hull points as a diameter or through three that encloses them all (within 1e-9 of the
    coordinates' size). Each circumcentre is solved as a 2x2 linear system."""
    pts = np.unique(np.asarray(points, float).reshape(-1, 2), axis=0)
    if len(pts) == 1:
        return float(pts[0, 0]), float(pts[0, 1]), 0.0
    hull = np.unique(shapely.get_coordinates(MultiPoint(pts).convex_hull), axis=0)
    pairs = np.array(list(itertools.combinations(range(len(hull)), 2)))
    centres = [(hull[pairs[:, 0]] + hull[pairs[:, 1]]) / 2]
    if len(hull) >= 3:
        a, b, c = (hull[i] for i in np.array(list(itertools.combinations(range(len(hull)), 3))).T)
        m = 2 * np.stack([b - a, c - a], axis=1)                 # (k, 2, 2) rows b-a, c-a
        rhs = np.stack([np.sum((b - a) ** 2, axis=1), np.sum((c - a) ** 2, axis=1)], axis=1)
        det = np.linalg.det(m)
        fine = np.abs(det) > 1e-14 * np.abs(m).max(axis=(1, 2)) ** 2  # else collinear
        if fine.any():
            centres.append(a[fine] + np.linalg.solve(m[fine], rhs[fine][..., None])[..., 0])
    centres = np.concatenate(centres)
    radii = np.hypot(pts[None, :, 0] - centres[:, None, 0],
                     pts[None, :, 1] - centres[:, None, 1]).max(axis=1)  # enclosing by design
    k = int(np.argmin(radii))
    return float(centres[k, 0]), float(centres[k, 1]), float(radii[k])
