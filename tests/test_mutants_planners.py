"""Tests that kill surviving mutants of planners (tangent_tree, tree_search, visibility,
options), found by benchmarks/mutation_stages.py (docs/testing.md).

Each states a property or a hand-worked value; where a path is judged, the oracle is the
tests' own (shapely, a hand-drawn scene), not the planner.
"""

import math

import pytest
import shapely
from shapely.geometry import LineString, Polygon

import bitangent
from bitangent import PlannerError
from bitangent.planners.options import Option
from bitangent.planners.tangent_tree import _segment_meets_box
from bitangent.testing import make_scenario, rect


# -- options: what `--help` and the refusals say ------------------------------------------

def test_an_option_describes_its_default_as_typed_and_what_it_allows():
    assert Option("shortcut", bool, True, "pull").describe() == "shortcut=true: pull; true or false"
    assert Option("x", bool, False, "h").describe() == "x=false: h; true or false"
    depth = Option("max_depth", int, None, "depth", low=1, high=9, none="all")
    assert depth.describe() == "max_depth=none: depth; an integer from 1 to 9, or none (all)"
    rule = Option("rule", str, "a", "which", choices=("a", "b"))
    assert rule.describe() == "rule=a: which; one of a, b"
    limit = Option("t", float, 2.0, "time", low=0, high=10, low_open=True)
    assert limit.describe() == "t=2.0: time; a number > 0 and <= 10"


def test_an_open_low_end_refuses_the_end_itself_and_a_closed_one_takes_it():
    open_low = Option("t", float, 2.0, "time", low=0, high=10, low_open=True)
    with pytest.raises(PlannerError, match=r"option t=0\.0 is not allowed: expected a number > 0"):
        open_low.check(0.0, "pst")
    assert open_low.check(1e-9, "pst") == 1e-9 and open_low.check(10, "pst") == 10.0
    closed = Option("n", int, 5, "n", low=1, high=10)
    assert closed.check(1, "pst") == 1 and closed.check(10, "pst") == 10
    for bad in (0, 11, True, 2.0):
        with pytest.raises(PlannerError):
            closed.check(bad, "pst")


# -- the tangent tree's blocking tests (§4.3, §4.4) ----------------------------------------

@pytest.mark.parametrize("p, q, meets", [
    ((5.0, 0.5), (6.0, 0.5), False),    # level with the box, beside it: only x excludes
    ((0.5, 5.0), (0.5, 6.0), False),    # above it: only y excludes
    ((-1.0, 0.5), (2.0, 0.5), True),    # straight through
    ((-1.0, 2.0), (2.0, 2.0), False),   # past it, parallel
    ((-1.0, 3.0), (3.0, -1.0), True),   # diagonally through the corner region
])
def test_the_slab_test_excludes_a_segment_on_either_axis(p, q, meets):
    assert _segment_meets_box(p, q, (0.0, 0.0, 1.0, 1.0), 1e-9) is meets


def _prepared(obstacles, **options):
    scene = make_scenario(obstacles, start=(-5.0, 0.0), goal=(-5.0, 0.5))
    prepared = bitangent.get_planner("pst", **options).prepare(scene)
    assert prepared.origin == (0.0, 0.0)  # the map's points are the scene's
    return prepared.tmap, scene.tolerance


def test_the_paper_line_test_meets_a_circle_on_the_line_beyond_the_segment():
    # the triangle (9, -1), (11, -1), (10, 1): its enclosing circle is its circumcircle,
    # centre (10, -0.25), radius 1.25 (not the bounding box's, centre (10, 0), radius sqrt 2).
    # Eqs. 1-4 block P->Q by it although it is beyond Q, from where the line enters it
    tmap, eps = _prepared([[(9, -1), (11, -1), (10, 1)]], blocking="paper_line")
    [(t, i)] = tmap.blockers((0.0, 0.0), (1.0, 0.0))  # 0.25 off the centre: half-chord sqrt 1.5
    assert i == 0 and t == pytest.approx(10 - math.sqrt(1.5), abs=1e-6)
    [(t, _)] = tmap.blockers((0.0, 0.75), (2.0, 0.75))  # 1 off: half-chord 0.75, per length 2
    assert t == pytest.approx((10 - 0.75) / 2, abs=1e-6)
    assert tmap.blockers((0.0, 1.25), (1.0, 1.25)) == []  # tangent to the circle: not nearer
    assert tmap.blockers((3.0, 3.0), (3.0, 3.0)) == []  # no line through one point
    assert tmap.segment_blockers((0.0, 0.0), (1.0, 0.0)) == []  # the exact test, asked for
    segment, _ = _prepared([[(9, -1), (11, -1), (10, 1)]])
    assert segment.blockers((0.0, 0.0), (1.0, 0.0)) == []  # the exact test: nothing there


def test_a_short_run_along_a_seam_blocks_a_point_robot():
    # two squares sharing the edge y = 0: the seam is inside their union, so a segment along
    # it for 1e-5 (far more than the tolerance) enters the obstacles, as shapely says too
    squares = [rect(0, 0, 1, 1), rect(0, -1, 1, 0)]
    tmap, eps = _prepared(squares)
    union = shapely.union_all([Polygon(s) for s in squares])
    for p, q in (((0.5, 0.0), (0.5 + 1e-5, 0.0)), ((1 - 1e-5, 0.0), (2.0, 0.0))):
        assert eps < 1e-6 and LineString([p, q]).relate_pattern(union, "T********")
        assert tmap.blockers(p, q), (p, q)
    assert not tmap.blockers((1.0, 0.0), (2.0, 0.0))  # from the seam's end outwards: free


def test_the_printed_rule_aims_at_the_farthest_vertex_from_the_line_not_the_widest_angle():
    # from (0, 0) towards (20, 0): above the line, (5, 2) is at the widest angle (21.8 deg
    # against 11.3) but (15, 3) is farthest from the line; below, (5, -1) is both (a tie at
    # distance 1 goes to the vertex nearer to P). P->(15, 3) crosses the polygon: the
    # printed rule keeps it, unrepaired; paper_perpendicular repairs it to (5, 2)
    scene = make_scenario([[(5, -1), (15, -1), (15, 3), (5, 2)]], start=(0, 0), goal=(20, 0))
    for rule, above in (("paper_printed", (15.0, 3.0)), ("paper_perpendicular", (5.0, 2.0)),
                        ("angular", (5.0, 2.0))):
        r = bitangent.plan(scene, "pst", tangent_rule=rule)
        assert {c for p, c in r.tree if p == (0.0, 0.0)} == {above, (5.0, -1.0)}, rule


@pytest.mark.parametrize("search", ["best_first", "exhaustive"])
def test_a_free_segment_is_found_by_expanding_the_start_alone(search):
    r = bitangent.plan(make_scenario([], start=(0, 0), goal=(20, 0)), "pst", search=search)
    assert r.path == ((0.0, 0.0), (20.0, 0.0)) and r.nodes_expanded == 1
    assert r.tree == (((0.0, 0.0), (20.0, 0.0)),)


def test_a_tie_for_the_first_hit_turns_around_the_obstacle_with_the_nearer_centre():
    # both rectangles are entered at x = 0; eq. 5 takes the one whose centre is nearer to P
    # (the small one, listed second), whose corners (0, +-1) are then the children
    big, small = rect(0, -3, 20, 3), rect(0, -1, 1, 1)
    r = bitangent.plan(make_scenario([big, small], start=(-5, 0), goal=(25, 0)), "pst")
    assert {c for p, c in r.tree if p == (-5.0, 0.0)} == {(0.0, 1.0), (0.0, -1.0)}


def test_a_start_and_a_goal_on_the_workspace_border_are_valid():
    scene = make_scenario([rect(0, -1, 10, 1)], start=(-20, 0), goal=(30, 0))  # x from -20 to 30
    for planner in ("pst", "vct"):
        r = bitangent.plan(scene, planner)
        assert r.status == bitangent.Status.SOLVED and r.path[-1] == (30.0, 0.0), planner


@pytest.mark.parametrize("search, nodes", [("best_first", 4), ("exhaustive", 3)])
def test_a_node_budget_that_runs_out_after_a_goal_was_reached_returns_that_path(search, nodes):
    box = rect(8, -2, 12, 2)
    scene = make_scenario([box], start=(0, 0), goal=(20, 0))
    r = bitangent.plan(scene, "pst", max_nodes=nodes, search=search)
    assert r.status == bitangent.Status.BUDGET_EXHAUSTED and r.path[0] == (0.0, 0.0)
    assert r.path[-1] == (20.0, 0.0)
    line = LineString(r.path)
    assert not line.relate_pattern(Polygon(box), "T********")  # shapely: it stays outside


def test_a_tie_within_the_scene_tolerance_goes_to_the_vertex_nearer_to_p():
    # above the line, (15, 3 + 1e-8) is farther from it than (5, 3) by less than the scene's
    # tolerance (6.4e-8 here): a tie, so the printed rule aims at the nearer (5, 3)
    scene = make_scenario([[(5, -1), (15, -1), (15, 3 + 1e-8), (5, 3)]], start=(0, 0),
                          goal=(20, 0))
    assert 1e-8 < scene.tolerance < 1e-6
    r = bitangent.plan(scene, "pst", tangent_rule="paper_printed")
    assert {c for p, c in r.tree if p == (0.0, 0.0)} == {(5.0, 3.0), (5.0, -1.0)}


def test_the_angular_rule_counts_no_paper_rule_repairs_where_tangents_are_occluded():
    from test_tree import _pinwheel

    scene = make_scenario(_pinwheel(), (0, 0), (20, 0), lo=(-10, -10), hi=(25, 10))
    r = bitangent.plan(scene, "pst")
    assert r.info["direct_blocked"] and r.info["paper_rule_repairs"] == 0
    assert bitangent.plan(scene, "pst", tangent_rule="paper_perpendicular").info[
        "paper_rule_repairs"] > 0


# -- the exact planner's answers ------------------------------------------------------------

def test_the_exact_planner_counts_at_least_the_start_and_each_corner_it_turns_at():
    # round the square [4, 6]^2 from (0, 5) to (10, 5): two corners, each expanded
    scene = make_scenario([rect(4, 4, 6, 6)], start=(0, 5), goal=(10, 5))
    r = bitangent.plan(scene, "visibility")
    assert len(r.path) == 4 and r.length == pytest.approx(2 * math.hypot(4, 1) + 2)
    assert r.nodes_expanded >= len(r.path) - 1


def test_wrapping_a_cluster_is_the_same_wherever_the_scene_is_moved():
    # five boxes, three of them overlapping in a cluster before the start; the swing around
    # the cluster (errata E2) is measured from the ray P->t, whatever P's coordinates
    boxes = [rect(3.04, 1.08, 8.83, 4.3), rect(11.1, -2.82, 13.45, 1.01),
             rect(2.25, -3.15, 6.57, 2.63), rect(12.07, -2.93, 15.2, -1.65),
             rect(2.69, 2.54, 4.58, 5.31)]

    def moved(dx, dy):
        return make_scenario([[(x + dx, y + dy) for x, y in b] for b in boxes],
                             start=(-1.39 + dx, -3.36 + dy), goal=(20.0 + dx, -1.0 + dy))

    optimum = bitangent.plan(moved(0, 0), "visibility").length
    for dx, dy in ((0, 0), (0, 4), (4, 0), (-3, 2)):
        r = bitangent.plan(moved(dx, dy), "pst", blocked="wrap_cluster")
        assert r.length == pytest.approx(optimum, rel=1e-9), (dx, dy)
