"""Spec §10.3–§10.5: line tests, segment against convex polygon, tangent selection."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import LineString, Point, Polygon

import bitangent
from bitangent.geometry.primitives import (angular_tangents, path_length, perpendicular_tangents,
                                point_in_convex, segment_enters_convex, signed_distance)
from bitangent.geometry.hull import chan_hull
from bitangent.testing import make_scenario, rect

SQUARE = [(4.0, -1.0), (6.0, -1.0), (6.0, 1.0), (4.0, 1.0)]
COUNTER = [(2.0, -1.0), (8.0, -1.0), (8.0, 1.5), (2.0, 1.0)]  # the §4.5 counterexample


# -- §10.3 line tests ----------------------------------------------------------------------

@pytest.mark.parametrize("p, g, v, expected", [
    ((0, 0), (0, 10), (-2, 5), 2.0),     # vertical upwards: left is -x
    ((0, 0), (0, 10), (3, 50), -3.0),
    ((0, 10), (0, 0), (-2, 5), -2.0),    # vertical downwards: left is +x
    ((0, 0), (10, 0), (5, 1), 1.0),
    ((0, 0), (10, 0), (5, -4), -4.0),
    ((1, 1), (2, 2), (0, 2), math.sqrt(2)),
    ((0, 0), (10, 0), (20, 0), 0.0),
])
def test_signed_distance_sign_means_left(p, g, v, expected):
    assert signed_distance(p, g, v) == pytest.approx(expected, abs=1e-12)


def test_signed_distance_matches_cross_product_side_on_random_points():
    rng = np.random.default_rng(5)
    for _ in range(500):
        p, g, v = rng.uniform(-10, 10, (3, 2))
        d = g - p
        cross = d[0] * (v[1] - p[1]) - d[1] * (v[0] - p[0])
        s = signed_distance(p, g, v)
        assert math.copysign(1, s) == math.copysign(1, cross)
        assert abs(s) == pytest.approx(LineString([p - 100 * d, g + 100 * d]).distance(Point(v)),
                                       rel=1e-6, abs=1e-9)


def test_vertical_segment_tests_need_no_slope():
    assert segment_enters_convex((5, -5), (5, 5), SQUARE) == pytest.approx(0.4)
    assert segment_enters_convex((4, -5), (4, 5), SQUARE) is None   # along an edge line
    assert segment_enters_convex((3.5, -5), (3.5, 5), SQUARE) is None


def test_segment_test_ignores_obstacles_behind_start_and_beyond_goal():
    behind = [(-6, -1), (-4, -1), (-4, 1), (-6, 1)]
    beyond = [(14, -1), (16, -1), (16, 1), (14, 1)]
    assert segment_enters_convex((0, 0), (10, 0), behind) is None
    assert segment_enters_convex((0, 0), (10, 0), beyond) is None
    scene = make_scenario([behind, beyond], (0, 0), (10, 0))
    for name in ("pst", "vct", "visibility"):
        for order in ("first_hit", "paper_center"):
            opts = {"order": order} if name != "visibility" else {}
            r = bitangent.plan(scene, name, **opts)
            assert r.status == bitangent.Status.SOLVED
            assert r.path == ((0.0, 0.0), (10.0, 0.0)), (name, order)


def test_vertical_start_goal_line_plans_around_a_square_for_every_planner():
    sq = rect(-1, 4, 1, 6)
    scene = make_scenario([sq], (0, 0), (0, 10), lo=(-5, -1), hi=(5, 11))
    exact = 2 * math.hypot(1, 4) + 2
    for name in ("pst", "visibility"):
        r = bitangent.plan(scene, name)
        assert r.status == bitangent.Status.SOLVED
        assert r.length == pytest.approx(exact, rel=1e-9), name
    assert bitangent.plan(scene, "vct").length >= exact


# -- §10.4 segment against convex polygon --------------------------------------------------

@pytest.mark.parametrize("p, q", [
    ((3, -2), (4, -1)),        # ends on a vertex, from outside
    ((2, -3), (6, -1 + 0.0)),  # ends on a vertex coming along... from below
    ((3, 0), (5, -2)),         # grazes the vertex (4, -1)
    ((0, 1), (10, 1)),         # runs along the top edge and beyond
    ((4.5, 1), (5.5, 1)),      # lies inside the top edge
    ((4, -1), (4, 1)),         # is the left edge
    ((4, 1), (0, 5)),          # leaves from a vertex outwards
    ((6, 1), (10, 1)),         # leaves from a vertex along the edge line
    ((0, 0), (3.9, 0)),        # stops short
])
def test_touching_and_running_along_do_not_block(p, q):
    assert segment_enters_convex(p, q, SQUARE) is None
    assert not LineString([p, q]).relate_pattern(Polygon(SQUARE), "T********")


@pytest.mark.parametrize("p, q, t_in", [
    ((0, 0), (10, 0), 0.4),
    ((4, -1), (6, 1), 0.0),    # vertex to vertex through the interior (a diagonal)
    ((4, 1), (5, 0), 0.0),     # from a vertex into the interior
    ((5, 0), (5, 0.5), 0.0),   # wholly inside
    ((5, -3), (5, 3), 1 / 3),
    ((0, 0.999), (10, 0.999), 0.4),
])
def test_crossing_blocks_and_reports_the_entry_parameter(p, q, t_in):
    assert segment_enters_convex(p, q, SQUARE) == pytest.approx(t_in, abs=1e-9)


def test_zero_length_segment_never_blocks():
    assert segment_enters_convex((5, 0), (5, 0), SQUARE) is None


def _random_convex(rng, integer: bool):
    if integer:
        pts = rng.integers(-5, 6, (int(rng.integers(3, 10)), 2))
    else:
        pts = rng.uniform(-5, 5, (int(rng.integers(3, 10)), 2))
    hull = chan_hull(pts)
    return [tuple(v) for v in hull] if len(hull) >= 3 else None


def _agreement_cases(integer: bool, count: int):
    rng = np.random.default_rng(17 if integer else 18)
    done = 0
    while done < count:
        poly = _random_convex(rng, integer)
        if poly is None:
            continue
        if integer:
            p, q = (tuple(map(float, v)) for v in rng.integers(-7, 8, (2, 2)))
        else:
            p, q = (tuple(v) for v in rng.uniform(-8, 8, (2, 2)))
        if p == q:
            continue
        done += 1
        yield p, q, poly


def test_agrees_with_shapely_interiors_intersect_on_integer_cases():
    """Exactly degenerate cases (through vertices, along edges) are exact on a small grid."""
    for p, q, poly in _agreement_cases(integer=True, count=3000):
        ours = segment_enters_convex(p, q, poly) is not None
        ref = LineString([p, q]).relate_pattern(Polygon(poly), "T********")
        assert ours == ref, (p, q, poly)


def test_agrees_with_shapely_interiors_intersect_on_generic_float_cases():
    skipped = 0
    for p, q, poly in _agreement_cases(integer=False, count=3000):
        line, shape = LineString([p, q]), Polygon(poly)
        inside = line.intersection(shape).length
        if line.distance(shape) < 1e-6 and inside < 1e-6:
            skipped += 1   # nearly grazing: either answer is within tolerance
            continue
        ours = segment_enters_convex(p, q, poly)
        assert (ours is not None) == line.relate_pattern(shape, "T********"), (p, q, poly)
        if ours is not None:  # the entry parameter is where shapely's intersection begins
            entry = min(line.project(Point(c)) for c in line.intersection(shape).coords)
            assert ours * line.length == pytest.approx(entry, abs=1e-7)
    assert skipped < 30


def test_point_in_convex_is_strict():
    assert point_in_convex((5, 0), SQUARE)
    assert not point_in_convex((4, 0), SQUARE)      # on an edge
    assert not point_in_convex((4, 1), SQUARE)      # a vertex
    assert not point_in_convex((7, 0), SQUARE)


# -- §10.5 tangents ------------------------------------------------------------------------

def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def test_angular_tangents_from_outside_support_the_polygon():
    rng = np.random.default_rng(23)
    checked = 0
    while checked < 400:
        poly = _random_convex(rng, integer=False)
        if poly is None or Polygon(poly).area < 0.5:
            continue
        p = tuple(rng.uniform(-15, 15, 2))
        shape = Polygon(poly)
        if shape.distance(Point(p)) < 0.1:
            continue
        c = shape.centroid
        left, right = angular_tangents(p, (c.x - p[0], c.y - p[1]), poly)
        assert left is not None and right is not None and left != right
        tl, tr = poly[left], poly[right]
        scale = 1e-9 * 30 * 30
        for v in poly:   # left tangent: every vertex on or right of p->tl, and vice versa
            assert _cross(p, tl, v) <= scale, (p, poly, tl, v)
            assert _cross(p, tr, v) >= -scale, (p, poly, tr, v)
        # and the tangent segments only touch the polygon
        assert segment_enters_convex(p, tl, poly) is None
        assert segment_enters_convex(p, tr, poly) is None
        checked += 1


def test_angular_tangents_from_a_vertex_are_its_neighbours():
    for k, v in enumerate(SQUARE):
        opposite = SQUARE[(k + 2) % 4]
        left, right = angular_tangents(v, (opposite[0] - v[0], opposite[1] - v[1]), SQUARE)
        assert {left, right} == {(k + 1) % 4, (k - 1) % 4}


def test_collinear_tangent_tie_goes_to_the_nearer_vertex():
    tri = [(2.0, 2.0), (4.0, 0.0), (4.0, 4.0)]   # (2, 2) and (4, 4) lie on one ray from (0, 0)
    left, right = angular_tangents((0, 0), (1, 0.2), tri)
    assert tri[left] == (2.0, 2.0)
    assert tri[right] == (4.0, 0.0)


def test_paper_counterexample_perpendicular_versus_angular():
    p, g = (0.0, 0.0), (10.0, 0.0)
    left_paper, _ = perpendicular_tangents(p, g, COUNTER)
    left_angular, right_angular = angular_tangents(p, (10.0, 0.0), COUNTER)
    assert COUNTER[left_paper] == (8.0, 1.5)
    assert COUNTER[left_angular] == (2.0, 1.0)
    assert COUNTER[right_angular] == (2.0, -1.0)
    # the paper's choice is not a tangent: P->(8, 1.5) passes through the obstacle
    assert segment_enters_convex(p, COUNTER[left_paper], COUNTER) is not None
    assert segment_enters_convex(p, COUNTER[left_angular], COUNTER) is None


def test_perpendicular_tie_goes_to_the_nearer_vertex():
    _, right = perpendicular_tangents((0, 0), (10, 0), COUNTER)
    assert COUNTER[right] == (2.0, -1.0)   # (2,-1) and (8,-1) tie on sigma = -1


def test_paper_rule_repair_is_counted_when_planning():
    scene = make_scenario([COUNTER], (0, 0), (10, 0))
    paper = bitangent.plan(scene, "pst", tangent_rule="paper_perpendicular")
    angular = bitangent.plan(scene, "pst")
    assert paper.info["paper_rule_repairs"] >= 1
    assert angular.info["paper_rule_repairs"] == 0
    assert paper.status == angular.status == bitangent.Status.SOLVED
    assert paper.length >= angular.length - 1e-9
    optimum = bitangent.plan(scene, "visibility").length
    assert angular.length == pytest.approx(optimum, rel=1e-9)


def test_path_length():
    assert path_length([(0, 0), (3, 4), (3, 10)]) == 11.0
    assert path_length([(1, 1)]) == 0


@given(st.floats(-50, 50), st.floats(-50, 50), st.floats(0.1, 20), st.floats(-math.pi, math.pi),
       st.floats(-30, 30), st.floats(-30, 30))
def test_property_signed_distance_is_invariant_under_rigid_motion(x, y, d, angle, vx, vy):
    c, s = math.cos(angle), math.sin(angle)

    def move(v):
        return (x + c * v[0] - s * v[1], y + s * v[0] + c * v[1])

    p, g, v = (0, 0), (d, 0), (vx, vy)
    assert signed_distance(move(p), move(g), move(v)) == pytest.approx(vy, abs=1e-9)
