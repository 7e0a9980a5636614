"""Spec §10.7 and errata E7: the VCT baseline on enclosing circles as circumscribed n-gons."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point, Polygon

import bitangent
from bitangent import PlannerError, Status
from bitangent.testing import assert_collision_free, make_scenario, random_disjoint_scene, rect

from judge import reference_circle


def around_disc(d: float, radius: float) -> float:
    """Shortest path between two points at distance d on opposite sides of a disc's centre."""
    alpha = math.acos(radius / d)
    return 2 * math.sqrt(d * d - radius * radius) + radius * (math.pi - 2 * alpha)


def _single_square(radius=0.5, margin=0.1):
    # square [9,11]x[-1,1]: enclosing circle centre (10, 0), radius sqrt(2)
    return make_scenario([rect(9, -1, 11, 1)], (0, 0), (20, 0), lo=(-5, -10), hi=(25, 10),
                         radius=radius, margin=margin)


def test_single_circle_analytic_length_within_half_a_percent():
    s = _single_square()
    grown = math.sqrt(2) + 0.6
    r = bitangent.plan(s, "vct")
    assert r.status == Status.SOLVED
    exact = around_disc(10.0, grown)
    assert exact <= r.length <= exact * 1.005
    assert_collision_free(r.path, s)


@pytest.mark.parametrize("sides", [8, 16, 64, 256])
def test_ngon_length_lies_between_the_inscribed_and_circumscribed_circles(sides):
    s = _single_square()
    grown = math.sqrt(2) + 0.6
    r = bitangent.plan(s, "vct", sides=sides)
    lower, upper = around_disc(10, grown), around_disc(10, grown / math.cos(math.pi / sides))
    assert lower * (1 - 1e-12) <= r.length <= upper * (1 + 1e-12)


def test_vct_wraps_a_single_near_obstacle():
    """One 2x4 rectangle, no robot radius: S and G are 5 from the circle's centre."""
    s = make_scenario([rect(4, -2, 6, 2)], (0, 0), (10, 0), lo=(-5, -5), hi=(15, 5))
    r = bitangent.plan(s, "vct")
    assert r.status == Status.SOLVED          # got no_path after 23 expansions
    exact = around_disc(5.0, math.sqrt(5))
    assert exact <= r.length <= exact * 1.005
    assert_collision_free(r.path, s)


def test_vct_wraps_a_single_near_obstacle_with_a_deeper_budget():
    s = make_scenario([rect(4, -2, 6, 2)], (0, 0), (10, 0), lo=(-5, -5), hi=(15, 5))
    r = bitangent.plan(s, "vct", max_depth=200)
    assert r.status == Status.SOLVED
    exact = around_disc(5.0, math.sqrt(5))
    assert exact <= r.length <= exact * 1.005


def test_vct_is_never_shorter_than_pst_around_one_obstacle():
    s = _single_square()
    assert bitangent.plan(s, "vct").length >= bitangent.plan(s, "pst").length


def _circles(scene):
    """Each obstacle's enclosing circle grown by the clearance, by the tests' own brute force
    (radius checked vs shapely)."""
    c = scene.robot.clearance
    out = []
    for o in scene.obstacles:
        x, y, r = reference_circle(o.polygon)
        assert r == pytest.approx(shapely.minimum_bounding_radius(Polygon(o.polygon)), rel=1e-9)
        out.append((Point(x, y), r + c))
    return out


def test_vct_paths_never_enter_a_grown_circle_on_random_scenes():
    rng = np.random.default_rng(404)
    solved = 0
    for _ in range(80):
        radius = float(rng.choice([0.0, 0.3]))
        scene = random_disjoint_scene(rng, int(rng.integers(1, 5)), radius=radius)
        r = bitangent.plan(scene, "vct")
        if r.status in (Status.INVALID_START, Status.INVALID_GOAL):
            centres = _circles(scene)
            assert any(Point(p).distance(c) < rad / math.cos(math.pi / 64) + 1e-9
                       for p in (scene.robot.start, scene.robot.goal) for c, rad in centres)
            continue
        if not r.path:
            assert r.status == Status.NO_PATH
            continue
        solved += 1
        line = LineString(r.path)
        for centre, rad in _circles(scene):
            assert line.distance(centre) >= rad - 1e-9 * 50, (r.path, centre, rad)
        assert_collision_free(r.path, scene)
        opt = bitangent.plan(scene, "visibility").length
        assert r.length >= opt * (1 - 1e-9)
    assert solved >= 40


def test_e7_goal_between_circle_and_ngon_is_invalid_goal():
    s = _single_square(radius=0.0, margin=0.0)
    rho = math.sqrt(2)
    between = rho * (1 + (1 / math.cos(math.pi / 64) - 1) / 2)  # along a vertex direction
    s = s.with_robot(goal=(10 + between, 0.0))
    assert bitangent.plan(s, "vct").status == Status.INVALID_GOAL
    assert bitangent.plan(s, "pst").status == Status.SOLVED
    assert bitangent.plan(s, "visibility").status == Status.SOLVED
    start_between = s.with_robot(start=(10 + between, 0.0), goal=(20, 0))
    assert bitangent.plan(start_between, "vct").status == Status.INVALID_START


def test_overlapping_circles_close_a_passage_that_pst_uses():
    # two squares with a 1-wide slot between them; their enclosing circles overlap
    s = make_scenario([rect(4, 0.5, 8, 4.5), rect(4, -4.5, 8, -0.5)], (0, 0), (12, 0),
                      lo=(-2, -20), hi=(14, 20))
    pst, vct = bitangent.plan(s, "pst"), bitangent.plan(s, "vct")
    assert pst.path == ((0.0, 0.0), (12.0, 0.0))
    assert vct.status == Status.SOLVED and vct.length > pst.length
    assert_collision_free(vct.path, s)


@pytest.mark.parametrize("sides", [4, 7, 8.5, "64"])
def test_bad_side_counts_are_refused(sides):
    with pytest.raises(PlannerError, match="sides"):
        bitangent.get_planner("vct", sides=sides)


def test_pst_has_no_sides_option():
    with pytest.raises(PlannerError):
        bitangent.get_planner("pst", sides=64)
