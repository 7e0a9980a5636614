"""The acceleration limit (`robot.max_accel`): a checked field of the robot, honoured by the
online policy (the recorded motion, differentiated here, never changes velocity by more than
a·dt a step, and still causes no collision), refused by the offline ones; and the braking
rule itself: a move is allowed only with room to brake to a stop clear of predicted people.

Data: the zara01 excerpts of tests/data (UCY, Lerner, Chrysanthou, Lischinski 2007)."""

import json
import math

import numpy as np
import pytest

import bitangent
from bitangent.errors import MotionError, ScenarioError
from bitangent.online import accel, chooser, replan
from bitangent.online.accel import AccelLimit, brake_clear, braking_distance, stopping_speed
from bitangent.online.gaps import step_allowed
from bitangent.online.sightings import Predicted
from bitangent.scenario.crowd import crowd_scenario_dict, read_recording, scene_walls
from test_crowds import DATA, OBSMAT, SURPRISES, WALLS, cli, crossing_doc, judge_online

A = 1.0  # m/s², the limit every benchmark is also run with

ROBOT = {"start": [1, 1], "goal": [9, 9]}
DOC = {"workspace": {"min": [0, 0], "max": [10, 10]}, "robot": ROBOT}


# -- the field ------------------------------------------------------------------------------

def test_max_accel_defaults_to_none_and_round_trips_through_a_document():
    assert bitangent.Scenario.from_dict(DOC).robot.max_accel is None
    assert "max_accel" not in bitangent.Scenario.from_dict(DOC).to_dict()["robot"]
    s = bitangent.Scenario.from_dict({**DOC, "robot": {**ROBOT, "max_accel": 1.5}})
    assert s.robot.max_accel == 1.5
    assert bitangent.Scenario.from_dict(json.loads(json.dumps(s.to_dict()))) == s


@pytest.mark.parametrize("bad, shown", [(0, "got 0.0"), (-1, "got -1.0"),
                                        (float("nan"), "got NaN"), (float("inf"), "Infinity"),
                                        ("fast", "got 'fast'"), (True, "got True")])
def test_a_bad_max_accel_is_refused_naming_the_field_and_value(bad, shown):
    with pytest.raises(ScenarioError, match=r"robot\.max_accel") as e:
        bitangent.Scenario.from_dict({**DOC, "robot": {**ROBOT, "max_accel": bad}})
    assert shown in str(e.value)


def test_offline_policies_refuse_a_limit_and_the_cli_exits_2(tmp_path, capsys):
    s = bitangent.Scenario.from_dict({**DOC, "robot": {**ROBOT, "max_accel": 1.0}})
    for policy in ("delay", "wait", "paper"):
        with pytest.raises(MotionError, match=rf"max_accel is 1.*{policy!r}.*'replan'"):
            bitangent.simulate(s, "visibility", policy)
    path = tmp_path / "s.json"
    path.write_text(json.dumps(s.to_dict()))
    code, out, err = cli("simulate", path, capsys=capsys)
    assert code == 2 and "max_accel" in err and "Traceback" not in err + out
    code, out, _ = cli("simulate", path, "--online", "--json", capsys=capsys)
    assert code == 0 and json.loads(out)["status"] == "arrived"


def test_simulate_max_accel_sets_the_limit_for_one_run(tmp_path, capsys):
    # a file without a limit: --max-accel gives it one for this run; the driven trajectory
    # (the JSON's own rows) changes velocity by at most a·dt a step, and without the flag
    # it does not keep to that; a bad value, or an offline policy, exits 2 naming it
    doc = next(crowd_runs())[1]
    path = tmp_path / "s.json"
    path.write_text(json.dumps(doc))

    def changes(*flags):
        code, out, err = cli("simulate", path, "--online", "--json", *flags, capsys=capsys)
        assert code == 0, err
        run = json.loads(out)
        assert run["status"] == "arrived" and run["crowd"]["caused_collisions"] == 0
        _, v = velocities(np.array(run["trajectory"]))
        return np.linalg.norm(np.diff(np.vstack([[0.0, 0.0], v]), axis=0), axis=1)
    assert changes("--max-accel", A).max() <= A * 0.1 + 1e-6
    assert changes().max() > 10 * A * 0.1
    code, _, err = cli("simulate", path, "--online", "--max-accel", 0, capsys=capsys)
    assert code == 2 and "--max-accel" in err and "'0'" in err
    code, _, err = cli("simulate", path, "--max-accel", A, capsys=capsys)
    assert code == 2 and "max_accel is 1" in err and "'replan'" in err


def test_import_crowd_writes_the_limit_and_refuses_a_bad_one(tmp_path, capsys):
    out = tmp_path / "s.json"
    args = ("import-crowd", OBSMAT, "--start", -6, 12, "--goal", 0.5, 12, "--t0", 2)
    assert cli(*args, "--max-accel", 1.0, "--out", out, capsys=capsys)[0] == 0
    assert bitangent.Scenario.from_dict(json.loads(out.read_text())).robot.max_accel == 1.0
    code, _, err = cli(*args, "--max-accel", 0, "--out", out, capsys=capsys)
    assert code == 2 and "--max-accel" in err


# -- the rule -------------------------------------------------------------------------------

def standing_at(x: float) -> Predicted:
    """One person standing at (x, 0), radius 0.25, predicted exactly (no growth)."""
    return Predicted(("p",), np.zeros(1), np.array([[x, 0.0]]), np.zeros((1, 2)),
                     np.array([0.25]), np.zeros(1))


def test_braking_distance_matches_summing_the_steps():
    for v in (0.0, 0.05, 0.1, 0.55, 1.2, 2.0):
        speeds, d = v, 0.0
        while speeds > 1e-12:
            d, speeds = d + 0.1 * speeds, speeds - A * 0.1
        assert braking_distance(v, A, 0.1) == pytest.approx(d, abs=1e-9)


def test_a_step_clear_by_itself_is_refused_without_room_to_brake():
    # at 1.2 m/s towards someone standing 1.25 m ahead: the step (0.12 m) is clear, but
    # braking takes 0.78 m and would end 0.08 m inside them; braking now (0.66 m) does not
    people, here, fast = standing_at(1.25), np.zeros(2), np.array([1.2, 0.0])
    assert step_allowed(here, [here + 0.1 * fast], people, 0.0, 0.1, 0.3).all()
    assert brake_clear(here, [fast], people, 0.0, 0.1, 0.3, A)[0] < 0
    assert brake_clear(here, [fast - [0.1, 0]], people, 0.0, 0.1, 0.3, A)[0] >= 0
    prepared = bitangent.get_planner("visibility").prepare(
        bitangent.Scenario.from_dict({"workspace": {"min": [-5, -5], "max": [5, 5]},
                                      "robot": {"start": [0, 0], "goal": [4, 0]}}))
    limit = AccelLimit(prepared, (4.0, 0.0), 1.2, A, 0.1, 0.3)
    limit.velocity = fast
    xy, arrived, how = limit.step(here, here + 0.12 * np.array([1, 0]), people, 0.0)
    # not the plan's step: one that slows (and may turn), within a·dt, with room to brake
    v = xy / 0.1
    assert how in ("braked", "evaded") and not arrived
    assert np.hypot(*(v - fast)) <= A * 0.1 + 1e-9 and v[0] < 1.2
    assert brake_clear(here, [v], people, 0.0, 0.1, 0.3, A)[0] >= 0


def test_the_look_ahead_reads_its_horizon_when_it_runs(monkeypatch):
    # ROLLOUT is a module constant like the look-ahead's others, and setting it takes effect
    # (a default argument would have kept the value of import time): from rest towards +x
    # at the limit, the way's knots are one a step, and it covers the distance the test
    # sums itself
    prepared = bitangent.get_planner("visibility").prepare(
        bitangent.Scenario.from_dict({"workspace": {"min": [-5, -5], "max": [5, 5]},
                                      "robot": {"start": [0, 0], "goal": [4, 0]}}))
    limit = AccelLimit(prepared, (4.0, 0.0), 1.2, A, 0.1, 0.3)
    for seconds in (0.5, 2.0):
        monkeypatch.setattr(accel, "ROLLOUT", seconds)
        way = limit._rollouts(np.zeros(2), np.array([[1.2, 0.0]]))[0]
        steps = round(seconds / 0.1)
        speeds = np.minimum(A * 0.1 * np.arange(1, steps + 1), 1.2)
        assert len(way) == steps + 1
        assert way[-1] == pytest.approx([0.1 * speeds.sum(), 0.0], abs=1e-12)


def test_a_robot_slow_to_move_starts_out_of_the_way_of_someone_walking_at_it():
    # standing, no plan (evading): a person walks straight at the robot, predicted exactly.
    # Standing is always allowed, and one step then braking moves it a centimetre either
    # way, so only looking further ahead (_evade's rollouts) gets it out of the way in time
    prepared = bitangent.get_planner("visibility").prepare(bitangent.Scenario.from_dict(
        {"workspace": {"min": [-5, -5], "max": [9, 5]}, "robot": {"start": [0, 0],
                                                                  "goal": [8, 0]}}))
    for start, speed in ((2.0, 1.3), (3.0, 1.3), (4.0, 1.5)):
        limit = AccelLimit(prepared, (8.0, 0.0), 1.2, A, 0.1, 0.3)
        here, v, worst = np.zeros(2), np.zeros(2), np.inf
        for k in range(40):
            now = 0.1 * k
            person = np.array([start - speed * now, 0.05])
            people = Predicted(("p",), np.array([now]), person[None],
                               np.array([[-speed, 0.0]]), np.array([0.25]), np.zeros(1))
            xy, _, _ = limit.step(here, here, people, now, evading=True)
            assert np.hypot(*((xy - here) / 0.1 - v)) <= A * 0.1 + 1e-9  # within the limit
            # both move linearly over the step: the least distance on it, sampled finely
            s = np.linspace(0, 1, 101)[:, None]
            rel = (here - person) + s * ((xy - here) - [-0.1 * speed, 0.0])
            worst = min(worst, np.linalg.norm(rel, axis=1).min() - 0.55)
            here, v = xy, (xy - here) / 0.1
        assert worst >= -1e-6, (start, speed, worst)



def test_braking_away_from_someone_close_behind_is_allowed_and_towards_them_is_not():
    # someone 0.5 m behind, inside the robot's reach: every piece of braking forwards
    # overlaps their growing disc, but the robot moves away from every centre they may
    # have, so it cannot move into them (caused); braking backwards would
    people = Predicted(("p",), np.zeros(1), np.array([[-0.5, 0.0]]), np.zeros((1, 2)),
                       np.array([0.25]), np.array([0.2]))
    here, forward = np.zeros(2), np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 1.0]])
    strict = brake_clear(here, forward, people, 0.0, 0.1, 0.3, A)
    relaxed = brake_clear(here, forward, people, 0.0, 0.1, 0.3, A, away=True)
    assert (strict < 0).all()
    assert relaxed[0] == np.inf and relaxed[1] < 0 and relaxed[2] < 0  # sideways: not away
    # the person's doubt (0.2 m/s of growth) is what "away" must clear: a person whose
    # possible centres reach past the robot's heading is not left behind
    doubtful = Predicted(("p",), np.full(1, -5.0), np.array([[-0.5, 0.0]]), np.zeros((1, 2)),
                         np.array([0.25]), np.array([0.2]))  # seen 5 s ago: 1 m of doubt
    assert brake_clear(here, forward[:1], doubtful, 0.0, 0.1, 0.3, A, away=True)[0] < 0

# -- the recorded motion ----------------------------------------------------------------------

def velocities(rows: np.ndarray):
    """(piece durations, piece velocities) of a run's knots (t, x, y), repeats dropped."""
    rows = rows[np.append(True, np.diff(rows[:, 0]) > 1e-12)]
    dt = np.diff(rows[:, 0])
    return dt, np.diff(rows[:, 1:], axis=0) / dt[:, None]


def crowd_runs():
    rec = read_recording(OBSMAT)
    yield "zara01", crowd_scenario_dict(rec, (-6, 12), (0.5, 12), 1.0, walls=scene_walls(WALLS))
    yield "zara01 later", crowd_scenario_dict(rec, (0.5, 12), (-6, 11), 4.0, walls=[])
    for case, rows in SURPRISES.items():
        walls = [(0.0, 0.6, 0.0, 3.0)] if case == "appears" else []
        yield case, crossing_doc("t,id,x,y\n" + "\n".join(rows) + "\n", walls=walls)


def arrives_within_the_limit(doc, least_gap: float = -1e-6, least_wall_gap: float = -1e-6):
    """Run the document's limited robot online and check that it arrives within the limit
    (from rest, each piece one step at most, its velocity within a·dt of the last and
    within top speed), causing no collision and keeping the tests' own exact gaps to people
    and walls above the floors given; (the scenario, for a rerun, and the result)."""
    scenario = bitangent.Scenario.from_dict(doc)
    result = bitangent.simulate(scenario, policy="replan")
    assert result.status == "arrived"
    durations, v = velocities(np.array(result.rows()))
    assert (durations <= 0.1 + 1e-9).all()
    change = np.linalg.norm(np.diff(np.vstack([[0.0, 0.0], v]), axis=0), axis=1)
    assert (change <= A * 0.1 + 1e-6).all(), change.max()
    assert np.linalg.norm(v, axis=1).max() <= 1.2 + 1e-6
    gap, wall_gap = judge_online(result, doc)
    assert result.crowd["caused_collisions"] == 0
    assert gap >= least_gap and wall_gap >= least_wall_gap
    return scenario, result


@pytest.mark.parametrize("name, doc", list(crowd_runs()), ids=lambda v: str(v)[:12])
def test_the_recorded_motion_keeps_the_limit_and_causes_no_collision(name, doc):
    doc["robot"]["max_accel"] = A
    arrives_within_the_limit(doc)


def test_without_the_limit_the_same_run_changes_speed_at_once():
    """The check above can fail: the unlimited robot goes from standing to (nearly) full
    speed in one step somewhere in the run."""
    name, doc = next(crowd_runs())
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    durations, v = velocities(np.array(result.rows()))
    change = np.linalg.norm(np.diff(np.vstack([[0.0, 0.0], v]), axis=0), axis=1)
    assert change.max() > 10 * A * 0.1


def test_with_the_limit_the_motion_up_to_t_ignores_the_recording_after_t():
    rec = read_recording(OBSMAT)

    def driven(rows):
        doc = crowd_scenario_dict(type(rec)(rows), (-6, 12), (0.5, 12), 1.0, duration=10.0,
                                  walls=[], max_accel=A)
        return np.array(bitangent.simulate(bitangent.Scenario.from_dict(doc),
                                           policy="replan").rows())

    whole, cut = driven(rec.rows), 4.0
    altered = rec.rows.copy()
    later = altered[:, 0] > 1.0 + cut + 1e-9
    # after T everyone jumps onto the robot's line just ahead of it: seen only after T
    ahead = whole[np.searchsorted(whole[:, 0], cut), 1] + 0.8
    altered[later, 2:4] = np.column_stack([ahead + 0.3 * altered[later, 1],
                                           np.full(later.sum(), 12.0)])
    changed = driven(altered)
    upto = lambda k: k[k[:, 0] <= cut + 1e-9]  # noqa: E731
    assert np.array_equal(upto(changed), upto(whole))
    assert not np.array_equal(changed, whole)


@pytest.mark.parametrize("distance", [0.0, 0.05, 0.72, 3.0])
def test_the_stopping_speed_stops_within_the_distance(distance):
    # slowing by accel * dt a step, each step moving at its new speed: the distance covered
    # from the stopping speed is the distance given, to within a step's change (exact when
    # the speed is a whole number of changes; an independent sum)
    accel, dt = 1.0, 0.1
    v, covered = stopping_speed(distance, accel, dt), 0.0
    while v > 1e-12:
        covered += v * dt
        v = max(0.0, v - accel * dt)
    assert abs(covered - distance) <= accel * dt * dt + 1e-12


def full_discs_as_before(monkeypatch):
    """The counterfactual runs below as they ran before the cornered rule, the detours' 1 s
    discs and `CLEAR_WAY_FIRST`: braking checked against the full discs, detours round them,
    and a step that can brake clear ranked first (each of these saves some of the runs by
    itself)."""
    monkeypatch.setattr(accel, "CORNERED_CAP", math.inf)
    monkeypatch.setattr(chooser, "DETOUR_CAP", math.inf)
    monkeypatch.setattr(accel, "CLEAR_WAY_FIRST", False)


def test_waiting_to_leave_a_limited_robot_moves_aside_before_it_is_walked_into(monkeypatch):
    # the tests' zara01 excerpt, from (-1.33, 13.45) to (-4.66, 5.75) with 1.0 m/s²: the plan
    # waits while people pass; the limit's look-ahead makes those steps (since 2026-12-24),
    # and the run is clear by the tests' own exact gap, within the limit. Following the
    # waiting plan instead (standing where it stood) it is walked into, as before (with
    # braking checked against the full discs and detours round them, as then: the cornered
    # rule saves it too)
    doc = crowd_scenario_dict(read_recording(OBSMAT), (-1.33, 13.45), (-4.66, 5.75), 0.04,
                              walls=scene_walls(WALLS), max_accel=A)
    scenario, _ = arrives_within_the_limit(doc, least_gap=0.0, least_wall_gap=-1e-9)
    full_discs_as_before(monkeypatch)
    monkeypatch.setattr(replan, "_look_ahead_decides",
                        lambda plan, now: plan is None or not plan.to_goal)
    before = bitangent.simulate(scenario, policy="replan")
    assert judge_online(before, doc)[0] < 0 and before.crowd["suffered_collisions"] > 0


def test_a_limited_robot_does_not_wait_where_someone_will_walk_in_two_seconds(monkeypatch):
    # tests/data/zara01_dodge.obsmat.txt (9 people, 15 s of zara01 from frame 3171), from
    # (-1.669, 16.119) to (-2.351, 7.464) at t0 128.824 with 1.0 m/s². The look-ahead breaks
    # ties between ways clear for 1.5 s by where each would leave the robot standing (its
    # dodge: the same turn for 1 s, then braking, judged over 3 s), so the run is clear by
    # the tests' own exact gap and within the limit. Without the dodge (and with braking
    # checked against the full discs and detours round them, as then) it stands in
    # someone's way and is walked into
    rec = read_recording(DATA / "zara01_dodge.obsmat.txt")
    doc = crowd_scenario_dict(rec, (-1.669, 16.119), (-2.351, 7.464), 128.824,
                              walls=scene_walls(WALLS), max_accel=A)
    scenario, _ = arrives_within_the_limit(doc, least_gap=0.0, least_wall_gap=-1e-9)
    monkeypatch.setattr(accel, "DODGE", 0.0)
    full_discs_as_before(monkeypatch)
    before = bitangent.simulate(scenario, policy="replan")
    assert judge_online(before, doc)[0] < 0 and before.crowd["suffered_collisions"] > 0


def test_a_cornered_limited_robot_moves_though_braking_may_meet_a_full_disc(monkeypatch):
    # tests/data/zara01_cornered.obsmat.txt (4 people, 16 s of zara01 from frame 2021), from
    # (0.274, 11.982) to (-3.637, 6.006) at t0 82.685 with 1.0 m/s². When stopping would be
    # walked into, a step need only brake clear of discs grown for 0.25 s at most
    # (`CORNERED_CAP`), so the robot moves out of the way: clear by the tests' own exact gap
    # and within the limit. Braking checked against the full discs (and detours round them,
    # as then), every move near these people is refused; it stops where it is and is walked
    # into
    rec = read_recording(DATA / "zara01_cornered.obsmat.txt")
    doc = crowd_scenario_dict(rec, (0.274, 11.982), (-3.637, 6.006), 82.685,
                              walls=scene_walls(WALLS), max_accel=A)
    scenario, _ = arrives_within_the_limit(doc, least_gap=0.0, least_wall_gap=-1e-9)
    full_discs_as_before(monkeypatch)
    before = bitangent.simulate(scenario, policy="replan")
    assert judge_online(before, doc)[0] < 0 and before.crowd["suffered_collisions"] > 0
    assert before.crowd["caused_collisions"] == 0


def test_a_limited_robot_fleeing_a_faster_walker_keeps_going_rather_than_braking(monkeypatch):
    # tests/data/zara01_clear_way.obsmat.txt (8 people, 16.4 s of zara01 from frame 2671),
    # from (-2.491, 7.512) to (-0.956, 16.892) at t0 108.547 with 1.0 m/s²: ped-39 walks at
    # the robot at 1.4 m/s. A way that keeps clear over the look-ahead now ranks above a
    # step that can brake clear (`CLEAR_WAY_FIRST`), so the run is clear by the tests' own
    # exact gap and within the limit. Ranked the other way round, as before, the robot,
    # fleeing at 0.9 m/s, slows to keep room to stop and is caught from behind: braking
    # clear checks the stop, not standing after it
    rec = read_recording(DATA / "zara01_clear_way.obsmat.txt")
    doc = crowd_scenario_dict(rec, (-2.491, 7.512), (-0.956, 16.892), 108.547,
                              walls=scene_walls(WALLS), max_accel=A)
    scenario, _ = arrives_within_the_limit(doc, least_gap=0.0, least_wall_gap=-1e-9)
    monkeypatch.setattr(accel, "CLEAR_WAY_FIRST", False)
    before = bitangent.simulate(scenario, policy="replan")
    assert judge_online(before, doc)[0] < 0
    assert before.crowd["suffered_from"] == ["ped-39"] and before.crowd["caused_collisions"] == 0


def test_a_limited_robot_enters_a_corridor_exactly_its_width():
    # walls 0.6 m apart for a 0.3 m robot: the exact planner's path is the centre line, and
    # the robot came to it at a slant, its step aimed past the corner onto it refused (it
    # would graze the far wall), and it stood at the mouth for 70 s in an empty scene
    walker = [[0.4 * k, 9 - 0.5 * k, 2] for k in range(13)]  # gone at 4.8 s
    doc = {"workspace": {"min": [0, 0], "max": [10, 4]},
           "robot": {"start": [1, 2], "goal": [9, 2], "radius": 0.3, "max_speed": 1.0,
                     "max_accel": A},
           "obstacles": [{"id": "low", "polygon": [[4, 0], [6, 0], [6, 1.7], [4, 1.7]]},
                         {"id": "high", "polygon": [[4, 2.3], [6, 2.3], [6, 4], [4, 4]]}],
           "moving": [{"id": "p", "radius": 0.25, "track": walker}]}
    _, result = arrives_within_the_limit(doc)
    assert result.arrival_time < 30
