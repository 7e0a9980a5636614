"""Focused tests that kill surviving mutants (docs/testing.md, "Mutation testing").

Each checks a behaviour of a small pure function that the rest of the suite left open.
"""

import pytest

# (more: tests/test_mutants_geometry.py, test_mutants_study.py, test_mutants_cli.py; the study
# statistics' reference tests are in tests/test_study_stats.py and test_study_invariants.py)


def test_point_in_convex_eps_is_a_distance_from_each_edge():
    """Inside 'by more than eps' means a distance, whatever the edge's length or direction."""
    from bitangent.geometry.primitives import point_in_convex

    square = [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)]   # edges of length 8
    assert not point_in_convex((4.0, 0.25), square, eps=0.25)     # exactly eps: not more
    assert not point_in_convex((4.0, 0.125), square, eps=0.25)
    assert point_in_convex((4.0, 0.375), square, eps=0.25)
    triangle = [(0.0, 0.0), (8.0, 0.0), (8.0, 6.0)]                # hypotenuse of length 10
    inward = (0.6, -0.8)                                           # unit normal into it
    for d, inside in ((0.2, False), (0.225, False), (0.3, True)):
        p = (4.0 + d * inward[0], 3.0 + d * inward[1])
        assert point_in_convex(p, triangle, eps=0.25) is inside, d


# --- run: the static verdict of a path that goes through an obstacle ----------------------------

def _box_scene(radius=1.0):
    import bitangent

    return bitangent.Scenario.from_dict({
        "workspace": {"min": [-5, -12], "max": [25, 12]},
        "robot": {"start": [0, 0], "goal": [20, 0], "radius": radius, "speed": 1.0, "dt": 0.5},
        "obstacles": [{"polygon": [[8, -2], [12, -2], [12, 2], [8, 2]]}], "moving": []})


@pytest.mark.parametrize("y,depth", [(0.0, 2.0), (1.5, 0.5), (-1.0, 1.0)])
def test_static_clearance_through_an_obstacle_is_minus_its_depth(y, depth):
    """A path crossing a box reports how deep it goes (the distance from the box's boundary of
    the deepest point on it), less the radius; to that box, not the border."""
    from bitangent.run.verify import static_clearance

    c = static_clearance(_box_scene(), [(0.0, y), (20.0, y)])
    assert c.to == "obstacle-0"
    assert c.gap == pytest.approx(-depth - 1.0, abs=1e-9)


def test_static_clearance_touching_is_zero_depth_and_outside_is_the_distance():
    from bitangent.run.verify import static_clearance

    assert static_clearance(_box_scene(0.5), [(0.0, 2.0), (20.0, 2.0)]).gap == pytest.approx(-0.5)
    c = static_clearance(_box_scene(0.5), [(0.0, 3.0), (20.0, 3.0)])
    assert (c.to, c.gap) == ("obstacle-0", pytest.approx(0.5))


# --- geometry.frame: when a map is shifted, and by what -----------------------------------------

@pytest.mark.parametrize("lo, hi, origin", [
    ((20.0, 0.0), (30.0, 10.0), (20.0, 0.0)),       # exactly twice its width from 0: shifted
    ((19.0, 0.0), (30.0, 10.0), (0.0, 0.0)),        # nearer: kept
    ((-30.0, -30.0), (-20.0, -20.0), (-20.0, -20.0)),  # the same below 0, by its high corner
    ((-30.0, 0.0), (-19.0, 10.0), (0.0, 0.0)),
    ((0.0, 1e6), (0.0, 1e6), (0.0, 1e6)),           # a point: every axis far from 0 is shifted
])
def test_the_local_origin_is_the_near_corner_once_the_box_is_twice_its_width_away(lo, hi, origin):
    from bitangent.geometry import local_origin

    assert local_origin(lo, hi) == origin


def test_shifted_adds_the_offset_to_each_coordinate_as_floats():
    from bitangent.geometry import shifted

    out = shifted([(1, 2), (3, 4)], (10.5, -20.0))
    assert out == ((11.5, -18.0), (13.5, -16.0))
    assert all(type(v) is float for p in out for v in p)


# --- geometry.primitives: which vertex is a tangent, on ties and on no side ----------------------
# Two vertices on one supporting line through p: the nearer one is the tangent (what a path
# turns round first). Each scene is off the origin, horizontal and vertical, with the farther
# vertex listed first, so no coordinate or order can stand in for the distance.

TIED = [  # p, a point ahead (direction p->ahead, or the line p->ahead), polygon, (left, right)
    ((10.0, 5.0), (5.0, 6.0), [(2.0, 5.0), (8.0, 5.0), (5.0, 8.0)], (1, 2)),
    ((5.0, 10.0), (6.0, 5.0), [(5.0, 2.0), (5.0, 8.0), (8.0, 5.0)], (2, 1)),
]


@pytest.mark.parametrize("p, ahead, polygon, expected", TIED)
def test_angular_tangents_break_a_tie_for_the_nearer_vertex(p, ahead, polygon, expected):
    from bitangent.geometry.primitives import angular_tangents

    direction = (ahead[0] - p[0], ahead[1] - p[1])
    assert angular_tangents(p, direction, polygon) == expected


@pytest.mark.parametrize("p, g, polygon, expected", [
    ((7.0, -4.0), (17.0, -4.0), [(15.0, -1.0), (9.0, -1.0), (12.0, -5.0)], (1, 2)),
    ((-6.0, 9.0), (-6.0, 19.0), [(-3.0, 17.0), (-3.0, 11.0), (-7.0, 14.0)], (2, 1)),
])
def test_perpendicular_tangents_break_a_tie_for_the_nearer_vertex(p, g, polygon, expected):
    from bitangent.geometry.primitives import perpendicular_tangents

    assert perpendicular_tangents(p, g, polygon) == expected


def test_a_side_with_no_vertex_strictly_on_it_has_no_tangent():
    """A vertex on the ray or line itself (within its tolerance) is on neither side."""
    from bitangent.geometry.primitives import angular_tangents, perpendicular_tangents

    above = [(3.0, -1.5e-12), (6.0, 2.0), (3.0, 2.0)]    # the first lies on the ray, just below
    assert angular_tangents((0.0, 0.0), (1.0, 0.0), above) == (2, None)
    assert angular_tangents((0.0, 0.0), (1.0, 0.0), [(3.0, 1.5e-12), (6.0, -2.0)]) == (None, 1)
    line_p, line_g = (1.0, 1.0), (11.0, 1.0)
    assert perpendicular_tangents(line_p, line_g, [(4.0, 1.0 - 1.5e-9), (6.0, 3.0)]) == (1, None)
    assert perpendicular_tangents(line_p, line_g, [(4.0, 1.0 + 1.5e-9), (6.0, -1.0)]) == (None, 1)


def test_a_vertex_at_p_itself_is_skipped_but_not_one_sharing_a_coordinate():
    from bitangent.geometry.primitives import perpendicular_tangents

    p, g = (2.0, 3.0), (12.0, 3.0)
    assert perpendicular_tangents(p, g, [(2.0, 3.0), (5.0, 6.0), (5.0, 0.0)]) == (1, 2)
    assert perpendicular_tangents(p, g, [(2.0, 7.0), (5.0, 6.0), (5.0, 0.0)]) == (0, 2)
    up = (2.0, 13.0)   # a vertical line: a vertex level with p is off it
    assert perpendicular_tangents(p, up, [(-1.0, 3.0), (0.0, 8.0), (3.0, 3.0)]) == (0, 2)
