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
    # a 2 x 2 square at (10, 0): its enclosing circle has radius sqrt(2); eqs. 1-4 block
    # P->Q by it although it is beyond Q, where the line enters it: t = (10 - sqrt 2) / 1
    tmap, eps = _prepared([rect(9, -1, 11, 1)], blocking="paper_line")
    [(t, i)] = tmap.blockers((0.0, 0.0), (1.0, 0.0))
    assert i == 0 and t == pytest.approx(10 - math.sqrt(2), abs=1e-6)
    # on a line 1 unit off the centre: the chord starts sqrt(2 - 1) before the foot, at 10
    [(t, _)] = tmap.blockers((0.0, 1.0), (2.0, 1.0))
    assert t == pytest.approx((10 - 1) / 2, abs=1e-6)
    assert tmap.blockers((0.0, 2.0), (1.0, 2.0)) == []  # the line misses the circle
    assert tmap.blockers((3.0, 3.0), (3.0, 3.0)) == []  # no line through one point
    segment, _ = _prepared([rect(9, -1, 11, 1)])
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
