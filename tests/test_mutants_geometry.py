"""Tests written against mutmut's surviving mutants of bitangent.geometry (docs/testing.md,
"Mutation testing", geometry): circle's tolerance and degenerate triples, the segment tests'
tolerances on long segments, and the flags passed on. Expected values are worked by hand or
recomputed with shapely."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from shapely.geometry import LineString, Polygon

from bitangent.errors import GeometryError
from bitangent.geometry import Circle, EdgeSet, graham_scan, min_enclosing_circle, monotone_chain
from bitangent.geometry.circle import _circumcircle
from bitangent.geometry.primitives import (convex_halfplanes, segment_enters_convex,
                                           segment_enters_halfplanes)

# --- circle -------------------------------------------------------------------------------------


class _Order:
    """An `rng` that visits the points in a given order (Welzl's result may then depend on
    the order only through eps)."""

    def __init__(self, order):
        self.order = order

    def permutation(self, n):
        return np.array(self.order)


@pytest.mark.parametrize("order", list(itertools.permutations(range(3))))
def test_a_point_within_eps_outside_a_circle_counts_as_inside(order):
    """(1, 1.1) is 0.1 outside the diameter circle of (0, 0)-(2, 0); with eps 0.2 that
    circle is the answer, in whichever order Welzl meets the three (the exact one, through
    all three, has r = 1.0045...)."""
    pts = [(0.0, 0.0), (2.0, 0.0), (1.0, 1.1)]
    assert min_enclosing_circle(pts, rng=_Order(order), eps=0.2) == Circle(1.0, 0.0, 1.0)
    exact = min_enclosing_circle(pts, rng=_Order(order))
    y = 0.21 / 2.2  # centre (1, y): 1 + y^2 = (1.1 - y)^2
    assert (exact.y, exact.r) == pytest.approx((y, math.hypot(1, y)))


@pytest.mark.parametrize("b,c", [((1e6, 0.0), (1.0, 1e-7)), ((0.0, 1e6), (1e-7, 1.0)),
                                 ((1.0, 1e-7), (1e6, 0.0)), ((1e-7, 1.0), (0.0, 1e6))])
def test_a_nearly_collinear_triple_gets_its_longest_sides_diameter_circle(b, c):
    """The longest coordinate difference, whichever of the four it is, sets the collinearity
    tolerance: (0, 0), b, c are collinear to 1e-13 of their extent, so the circle is the
    farthest pair's diameter circle (r = 5e5), not a circumcircle of radius ~5e12."""
    a = (0.0, 0.0)
    far = max((math.dist(p, q), p, q) for p, q in ((a, b), (a, c), (b, c)))
    got = _circumcircle(a, b, c)
    assert got.r == pytest.approx(far[0] / 2)
    assert (got.x, got.y) == pytest.approx(((far[1][0] + far[2][0]) / 2,
                                            (far[1][1] + far[2][1]) / 2))


def test_a_tiny_triangle_gets_the_circle_through_its_three_corners():
    """Collinearity is relative to the triangle's size: a triangle a micrometre long and a
    thousandth as high is a triangle, and its circumcircle passes through all three."""
    pts = [(0.0, 0.0), (1e-6, 0.0), (5e-7, 1e-9)]
    got = _circumcircle(*pts)
    for p in pts:
        assert math.dist((got.x, got.y), p) == pytest.approx(got.r, rel=1e-9)
    assert got.r == pytest.approx(1.25e-4, rel=1e-4)  # (0.25e-12 + 1e-18) / 2e-9


def test_three_equal_points_have_a_zero_circle():
    assert _circumcircle((1.0, 2.0), (1.0, 2.0), (1.0, 2.0)) == Circle(1.0, 2.0, 0.0)


def test_small_integer_points_do_not_overflow():
    points = np.array([[-100, 0], [100, 0]], dtype=np.int8)  # 100 - (-100) overflows int8
    assert min_enclosing_circle(points) == Circle(0.0, 0.0, 100.0)


def test_no_point_is_an_error_that_says_so():
    with pytest.raises(GeometryError, match="^min_enclosing_circle needs at least one point$"):
        min_enclosing_circle([])


def test_a_circle_contains_its_boundary_and_no_more_by_default():
    unit = Circle(0.0, 0.0, 1.0)
    assert unit.contains((1.0, 0.0)) and unit.contains((0.0, -1.0))
    assert not unit.contains((1.5, 0.0))
    assert unit.contains((1.5, 0.0), eps=0.5) and not unit.contains((1.5, 0.0), eps=0.4)


# --- segments against convex polygons -----------------------------------------------------------

SQUARE = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]


def test_a_long_segment_that_cuts_a_corner_enters():
    """A 1000-long segment across the corner (1, 1), 5e-5 deep: it enters (t_in as shapely
    finds it), however short its chord is as a share of its length."""
    d, half = 1e-4, 500 / math.sqrt(2)
    mid = (1 - d / 2, 1 - d / 2)
    p, q = (mid[0] - half, mid[1] + half), (mid[0] + half, mid[1] - half)
    chord = LineString([p, q]).intersection(Polygon(SQUARE))
    assert chord.length == pytest.approx(d * math.sqrt(2))
    first = min(chord.coords, key=lambda v: math.dist(v, p))
    t = segment_enters_convex(p, q, SQUARE)
    assert t == pytest.approx(math.dist(first, p) / 1000, abs=1e-12)


def test_the_default_tolerance_is_tiny_and_a_given_one_is_used():
    """Through the square's middle, 0.5 deep: entering by default; not with eps 0.6."""
    p, q = (0.5, -1.0), (0.5, 2.0)
    assert segment_enters_halfplanes(p, q, convex_halfplanes(SQUARE)) == pytest.approx(1 / 3)
    assert segment_enters_convex(p, q, SQUARE) == pytest.approx(1 / 3)
    assert segment_enters_convex(p, q, SQUARE, eps=0.6) is None
    assert segment_enters_convex(p, q, SQUARE, eps=0.4) == pytest.approx(1 / 3)


# --- hulls and edge sets ------------------------------------------------------------------------

def test_a_hull_of_two_or_no_points_is_a_two_column_array():
    assert monotone_chain([(1, 1), (0, 0), (1, 1)]).tolist() == [[0.0, 0.0], [1.0, 1.0]]
    assert monotone_chain([]).shape == (0, 2)


def test_graham_scan_runs_counter_clockwise_from_the_lowest_point():
    """Lowest y, then lowest x: (1, 0), not the lexicographic minimum (0, 1)."""
    diamond = [(0, 1), (2, 1), (1, 2), (1, 0), (1, 1)]
    assert graham_scan(diamond) == [(1.0, 0.0), (2.0, 1.0), (1.0, 2.0), (0.0, 1.0)]
    assert graham_scan([(2, 0), (0, 0), (1, 1)]) == [(0.0, 0.0), (2.0, 0.0), (1.0, 1.0)]


@pytest.mark.parametrize("height,crosses", [(5e-7, False), (2e-6, True)])
def test_a_long_segment_crosses_an_edge_only_beyond_eps_of_its_end(height, crosses):
    """Edge (0, -1)-(0, height) against the 1000-long segment along y = 0: its end within eps
    (1e-6) of the segment is a touch, beyond it a crossing, whatever the segment's length."""
    edges = EdgeSet([np.array([(0.0, -1.0), (0.0, height), (1.0, -1.0)])], eps=1e-6)
    p, q = (-500.0, 0.0), (500.0, 0.0)
    assert edges.crosses(p, q, [0]) is crosses
    assert (edges.blocking_edge(p, q) == 0) is crosses  # the vectorised test agrees


def test_an_empty_region_holds_no_point_and_no_segment():
    nothing = EdgeSet([], eps=1e-9)
    assert not nothing.contains_point((0.0, 0.0))
    assert nothing.blocking_edge((0.0, 0.0), (1.0, 1.0)) == -1
    assert not nothing.segment_inside((0.0, 0.0), (1.0, 1.0))


def test_ends_free_skips_the_point_test_as_the_caller_vouches():
    """A segment beside a square crosses and touches nothing: outside it by the point test,
    free when the caller says both ends leave through free space (the flag is passed on)."""
    edges = EdgeSet([np.array(SQUARE)], eps=1e-9)
    p, q = (2.0, 0.0), (2.0, 1.0)
    assert edges.segment_inside(p, q) is False
    assert edges.segment_inside(p, q, ends_free=True) is True
