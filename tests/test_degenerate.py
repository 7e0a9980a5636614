"""Degenerate geometry with known answers, for every planner, each case also run reversed.

The rule (README, docs/robustness.md): touching is allowed. The robot's disc may touch
obstacles and walls but never overlap the inside of an obstacle, and obstacles that touch or
overlap count as one solid (their union). So a gap exactly 2r wide is open; for a point robot
(r = 0) two obstacles touching at one vertex leave a passage through that point, and two
sharing an edge leave none. An obstacle flush against a wall leaves a passage of zero width
along it, like a corridor of exactly 2r. VCT follows the rule on its own, larger model.
"""

from __future__ import annotations

import math

import pytest

import bitangent
from bitangent import Status
from bitangent.testing import assert_collision_free, make_scenario, rect

from conftest import PLANNER_NAMES

REL = 1e-9
EXACT_AND_PST = ("visibility", "pst")
BOX = dict(lo=(0, 0), hi=(20, 20))


def _reversed(scene):
    return scene.with_robot(start=scene.robot.goal, goal=scene.robot.start)


def _both_ways(scene, name):
    """The plan and the reversed plan, which must agree on status and length."""
    there, back = bitangent.plan(scene, name), bitangent.plan(_reversed(scene), name)
    assert there.status == back.status
    if there.path:
        assert back.length == pytest.approx(there.length, rel=REL)
        assert_collision_free(there.path, scene)
        assert_collision_free(back.path, scene)
    return there


def _solved_with_length(scene, names, length):
    for name in names:
        r = _both_ways(scene, name)
        assert r.status == Status.SOLVED, name
        assert r.length == pytest.approx(length, rel=REL), name


def _no_path(scene, names=PLANNER_NAMES):
    for name in names:
        assert _both_ways(scene, name).status == Status.NO_PATH, name


# -- a gap exactly 2r wide is open -----------------------------------------------------------

def test_a_corridor_exactly_2r_wide_along_a_wall_is_open():
    """The block stands on the floor; the only way over it leaves exactly 2r to the ceiling."""
    scene = make_scenario([rect(5, 0, 15, 9)], (1, 9.5), (19, 9.5), lo=(0, 0), hi=(20, 10),
                          radius=0.5)
    _solved_with_length(scene, EXACT_AND_PST, 18.0)   # straight along y = 9.5, touching both


def test_a_gap_exactly_2r_wide_between_two_obstacles_is_open():
    scene = make_scenario([rect(5, 0, 15, 9), rect(5, 10, 15, 20)], (1, 9.5), (19, 9.5),
                          radius=0.5, **BOX)
    _solved_with_length(scene, EXACT_AND_PST, 18.0)
    bent = scene.with_robot(start=(1, 3), goal=(19, 16))
    exact, pst = _both_ways(bent, "visibility"), _both_ways(bent, "pst")
    assert exact.status == pst.status == Status.SOLVED
    assert exact.length == pytest.approx(pst.length, rel=REL)  # both through the gap


def test_a_gap_narrower_than_2r_beyond_the_tolerance_is_closed():
    scene = make_scenario([rect(5, 0, 15, 9), rect(5, 10, 15, 20)], (1, 9.5), (19, 9.5),
                          radius=0.5 + 1e-6, **BOX)
    _no_path(scene)


def test_vct_leaves_a_touching_gap_open_on_its_own_model():
    """VCT's 64-gon around the square's grown circle has a vertex on top: put the ceiling
    exactly 2r above it, and the straight path along y = ceiling - r touches that vertex."""
    r, rho = 0.5, math.hypot(1, 1)
    top = 5 + (rho + r) / math.cos(math.pi / 64)
    scene = make_scenario([rect(9, 4, 11, 6)], (1, top), (19, top), lo=(0, 0),
                          hi=(20, top + r), radius=r)
    _solved_with_length(scene, PLANNER_NAMES, 18.0)


# -- point robots: touching obstacles ----------------------------------------------------------

def test_a_point_robot_may_not_run_between_obstacles_sharing_an_edge():
    """The two blocks are one solid from floor to ceiling; the way round runs along the floor
    (the block's edge lies on the wall: a passage of zero width, open like a 2r corridor)."""
    scene = make_scenario([rect(5, 0, 15, 9), rect(5, 9, 15, 20)], (1, 9), (19, 9), **BOX)
    _solved_with_length(scene, EXACT_AND_PST, 2 * math.hypot(4, 9) + 10)


def test_a_point_robot_goes_over_a_thin_slab_not_along_its_seam():
    """A slab 1e-5 thick (350 tolerances) lies on a block that crosses the floor: the seam
    between them is inside their union, the slab's top is the way."""
    scene = make_scenario([rect(5, -5, 15, 9), rect(5, 9, 15, 9 + 1e-5)], (1, 9), (19, 9),
                          **BOX)
    _solved_with_length(scene, EXACT_AND_PST, 2 * math.hypot(4, 1e-5) + 10)


def test_a_point_robot_passes_where_two_obstacles_touch_at_one_vertex():
    scene = make_scenario([rect(5, 0, 10, 9), rect(10, 9, 15, 20)], (1, 9), (19, 9), **BOX)
    _solved_with_length(scene, EXACT_AND_PST, 18.0)   # along both edges, through (10, 9)
    bent = scene.with_robot(start=(1, 15), goal=(19, 3))
    _solved_with_length(bent, EXACT_AND_PST, math.hypot(9, 6) + math.hypot(9, 6))


def test_a_disc_cannot_pass_where_two_obstacles_touch_at_one_vertex():
    scene = make_scenario([rect(5, 0, 10, 9), rect(10, 9, 15, 20)], (1, 9), (19, 9),
                          radius=0.2, **BOX)
    _no_path(scene)


# -- start and goal on a boundary ------------------------------------------------------------

SQUARE = dict(lo=(-5, -5), hi=(15, 5))


@pytest.mark.parametrize("start, goal, length", [
    ((4, 0), (10, 0), 1 + 2 + math.hypot(4, 1)),      # start on an edge
    ((4, 1), (10, 0), 2 + math.hypot(4, 1)),          # start at a vertex
    ((0, 0), (6, -1), math.hypot(4, 1) + 2),          # goal at a vertex
    ((4, -1), (6, 1), 4.0),                           # vertex to the opposite vertex
])
def test_start_or_goal_on_an_obstacle_boundary_is_valid_for_a_point_robot(start, goal, length):
    scene = make_scenario([rect(4, -1, 6, 1)], start, goal, **SQUARE)
    _solved_with_length(scene, EXACT_AND_PST, length)


def test_a_disc_may_start_exactly_its_radius_from_an_obstacle():
    scene = make_scenario([rect(4, -1, 6, 1)], (3.5, 0), (10, 0), radius=0.5, **SQUARE)
    exact, pst = _both_ways(scene, "visibility"), _both_ways(scene, "pst")
    assert exact.status == pst.status == Status.SOLVED
    assert exact.length == pytest.approx(pst.length, rel=REL)
    nearer = scene.with_robot(start=(3.5 + 1e-6, 0))
    for name in EXACT_AND_PST:
        assert bitangent.plan(nearer, name).status == Status.INVALID_START


def test_a_point_on_the_workspace_border_is_a_valid_start():
    scene = make_scenario([], (0, 0), (10, 10), lo=(0, 0), hi=(10, 10))
    _solved_with_length(scene, PLANNER_NAMES, math.hypot(10, 10))


# -- collinear vertices ----------------------------------------------------------------------

def test_vertices_on_the_start_goal_line_do_not_block_it():
    """Two triangles touch the line from either side at a vertex, a block lies on it."""
    scene = make_scenario([[(3, 0), (4, 2), (2, 2)], [(6, 0), (5, -2), (7, -2)],
                           rect(8, 0, 9, 1)], (0, 0), (10, 0), **SQUARE)
    _solved_with_length(scene, EXACT_AND_PST, 10.0)
    assert _both_ways(scene, "vct").length >= 10.0


def test_collinear_vertices_of_one_polygon_along_the_path():
    """An edge with extra vertices along it, lying on the start-goal line."""
    comb = [(2, 0), (3, 0), (4, 0), (5, 0), (6, 0), (6, 2), (2, 2)]
    scene = make_scenario([comb], (0, 0), (10, 0), **SQUARE)
    _solved_with_length(scene, EXACT_AND_PST, 10.0)


# -- a goal walled in ------------------------------------------------------------------------

def _ring_of_squares(x0, y0, n):
    """Unit squares around an n x n block, each sharing an edge with the next."""
    cells = [(i, j) for i in range(n) for j in range(n) if i in (0, n - 1) or j in (0, n - 1)]
    return [rect(x0 + i, y0 + j, x0 + i + 1, y0 + j + 1) for i, j in cells]


@pytest.mark.parametrize("radius", [0.0, 0.2])
def test_a_goal_enclosed_by_a_ring_of_touching_obstacles_has_no_path(radius):
    scene = make_scenario(_ring_of_squares(8, -2, 5), (0, 0), (10.5, 0.5), lo=(-2, -8),
                          hi=(18, 8), radius=radius)
    _no_path(scene)


def test_a_ring_touching_only_at_corners_leaks_for_a_point_robot():
    """Four bars, each touching the next at one corner: a point robot gets through a corner,
    a disc does not."""
    bars = [rect(8, -3, 14, -2), rect(14, -2, 15, 3), rect(9, 3, 14, 4), rect(8, -2, 9, 3)]
    scene = make_scenario(bars, (0, 0), (11, 0), lo=(-2, -8), hi=(18, 8))
    exact, pst = _both_ways(scene, "visibility"), _both_ways(scene, "pst")
    assert exact.status == pst.status == Status.SOLVED
    assert exact.length == pytest.approx(pst.length, rel=REL)
    _no_path(scene.with_robot(radius=0.1), EXACT_AND_PST)
