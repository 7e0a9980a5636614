"""Focused tests that kill surviving mutants (docs/testing.md, "Mutation testing").

Each checks a behaviour of a small pure function that the rest of the suite left open.
"""

import numpy as np
import pytest

# (the study statistics' mutant-killing tests live in tests/test_study_stats.py and
# tests/test_study_invariants.py, written against the statistics as they now are)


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
