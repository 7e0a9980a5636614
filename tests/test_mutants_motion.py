"""Tests that kill surviving mutants of motion (clearance, delay, schedule, wait) and run
(verify, simulation), found by benchmarks/mutation_stages.py (docs/testing.md).

Each states a property or a hand-worked value; where a result is judged, the oracle is the
tests' own (`judge`, shapely), not the code under test.
"""

import math

import numpy as np
import pytest

import bitangent
from bitangent import get_planner
from bitangent.run import execute
from bitangent.run.verify import static_clearance
from bitangent.testing import make_scenario, rect

from judge import exact_gap, walks_of_document

ROBOT = {"start": [0, 0], "goal": [20, 0], "radius": 1.0, "speed": 1.0, "dt": 0.5}
BOX = {"min": [-2, -10], "max": [22, 10]}


def _scene(**parts):
    return bitangent.Scenario.from_dict({"workspace": BOX, "robot": ROBOT, **parts})


# -- run.result: the one line a run is summed up in ----------------------------------------

def test_the_summary_line_of_a_crossing_says_the_hand_worked_figures():
    # the delay doctest's crossing: delay 3 steps (1.5 s); then the robot is at (t - 3, 0)
    # and the person at (10, t - 10), nearest at t = 11.5 steps (5.75 s), 1.5 * sqrt 2 apart
    person = {"id": "p", "radius": 1.0, "start": [10, -10], "velocity": [0, 1]}
    gap = 1.5 * math.sqrt(2) - 2
    line = bitangent.simulate(_scene(moving=[person]), policy="delay").summary()
    assert line == (f"pst + delay: arrived at step 23 (11.50 s), path 20, delay 1.5 s, "
                    f"min clearance to people {gap:.4g} (p at 5.75 s), no collision")


def test_the_summary_says_no_people_a_budget_that_ran_out_and_a_disc_note():
    assert bitangent.simulate(_scene()).summary() == (
        "pst + delay: arrived at step 20 (10.00 s), path 20, delay 0 s, no people, no collision")
    box = {"id": "b", "polygon": [[8, -2], [12, -2], [12, 2], [8, 2]]}
    cut = bitangent.simulate(_scene(obstacles=[box]), max_nodes=4, search="exhaustive")
    first, warning = cut.summary().split("\n")
    assert cut.path and first.startswith("pst + delay: arrived at step ")
    assert warning == "warning: " + cut.plan.info["reason"] and "node budget" in warning
    failed = bitangent.simulate(_scene(obstacles=[box]), max_nodes=1)
    assert failed.summary() == "pst + delay: budget_exhausted: " + failed.plan.info["reason"]
    square = {"id": "sq", "polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "start": [10, -9],
              "velocity": [0, 0]}
    # a polygon person is timed as its polygon: no note; as its enclosing disc, a note says so
    assert "\n" not in bitangent.simulate(_scene(moving=[square])).summary()
    lines = bitangent.simulate(_scene(moving=[square]), footprints="disc").summary().split("\n")
    assert len(lines) == 2 and lines[0].endswith("no collision")
    assert lines[1].startswith("note: moving obstacle 'sq' (radius 1.414): its polygon")


# -- run.simulation: the online run and a run verified against the truth ------------------

def test_an_online_run_is_the_exact_planner_replanning_and_records_only_when_asked():
    from bitangent.run import execute_online

    person = {"id": "p", "radius": 0.5, "start": [10, -10], "velocity": [0, 1]}
    scene = _scene(moving=[person])
    run = execute_online(scene)
    assert (run.planner, run.policy, run.status, run.predictions) == (
        "visibility", "replan", "arrived", ())
    assert run.rows() == execute_online(scene, "smooth").rows()  # the default predictor
    recorded = execute_online(scene, record_predictions=True)
    assert recorded.predictions and recorded.rows() == run.rows()


def test_a_run_timed_on_a_belief_keeps_its_timing_and_is_judged_on_the_truth():
    # believed: a person standing far off the path; truth: standing on it at x = 10
    believed = _scene(moving=[{"id": "p", "radius": 1.0, "start": [10, 8], "velocity": [0, 0]}])
    doc = {"workspace": BOX, "robot": ROBOT,
           "moving": [{"id": "p", "radius": 1.0, "start": [10, 0], "velocity": [0, 0]}]}
    truth = bitangent.Scenario.from_dict(doc)
    plan = get_planner("visibility").plan(believed)
    run = execute(believed, plan, "delay", truth=truth)
    assert run.delay_steps == 0 and run.arrival_step == 20  # the believed timing, kept
    rows = np.array(run.rows())
    gap, *_ = exact_gap(rows[:, 0], rows[:, 1:], walks_of_document(doc), 1.0)
    assert gap == pytest.approx(-2.0) and run.people_clearance == pytest.approx(gap)
    assert run.collided


# -- run.verify: how deep a path through an obstacle goes ----------------------------------

def test_the_depth_of_a_path_turning_deep_inside_is_found_to_within_its_sampling():
    # into the square [0, 100]^2 from below to its centre (depth 50), then right: the part
    # inside is 50 + 46.97 long and turns at 33/64 of it. 65 samples bound the error by half
    # their spacing times the depth's slope (1): 96.97 / 128
    inside = 50 * 64 / 33
    path = [(50.0, -1.0), (50.0, 50.0), (50.0 + inside - 50, 50.0)]
    scene = make_scenario([rect(0, 0, 100, 100)], start=path[0], goal=path[-1],
                          lo=(-10, -10), hi=(110, 110))
    gap, to = static_clearance(scene, path)
    assert to == "o0" and -50 <= gap <= -50 + inside / 128


# -- motion.wait: one layer of the breadth-first search ------------------------------------

@pytest.mark.parametrize("free, reached, steps", [
    ([True, True, True], [True, True, True, False], [0, 1, 2, -1]),  # wait, 1 or 2 cells on
    ([True, False, True], [True, True, False, False], [0, 1, -1, -1]),  # block 1 forbidden
    ([False, True, True], [False, False, False, False], [-1, -1, -1, -1]),  # nowhere to be
])
def test_a_layer_reaches_every_node_up_to_full_speed_over_free_blocks_only(free, reached, steps):
    from bitangent.motion.wait import _advance

    # from node 0 of 4 (3 blocks), at most 2 cells a layer; a node stays reachable by waiting
    # if either block it lies on is free
    new, step = _advance(np.array([True, False, False, False]), np.array(free), 2)
    assert new.tolist() == reached and step.tolist() == steps


# -- motion: a point robot, the coarsest wait grid ----------------------------------------

def test_a_point_robot_waits_until_the_crossing_is_a_radius_away():
    from bitangent.motion import Mover, plan_delay, plan_wait

    # the robot at (t - d, 0), the person (radius 1) at (10, t - 10): nearest |d| / sqrt 2
    # apart, so the least whole delay is 2; `wait` on the coarsest grid (one cell a layer)
    # is safe and never later
    person = Mover.linear("p", 1.0, p0=(10.0, -10.0), velocity=(0.0, 1.0))
    path = [(0.0, 0.0), (20.0, 0.0)]
    by_delay = plan_delay(path, speed=1.0, robot_radius=0.0, movers=[person])
    assert (by_delay.policy, by_delay.delay_steps, by_delay.arrival_step) == ("delay", 2, 22)
    assert by_delay.min_clearance == pytest.approx(math.sqrt(2) - 1)
    waited = plan_wait(path, 1.0, 0.0, [person], t_max=40, substeps=1, cells_per_substep=1)
    assert waited.policy == "wait" and waited.arrival_time <= by_delay.arrival_time
    rows = np.array(waited.to_rows(1.0))
    person_doc = {"robot": {"dt": 1.0}, "moving": [{"id": "p", "radius": 1.0,
                                                     "start": [10, -10], "velocity": [0, 1]}]}
    gap, *_ = exact_gap(rows[:, 0], rows[:, 1:], walks_of_document(person_doc), 0.0)
    assert gap >= -1e-9


def test_a_schedules_rows_default_to_steps_of_a_tenth_of_a_second():
    from bitangent.motion import Mover, plan_delay

    person = Mover.linear("p", 1.0, p0=(10.0, -10.0), velocity=(0.0, 1.0))
    r = plan_delay([(0.0, 0.0), (20.0, 0.0)], speed=1.0, robot_radius=1.0, movers=[person])
    rows = r.to_rows()
    assert rows[0] == [0.0, 0.0, 0.0] and rows[-1] == [2.3, 20.0, 0.0]  # arrival at step 23


def test_a_recorded_person_gone_before_the_robot_leaves_is_no_one_to_keep_clear_of():
    from bitangent.motion import Mover, Trajectory
    from bitangent.motion.clearance import clearance

    # recorded at steps 50 to 60 only: absent over the robot's run, [0, 10]
    late = Mover("p", 1.0, np.array([50.0, 60.0]), np.array([[5.0, 0.0], [5.0, 1.0]]), False)
    c = clearance(Trajectory.along([(0.0, 0.0), (10.0, 0.0)], speed=1.0), [late], 1.0)
    assert c.min_gap == math.inf and math.isnan(c.time) and c.mover_id is None
