"""`EdgeSet` (geometry/segments.py), the exact planner's segment test, against shapely.

A closed segment lies in the closed region iff shapely's region `covers` it; a point is on
the boundary, inside or outside as shapely's `touches`, `contains` say; an edge the segment
"properly crosses" is one shapely's `crosses` (interiors meet in a point) agrees with.
Regions have holes, touching and overlapping obstacles; on an integer grid every degenerate
case (through a vertex, along an edge, ending on one) is exact in floating point, so the
answers must agree to the bit; on floats, segments within 1e-6 of grazing are left out.
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, Polygon
from shapely.geometry import box as shapely_box
from shapely.geometry.polygon import orient

from bitangent.geometry import EdgeSet
from bitangent.testing import random_star

BOX = (0, 0, 12, 9)


def components(region) -> list[Polygon]:
    return [p for p in getattr(region, "geoms", [region]) if not p.is_empty]


def edge_set(component: Polygon, eps: float = 1e-9 * 15):
    """The EdgeSet of the component's rings with the region on their left (exterior CCW,
    holes CW), and each of its edges as a shapely line."""
    p = orient(component, sign=1.0)
    rings = [np.asarray(r.coords)[:-1] for r in (p.exterior, *p.interiors)]
    edges = EdgeSet(rings, eps)
    shapely.prepare(component)
    return edges, shapely.linestrings(np.stack([edges.a, edges.b], axis=1))


def integer_region(rng) -> Polygon:
    """The box minus integer rectangles that overlap, touch and nest (rings with holes)."""
    cut = []
    for _ in range(int(rng.integers(1, 7))):
        x, y = rng.integers(0, 11), rng.integers(0, 8)
        w, h = rng.integers(1, 5, 2)
        rectangle = shapely_box(x, y, x + w, y + h)
        if rng.random() < 0.3 and w >= 3 and h >= 3:   # a ring: the region keeps its inside
            rectangle = rectangle.difference(shapely_box(x + 1, y + 1, x + w - 1, y + h - 1))
        cut.append(rectangle)
    return shapely_box(*BOX).difference(shapely.union_all(cut))


def float_region(rng) -> Polygon:
    """The box minus random star-shaped polygons, some overlapping, one with a star hole."""
    cut = [Polygon(random_star(rng, rng.uniform((1, 1), (11, 8)), rng.uniform(0.8, 2.5)))
           for _ in range(int(rng.integers(1, 6)))]
    cut = [c for c in cut if c.is_valid]
    region = shapely_box(*BOX).difference(shapely.union_all(cut))
    if rng.random() < 0.5:   # an island with a hole inside the free space
        c = rng.uniform((3, 3), (9, 6))
        island = Polygon(random_star(rng, c, 2.0, 8)).difference(
            Polygon(random_star(rng, c, 0.6, 6)))
        region = region.difference(island) if island.is_valid else region
    return region


def where(component: Polygon, p) -> str:
    point = Point(p)
    if component.boundary.intersects(point):
        return "boundary"
    return "inside" if component.contains(point) else "outside"


def assert_agrees(built, component: Polygon, p, q) -> bool:
    """Every answer of the EdgeSet about p, q and the segment p-q is shapely's."""
    edges, lines = built
    segment = LineString([p, q]) if p != q else Point(p)
    covered = component.covers(segment)
    assert edges.segment_inside(p, q) == covered, (p, q, component.wkt)
    blocker = edges.blocking_edge(p, q)
    assert (blocker is None) == covered
    if blocker is not None and blocker >= 0:  # an edge it properly crosses
        assert lines[blocker].crosses(segment), (p, q, lines[blocker].wkt)
    if p != q:
        crossed = np.flatnonzero(shapely.crosses(lines, segment))
        assert edges.crosses(p, q, range(len(edges.a))) == bool(crossed.size), (p, q, crossed)
        if crossed.size:
            assert blocker is not None and blocker >= 0
        if where(component, p) == where(component, q) == "inside":  # ends known free
            assert edges.segment_inside(p, q, ends_free=True) == covered, (p, q)
    for v in (p, q):
        assert edges.locate(v) == where(component, v), (v, component.wkt)
        assert edges.contains_point(v) == component.covers(Point(v))
    return covered


def test_integer_regions_agree_with_shapely_on_every_degenerate_segment():
    rng = np.random.default_rng(31)
    inside = outside = 0
    for _ in range(20):
        for component in components(integer_region(rng)):
            edges = edge_set(component)
            vertices = [tuple(map(float, v)) for v in shapely.get_coordinates(component)]
            for _ in range(60):
                # ends on the grid, often on the region's own vertices
                p, q = (vertices[int(rng.integers(len(vertices)))] if rng.random() < 0.4
                        else tuple(map(float, rng.integers(-1, 14, 2))) for _ in range(2))
                if assert_agrees(edges, component, p, q):
                    inside += 1
                else:
                    outside += 1
    assert inside > 250 and outside > 250


def test_float_regions_agree_with_shapely_away_from_grazing():
    rng = np.random.default_rng(32)
    checked = 0
    for _ in range(20):
        for component in components(float_region(rng)):
            edges = edge_set(component)
            for _ in range(60):
                p, q = (tuple(rng.uniform((-1, -1), (13, 10))) for _ in range(2))
                segment = LineString([p, q])
                grazing = component.boundary.distance(segment) < 1e-6 and not (
                    segment.crosses(component.boundary))
                near_ends = min(component.boundary.distance(Point(v)) for v in (p, q)) < 1e-6
                if grazing or near_ends:
                    continue
                assert_agrees(edges, component, p, q)
                checked += 1
    assert checked > 1000


def test_touching_along_an_edge_and_through_a_vertex_is_inside():
    ring = shapely_box(0, 0, 10, 10).difference(shapely_box(4, 4, 6, 6))   # a square hole
    built = edge_set(ring)
    edges = built[0]
    for p, q in [((4, 2), (4, 8)),       # along the hole's edge line, over its side
                 ((2, 2), (8, 8)),       # the diagonal through the hole: blocked
                 ((2, 6), (8, 6)),       # along the hole's top edge
                 ((0, 0), (10, 10)),     # corner to corner, through the hole
                 ((3, 7), (7, 3)),       # grazes the hole's corners? no: crosses it
                 ((2, 4), (4, 6)),       # touches the hole at the corner (4, 6)? ends there
                 ((3, 5), (5, 7)),       # through the corner (4, 6) from outside the hole
                 ((0, 0), (0, 10)),      # along the box's side
                 ((0, 0), (11, 0))]:     # leaves the box
        assert_agrees(built, ring, tuple(map(float, p)), tuple(map(float, q)))
    assert edges.segment_inside((3.0, 5.0), (5.0, 7.0))
    assert not edges.segment_inside((2.0, 2.0), (8.0, 8.0))


@st.composite
def integer_cases(draw):
    rects = draw(st.lists(st.tuples(st.integers(0, 10), st.integers(0, 7), st.integers(1, 4),
                                    st.integers(1, 4), st.booleans()), min_size=1, max_size=6))
    cut = []
    for x, y, w, h, ring in rects:
        shape = shapely_box(x, y, x + w, y + h)
        if ring and w >= 3 and h >= 3:
            shape = shape.difference(shapely_box(x + 1, y + 1, x + w - 1, y + h - 1))
        cut.append(shape)
    region = shapely_box(*BOX).difference(shapely.union_all(cut))
    parts = components(region)
    if not parts:
        return None
    component = parts[draw(st.integers(0, len(parts) - 1))]
    grid = st.tuples(st.integers(-1, 13), st.integers(-1, 10)).map(
        lambda v: (float(v[0]), float(v[1])))
    vertices = st.sampled_from([tuple(map(float, v)) for v in shapely.get_coordinates(component)])
    end = st.one_of(grid, vertices)
    return component, draw(end), draw(end)


@given(integer_cases())
def test_property_edge_set_agrees_with_shapely_on_integer_regions(case):
    if case is not None:
        component, p, q = case
        assert_agrees(edge_set(component), component, p, q)


@pytest.mark.parametrize("scale, shift", [(2.0 ** -10, 0.0), (1.0, 1e6), (1e4, -3e7)])
def test_agreement_does_not_depend_on_scale_or_origin(scale, shift):
    """Scaled by a power of two or an integer and shifted by one, the grid stays exact."""
    rng = np.random.default_rng(33)
    for _ in range(10):
        component = components(integer_region(rng))[0]
        moved = shapely.transform(component, lambda xy: xy * scale + shift)
        extent = max(np.ptp(shapely.get_coordinates(moved), axis=0))
        edges = edge_set(moved, eps=1e-9 * extent)
        for _ in range(40):
            p, q = (tuple(rng.integers(-1, 14, 2) * scale + shift) for _ in range(2))
            assert_agrees(edges, moved, p, q)
