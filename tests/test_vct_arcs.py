"""VCT with exact arcs (spec §5.4, `arcs=exact`): its length against the closed form, its path
against an oracle that samples the arcs themselves, and against the n-gon VCT."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shapely.geometry import LineString
from shapely.ops import unary_union

import bitangent
from bitangent.study import ExperimentConfig, scene_for
from bitangent.testing import assert_collision_free, make_scenario, obstacle_polygons, rect

SQUARE = [{"id": "box", "polygon": rect(-1, -1, 1, 1)}]  # its enclosing circle: centre 0


def _one_circle(goal_y=0.0):
    return make_scenario(SQUARE, (-6, 0.0), (6, goal_y), lo=(-8, -8), hi=(8, 8), radius=0.5,
                         margin=0.0)


def test_one_circle_has_the_closed_form_length():
    scene = _one_circle()
    r = bitangent.plan(scene, "vct", arcs="exact")
    R = math.sqrt(2) + 0.5  # the square's enclosing circle grown by the robot's radius
    d = 6.0
    tangent = math.sqrt(d * d - R * R)
    sweep = math.pi - 2 * math.acos(R / d)  # the arc between the two contacts
    assert r.info["arcs"] == "exact"
    assert r.info["arc_length"] == pytest.approx(2 * tangent + R * sweep, rel=1e-12)
    # the 64-gon's wrap is longer, by about pi^2 / (3 * 64^2) of the arc (spec §5.3)
    ngon = bitangent.plan(scene, "vct")
    assert ngon.length == pytest.approx(r.info["ngon_length"], rel=1e-15)
    assert 0 < ngon.length - r.info["arc_length"] < R * sweep * 1e-3
    assert r.info["arc_length"] <= r.length < r.info["arc_length"] * (1 + 3e-5)


def _sampled(result, scene, per_radian=2000):
    """The exact path from its parts (tangent legs, arcs on the circles), sampled finely."""
    pts = []
    legs, wraps = result.info["arc_legs"], result.info["arc_wraps"]
    centres = result.info["arc_circles"]
    for k, (p, q) in enumerate(legs):
        pts += [p, q]
        if k < len(wraps):
            i, side, sweep = wraps[k]
            cx, cy, rr = centres[k]
            a0 = math.atan2(q[1] - cy, q[0] - cx)
            t = np.linspace(0, sweep, max(2, int(sweep * per_radian)))
            pts += list(zip(cx + rr * np.cos(a0 + side * t), cy + rr * np.sin(a0 + side * t)))
    return pts


@pytest.mark.parametrize("seed", range(12))
def test_exact_arcs_on_study_scenes_are_safe_shorter_and_symmetric(seed):
    scene = scene_for(seed, ExperimentConfig(seeds=12)).scenario(4, 0)
    ngon = bitangent.plan(scene, "vct")
    r = bitangent.plan(scene, "vct", arcs="exact")
    assert r.status == ngon.status
    if not ngon.path:
        return
    assert_collision_free(r.path, scene)  # the path handed on: the arcs' outer polylines
    if r.info["arcs"] != "exact":
        assert r.path == ngon.path and r.info["arcs_kept_polygon"]
        return
    assert r.info["arc_length"] <= ngon.length + 1e-9
    # oracle: the arcs themselves, sampled, keep the robot's radius from every raw polygon
    walls = unary_union(obstacle_polygons(scene))
    exact = LineString(_sampled(r, scene))
    assert exact.distance(walls) >= scene.robot.radius - 1e-6
    assert exact.length == pytest.approx(r.info["arc_length"], rel=1e-6)
    # reversed: VCT's tree may take another way back; where it takes the same, so do the arcs
    back = bitangent.plan(_swap(scene), "vct", arcs="exact")
    if back.info.get("arcs") == "exact" and back.info["ngon_length"] == pytest.approx(
            ngon.length, rel=1e-12):
        assert back.info["arc_length"] == pytest.approx(r.info["arc_length"], rel=1e-9)


def _swap(scene):
    from dataclasses import replace

    robot = replace(scene.robot, start=scene.robot.goal, goal=scene.robot.start)
    return replace(scene, robot=robot)


def test_a_straight_path_is_its_own_exact_path():
    scene = make_scenario(SQUARE, (-6, 5.0), (6, 5.0), lo=(-8, -8), hi=(8, 8), radius=0.5,
                          margin=0.0)
    r = bitangent.plan(scene, "vct", arcs="exact")
    assert r.info["arcs"] == "exact" and r.info["arc_length"] == pytest.approx(12.0)
    assert list(r.path) == [(-6.0, 5.0), (6.0, 5.0)]
