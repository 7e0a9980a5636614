"""Spec §10.6 and errata §12: the PST binary tangent tree and its search."""

from __future__ import annotations

import math

import numpy as np
import pytest

import bitangent
from bitangent import PlannerError, Status
from bitangent.testing import assert_collision_free, make_scenario, random_disjoint_scene, rect

REL = 1e-9


def _rel_equal(a: float, b: float) -> bool:
    return abs(a - b) <= REL * max(abs(a), abs(b), 1.0)


def _random_scenes(count: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        radius = float(rng.choice([0.0, 0.0, 0.25]))
        yield random_disjoint_scene(rng, int(rng.integers(0, 5)), radius=radius)


# -- search modes agree (§4.8, E1) ---------------------------------------------------------

def test_exhaustive_and_best_first_find_the_same_tree_optimum_on_random_scenes():
    solved = 0
    for k, scene in enumerate(_random_scenes(300, seed=101)):
        opt = bitangent.plan(scene, "visibility")
        lengths = []
        for opts in ({}, {"search": "exhaustive"}, {"closed_set": False},
                     {"search": "exhaustive", "shortcut": False}):
            r = bitangent.plan(scene, "pst", **opts)
            assert r.status == Status.SOLVED or not r.path, (k, opts)
            if r.path:
                assert_collision_free(r.path, scene)
                assert r.path[0] == scene.robot.start and r.path[-1] == scene.robot.goal
                assert r.length >= opt.length * (1 - REL), (k, opts, r.length, opt.length)
                assert r.length <= r.info["tree_length"] * (1 + REL)  # shortcut never lengthens
            lengths.append(r.info["tree_length"])
        assert all(v is None for v in lengths) or all(
            _rel_equal(v, lengths[0]) for v in lengths), (k, lengths)
        solved += lengths[0] is not None
    assert solved >= 250


def test_taut_tree_paths_are_never_shorter_with_other_ablations():
    for scene in _random_scenes(60, seed=202):
        opt = bitangent.plan(scene, "visibility").length
        for opts in ({"order": "paper_center"}, {"tangent_rule": "paper_perpendicular"},
                     {"blocked": "wrap_cluster"}, {"blocked": "drop"}, {"shortcut": False}):
            r = bitangent.plan(scene, "pst", **opts)
            if r.path:
                assert_collision_free(r.path, scene)
                assert r.length >= opt * (1 - REL), opts


# -- simple analytic cases -----------------------------------------------------------------

def test_no_obstacles_gives_the_straight_segment(empty_scene):
    for name in ("pst", "vct", "visibility"):
        r = bitangent.plan(empty_scene, name)
        assert r.status == Status.SOLVED
        assert r.path == ((1.0, 2.0), (9.0, 7.0)), name
        assert r.length == pytest.approx(math.hypot(8, 5))


def test_start_equal_to_goal_is_a_zero_length_plan(empty_scene):
    s = empty_scene.with_robot(goal=empty_scene.robot.start)
    for name in ("pst", "vct", "visibility"):
        r = bitangent.plan(s, name)
        assert r.status == Status.SOLVED, name
        assert r.length == pytest.approx(0.0, abs=1e-12)


def test_single_square_gives_the_analytic_length(square_scene):
    # square [4,6]x[-1,1], S=(0,0), G=(10,0): over two corners and the top edge
    r = bitangent.plan(square_scene, "pst")
    assert r.status == Status.SOLVED
    assert r.length == pytest.approx(2 * math.hypot(4, 1) + 2, rel=REL)
    assert len(r.path) == 4
    assert r.info["direct_blocked"] is True


def test_inflated_square_lies_between_the_bare_and_the_mitre_lengths(square_scene):
    # with clearance c, PST plans on the mitre offset cut by VCT's 64-gon: never shorter than
    # around the bare square, never longer than around the mitre square, and for a convex
    # obstacle exactly the exact planner's length (both plan on the same model)
    c = 0.5
    s = square_scene.with_robot(radius=c * 0.6, static_margin=c * 0.4)
    r = bitangent.plan(s, "pst")
    assert r.status == Status.SOLVED
    assert 2 * math.hypot(4, 1) + 2 < r.length <= 2 * math.hypot(4 - c, 1 + c) + 2 + 2 * c
    assert r.length == pytest.approx(bitangent.plan(s, "visibility").length, rel=REL)
    assert_collision_free(r.path, s, radius=s.robot.clearance)


def test_square_path_is_mirror_symmetric_under_reversal(square_scene):
    fwd = bitangent.plan(square_scene, "pst")
    back = bitangent.plan(square_scene.with_robot(start=(10, 0), goal=(0, 0)), "pst")
    assert back.length == pytest.approx(fwd.length, rel=REL)


def test_paper_counterexample_with_drop_still_needs_the_repair():
    obstacle = [(2, -1), (8, -1), (8, 1.5), (2, 1)]
    scene = make_scenario([obstacle], (0, 0), (10, 0))
    r = bitangent.plan(scene, "pst", tangent_rule="paper_perpendicular", blocked="drop")
    assert r.info["paper_rule_repairs"] >= 1
    if r.path:
        assert_collision_free(r.path, scene)


# -- errata scenes (§12) -------------------------------------------------------------------

E4_OBSTACLES = [rect(4, -3, 5, 3), rect(2, 1, 2.5, 5), rect(2, -5, 2.5, -1)]
E5_OBSTACLES = [rect(2, -0.5, 3, 0.5), rect(6, -6, 6.5, 4)]


def test_e4_default_branch_goes_through_the_gap():
    s = make_scenario(E4_OBSTACLES, (0, 0), (10, 0))
    optimum = bitangent.plan(s, "visibility").length
    assert optimum == pytest.approx(12.024, abs=1e-3)
    default = bitangent.plan(s, "pst")
    assert default.length == pytest.approx(optimum, rel=REL)
    assert_collision_free(default.path, s)
    wrap = bitangent.plan(s, "pst", blocked="wrap_cluster")
    assert wrap.length == pytest.approx(14.899, abs=1e-3)      # the overshoot E4 describes
    assert bitangent.plan(s, "pst", blocked="drop").status == Status.NO_PATH


def test_e5_shortcut_recovers_the_optimum_that_misses_the_first_obstacle():
    s = make_scenario(E5_OBSTACLES, (0, 0), (10, 0))
    optimum = bitangent.plan(s, "visibility").length
    assert optimum == pytest.approx(13.026, abs=1e-3)
    raw = bitangent.plan(s, "pst", shortcut=False)
    assert raw.length == pytest.approx(13.486, abs=1e-3)
    pulled = bitangent.plan(s, "pst")
    assert pulled.length == pytest.approx(optimum, rel=REL)
    assert pulled.info["tree_length"] == pytest.approx(raw.length, rel=REL)
    assert_collision_free(pulled.path, s)


def _thin_bar(a, b, width=0.02):
    (x0, y0), (x1, y1) = a, b
    length = math.hypot(x1 - x0, y1 - y0)
    nx, ny = -(y1 - y0) / length * width / 2, (x1 - x0) / length * width / 2
    return [(x0 - nx, y0 - ny), (x1 - nx, y1 - ny), (x1 + nx, y1 + ny), (x0 + nx, y0 + ny)]


def _pinwheel(n=7, r0=1.0, r1=2.2, overlap=0.35):
    """Thin blades spiralling out around S: every ray from S hits one, channels between."""
    blades = []
    for k in range(n):
        phi = 2 * math.pi * k / n
        span = 2 * math.pi / n + overlap
        a = (r0 * math.cos(phi), r0 * math.sin(phi))
        b = (r1 * math.cos(phi + span), r1 * math.sin(phi + span))
        blades.append(_thin_bar(a, b))
    return blades


def test_e3_like_occluded_tangents_default_branch_finds_a_path():
    """Every ray from S hits a blade; each blade's outer end hides behind the next one."""
    s = make_scenario(_pinwheel(), (0, 0), (20, 0), lo=(-10, -10), hi=(25, 10))
    optimum = bitangent.plan(s, "visibility")
    assert optimum.status == Status.SOLVED
    r = bitangent.plan(s, "pst")
    assert r.status == Status.SOLVED
    assert_collision_free(r.path, s)
    assert r.length >= optimum.length * (1 - REL)
    assert r.info["direct_blocked"]


# -- budgets and options -------------------------------------------------------------------

def _grid_behind_wall(k):
    squares = [rect(3 + 2 * i, -k + 2 * j, 4 + 2 * i, -k + 2 * j + 1)
               for i in range(k) for j in range(k)]
    wall = rect(3 + 2 * k + 1, -3 * k, 3 + 2 * k + 2, 3 * k)
    return make_scenario(squares + [wall], (0, 0.5), (4 * k + 12, 0.5),
                         lo=(-5, -4 * k - 5), hi=(4 * k + 15, 4 * k + 5))


def test_e1_closed_set_keeps_the_grid_scene_small():
    s = _grid_behind_wall(6)
    closed = bitangent.plan(s, "pst")
    assert closed.status == Status.SOLVED
    total_vertices = 4 * 37
    assert closed.nodes_expanded <= total_vertices + 2
    assert closed.length >= bitangent.plan(s, "visibility").length * (1 - REL)
    assert_collision_free(closed.path, s)


def test_node_budget_reports_budget_exhausted_not_an_error():
    s = _grid_behind_wall(4)
    r = bitangent.plan(s, "pst", closed_set=False, max_nodes=5)
    assert r.status in (Status.BUDGET_EXHAUSTED, Status.NO_PATH)
    assert r.status == Status.BUDGET_EXHAUSTED
    assert r.nodes_expanded <= 5
    if r.path:
        assert_collision_free(r.path, s)


def test_max_depth_one_cannot_wrap_an_obstacle(square_scene):
    r = bitangent.plan(square_scene, "pst", max_depth=1)
    assert not r.path or r.length >= bitangent.plan(square_scene, "pst").length * (1 - REL)


@pytest.mark.parametrize("name", ["pst", "vct"])
@pytest.mark.parametrize("bad", [{"tangent_rule": "nope"}, {"order": "x"}, {"blocked": "y"},
                                 {"search": "dfs"}, {"no_such_option": 1}])
def test_unknown_options_raise_planner_error(name, bad):
    with pytest.raises(PlannerError, match=next(iter(bad))):
        bitangent.get_planner(name, **bad)


def test_unknown_planner_raises_planner_error():
    with pytest.raises(PlannerError, match="unknown planner 'rrt'"):
        bitangent.get_planner("rrt")
    with pytest.raises(PlannerError):
        bitangent.plan(make_scenario([]), "rrt")


def test_visibility_rejects_tree_options():
    with pytest.raises(PlannerError, match="tangent_rule"):
        bitangent.get_planner("visibility", tangent_rule="angular")


def test_prepared_map_answers_many_queries(square_scene):
    prepared = bitangent.get_planner("pst").prepare(square_scene)
    a = prepared.query((0, 0), (10, 0))
    b = prepared.query((10, 0), (0, 0))
    c = prepared.query((0, 3), (10, 3))
    assert a.length == pytest.approx(b.length, rel=REL)
    assert c.path == ((0.0, 3.0), (10.0, 3.0))
    assert a.info["paper_rule_repairs"] == 0


def test_inflate_false_plans_for_a_point_and_the_path_can_graze(square_scene):
    s = square_scene.with_robot(radius=0.5)
    r = bitangent.plan(s, "pst", inflate=False)
    assert r.length == pytest.approx(2 * math.hypot(4, 1) + 2, rel=REL)
    assert_collision_free(r.path, s, radius=0.0)
    with pytest.raises(AssertionError):   # grazing at the real radius is a reported collision
        assert_collision_free(r.path, s)
