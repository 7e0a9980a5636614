"""The exact planner's free space (models/freespace.py) judged against shapely's `buffer`
distance to the *raw* polygons, never against bitangent's own model.

The model is conservative by design (docs/method.md): each obstacle grows by the mitre offset
of the polygon, cut by PST's convex model, which contains the exact grown shape (obstacle
plus disc). So, for a robot centre p at distance d from the raw obstacles:

* sound: if p is in the free space, d >= r (within the oracle's tolerance), and p is in the
  workspace box shrunk by r;
* nearly complete: if d >= r and p is inside the shrunk box, p is free, unless it lies in a
  mitre corner: within `MITRE_LIMIT` * r of a vertex of the raw polygons.

Points are drawn where the model is tight: along the model's own boundary, on the raw
obstacles' buffer at a distance just over r, and uniformly in the box.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import MultiPolygon, Polygon

from bitangent.models import MITRE_LIMIT, free_space
from bitangent.testing import (RELATIVE_TOL, make_scenario, obstacle_polygons,
                               random_disjoint_scene, random_mixed_scene, rect)


def planned_region(fs):
    """The free space the exact planner works on: its rings, as shapely polygons (a sliver
    below the tolerance has none left)."""
    polygons = [Polygon(rings[0], rings[1:]) for rings in fs.component_rings if rings]
    return MultiPolygon(polygons) if polygons else Polygon()


def probe_points(scene, region, r, rng, n_uniform=1500):
    """Where a wrong inflation shows: the model's boundary (every r/4), the raw obstacles'
    buffer at r (1 + 1e-3) and at 1.005 r, and uniform points in the workspace."""
    raw = shapely.union_all(obstacle_polygons(scene))
    step = max(r, 0.05) / 4
    parts = [shapely.get_coordinates(shapely.segmentize(region.boundary, step))]
    for grow in (1.001, 1.005):
        if r > 0 and not raw.is_empty:
            shell = raw.buffer(r * grow, quad_segs=64).boundary
            parts.append(shapely.get_coordinates(shapely.segmentize(shell, step)))
    (x0, y0), (x1, y1) = scene.workspace.min, scene.workspace.max
    parts.append(np.column_stack([rng.uniform(x0, x1, n_uniform), rng.uniform(y0, y1, n_uniform)]))
    return np.concatenate(parts), raw


def corner_distance(points, scene):
    """Each point's distance to the nearest vertex of the raw polygons (inf without any)."""
    vertices = [np.asarray(v, float) for o in scene.obstacles for v in (o.polygon, *o.holes)]
    if not vertices or not len(points):
        return np.full(len(points), np.inf)
    tree = shapely.STRtree(shapely.points(np.concatenate(vertices)))
    _, dist = tree.query_nearest(shapely.points(points), return_distance=True, all_matches=False)
    return dist


def assert_free_space_is_the_inflated_raw_obstacles(scene, r, rng):
    fs = free_space(scene, r)
    region = planned_region(fs)
    ws = scene.workspace
    tol = RELATIVE_TOL * math.hypot(*np.subtract(ws.max, ws.min))
    points, raw = probe_points(scene, region, r, rng)
    at = shapely.points(points)
    d = shapely.distance(raw, at) if not raw.is_empty else np.full(len(points), np.inf)
    grown = region.buffer(tol * 1e-3)   # so that points on the boundary count as free
    shapely.prepare(grown)
    free = shapely.covers(grown, at)
    # how far each point lies inside the box shrunk by r (negative: outside it)
    inside = np.min([points[:, 0] - ws.min[0], ws.max[0] - points[:, 0],
                     points[:, 1] - ws.min[1], ws.max[1] - points[:, 1]], axis=0) - r
    # sound: nothing free comes within r of a raw obstacle, or leaves the shrunk box
    bad = np.flatnonzero(free & ((d < r - tol) | (inside < -tol)))
    assert not bad.size, (f"free but within r={r} of an obstacle or the border: "
                          f"{points[bad[:5]].tolist()}, distances {d[bad[:5]].tolist()}")
    # nearly complete: everything at least r away is free, but in the mitre corners
    missed = np.flatnonzero(~free & (inside > tol) & (d >= r + tol))
    corner = corner_distance(points[missed], scene) <= MITRE_LIMIT * r + tol
    bad = missed[~corner]
    assert not bad.size, (f"blocked though {r} + tol away from every obstacle and no corner: "
                          f"{points[bad[:5]].tolist()}, distances {d[bad[:5]].tolist()}")
    return int((free & (d < r + 0.01 * max(r, 0.1))).sum())  # tight free points probed


@pytest.mark.parametrize("family", ["mixed", "disjoint"])
def test_free_space_is_the_raw_obstacles_grown_by_r_on_random_scenes(family):
    """Overlapping, touching obstacles with holes (the overlay), and disjoint ones (the
    fast path that skips it), each with a radius drawn from a range, not a short list."""
    rng = np.random.default_rng(1010 if family == "mixed" else 2020)
    tight = 0
    for _ in range(25):
        r = float(rng.uniform(0.0, 1.2)) if rng.random() < 0.9 else 0.0
        if family == "mixed":
            scene = random_mixed_scene(rng, radius=0.0)
        else:
            scene = random_disjoint_scene(rng, int(rng.integers(1, 6)))
        tight += assert_free_space_is_the_inflated_raw_obstacles(scene, r, rng)
    assert tight > 1000  # the probes reached the model's boundary


@given(seed=st.integers(0, 2 ** 32 - 1), r=st.floats(0.0, 1.5), mixed=st.booleans())
def test_property_free_space_is_the_raw_obstacles_grown_by_r(seed, r, mixed):
    rng = np.random.default_rng(seed)
    scene = random_mixed_scene(rng) if mixed else random_disjoint_scene(rng, 4)
    assert_free_space_is_the_inflated_raw_obstacles(scene, r, rng)


def test_a_ring_rim_a_hole_and_a_slit_are_grown_on_both_sides():
    """A ring whose hole is wide enough for the disc, two squares sharing an edge, and a pair
    with a slit narrower than 2r between them (it closes)."""
    ring = {"polygon": rect(2, 2, 9, 9), "holes": [rect(3, 3, 8, 8)]}
    pair = [rect(11, 2, 13, 4), rect(13, 2, 15, 4), rect(11, 5, 15, 7), rect(11, 7.5, 15, 9)]
    scene = make_scenario([ring, *pair], lo=(0, 0), hi=(17, 11))
    rng = np.random.default_rng(0)
    for r in (0.2, 0.3, 0.5):
        assert_free_space_is_the_inflated_raw_obstacles(scene, r, rng)
    region = planned_region(free_space(scene, 0.3))
    assert region.covers(shapely.Point(5.5, 5.5))          # inside the hole
    assert not region.covers(shapely.Point(13, 7.25))       # the 0.5 slit is shut for r=0.3


@pytest.mark.parametrize("planner", ["pst", "vct", "visibility"])
def test_a_radius_below_the_coordinates_precision_plans_as_a_point(planner):
    """GEOS buffers a polygon by 1e-16 to nothing, and a ring to its outline without the
    hole; the obstacle and its hole must stay (a radius of 1e-16 once raised
    'min_enclosing_circle needs at least one point', and one of 1e-37 filled the hole)."""
    import bitangent

    ring = {"polygon": rect(14, 0, 18, 3), "holes": [rect(15, 1, 17, 2)]}
    scene = make_scenario([rect(8, 2, 12, 8), ring], (1, 1), (19, 9), lo=(0, 0), hi=(20, 10))
    point = bitangent.plan(scene, planner)
    for r in (1e-300, 1e-16):
        tiny = bitangent.plan(scene.with_robot(radius=r), planner)
        assert tiny.status == point.status == bitangent.Status.SOLVED
        assert tiny.length == pytest.approx(point.length, rel=1e-12)
        region = planned_region(free_space(scene, r))
        assert region.area == pytest.approx(planned_region(free_space(scene, 0.0)).area)
        assert region.covers(shapely.Point(16, 1.5))  # the hole is free
