"""Scene builders and seeded random scenes, for the tests and the benchmarks.

Every random draw comes from the numpy Generator (or seed) passed in, so a scene is a pure
function of its arguments. Two families, kept apart because their seeded outputs are pinned:

* the tests' scenes (`random_disjoint_scene`, `random_mixed_scene`, built from `random_star`):
  a `Scenario` in a fixed workspace, drawn from a Generator the test owns;
* the static benchmarks' workspaces (`benchmark_scene`): N disjoint polygons in a box that
  grows with N, as `(box, polygons, start, goal)`, a pure function of `(N, seed)`.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import Point, Polygon, box as shapely_box

from ..scenario import Scenario
from .collision import raw_union

__all__ = ["rect", "make_scenario", "random_star", "random_disjoint_scene",
           "random_mixed_scene", "benchmark_scene", "benchmark_box_side"]


def rect(x0, y0, x1, y1) -> list[tuple]:
    """The axis-aligned rectangle's four corners, counter-clockwise."""
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def make_scenario(obstacles=(), start=(0.0, 0.0), goal=(10.0, 0.0), lo=(-20.0, -20.0),
                  hi=(30.0, 20.0), radius=0.0, margin=0.0) -> Scenario:
    """A Scenario from plain polygons, or from dicts {"polygon": ..., "holes": ..., "id": ...}."""
    obs = []
    for i, o in enumerate(obstacles):
        d = dict(o) if isinstance(o, dict) else {"polygon": o}
        d.setdefault("id", f"o{i}")
        d["polygon"] = [list(map(float, p)) for p in d["polygon"]]
        if "holes" in d:
            d["holes"] = [[list(map(float, p)) for p in h] for h in d["holes"]]
        obs.append(d)
    return Scenario.from_dict({
        "workspace": {"min": list(lo), "max": list(hi)},
        "robot": {"start": list(start), "goal": list(goal), "radius": radius,
                  "static_margin": margin},
        "obstacles": obs,
    })


# -- the tests' random scenes --------------------------------------------------------------

def random_star(rng, centre, radius, n=None) -> list[tuple]:
    """A star-shaped (often non-convex) polygon of 3-7 vertices around `centre`."""
    n = n or int(rng.integers(3, 8))
    # evenly spread angles with jitter: consecutive gaps stay below pi, so the ring is simple
    angles = (np.arange(n) + rng.uniform(-0.2, 0.2, n)) * 2 * math.pi / n
    rad = radius * rng.uniform(0.5, 1.0, n)
    return [(centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)) for a, r in zip(angles, rad)]


def random_disjoint_scene(rng, n_obstacles, radius=0.0, start=(0.0, 0.0), goal=(20.0, 0.0),
                          gap=0.05) -> Scenario:
    """Up to n disjoint random star-shaped obstacles near the start-goal line.

    S and G keep `radius` + `gap` from every obstacle's convex hull, so that they are valid
    for every planner's model.
    """
    placed = []
    clear = radius + gap
    for _ in range(200 * max(n_obstacles, 1)):
        if len(placed) >= n_obstacles:
            break
        c = (rng.uniform(2, 18), rng.uniform(-4, 4))
        shape = Polygon(random_star(rng, c, rng.uniform(1.0, 3.5)))
        if not shape.is_valid or shape.area < 0.2:
            continue
        if any(shape.convex_hull.distance(Point(p)) <= clear for p in (start, goal)):
            continue
        if any(shape.distance(q) <= gap for q in placed):
            continue
        placed.append(shape)
    polys = [list(p.exterior.coords)[:-1] for p in placed]
    return make_scenario(polys, start, goal, lo=(-8, -14), hi=(28, 14), radius=radius)


def random_mixed_scene(rng, radius=0.0, n_max=8) -> Scenario:
    """Non-convex, overlapping, touching obstacles and rings with holes on an integer grid
    (plus a few float stars); S and G sampled in the free space of a disc of `radius`."""
    lo, hi = (-3.0, -10.0), (23.0, 10.0)
    obs = [_grid_obstacle(rng) for _ in range(int(rng.integers(1, n_max + 1)))]
    blocked = raw_union(make_scenario(obs, lo=lo, hi=hi))
    room = shapely_box(lo[0] + radius, lo[1] + radius, hi[0] - radius,
                       hi[1] - radius).buffer(-0.05)
    ends = []
    while len(ends) < 2:
        p = (float(rng.uniform(lo[0], hi[0])), float(rng.uniform(lo[1], hi[1])))
        if room.contains(Point(p)) and blocked.distance(Point(p)) > radius + 0.05:
            ends.append(p)
    return make_scenario(obs, ends[0], ends[1], lo=lo, hi=hi, radius=radius)


def _grid_obstacle(rng):
    """A rectangle, an L, a float star or a ring (a dict with a hole), equally likely."""
    kind = int(rng.integers(0, 4))
    x, y = int(rng.integers(0, 16)), int(rng.integers(-6, 6))
    w, h = (int(v) for v in rng.integers(2, 6, 2))
    if kind == 0:
        return rect(x, y, x + w - 1, y + h - 1)
    if kind == 1:   # an L
        return [(x, y), (x + w, y), (x + w, y + 1), (x + 1, y + 1), (x + 1, y + h), (x, y + h)]
    if kind == 2:
        return random_star(rng, (x + rng.uniform(), y + rng.uniform()), rng.uniform(1, 3))
    w, h = w + 1, h + 1   # a ring
    return {"polygon": rect(x, y, x + w, y + h),
            "holes": [rect(x + 1, y + 1, x + w - 1, y + h - 1)]}


# -- the static benchmarks' workspaces -----------------------------------------------------

R_MIN, R_MAX = 0.6, 1.0  # outer radius of an obstacle: same size for every N
GAP = 0.05  # minimum distance between two obstacles, and to start/goal
CORRIDOR_FRACTION = 0.8  # share of obstacles placed around the start-goal line
CELL_AREA = 6.0  # corridor area reserved per corridor obstacle (sets its width)
BOX_MARGIN = R_MAX + 1.0  # obstacle centres keep this far from the box edges
ENDPOINT_INSET = 1.5  # start/goal distance from the left/right box edges
MAX_TRIES_PER_POLYGON = 400


def benchmark_box_side(n_polygons: int) -> float:
    """Side of the square workspace: grows like sqrt(N), at least ~13."""
    return 8.0 + 4.0 * math.sqrt(n_polygons)


def benchmark_scene(n_polygons: int, seed):
    """`(box, polygons, start, goal)`: N disjoint random polygons, a pure function of the seed.

    * `box = (xmin, ymin, xmax, ymax)`, a square whose side grows like sqrt(N) so that the
      obstacle density stays roughly constant as N goes from 2 to 512;
    * `polygons`: N simple, pairwise disjoint (gap >= `GAP`), counter-clockwise polygons as
      `(n, 2)` float arrays of 5-6 vertices, about half convex and half non-convex stars, all
      of similar size whatever N;
    * `start`, `goal`: points on the horizontal mid-line of the box, in free space.

    About 80 % of the obstacles are dropped in a corridor around the start-goal segment, so
    that they block the straight line and the optimal path has to weave; the corridor widens
    with N so that they fit. The rest are scattered over the whole box. Every obstacle keeps a
    margin from the box boundary. Why: the box is convex, so a shortest path with interior
    endpoints then never touches it, and peers that ignore the workspace boundary
    (pyvisgraph) find the same optimum as those that honour it.

    `seed` is an int or a numpy Generator (drawn from in place). As a Scenario:
    `box, polygons, start, goal = benchmark_scene(64, 0)`, then
    `make_scenario(polygons, start, goal, box[:2], box[2:])`.
    """
    if n_polygons < 0:
        raise ValueError(f"n_polygons must be >= 0, got {n_polygons}")
    rng = np.random.default_rng(seed)
    side = benchmark_box_side(n_polygons)
    box = (0.0, 0.0, side, side)
    start = (ENDPOINT_INSET, side / 2.0)
    goal = (side - ENDPOINT_INSET, side / 2.0)
    n_corridor = int(math.ceil(CORRIDOR_FRACTION * n_polygons))
    placed: list[Polygon] = []
    for index in range(n_polygons):
        in_corridor = index < n_corridor
        sample_centre = _corridor_sampler(side, n_corridor) if in_corridor else _box_sampler(side)
        placed.append(_place_one(rng, sample_centre, placed, start, goal))
    polygons = [np.asarray(poly.exterior.coords[:-1], dtype=float) for poly in placed]
    return box, polygons, start, goal


def _corridor_sampler(side: float, n_corridor: int):
    """Centres uniform in a band around the start-goal segment, as long as the free part of
    the segment and wide enough to give each corridor obstacle `CELL_AREA` (so packing never
    jams)."""
    x_lo, x_hi = ENDPOINT_INSET + R_MAX, side - ENDPOINT_INSET - R_MAX
    half_width = 0.5 * n_corridor * CELL_AREA / (x_hi - x_lo)
    half_width = float(np.clip(half_width, 0.5 * R_MAX, side / 2.0 - BOX_MARGIN))

    def sample(rng):
        return rng.uniform(x_lo, x_hi), side / 2.0 + rng.uniform(-half_width, half_width)

    return sample


def _box_sampler(side: float):
    """Centres uniform in the box, keeping the margin to its boundary."""

    def sample(rng):
        return tuple(rng.uniform(BOX_MARGIN, side - BOX_MARGIN, size=2))

    return sample


def _place_one(rng, sample_centre, placed, start, goal) -> Polygon:
    """Rejection-sample one polygon clear of `placed`, start and goal."""
    existing = np.array(placed + [Point(start), Point(goal)], dtype=object)
    for _ in range(MAX_TRIES_PER_POLYGON):
        candidate = _convex_or_star(rng, sample_centre(rng))
        # dwithin is vectorised over the existing geometries: one call per try
        if not shapely.dwithin(existing, candidate, GAP).any():
            return candidate
    raise RuntimeError(f"could not place polygon {len(placed)} after {MAX_TRIES_PER_POLYGON} "
                       "tries; lower the density (CELL_AREA) or the polygon size")


def _convex_or_star(rng, centre) -> Polygon:
    """The benchmark's draw (not `random_star`'s): a convex or a star-shaped polygon with 5 or
    6 vertices, counter-clockwise."""
    n_vertices = int(rng.integers(5, 7))
    radius = rng.uniform(R_MIN, R_MAX)
    # jittered, strictly increasing angles: vertices in CCW order, ring simple
    step = 2.0 * math.pi / n_vertices
    angles = rng.uniform(0, 2 * math.pi) + step * (np.arange(n_vertices)
                                                   + rng.uniform(-0.3, 0.3, n_vertices))
    if rng.random() < 0.5:
        radii = radius * rng.uniform(0.85, 1.0, n_vertices)  # near a circle
        polygon = Polygon(_ring(centre, angles, radii)).convex_hull  # then truly convex
    else:  # a star: every other vertex dented in
        radii = np.where(np.arange(n_vertices) % 2 == 0, 1.0, rng.uniform(0.3, 0.5, n_vertices))
        polygon = Polygon(_ring(centre, angles, radius * radii))
    return shapely.geometry.polygon.orient(polygon, sign=1.0)


def _ring(centre, angles, radii) -> np.ndarray:
    cx, cy = centre
    return np.column_stack([cx + radii * np.cos(angles), cy + radii * np.sin(angles)])
