"""Seeded random workspaces for the static-planner benchmarks.

``random_scene(n_polygons, seed)`` returns ``(box, holes, start, goal)``:

* ``box = (xmin, ymin, xmax, ymax)``, a square whose side grows like sqrt(N) so
  that the obstacle density stays roughly constant as N goes from 2 to 512;
* ``holes``: N simple, pairwise disjoint (gap >= ``GAP``), counter-clockwise
  polygons as ``(n, 2)`` float arrays, 5-6 vertices each, about half convex and
  half non-convex star shapes, all of similar size whatever N;
* ``start``/``goal``: points on the horizontal mid-line of the box, in free space.

About 80 % of the obstacles are dropped in a corridor around the start-goal
segment so that they block the straight line and the optimal path has to weave;
the corridor widens with N so that those obstacles fit.  The rest are scattered
over the whole box.

Every obstacle keeps a margin from the box boundary.  Why: the box is convex, so
a shortest path with interior endpoints then never touches it, and peers that
ignore the workspace boundary (pyvisgraph) find the same optimum as those that
honour it.

Only ``numpy.random.default_rng(seed)`` is used for randomness, so a scene is a
pure function of ``(n_polygons, seed)``.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import Point, Polygon

R_MIN, R_MAX = 0.6, 1.0  # outer radius of an obstacle: same size for every N
GAP = 0.05  # minimum distance between two obstacles, and to start/goal
CORRIDOR_FRACTION = 0.8  # share of obstacles placed around the start-goal line
CELL_AREA = 6.0  # corridor area reserved per corridor obstacle (sets its width)
BOX_MARGIN = R_MAX + 1.0  # obstacle centres keep this far from the box edges
ENDPOINT_INSET = 1.5  # start/goal distance from the left/right box edges
MAX_TRIES_PER_POLYGON = 400


def box_side(n_polygons: int) -> float:
    """Side of the square workspace: grows like sqrt(N), at least ~13."""
    return 8.0 + 4.0 * math.sqrt(n_polygons)


def random_scene(n_polygons: int, seed: int):
    """Return ``(box, holes, start, goal)`` for N disjoint random polygons."""
    if n_polygons < 0:
        raise ValueError("n_polygons must be >= 0")
    rng = np.random.default_rng(seed)
    side = box_side(n_polygons)
    box = (0.0, 0.0, side, side)
    start = (ENDPOINT_INSET, side / 2.0)
    goal = (side - ENDPOINT_INSET, side / 2.0)
    n_corridor = int(math.ceil(CORRIDOR_FRACTION * n_polygons))
    placed: list[Polygon] = []
    for index in range(n_polygons):
        in_corridor = index < n_corridor
        sample_centre = _corridor_sampler(side, n_corridor) if in_corridor else _box_sampler(side)
        placed.append(_place_one(rng, sample_centre, placed, start, goal))
    holes = [np.asarray(poly.exterior.coords[:-1], dtype=float) for poly in placed]
    return box, holes, start, goal


def _corridor_sampler(side: float, n_corridor: int):
    """Centres uniform in a band around the start-goal segment.

    The band is as long as the free part of the segment and wide enough to give
    each corridor obstacle ``CELL_AREA`` of room (so packing never jams).
    """
    x_lo, x_hi = ENDPOINT_INSET + R_MAX, side - ENDPOINT_INSET - R_MAX
    length = x_hi - x_lo
    half_width = 0.5 * n_corridor * CELL_AREA / length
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
    """Rejection-sample one polygon clear of ``placed``, start and goal."""
    endpoints = [Point(start), Point(goal)]
    existing = np.array(placed + endpoints, dtype=object)
    for _ in range(MAX_TRIES_PER_POLYGON):
        centre = sample_centre(rng)
        candidate = _random_polygon(rng, centre)
        # dwithin is vectorised over the existing geometries: one call per try.
        if not shapely.dwithin(existing, candidate, GAP).any():
            return candidate
    raise RuntimeError(
        f"could not place polygon {len(placed)} after {MAX_TRIES_PER_POLYGON} tries; "
        "lower the density (CELL_AREA) or the polygon size"
    )


def _random_polygon(rng, centre) -> Polygon:
    """A convex or star-shaped (non-convex) polygon with 5 or 6 vertices, CCW."""
    n_vertices = int(rng.integers(5, 7))
    radius = rng.uniform(R_MIN, R_MAX)
    # Jittered, strictly increasing angles => vertices in CCW order and simple.
    step = 2.0 * math.pi / n_vertices
    angles = rng.uniform(0, 2 * math.pi) + step * (np.arange(n_vertices) + rng.uniform(-0.3, 0.3, n_vertices))
    if rng.random() < 0.5:
        radii = radius * rng.uniform(0.85, 1.0, n_vertices)  # convex-ish: near a circle
        coords = _ring(centre, angles, radii)
        polygon = Polygon(coords).convex_hull  # make the convex ones truly convex
    else:
        radii = np.where(np.arange(n_vertices) % 2 == 0, 1.0, rng.uniform(0.3, 0.5, n_vertices))
        polygon = Polygon(_ring(centre, angles, radius * radii))  # star: every other vertex dented in
    polygon = shapely.geometry.polygon.orient(polygon, sign=1.0)  # CCW exterior
    assert polygon.is_valid and len(polygon.exterior.coords) - 1 >= 3
    return polygon


def _ring(centre, angles, radii) -> np.ndarray:
    cx, cy = centre
    return np.column_stack([cx + radii * np.cos(angles), cy + radii * np.sin(angles)])
