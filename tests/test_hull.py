"""Spec §10.1: Chan's hull = monotone chain = shapely, CCW from the lexicographic minimum."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from shapely.geometry import MultiPoint

from bitangent.geometry.hull import chan_hull, graham_scan, monotone_chain


def _point_set(rng, kind: str, n: int) -> np.ndarray:
    """Integer-valued (so exactly collinear where intended) or generic float point sets."""
    if kind == "uniform":
        return rng.uniform(-100, 100, (n, 2))
    if kind == "grid":  # many duplicates and collinear triples, exact in floating point
        return rng.integers(-6, 7, (n, 2)).astype(float)
    if kind == "circle":  # every point on the hull
        a = rng.uniform(0, 2 * np.pi, n)
        return np.c_[np.cos(a), np.sin(a)] * 50.0
    if kind == "square_edges":  # points spread along the edges of a square: collinear runs
        t = rng.integers(0, 21, n).astype(float)
        side = rng.integers(0, 4, n)
        pts = np.select([side[:, None] == k for k in range(4)],
                        [np.c_[t, 0 * t], np.c_[20 + 0 * t, t], np.c_[t, 20 + 0 * t],
                         np.c_[0 * t, t]])
        return np.vstack([pts, [[0, 0], [20, 20]], rng.integers(1, 20, (3, 2))])
    if kind == "duplicated":
        base = rng.uniform(-10, 10, (max(3, n // 4), 2))
        return base[rng.integers(0, len(base), n)]
    raise ValueError(kind)


KINDS = ("uniform", "grid", "circle", "square_edges", "duplicated")


def _shapely_vertices(points) -> set:
    hull = MultiPoint([tuple(p) for p in points]).convex_hull
    return {tuple(c) for c in hull.exterior.coords}


def _assert_ccw_strict(hull: np.ndarray) -> None:
    n = len(hull)
    for i in range(n):
        o, a, b = hull[i], hull[(i + 1) % n], hull[(i + 2) % n]
        turn = (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
        assert turn > 0, f"not a strict left turn at {a}: {hull.tolist()}"
    assert tuple(hull[0]) == min(map(tuple, hull)), "does not start at the lexicographic min"


def _cases(count: int):
    rng = np.random.default_rng(20240601)
    for k in range(count):
        kind = KINDS[k % len(KINDS)]
        n = int(np.exp(rng.uniform(np.log(3), np.log(201))))  # log-uniform in 3..200
        pts = _point_set(rng, kind, n)
        if len({tuple(p) for p in pts}) >= 3 and MultiPoint(pts).convex_hull.area > 0:
            yield kind, pts


def test_chan_equals_monotone_chain_and_shapely_on_1000_sets():
    checked = 0
    for kind, pts in _cases(1050):
        chan, ref = chan_hull(pts), monotone_chain(pts)
        assert chan.shape[1] == 2
        assert chan.tolist() == ref.tolist(), kind
        assert {tuple(p) for p in chan} == _shapely_vertices(pts), kind
        assert len(chan) == len({tuple(p) for p in chan})
        _assert_ccw_strict(chan)
        checked += 1
    assert checked >= 1000


def test_graham_scan_gives_the_same_vertex_set():
    for kind, pts in _cases(200):
        assert set(graham_scan(pts)) == {tuple(p) for p in monotone_chain(pts)}, kind


def test_docstring_example_and_collinear_and_duplicates_removed():
    pts = [(0, 0), (2, 0), (1, 1), (2, 2), (0, 2), (1, 0), (0, 0), (2, 2), (0, 1)]
    assert chan_hull(pts).tolist() == [[0, 0], [2, 0], [2, 2], [0, 2]]


def test_output_is_numpy_n_by_2_float():
    hull = chan_hull([(0, 0), (1, 0), (0, 1)])
    assert isinstance(hull, np.ndarray) and hull.dtype == float and hull.shape == (3, 2)


@pytest.mark.parametrize("hull_fn", [chan_hull, monotone_chain])
def test_degenerate_inputs_return_at_most_two_points(hull_fn):
    assert hull_fn([(1, 1)] * 5).tolist() == [[1, 1]]
    collinear = hull_fn([(0, 0), (3, 3), (1, 1), (2, 2)])
    assert sorted(map(tuple, collinear.tolist())) == [(0, 0), (3, 3)]


def test_large_hull_needs_several_chan_rounds():
    # 300 points on a circle: the hull has more than 16 vertices, so t = 1, 2 both fail
    a = np.linspace(0, 2 * np.pi, 300, endpoint=False)
    pts = np.c_[np.cos(a), np.sin(a)] * 1000
    hull = chan_hull(pts)
    assert len(hull) == 300
    assert hull.tolist() == monotone_chain(pts).tolist()


@given(st.lists(st.tuples(st.integers(-20, 20), st.integers(-20, 20)), min_size=3, max_size=60))
def test_property_chan_matches_shapely_on_integer_points(points):
    hull = MultiPoint(points).convex_hull
    if hull.geom_type != "Polygon":
        assert len(chan_hull(points)) <= 2
        return
    chan = chan_hull(points)
    assert {tuple(p) for p in chan} == _shapely_vertices(points)
    _assert_ccw_strict(chan)
    # permutation does not matter
    assert chan_hull(points[::-1]).tolist() == chan.tolist()
