"""The wavefront (`online.wavefront`): the space-time grid search the online robot uses when
every candidate path has to wait. Judged by a reachability search of the tests' own (a plain
breadth-first search over (step, cell) with Python sets, sharing no code), by the exact gap
of a driven run, and by what a user sees: a robot behind a slow walker in a corridor follows
rather than standing."""

import math

import numpy as np
import pytest

import bitangent
from bitangent.online.sightings import Predicted
from bitangent.online import chooser
from bitangent.online.wavefront import wavefront
from test_accel import arrives_within_the_limit
from test_crowds import SURPRISES, crossing_doc, judge_online, walker

DT, SPEED, RADIUS = 0.1, 1.2, 0.3


def people_at(rng, n):
    return Predicted(tuple(map(str, range(n))), np.zeros(n), rng.uniform(-2.5, 2.5, (n, 2)),
                     rng.uniform(-1.3, 1.3, (n, 2)), np.full(n, 0.25), np.full(n, 0.7),
                     cap=0.5)


def reachable_by_bfs(people, horizon, free, buffer):
    """{(i, j)} cells reachable at the horizon's end: cell (i, j) is at (i, j) * step / sqrt 2."""
    steps = round(horizon / DT)
    cell = SPEED * DT / math.sqrt(2)
    front = {(0, 0)}
    for k in range(1, steps + 1):
        t = k * DT
        nxt = set()
        for i, j in front:
            for a in (i - 1, i, i + 1):
                for b in (j - 1, j, j + 1):
                    x, y = a * cell, b * cell
                    if not free(x, y):
                        continue
                    ok = True
                    for p in range(len(people)):
                        cx = people.last_xy[p, 0] + t * people.velocity[p, 0]
                        cy = people.last_xy[p, 1] + t * people.velocity[p, 1]
                        r = people.radius[p] + people.growth[p] * min(t, people.cap)
                        if math.hypot(x - cx, y - cy) < RADIUS + buffer + r:
                            ok = False
                            break
                    if ok:
                        nxt.add((a, b))
        front = nxt
        if not front:
            return front
    return front


@pytest.mark.parametrize("seed", range(6))
def test_the_way_ends_in_the_best_cell_the_search_of_the_tests_reaches(seed):
    rng = np.random.default_rng(seed)
    people, goal = people_at(rng, 6), np.array([4.0, 1.0])
    wall = lambda x, y: not (0.6 < x < 0.9 and -1.0 < y < 2.0)  # noqa: E731  a thin wall
    free = lambda p: np.array([wall(x, y) for x, y in p])  # noqa: E731
    ctg = lambda p: np.hypot(*(goal - p).T)  # noqa: E731
    way = wavefront((0, 0), people, 0.0, DT, SPEED, RADIUS, 1.5, free, ctg, 0.1)
    cells = reachable_by_bfs(people, 1.5, wall, 0.1)
    if not cells:
        assert way is None
        return
    cell = SPEED * DT / math.sqrt(2)
    best = min(math.hypot(goal[0] - i * cell, goal[1] - j * cell) for i, j in cells)
    assert way is not None and way.cells.shape == (16, 2)
    assert way.score == pytest.approx(1.5 + best / SPEED)
    # the way itself: one king's move a step, every cell free and clear at its step
    moves = np.abs(np.diff(way.cells, axis=0)) / cell
    assert np.allclose(moves, np.round(moves)) and moves.max() <= 1 + 1e-9
    for k, (x, y) in enumerate(way.cells[1:], start=1):
        assert wall(x, y)
        c = people.last_xy + k * DT * people.velocity
        r = people.radius + people.growth * min(k * DT, 0.5)
        assert (np.hypot(*(c - [x, y]).T) >= RADIUS + 0.1 + r - 1e-9).all()


def test_no_way_when_the_robot_cannot_stay_clear():
    # a wall of people walking into the robot from every side
    angles = np.linspace(0, 2 * math.pi, 12, endpoint=False)
    ring = np.column_stack([np.cos(angles), np.sin(angles)])
    people = Predicted(tuple(map(str, range(12))), np.zeros(12), 1.2 * ring, -1.0 * ring,
                       np.full(12, 0.25), np.zeros(12))
    free = lambda p: np.ones(len(p), bool)  # noqa: E731
    assert wavefront((0, 0), people, 0.0, DT, SPEED, RADIUS, 2.0, free,
                     lambda p: np.hypot(*p.T)) is None


def stream_doc(dx: float = 0.0, dy: float = 0.0):
    """Fifteen people in single file crossing the robot's line 3 m ahead for about 12 s,
    the whole scene moved by (dx, dy)."""
    rows = sum((walker(i, 0, 30, (3.0 + dx, -2.0 - 0.8 * i + dy), (0.0, 1.0))
                for i in range(15)), [])
    rows += walker(99, 0, 30, (-3 + dx, 5 + dy), (0, 0))
    doc = crossing_doc("t,id,x,y\n" + "\n".join(rows), start=(dx, dy), goal=(6.0 + dx, dy))
    doc["workspace"] = {"min": [-4.0 + dx, -3.0 + dy], "max": [8.0 + dx, 3.0 + dy]}
    return doc


def test_before_a_stream_of_people_crossing_its_way_the_robot_waits_near_it_not_far_back():
    # fifteen people in single file crossing the robot's line 3 m ahead for about 12 s: every
    # candidate path waits; the wavefront walks up to the stream and waits there (without
    # it the robot stood 0.5 m from its start), judged clear by the tests' own exact gap
    doc = stream_doc()
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    assert result.status == "arrived"
    gap, wall_gap = judge_online(result, doc)
    assert gap >= 0 and wall_gap >= -1e-9
    assert result.plan.info["decisions"].get("wavefront", 0) > 10
    rows = np.array(result.rows())
    waiting = rows[(rows[:, 0] >= 3.0) & (rows[:, 0] <= 10.0)]
    assert (waiting[:, 1] >= 1.2).all() and (waiting[:, 1] <= 3.0 - 0.55).all()


def test_under_an_acceleration_limit_the_wavefront_leads_on_within_the_limit(monkeypatch):
    # a person ahead turns back towards the robot (test_accel's case): the limited robot
    # takes the wavefront's way on, as aims for the limit's look-ahead, keeping the limit
    # and clear by the tests' own exact gap, and arrives sooner than with the wavefront
    # finding nothing (as before 2026-12-24, when it was off under a limit): 9.2 s against
    # 10.2 s (8.8 s before the look-ahead's dodge, accel.DODGE)
    doc = crossing_doc("t,id,x,y\n" + "\n".join(SURPRISES["turns back"]) + "\n")
    doc["robot"]["max_accel"] = 1.0
    scenario, result = arrives_within_the_limit(doc, least_gap=0.0, least_wall_gap=-1e-9)
    assert sum(n for k, n in result.plan.info["decisions"].items()
               if k.startswith("wavefront")) >= 5
    monkeypatch.setattr(chooser.Chooser, "_way", lambda self, *args: None)
    without = bitangent.simulate(scenario, policy="replan")
    assert not any(k.startswith("wavefront") for k in without.plan.info["decisions"])
    assert result.arrival_time < without.arrival_time - 0.5


def test_far_from_the_origin_the_stream_is_driven_as_at_it():
    # the exact planner keeps a far map in a local frame; the wavefront's free-space test must
    # take the cells there too (at first it tested survey coordinates against the local
    # shapes, found no free cell, and the wavefront never ran)
    runs = []
    for dx, dy in ((0.0, 0.0), (5e5, 4.2e6)):
        result = bitangent.simulate(bitangent.Scenario.from_dict(stream_doc(dx, dy)),
                                    policy="replan")
        runs.append((np.array(result.rows()) - [0.0, dx, dy], result.plan.info["decisions"]))
    (near, near_how), (far, far_how) = runs
    assert far_how == near_how and near_how.get("wavefront", 0) > 10
    assert far.shape == near.shape and np.abs(far - near).max() <= 1e-6
