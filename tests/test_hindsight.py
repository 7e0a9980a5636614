"""benchmarks/hindsight.py, the crowd benchmark's bound: its ways, found knowing the recording
ahead, keep clear of every person and wall by the tests' own exact gap (judge.py), keep the
robot's speed and acceleration limits, and arrive as soon as a straight drive where nobody
is in the way; its proof that no robot starting at rest can avoid someone holds against the
best escape there is."""

import math
import sys
from pathlib import Path

import numpy as np
import pytest

import bitangent
from judge import exact_gap, static_gap, walks_of_document
from test_crowds import crossing_doc, walker

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
import hindsight  # noqa: E402
import hindsight_limited  # noqa: E402

FAR = walker(9, 0, 45, (9, 9), (0, 0))  # someone standing far away (a recording needs one)
WALL = [[-0.5, 0.6], [0.5, 0.6], [0.5, 0.7], [-0.5, 0.7]]  # beside the straight line


def scene(rows, accel=None, walls=()):
    doc = crossing_doc("t,id,x,y\n" + "\n".join(rows) + "\n")
    doc["obstacles"] = [{"id": f"wall-{i}", "polygon": w} for i, w in enumerate(walls)]
    doc["robot"]["max_accel"] = accel
    return doc, bitangent.Scenario.from_dict(doc)


def way(accel, doc, scenario):
    traj, arrived = (hindsight.unlimited if accel is None else hindsight.limited)(scenario)
    t = traj.times * scenario.robot.dt
    return arrived, t, traj.positions


# People in the way: one crossing the line when the robot would be there, one walking along
# it towards the robot, one walking through the goal about when it would arrive (a limited
# way that skipped checking its last approach to the goal ran into them).
CROWD = (walker(1, 0, 12, (0, -4), (0, 1.0)) + walker(2, 0, 12, (6, 0.1), (-0.9, 0))
         + walker(3, 0, 14, (4, -9.0), (0, 1.0)) + FAR)


@pytest.mark.parametrize("accel", [None, 1.0])
def test_a_way_with_hindsight_is_clear_by_the_tests_own_gap_and_within_the_limits(accel):
    doc, scenario = scene(CROWD, accel, walls=[WALL])
    arrived, t, xy = way(accel, doc, scenario)
    robot = scenario.robot
    assert arrived and np.allclose(xy[0], robot.start) and np.allclose(xy[-1], robot.goal)
    gap, _, who = exact_gap(t, xy, walks_of_document(doc), robot.radius)
    wall_gap, enters = static_gap(xy, doc)
    assert gap >= 0 and wall_gap >= -1e-9 and not enters, (gap, who, wall_gap)
    velocity = np.diff(xy, axis=0) / np.diff(t)[:, None]
    assert np.linalg.norm(velocity, axis=1).max() <= robot.max_speed * (1 + 1e-9)
    if accel is not None:  # every step within a·dt of the last, from rest; then the approach
        changes = np.diff(np.vstack([[0.0, 0.0], velocity[:-1]]), axis=0)
        assert np.linalg.norm(changes, axis=1).max() <= accel * robot.dt * (1 + 1e-9)
        assert np.hypot(*velocity[-1]) <= hindsight_limited.ARRIVE_SPEED * (1 + 1e-9)
        assert np.hypot(*(xy[-1] - xy[-2])) <= hindsight_limited.ARRIVE + 1e-9


def test_with_nobody_in_the_way_it_arrives_as_soon_as_a_straight_drive():
    doc, scenario = scene(FAR)
    arrived, t, xy = way(None, doc, scenario)
    least = 8.0 / scenario.robot.max_speed  # start and goal are 8 m apart
    assert arrived and least - 1e-9 <= t[-1] <= least + scenario.robot.dt


def test_it_waits_or_goes_round_rather_than_through_someone_standing_on_the_line():
    doc, scenario = scene(walker(1, 0, 20, (0, 0), (0, 0)) + FAR)
    arrived, t, xy = way(None, doc, scenario)
    gap, _, _ = exact_gap(t, xy, walks_of_document(doc), scenario.robot.radius)
    assert arrived and gap >= 0 and np.abs(xy[:, 1]).max() >= 0.55 - 1e-9


def escapes(robot, doc, headings=16):
    """The tests' own escapes from rest: standing, and speeding up at the limit each step
    in each of `headings` directions; the exact gap of each over 3 s (a check, not a proof:
    `trapped` and `relaxed` prove that no way exists, these only fail to find one)."""
    walks, out = walks_of_document(doc), []
    speeds = np.minimum(robot.max_accel * robot.dt * np.arange(1, 31), robot.max_speed)
    for angle in np.arange(headings) * 2 * math.pi / headings:
        heading = np.array([math.cos(angle), math.sin(angle)])
        xy = robot.start + np.concatenate([[0.0], np.cumsum(speeds * robot.dt)])[:, None] * heading
        out.append(exact_gap(robot.dt * np.arange(len(xy)), xy, walks, robot.radius)[0])
    still = np.array([robot.start, robot.start], float)
    out.append(exact_gap(np.array([0.0, 3.0]), still, walks, robot.radius)[0])
    return np.array(out)


def test_trapped_names_a_person_walking_onto_the_start_and_the_best_escape_still_collides():
    # at the start's left, 0.85 m from its centre, walking at it at 1.5 m/s
    doc, scenario = scene(walker(1, 0, 8, (-4.85, 0), (1.5, 0)) + FAR, accel=1.0)
    assert hindsight.trapped(scenario.with_robot(max_accel=None)) is None
    who, when = hindsight.trapped(scenario)
    assert who == "ped-1" and 0 < when < 1
    assert (escapes(scenario.robot, doc) < 0).all()  # the tests' own escapes


def test_relaxed_proves_two_people_closing_from_both_sides_leave_no_way_out():
    # each would pass 0.3 m beside the start, one on each side, 0.9 s from now: neither
    # alone covers all the robot can reach (`trapped` finds nothing), together they do
    pair = walker(1, 0, 8, (-5.35, 0.3), (1.5, 0)) + walker(2, 0, 8, (-2.65, -0.3), (-1.5, 0))
    doc, scenario = scene(pair + FAR, accel=1.0)
    assert hindsight.trapped(scenario) is None
    assert not hindsight.relaxed(scenario)
    assert (escapes(scenario.robot, doc) < 0).all()
    # one of them alone leaves a way out, and so does having no limit
    doc, alone = scene(walker(1, 0, 8, (-5.35, 0.3), (1.5, 0)) + FAR, accel=1.0)
    assert hindsight.relaxed(alone) and (escapes(alone.robot, doc) >= 0).any()
    assert hindsight.relaxed(scenario.with_robot(max_accel=None))


def test_the_summary_counts_a_clean_run_from_either_csv_and_the_proofs(tmp_path, capsys):
    head = ("scene,t0,method,max_accel,arrived,time_to_goal,caused_collisions,"
            "suffered_collisions,min_static_clearance,trapped_by,possible\n")
    bound = tmp_path / "hindsight.csv"
    bound.write_text(head + "a,1.0,hindsight,1.0,True,9.0,0,0,0.1,,True\n"  # clean
                     "a,2.0,hindsight,1.0,False,,0,0,0.1,ped-4,False\n"  # proved: none
                     "a,3.0,hindsight,1.0,False,,0,0,0.1,,True\n"  # the beam found none
                     "a,4.0,hindsight,1.0,True,8.0,0,1,0.1,,True\n")  # found, walked into
    runs = tmp_path / "crowds.csv"
    runs.write_text(head + "a,3.0,online-smooth,1.0,True,12.0,0,0,0.0,,\n"
                    "a,1.0,online-smooth,1.0,True,18.0,0,0,-0.01,,\n"  # hit a wall
                    "a,2.0,online-smooth,1.0,True,7.0,0,1,0.1,,\n")
    assert hindsight.main(["--from", str(bound), "--against", str(runs)]) == 0
    out = capsys.readouterr().out
    assert "hindsight: clean 1 / 4; no clean run possible (proved) 1, of them trapped at " \
           "the start 1; time to goal median 9.00 s" in out
    assert "online-smooth failed 2: no clean run possible 1, a clean way with hindsight 1" in out
    assert "a clean run exists in 2 of 4 (hindsight's 1, 1 more run clean by a method of " \
           "the CSV); none in 1; undecided 1" in out
