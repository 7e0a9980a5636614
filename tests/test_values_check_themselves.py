"""Values check themselves: a scenario built in code is refused with the same problem as the
same scenario read from a document, and accepted values come out the same either way.

Each case builds the invalid value with the constructors (Workspace, Robot, Obstacle,
MovingObstacle, Scenario) and reads the equivalent document with `Scenario.from_dict` and
`bitangent.loads`; the problem must be word for word the same, and the document's error also
says where: the field path, the list index and the id.
"""

from __future__ import annotations

import json
import math
from typing import Callable, NamedTuple

import numpy as np
import pytest

import bitangent
from bitangent import MovingObstacle, Obstacle, Robot, Scenario, ScenarioError, Workspace

NAN, INF = math.nan, math.inf
WS, ROBOT = Workspace((0, 0), (10, 10)), Robot((1, 1), (9, 9))  # dt 0.1
FINE = Obstacle("ok", ((1, 5), (2, 5), (2, 6)))  # so that the bad one is obstacles[1]
WALKER = MovingObstacle("ok", 1.0, (0.0, 0.1), ((0, 0), (1, 0)))  # and moving[1]
FINE_DOC = {"id": "ok", "polygon": [[1, 5], [2, 5], [2, 6]]}
WALKER_DOC = {"id": "ok", "radius": 1.0, "start": [0, 0], "velocity": [1, 0]}
SQUARE = ((4, 4), (6, 4), (6, 6), (4, 6))


class Case(NamedTuple):
    name: str
    build: Callable[[], object]  # builds the invalid value in code
    document: dict               # the same scenario as a document
    own: str                     # where the value names the field itself
    located: str                 # where the document's error names it


def lists(value):
    """Tuples as JSON lists, all the way down."""
    return [lists(v) for v in value] if isinstance(value, (tuple, list)) else value


def document(**parts) -> dict:
    return {"workspace": {"min": [0, 0], "max": [10, 10]},
            "robot": {"start": [1, 1], "goal": [9, 9]}, **parts}


def workspace_case(name, lo, hi, field="workspace"):
    return Case(name, lambda: Scenario(Workspace(lo, hi), ROBOT),
                document(workspace={"min": lists(lo), "max": lists(hi)}), field, field)


def robot_case(name, field, value):
    where = f"robot.{field}"
    return Case(name, lambda: Scenario(WS, Robot(**{"start": (1, 1), "goal": (9, 9),
                                                    field: value})),
                document(robot={"start": [1, 1], "goal": [9, 9], field: lists(value)}),
                where, where)


def obstacle_case(name, field, polygon, holes=()):
    entry = {"id": "bad", "polygon": lists(polygon), **({"holes": lists(holes)} if holes else {})}
    return Case(name, lambda: Scenario(WS, ROBOT, (FINE, Obstacle("bad", polygon, holes))),
                document(obstacles=[FINE_DOC, entry]), f"obstacle 'bad'.{field}",
                f"obstacles[1] (id 'bad').{field}")


def moving_case(name, own_field, file_field, entry, *args, **kwargs):
    return Case(name, lambda: Scenario(WS, ROBOT, (), (WALKER, MovingObstacle("p", *args,
                                                                              **kwargs))),
                document(moving=[WALKER_DOC, {"id": "p", **entry}]),
                f"moving obstacle 'p'.{own_field}", f"moving[1] (id 'p').{file_field}")


def track_case(name, own_field, file_field, rows):
    """A track: a file's samples [t, x, y] are the value's times and positions."""
    times, positions = tuple(r[0] for r in rows), tuple(r[1:] for r in rows)
    return moving_case(name, own_field, file_field, {"radius": 1.0, "track": lists(rows)},
                       1.0, times, positions, False, form="track")


def footprint_case(name, polygon, field="polygon"):
    return moving_case(name, field, field,
                       {"polygon": lists(polygon), "start": [0, 0], "velocity": [1, 0]},
                       0.0, (0.0, 0.1), ((0, 0), (1, 0)), footprint=polygon)


def walker_case(name, own_field, file_field, radius, start, velocity):
    """A person given by start and velocity per step: samples at t = 0 and one step later."""
    later = tuple(a + b for a, b in zip(start, velocity))
    return moving_case(name, own_field, file_field,
                       {"radius": lists(radius), "start": lists(start),
                        "velocity": lists(velocity)}, radius, (0.0, 0.1), (start, later))


CASES = [
    workspace_case("workspace max not above min", (0, 0), (0, 10)),
    workspace_case("workspace max below min", (5, 5), (4, 10)),
    workspace_case("workspace too thin", (0, 0), (1e7, 1)),
    workspace_case("workspace side under 1e-12", (0, 0), (1e-13, 1e-13)),
    workspace_case("workspace min not finite", (0, NAN), (10, 10), "workspace.min"),
    workspace_case("workspace max beyond 1e12", (0, 0), (2e12, 1e12), "workspace.max"),
    workspace_case("workspace min of three numbers", (0, 0, 0), (10, 10), "workspace.min"),
    workspace_case("workspace min a string", ("a", 0), (10, 10), "workspace.min"),
    robot_case("robot start not finite", "start", (1, INF)),
    robot_case("robot goal beyond 1e12", "goal", (1e13, 0)),
    robot_case("robot start of three numbers", "start", (1, 2, 3)),
    robot_case("robot start a string", "start", "here"),
    robot_case("robot radius negative", "radius", -5),
    robot_case("robot radius NaN", "radius", NAN),
    robot_case("robot radius a string", "radius", "big"),
    robot_case("robot radius a bool", "radius", True),
    robot_case("robot radius beyond 1e12", "radius", 2e12),
    robot_case("robot speed zero", "speed", 0),
    robot_case("robot speed infinite", "speed", INF),
    robot_case("robot dt negative", "dt", -0.1),
    robot_case("robot dt zero", "dt", 0),
    robot_case("robot static_margin negative", "static_margin", -1),
    obstacle_case("two points", "polygon", ((0, 0), (1, 1))),
    obstacle_case("three points, two distinct", "polygon", ((0, 0), (1, 1), (0, 0))),
    obstacle_case("one point repeated", "polygon", ((1, 1),) * 4),
    obstacle_case("collinear", "polygon", ((0, 0), (1, 1), (2, 2))),
    obstacle_case("collinear, back and forth", "polygon", ((1, 1), (2, 1), (3, 1), (2, 1))),
    obstacle_case("self-intersection", "polygon", ((0, 0), (2, 2), (2, 0), (0, 2))),
    obstacle_case("pinched self-intersection", "polygon",
                  ((0, 0), (4, 0), (4, 4), (2, -1), (0, 4))),
    obstacle_case("vertex not finite", "polygon[1]", ((0, 0), (2, NAN), (2, 0))),
    obstacle_case("vertex infinite", "polygon[2]", ((0, 0), (2, 2), (3, -INF))),
    obstacle_case("vertex beyond 1e12", "polygon[1]", ((0, 0), (2, 2e12), (2, 0))),
    obstacle_case("vertex of three numbers", "polygon[0]", ((0, 0, 0), (2, 2), (2, 0))),
    obstacle_case("vertex a string", "polygon[0]", (("a", 0), (2, 2), (2, 0))),
    obstacle_case("polygon not a list", "polygon", 5),
    obstacle_case("hole outside", "holes[0]", SQUARE, (((8, 8), (9, 8), (9, 9)),)),
    obstacle_case("hole crossing the shell", "holes[0]", SQUARE,
                  (((5, 5), (8, 5), (8, 8), (5, 8)),)),
    obstacle_case("holes overlapping", "holes", ((0, 0), (6, 0), (6, 6), (0, 6)),
                  (((1, 1), (4, 1), (4, 4), (1, 4)), ((2, 2), (5, 2), (5, 5), (2, 5)))),
    obstacle_case("hole of two points", "holes[0]", SQUARE, (((5, 5), (5.5, 5)),)),
    obstacle_case("hole of one point", "holes[0]", SQUARE, (((5, 5),) * 3,)),
    obstacle_case("hole vertex not finite", "holes[0][1]", SQUARE,
                  (((4.5, 4.5), (5, NAN), (5.5, 5.5)),)),
    obstacle_case("holes not a list of rings", "holes", SQUARE, 7),
    walker_case("person radius negative", "radius", "radius", -1.0, (0, 0), (1, 0)),
    walker_case("person radius NaN", "radius", "radius", NAN, (0, 0), (1, 0)),
    walker_case("person radius a string", "radius", "radius", "big", (0, 0), (1, 0)),
    walker_case("person start not finite", "positions[0]", "start", 1.0, (0, NAN), (1, 0)),
    walker_case("person start beyond 1e12", "positions[0]", "start", 1.0, (2e12, 0), (0, 0)),
    walker_case("person velocity beyond 1e12", "positions[1]", "velocity", 1.0, (0, 0),
                (2e12, 0)),
    moving_case("observed position not finite", "positions[1]", "observed[1]",
                {"radius": 1.0, "observed": [[0, 0], [NAN, 0]]}, 1.0, (-0.1, 0.0),
                ((0, 0), (NAN, 0)), form="observed"),
    moving_case("observed position of three numbers", "positions[0]", "observed[0]",
                {"radius": 1.0, "observed": [[0, 0, 0], [1, 0]]}, 1.0, (-0.1, 0.0),
                ((0, 0, 0), (1, 0)), form="observed"),
    track_case("track of one sample", "times", "track", ((0, 0, 0),)),
    track_case("track times equal", "times[1]", "track[1]", ((0, 0, 0), (0, 1, 0))),
    track_case("track times decreasing", "times[2]", "track[2]",
               ((0, 0, 0), (1, 1, 0), (0.5, 2, 0))),
    track_case("track time not finite", "times[1]", "track[1]", ((0, 0, 0), (NAN, 1, 0))),
    track_case("track time beyond 1e12", "times[1]", "track[1]", ((0, 0, 0), (2e12, 1, 0))),
    track_case("track time a string", "times[0]", "track[0]", (("t", 0, 0), (1, 1, 0))),
    track_case("track position not finite", "positions[1]", "track[1]",
               ((0, 0, 0), (1, 1, NAN))),
    track_case("track position beyond 1e12", "positions[0]", "track[0]",
               ((0, -2e12, 0), (1, 1, 0))),
    footprint_case("footprint of two points", ((0, 0), (1, 1))),
    footprint_case("footprint collinear", ((0, 0), (1, 1), (2, 2))),
    footprint_case("footprint self-intersecting", ((0, 0), (2, 2), (2, 0), (0, 2))),
    footprint_case("footprint vertex not finite", ((0, 0), (1, INF), (1, 0)), "polygon[1]"),
    Case("duplicate obstacle ids",
         lambda: Scenario(WS, ROBOT, (FINE, Obstacle("ok", SQUARE))),
         document(obstacles=[FINE_DOC, {"id": "ok", "polygon": lists(SQUARE)}]),
         "obstacles[1]", "obstacles[1]"),
    Case("duplicate default obstacle ids",
         lambda: Scenario(WS, ROBOT, (Obstacle("obstacle-2", SQUARE), FINE,
                                      Obstacle("obstacle-2", SQUARE))),
         document(obstacles=[{"id": "obstacle-2", "polygon": lists(SQUARE)}, FINE_DOC,
                             {"polygon": lists(SQUARE)}]),
         "obstacles[2]", "obstacles[2]"),
    Case("duplicate moving ids",
         lambda: Scenario(WS, ROBOT, (), (WALKER, WALKER)),
         document(moving=[WALKER_DOC, WALKER_DOC]), "moving[1]", "moving[1]"),
]


def refusal(build) -> ScenarioError:
    with pytest.raises(ScenarioError) as info:
        build()
    return info.value


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_code_and_document_refuse_with_the_same_problem(case):
    in_code = refusal(case.build)
    from_document = refusal(lambda: Scenario.from_dict(case.document))
    assert (in_code.where, in_code.problem) == (case.own, from_document.problem)
    assert from_document.where == case.located
    from_file = refusal(lambda: bitangent.loads(json.dumps(case.document), "case.json"))
    assert (from_file.where, from_file.problem) == (f"case.json: {case.located}",
                                                    in_code.problem)
    assert str(from_file) == f"case.json: {case.located}: {in_code.problem}"


def test_the_issues_own_example_is_refused():
    error = refusal(lambda: Scenario(Workspace((0, 0), (10, 10)),
                                     Robot((1, 1), (9, 9), radius=-5, speed=0),
                                     (Obstacle("bad", ((0, 0), (1, 1))),)))
    assert (error.where, error.problem) == (
        "robot.radius", "must be a finite non-negative number up to 1e+12, got -5.0")
    doc = document(robot={"start": [1, 1], "goal": [9, 9], "radius": -5, "speed": 0},
                   obstacles=[{"id": "bad", "polygon": [[0, 0], [1, 1]]}])
    assert refusal(lambda: Scenario.from_dict(doc)).problem == error.problem
    alone = refusal(lambda: Obstacle("bad", ((0, 0), (1, 1))))
    assert (alone.where, alone.problem) == ("obstacle 'bad'.polygon",
                                            "needs at least 3 distinct points, got 2")


def test_the_old_margin_name_is_located_under_its_own_name():
    in_code = refusal(lambda: Robot((1, 1), (9, 9), static_margin=-1))
    doc = document(robot={"start": [1, 1], "goal": [9, 9], "margin": -1})
    from_document = refusal(lambda: Scenario.from_dict(doc))
    assert from_document.problem == in_code.problem
    assert (in_code.where, from_document.where) == ("robot.static_margin", "robot.margin")


def test_too_many_vertices_are_counted_alike(monkeypatch):
    """Closing repeats do not count, and a person given by start and velocity is 2 samples,
    whether the scenario is built in code or read."""
    import bitangent.scenario.model

    monkeypatch.setattr(bitangent.scenario.model, "MAX_VERTICES", 10)
    closed = (*SQUARE, SQUARE[0])
    track = ((0.0, 0, 0), (1.0, 1, 0), (2.0, 2, 0))
    shifted = tuple((x + 3, y) for x, y in closed)
    in_code = refusal(lambda: Scenario(
        WS, ROBOT, (Obstacle("a", closed), Obstacle("b", shifted)),
        (WALKER, MovingObstacle("t", 1.0, tuple(r[0] for r in track),
                                tuple(r[1:] for r in track), False, form="track"))))
    doc = document(obstacles=[{"id": "a", "polygon": lists(closed)},
                              {"id": "b", "polygon": lists(shifted)}],
                   moving=[WALKER_DOC, {"id": "t", "radius": 1.0, "track": lists(track)}])
    from_document = refusal(lambda: Scenario.from_dict(doc))
    assert in_code.problem == from_document.problem
    assert in_code.problem.startswith("13 vertices and samples exceed the limit of 10")
    assert in_code.where == from_document.where == ""


@pytest.mark.parametrize("build, where", [
    (lambda: Scenario(WS, ROBOT, (), (MovingObstacle("p", 1.0, (0.0, 1.0), ((0, 0), (1, 0))),)),
     "moving[0] (id 'p').times[1]"),
    (lambda: Scenario(WS, ROBOT, (), (MovingObstacle("p", 1.0, (-1.0, 0.0), ((0, 0), (1, 0)),
                                                     form="observed"),)),
     "moving[0] (id 'p').times[0]"),
    (lambda: MovingObstacle("p", 1.0, (0.0, 0.1, 0.2), ((0, 0), (1, 0), (2, 0))),
     "moving obstacle 'p'.times"),
    (lambda: MovingObstacle("p", 1.0, (0.5, 0.6), ((0, 0), (1, 0))),
     "moving obstacle 'p'.times[0]"),
    (lambda: MovingObstacle("p", 1.0, (0.0, 0.1), ((0, 0), (1, 0)), extrapolate=False),
     "moving obstacle 'p'.extrapolate"),
    (lambda: MovingObstacle("p", 1.0, (0.0, 1.0), ((0, 0), (1, 0)), form="track"),
     "moving obstacle 'p'.extrapolate"),
    (lambda: MovingObstacle("p", 1.0, (0.0, 1.0), ((0, 0), (1, 0)), False, form="walk"),
     "moving obstacle 'p'.form"),
], ids=["velocity a second apart", "observed a second apart", "velocity of three samples",
        "velocity not from t = 0", "velocity not extrapolated", "track extrapolated",
        "unknown form"])
def test_a_motion_must_fit_the_form_it_is_written_in(build, where):
    """No document gives a 'velocity' person samples a second apart, or a track that goes on
    for ever: such a value would be written as a different motion, so it is refused."""
    assert refusal(build).where == where


# -- accepted values: normalised alike ---------------------------------------------------

def assert_plain(value) -> None:
    """Tuples of plain floats all the way down (no lists, ints or numpy scalars)."""
    if isinstance(value, tuple):
        for v in value:
            assert_plain(v)
    else:
        assert type(value) is float, f"{value!r} is a {type(value).__name__}"


def signed_area2(ring) -> float:
    return sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(ring, ring[1:] + ring[:1]))


CLOCKWISE_CLOSED = [[0, 0], [0, 6], [6, 6], [6, 0], [0, 0]]
HOLE_CLOCKWISE = [[2, 2], [2, 4], [4, 4], [4, 2]]


def test_rings_built_in_code_are_normalised_like_parsed_ones():
    built = Obstacle(3, CLOCKWISE_CLOSED, [HOLE_CLOCKWISE])
    parsed = Scenario.from_dict(document(obstacles=[
        {"id": 3, "polygon": CLOCKWISE_CLOSED, "holes": [HOLE_CLOCKWISE]}])).obstacles[0]
    assert built == parsed and built.id == "3"
    assert len(built.polygon) == 4 and built.polygon[0] != built.polygon[-1]
    assert signed_area2(built.polygon) > 0 and signed_area2(built.holes[0]) > 0
    assert_plain(built.polygon), assert_plain(built.holes)


def test_numpy_inputs_are_accepted_and_stored_as_floats():
    ws = Workspace(np.array([0, 0]), np.array([10.0, 10.0]))
    robot = Robot(np.array([1, 1]), np.array([9.0, 9.0]), radius=np.float64(0.5),
                  speed=np.int64(2), dt=np.float32(0.25), static_margin=np.int32(0))
    obstacle = Obstacle("a", np.array(CLOCKWISE_CLOSED), np.array([HOLE_CLOCKWISE]))
    person = MovingObstacle("p", np.float64(0.3), np.array([0.0, 0.25]),
                            np.array([[0, 0], [1, 0]]))
    shaped = MovingObstacle("q", 0.0, np.array([-0.25, 0.0]), np.array([[5, 5], [5, 6]]),
                            footprint=np.array([[0, 0], [1, 0], [0, 1]]), form="observed")
    for value in (ws.min, ws.max, robot.start, robot.goal, obstacle.polygon, obstacle.holes,
                  person.times, person.positions, shaped.footprint, shaped.offset):
        assert_plain(value)
    for number in (robot.radius, robot.speed, robot.dt, robot.static_margin, person.radius):
        assert type(number) is float
    s = Scenario(ws, robot, [obstacle], [person, shaped])
    assert isinstance(s.obstacles, tuple) and isinstance(s.moving, tuple)
    assert s == Scenario.from_dict(json.loads(json.dumps(s.to_dict())))


def code_built_scenario() -> Scenario:
    """Holes, a polygon footprint, and every form a moving obstacle can be written in."""
    robot = Robot((1, 1), (19, 9), radius=0.25, speed=0.5, dt=0.2, static_margin=0.05)
    ring = Obstacle("ring", ((8, 2), (14, 2), (14, 8), (8, 8)),
                    (((9, 3), (11, 3), (11, 5), (9, 5)), ((12, 6), (13, 6), (13, 7.5))))
    wall = Obstacle("wall", ((3, 0.5), (4, 0.5), (4, 6), (3, 6)))
    walker = MovingObstacle("walker", 0.3, (0.0, 0.2), ((0.2, 9.7), (0.9, 9.3)))
    seen = MovingObstacle("seen", 0.0, (-0.2, 0.0), ((16, 1), (16, 1.1)),
                          footprint=((0, 0), (0.5, 0), (0.5, 0.4), (0, 0.4)), form="observed")
    tracked = MovingObstacle("tracked", 0.4, (0.0, 1.5, 4.0), ((6, 1), (7, 2), (7, 5)),
                             extrapolate=False, form="track")
    return Scenario(Workspace((0, 0), (20, 10)), robot, (ring, wall), (walker, seen, tracked),
                    name="code built")


def test_a_code_built_scenario_survives_its_document():
    s = code_built_scenario()
    assert [m.to_dict().keys() - {"id"} for m in s.moving] == [
        {"radius", "start", "velocity"}, {"polygon", "observed"}, {"radius", "track"}]
    assert Scenario.from_dict(s.to_dict()) == s
    assert bitangent.loads(json.dumps(s.to_dict()), "s.json") == s
    assert s.moving[1].offset == pytest.approx((0.25, 0.2)) and s.moving[1].radius > 0


def test_a_velocity_given_in_code_reads_back_from_its_document():
    """Start + (end - start) need not be the end in floats: the value keeps what its
    document will read back, off by an ulp at most."""
    end = (0.9, 9.3)
    walker = MovingObstacle("w", 0.3, (0.0, 0.1), ((0.2, 9.7), end))
    assert walker.positions[1] != end and walker.positions[1] == pytest.approx(end, rel=1e-15)
    assert Scenario.from_dict(document(moving=[walker.to_dict()])).moving == (walker,)
    assert MovingObstacle("w", 0.3, walker.times, walker.positions) == walker
