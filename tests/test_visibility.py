"""The exact planner against an independent brute-force visibility graph, and properties that
every planner must satisfy (collision-free by shapely, reversible, statuses not errors)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import bitangent
from bitangent import Status
from bitangent.models import free_space
from bitangent.testing import (assert_collision_free, brute_force_length, make_scenario,
                               point_free_space, random_mixed_scene, rect)

from conftest import PLANNER_NAMES

REL = 1e-9


def _same_length(a: float, b: float, rel: float = 1e-7) -> bool:
    if math.isinf(a) or math.isinf(b):
        return math.isinf(a) and math.isinf(b)
    return abs(a - b) <= rel * max(a, b, 1.0)


def _reversed(scene):
    return scene.with_robot(start=scene.robot.goal, goal=scene.robot.start)


# -- exact = brute force -------------------------------------------------------------------

def test_exact_length_equals_brute_force_visibility_graph_for_a_point_robot():
    rng = np.random.default_rng(808)
    solved = 0
    for k in range(45):
        scene = random_mixed_scene(rng, radius=0.0)
        r = bitangent.plan(scene, "visibility")
        expected = brute_force_length(point_free_space(scene), scene.robot.start,
                                      scene.robot.goal, scene.workspace.diagonal)
        assert _same_length(r.length, expected), (k, r.length, expected, scene.to_dict())
        if r.path:
            solved += 1
            assert r.status == Status.SOLVED
            assert_collision_free(r.path, scene)
        else:
            assert r.status == Status.NO_PATH
    assert solved >= 30


def test_exact_length_equals_brute_force_on_the_grown_free_space():
    rng = np.random.default_rng(909)
    for k in range(20):
        scene = random_mixed_scene(rng, radius=0.3)
        r = bitangent.plan(scene, "visibility")
        region = free_space(scene, 0.3).region
        expected = brute_force_length(region, scene.robot.start, scene.robot.goal,
                                      scene.workspace.diagonal)
        assert _same_length(r.length, expected), (k, r.length, expected)
        if r.path:
            assert_collision_free(r.path, scene)


@pytest.mark.parametrize("fixture", ["square_scene", "nonconvex_scene", "touching_scene",
                                     "holes_scene"])
def test_exact_planner_on_named_scenes_matches_brute_force(fixture, request):
    scene = request.getfixturevalue(fixture)
    r = bitangent.plan(scene, "visibility")
    assert r.status == Status.SOLVED
    expected = brute_force_length(point_free_space(scene), scene.robot.start,
                                  scene.robot.goal, scene.workspace.diagonal)
    assert r.length == pytest.approx(expected, rel=1e-9)
    assert_collision_free(r.path, scene)


def test_square_analytic_length(square_scene):
    r = bitangent.plan(square_scene, "visibility")
    assert r.length == pytest.approx(2 * math.hypot(4, 1) + 2, rel=REL)


# -- properties of every planner -----------------------------------------------------------

def test_every_planner_is_collision_free_and_never_beats_the_exact_one():
    rng = np.random.default_rng(1001)
    for k in range(40):
        scene = random_mixed_scene(rng, radius=float(rng.choice([0.2, 0.35])))
        exact = bitangent.plan(scene, "visibility")
        for name in ("pst", "vct"):
            r = bitangent.plan(scene, name)
            if r.path:
                assert_collision_free(r.path, scene)
                assert r.length >= exact.length * (1 - REL), (k, name, r.length, exact.length)
        if exact.path:
            assert_collision_free(exact.path, scene)


def test_exact_planner_is_symmetric_under_swapping_start_and_goal():
    rng = np.random.default_rng(1102)
    for k in range(40):
        scene = random_mixed_scene(rng, radius=float(rng.choice([0.0, 0.25])))
        fwd = bitangent.plan(scene, "visibility")
        back = bitangent.plan(_reversed(scene), "visibility")
        assert fwd.status == back.status
        assert _same_length(fwd.length, back.length, rel=REL), (k, fwd.length, back.length)


@pytest.mark.parametrize("name", PLANNER_NAMES)
@pytest.mark.parametrize("fixture", ["square_scene", "nonconvex_scene", "touching_scene",
                                     "holes_scene"])
def test_named_scenes_collision_free_with_a_disc_robot(name, fixture, request):
    scene = request.getfixturevalue(fixture).with_robot(radius=0.3, static_margin=0.05)
    r = bitangent.plan(scene, name)
    exact = bitangent.plan(scene, "visibility")
    assert exact.status == Status.SOLVED
    if r.path:
        assert_collision_free(r.path, scene)
        assert r.length >= exact.length * (1 - REL)


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_vertical_start_goal_line(name):
    scene = make_scenario([rect(-2, 3, 2, 4), rect(-5, 8, -1, 9)], (0.5, 0), (0.5, 12),
                          lo=(-10, -2), hi=(10, 14), radius=0.2)
    r = bitangent.plan(scene, name)
    assert r.status == Status.SOLVED
    assert_collision_free(r.path, scene)
    back = bitangent.plan(_reversed(scene), name)
    assert back.status == Status.SOLVED
    if name == "visibility":
        assert back.length == pytest.approx(r.length, rel=REL)


# -- statuses ------------------------------------------------------------------------------

@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_goal_enclosed_by_obstacles_is_no_path(name, enclosed_goal_scene):
    scene = enclosed_goal_scene
    r = bitangent.plan(scene, name)
    if name == "visibility":
        assert r.status == Status.NO_PATH
    else:  # the convex-hull / circle models swallow the hole: the goal is inside them
        assert r.status in (Status.NO_PATH, Status.INVALID_GOAL)
    assert r.path == () and r.length == math.inf and not r.ok


@pytest.mark.parametrize("name", ["pst", "vct", "visibility"])
def test_goal_walled_in_by_separate_touching_bars_is_no_path(name):
    walls = [rect(8, -3, 14, -2), rect(8, 2, 14, 3), rect(8, -2, 9, 2), rect(13, -2, 14, 2)]
    scene = make_scenario(walls, (0, 0), (11, 0), lo=(-2, -8), hi=(18, 8))
    r = bitangent.plan(scene, name)
    allowed = {Status.NO_PATH, Status.INVALID_GOAL} if name == "vct" else {Status.NO_PATH}
    assert r.status in allowed, r.path      # VCT: the goal lies inside a bar's circle
    assert r.to_json()["length"] is None


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_start_inside_an_obstacle_is_invalid_start(name, square_scene):
    r = bitangent.plan(square_scene.with_robot(start=(5, 0)), name)
    assert r.status == Status.INVALID_START
    assert r.path == ()


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_start_too_close_for_the_radius_is_invalid_start(name, square_scene):
    r = bitangent.plan(square_scene.with_robot(start=(3.8, 0), radius=0.5), name)
    assert r.status == Status.INVALID_START


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_goal_outside_the_workspace_is_invalid_goal(name, square_scene):
    r = bitangent.plan(square_scene.with_robot(goal=(100, 0)), name)
    assert r.status == Status.INVALID_GOAL


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_goal_within_radius_of_the_wall_is_invalid_goal(name, square_scene):
    r = bitangent.plan(square_scene.with_robot(goal=(14.9, 0), radius=0.5), name)
    assert r.status == Status.INVALID_GOAL


@pytest.mark.parametrize("name", ["pst", "vct", "visibility"])
def test_no_path_along_the_seam_between_two_squares_sharing_an_edge(name):
    scene = make_scenario([rect(4, -2, 6, 0), rect(4, 0, 6, 2)], (0, 0), (10, 0),
                          lo=(-5, -5), hi=(15, 5))
    exact = bitangent.plan(scene, "visibility")
    assert exact.length == pytest.approx(2 * math.hypot(4, 2) + 2, rel=REL)
    r = bitangent.plan(scene, name)
    if r.path:
        assert_collision_free(r.path, scene)   # PST returns [S, G] straight through the seam
        assert r.length >= exact.length * (1 - REL)


def test_start_in_the_hole_of_a_ring_reaches_a_goal_in_the_same_hole(holes_scene):
    inside = holes_scene.with_robot(start=(6, 0), goal=(8, 1.5))
    r = bitangent.plan(inside, "visibility")
    assert r.path == ((6.0, 0.0), (8.0, 1.5))
    out = bitangent.plan(holes_scene.with_robot(start=(6, 0)), "visibility")
    assert out.status == Status.NO_PATH


def test_result_json_round_trips(square_scene):
    import json

    r = bitangent.plan(square_scene, "visibility")
    data = json.loads(json.dumps(r.to_json()))
    assert data["status"] == "solved" and data["planner"] == "visibility"
    assert data["length"] == pytest.approx(r.length)
    assert [tuple(p) for p in data["path"]] == list(r.path)
    assert r.cpu_seconds >= 0 and r.nodes_expanded >= 1


def test_capabilities_say_which_planner_is_exact():
    assert bitangent.get_planner("visibility").capabilities.exact is True
    assert bitangent.get_planner("pst").capabilities.exact is False
    assert bitangent.get_planner("vct").capabilities.exact is False


def test_prepared_visibility_map_is_reusable(touching_scene):
    prepared = bitangent.get_planner("visibility").prepare(touching_scene)
    a = prepared.query(touching_scene.robot.start, touching_scene.robot.goal)
    b = prepared.query(touching_scene.robot.goal, touching_scene.robot.start)
    assert a.length == pytest.approx(b.length, rel=REL)
    assert prepared.query((5, 1), (0, 0)).status == Status.INVALID_START
