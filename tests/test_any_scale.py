"""Survey coordinates and micrometres: the reported cases, and the layers that make them work
(the zero-area test, the planners' local frame, the run's verification, the motion's
clearance, specks below the tolerance, the CLI's numbers)."""

from __future__ import annotations

import json
import math

import pytest

import bitangent
from bitangent import ScenarioError, Status
from bitangent.cli import main
from bitangent.geometry import local_origin
from bitangent.run.verify import static_clearance
from bitangent.scenario import builtin_scenario, translated
from bitangent.testing import assert_collision_free, make_scenario, rect

from conftest import PLANNER_NAMES

UTM = (500000.0, 4200000.0)

SURVEY = {"workspace": {"min": [500000, 4200000], "max": [500010, 4200010]},
          "robot": {"start": [500001, 4200001], "goal": [500009, 4200009], "radius": 0.3},
          "obstacles": [{"polygon": [[500004, 4200004], [500006, 4200004], [500006, 4200006],
                                     [500004, 4200006]]}]}
MICRO = {"workspace": {"min": [0, 0], "max": [1e-5, 1e-5]},
         "robot": {"start": [1e-6, 1e-6], "goal": [9e-6, 6e-6], "radius": 3e-7},
         "obstacles": [{"polygon": [[3e-6, 2e-6], [6e-6, 2e-6], [6e-6, 5e-6], [3e-6, 5e-6]]}]}


def _at_origin(scene):
    return translated(scene, (-scene.workspace.min[0], -scene.workspace.min[1]))


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_a_map_in_utm_coordinates_plans_as_it_does_at_the_origin(name):
    scene = bitangent.Scenario.from_dict(SURVEY)   # was refused: "zero area"
    here, there = bitangent.plan(scene, name), bitangent.plan(_at_origin(scene), name)
    assert here.status == there.status == Status.SOLVED
    assert here.length == pytest.approx(there.length, rel=1e-9)
    assert here.path[0] == scene.robot.start and here.path[-1] == scene.robot.goal
    assert_collision_free(here.path, scene)


def test_the_exact_planner_at_micrometres_is_safe_and_never_beaten():
    scene = bitangent.Scenario.from_dict(MICRO)
    exact, pst = bitangent.plan(scene, "visibility"), bitangent.plan(scene, "pst")
    assert_collision_free(exact.path, scene)     # it cut 1.1 % of the radius into the box
    assert exact.length <= pst.length * (1 + 1e-9)
    assert exact.length == pytest.approx(pst.length, rel=1e-9)  # both wrap the same corner


def test_a_quadrilateral_at_full_precision_utm_coordinates():
    """The exact planner took 122.731 here and 122.539 at the origin: its candidate test
    multiplied coordinates of 4.2e6 and lost the tangents."""
    offset = (512650.37901778077, 4212947.890916513)
    quad = [(49.67085943912991, 53.09609879025611), (34.86574249288068, 42.090698336431274),
            (25.17697508750123, 36.164905925842945), (53.82111469797252, 28.565156525469845)]

    def scene(o):
        return make_scenario([[(x + o[0], y + o[1]) for x, y in quad]], (5 + o[0], 5 + o[1]),
                             (95 + o[0], 80 + o[1]), lo=o, hi=(100 + o[0], 100 + o[1]),
                             radius=4.64)

    far, near = bitangent.plan(scene(offset), "visibility"), bitangent.plan(scene((0, 0)),
                                                                            "visibility")
    assert far.length == pytest.approx(near.length, rel=1e-9)
    assert far.length == pytest.approx(122.53873120417592, rel=1e-9)


# -- the zero-area test is relative to the polygon itself ---------------------------------------

@pytest.mark.parametrize("origin", [(0.0, 0.0), UTM, (-1e7, 3e6)])
@pytest.mark.parametrize("size", [2e-6, 2.0, 2e4])
def test_a_square_is_accepted_and_a_flat_ring_refused_wherever_and_however_large(origin, size):
    ox, oy = origin
    square = [(ox, oy), (ox + size, oy), (ox + size, oy + size), (ox, oy + size)]
    assert len(bitangent.Obstacle("sq", square).polygon) == 4
    flat = [(ox, oy), (ox + size, oy), (ox + 2 * size, oy), (ox + size, oy)]
    with pytest.raises(ScenarioError, match="zero area"):
        bitangent.Obstacle("flat", flat)


# -- the local frame -----------------------------------------------------------------------

def test_the_local_origin_keeps_a_map_near_zero_where_it_is():
    assert local_origin((0, 0), (800, 600)) == (0.0, 0.0)
    assert local_origin((-3, -10), (23, 10)) == (0.0, 0.0)
    assert local_origin(*((500000, 4200000), (500010, 4200010))) == UTM
    assert local_origin((-5e6, 10), (-5e6 + 100, 20)) == (-5e6 + 100, 0.0)


def test_prepared_maps_answer_in_the_scenes_own_coordinates():
    scene = bitangent.Scenario.from_dict(SURVEY)
    prepared = bitangent.get_planner("pst").prepare(scene)
    assert prepared.origin == UTM
    r = prepared.query((500001, 4200009), (500009, 4200001))
    assert r.status == Status.SOLVED
    assert r.path[0] == (500001.0, 4200009.0) and r.path[-1] == (500009.0, 4200001.0)
    assert all(500000 <= x <= 500010 and 4200000 <= y <= 4200010 for edge in r.tree
               for x, y in edge)


def test_a_far_polygon_the_move_would_round_away_leaves_the_map_where_it_is():
    """A speck at 1e-20, a million units from a map it cannot touch: moved next to the map it
    would merge into one point, so the map is planned where it is."""
    speck = [(1e-20, 0.0), (3e-20, 0.0), (1e-20, 2e-20)]
    lo = (1e6, 1e6)
    scene = make_scenario([speck, rect(1e6 + 4, 1e6 + 4, 1e6 + 6, 1e6 + 6)], (1e6 + 1, 1e6 + 1),
                          (1e6 + 9, 1e6 + 9), lo=lo, hi=(1e6 + 10, 1e6 + 10), radius=0.3)
    for name in PLANNER_NAMES:
        prepared = bitangent.get_planner(name).prepare(scene)
        assert prepared.origin == (0.0, 0.0)
        r = prepared.query(scene.robot.start, scene.robot.goal)
        assert r.status == Status.SOLVED
        assert_collision_free(r.path, scene)


# -- obstacles below the tolerance -----------------------------------------------------------

SPECKS = {  # each below the scene tolerance (1.6e-8) in one direction or both
    "speck": ([(5, 0), (5 + 1e-11, 0), (5, 1e-11)], (0.0, 3e4)),
    "speck of 1e-20 at 0": ([(0, 1e-20), (1e-20, 1e-20), (0, 2e-20)], (0.0,)),
    "sliver": ([(2, 0), (8, 0), (8, 1e-11)], (0.0, 3e4)),
    "thin wall": ([(5, -5), (5 + 1e-10, -5), (5 + 1e-10, 5), (5, 5)], (0.0, 3e4)),
}
SPECK_CASES = [(kind, at) for kind, (_, places) in sorted(SPECKS.items()) for at in places]


@pytest.mark.parametrize("radius", [0.0, 0.3])
@pytest.mark.parametrize("kind, at", SPECK_CASES)
def test_obstacles_below_the_tolerance_never_crash_a_planner_or_give_an_unsafe_path(
        kind, at, radius):
    shift = [(x + at, y - at) for x, y in SPECKS[kind][0]]
    scene = make_scenario([shift, rect(3 + at, 1 - at, 4 + at, 2 - at)], (-0.5 + at, -at),
                          (10 + at, 0.5 - at), lo=(-1 + at, -5 - at), hi=(11 + at, 5 - at),
                          radius=radius)
    for name in PLANNER_NAMES:
        r = bitangent.plan(scene, name)
        assert r.status in Status
        if r.path:
            assert_collision_free(r.path, scene)


# -- the run and the motion ------------------------------------------------------------------

def test_static_clearance_is_the_same_wherever_the_map_is():
    scene = bitangent.Scenario.from_dict(SURVEY)
    near = _at_origin(scene)
    path = bitangent.plan(near, "visibility").path
    far_path = [(x + UTM[0], y + UTM[1]) for x, y in path]
    a, b = static_clearance(near, path), static_clearance(scene, far_path)
    assert a.to == b.to
    assert b.gap == pytest.approx(a.gap, abs=scene.tolerance)


def test_a_run_among_people_is_the_same_wherever_the_map_is():
    scene = builtin_scenario("crossing")
    far = translated(scene, UTM)
    for policy in ("delay", "wait"):
        a, b = bitangent.simulate(scene, "pst", policy), bitangent.simulate(far, "pst", policy)
        assert (a.status, a.arrival_step, a.collided) == (b.status, b.arrival_step, b.collided)
        assert b.delay_steps == pytest.approx(a.delay_steps, rel=1e-9)
        assert b.min_clearance == pytest.approx(a.min_clearance, abs=10 * scene.tolerance)


# -- what the CLI prints ---------------------------------------------------------------------

def test_the_cli_prints_lengths_and_waypoints_that_a_micrometre_map_can_read(tmp_path, capsys):
    path = tmp_path / "micro.json"
    path.write_text(json.dumps(MICRO))
    assert main(["plan", str(path), "--planner", "visibility"]) == 0
    out = capsys.readouterr().out
    length = float(out.split("length ")[1].split(",")[0])
    assert length == pytest.approx(bitangent.plan(bitangent.Scenario.from_dict(MICRO),
                                                  "visibility").length, rel=1e-6)
    assert "(0.00000100000, 0.00000100000)" in out   # a millionth of the map's extent
    assert not math.isclose(length, 0.0)


def _demo_times(k: float) -> dict:
    """The built-in demo with every length (and so the speed) multiplied by k."""
    def scale(o):
        if isinstance(o, list):
            return [scale(x) for x in o]
        if isinstance(o, dict):
            return {key: v if key in ("id", "name", "description", "dt") else scale(v)
                    for key, v in o.items()}
        return o * k if isinstance(o, (int, float)) and not isinstance(o, bool) else o
    return scale(builtin_scenario("demo").to_dict())


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_the_smallest_workspace_accepted_plans_as_at_metres(name):
    # sides down to 1e-12 are accepted: the demo at 1e-13 (sides of 4e-12 and 3e-12) plans
    # and runs as in metres. Far below that, at 1e-84, PST and VCT returned paths through a
    # crate (products of four lengths underflow); a side under 1e-12 is refused, by name
    k = 1e-13
    small = bitangent.Scenario.from_dict(_demo_times(k))
    ours, metres = bitangent.plan(small, name), bitangent.plan(builtin_scenario("demo"), name)
    assert ours.status == metres.status == Status.SOLVED
    assert ours.length == pytest.approx(metres.length * k, rel=1e-9)
    assert_collision_free(ours.path, small)
    run, ref = bitangent.simulate(small, name), bitangent.simulate(builtin_scenario("demo"), name)
    assert (run.status, run.collided, run.arrival_step) == (ref.status, ref.collided,
                                                            ref.arrival_step)
    with pytest.raises(ScenarioError, match=r"workspace: .* is too small \(a side under 1e-12\)"):
        bitangent.Scenario.from_dict(_demo_times(1e-14))
