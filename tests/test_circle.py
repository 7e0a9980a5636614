"""Spec §10.2: Welzl's circle = an independent brute force = shapely's radius; seed-independent;
encloses all, and is supported as only the smallest circle is.

The brute force is the tests' own (`judge.reference_circle`), sharing no code with Welzl's.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import MultiPoint

from shapely.geometry import Point

from bitangent.geometry.circle import Circle, min_enclosing_circle
from bitangent.geometry.hull import chan_hull

from judge import reference_circle

REL = 1e-9


def _close(a: float, b: float, scale: float) -> bool:
    return abs(a - b) <= REL * max(scale, 1.0)


def _assert_encloses(circle: Circle, pts, scale: float) -> None:
    for p in pts:
        assert math.hypot(p[0] - circle.x, p[1] - circle.y) <= circle.r + REL * scale, p


def _assert_smallest(circle: Circle, pts, scale: float) -> None:
    """An enclosing circle is the smallest iff its centre lies in the convex hull of the points
    on it (else moving towards them shrinks it): a check that pins the centre, by shapely."""
    _assert_encloses(circle, pts, scale)
    pts = np.asarray(pts, float).reshape(-1, 2)
    on = pts[np.hypot(*(pts - (circle.x, circle.y)).T) >= circle.r - 1e-7 * scale]
    support = MultiPoint(on).convex_hull.buffer(1e-7 * scale)
    assert support.covers(Point(circle.x, circle.y)), (circle, on.tolist())


def _assert_equals_reference(circle: Circle, pts, scale: float) -> None:
    x, y, r = reference_circle(pts)
    assert _close(circle.r, r, scale), (np.asarray(pts).tolist(), circle, (x, y, r))
    # the centre is unique, but a radius within REL leaves it free by about sqrt(REL)
    assert math.hypot(circle.x - x, circle.y - y) <= 1e-6 * max(scale, 1.0), (circle, (x, y))


def _sets(count: int, n_max: int):
    rng = np.random.default_rng(7)
    for k in range(count):
        n = int(rng.integers(1, n_max + 1))
        if k % 3 == 0:
            pts = rng.integers(-5, 6, (n, 2)).astype(float)  # duplicates, collinear
        else:
            pts = rng.uniform(-50, 50, (n, 2))
        yield pts


def test_welzl_equals_an_independent_brute_force_and_shapely_for_small_sets():
    for pts in _sets(400, 10):
        scale = float(np.abs(pts).max()) or 1.0
        welzl = min_enclosing_circle(pts)
        _assert_equals_reference(welzl, pts, scale)
        assert _close(welzl.r, shapely.minimum_bounding_radius(MultiPoint(pts)), scale)
        _assert_smallest(welzl, pts, scale)


def test_welzl_matches_shapely_and_the_brute_force_for_larger_sets():
    for pts in _sets(100, 300):
        scale = float(np.abs(pts).max()) or 1.0
        c = min_enclosing_circle(pts)
        assert _close(c.r, shapely.minimum_bounding_radius(MultiPoint(pts)), scale), pts.tolist()
        _assert_equals_reference(c, pts, scale)
        _assert_smallest(c, pts, scale)


def test_result_does_not_depend_on_the_permutation_seed():
    rng = np.random.default_rng(3)
    for _ in range(30):
        pts = rng.uniform(-10, 10, (int(rng.integers(2, 40)), 2))
        ref = min_enclosing_circle(pts, np.random.default_rng(0))
        for seed in (1, 2, 99, 12345):
            c = min_enclosing_circle(pts, np.random.default_rng(seed))
            assert all(_close(u, v, 10.0) for u, v in zip(c, ref)), (seed, c, ref)


def test_mec_of_the_hull_equals_mec_of_all_points():
    rng = np.random.default_rng(11)
    for _ in range(50):
        pts = rng.uniform(-10, 10, (int(rng.integers(3, 60)), 2))
        a, b = min_enclosing_circle(pts), min_enclosing_circle(chan_hull(pts))
        assert all(_close(u, v, 10.0) for u, v in zip(a, b))


@pytest.mark.parametrize("pts, expected", [
    ([(2, 3)], (2, 3, 0)),
    ([(0, 0), (4, 0)], (2, 0, 2)),
    ([(0, 0), (4, 0), (0, 3)], (2, 1.5, 2.5)),                   # right triangle: hypotenuse
    ([(0, 0), (1, 1), (2, 2), (3, 3)], (1.5, 1.5, 1.5 * math.sqrt(2))),  # collinear
    ([(0, 0), (0, 0), (2, 0), (2, 0)], (1, 0, 1)),                # duplicates
    ([(-1, 0), (1, 0), (0, 0.1)], (0, 0, 1)),                     # obtuse: diameter circle
    ([(1, 0), (-0.5, math.sqrt(3) / 2), (-0.5, -math.sqrt(3) / 2)], (0, 0, 1)),  # equilateral
])
def test_known_circles(pts, expected):
    c = min_enclosing_circle(pts)
    assert c == pytest.approx(expected, abs=1e-12)
    assert reference_circle(pts) == pytest.approx(expected, abs=1e-12)


def test_empty_input_is_refused():
    with pytest.raises(ValueError):
        min_enclosing_circle([])


coordinate = st.floats(-1e3, 1e3, allow_nan=False)


@st.composite
def point_sets(draw):
    """Free floats, or points on a small integer grid (duplicates, collinear runs, exact
    cocircular quadruples), scaled and shifted anywhere."""
    if draw(st.booleans()):
        return draw(st.lists(st.tuples(coordinate, coordinate), min_size=1, max_size=40))
    grid = draw(st.lists(st.tuples(st.integers(-4, 4), st.integers(-4, 4)), min_size=1,
                         max_size=25))
    size = draw(st.floats(1e-3, 1e3))
    dx, dy = draw(coordinate), draw(coordinate)
    return [(dx + size * i, dy + size * j) for i, j in grid]


@given(point_sets())
def test_property_encloses_is_smallest_and_matches_the_brute_force(points):
    c = min_enclosing_circle(points)
    scale = max(max(abs(v) for p in points for v in p), 1.0)
    _assert_smallest(c, points, scale)
    _assert_equals_reference(c, points, scale)
