"""The online robot among people who do not react: it steps out of the way of someone walking
straight at it (standing is not safe then), its plans look far ahead with capped discs while
every step it takes keeps clear of the full predicted disc, and it is judged by the tests' own
exact gap."""

import numpy as np
import pytest

import bitangent
from bitangent.online import PREDICTORS, Sighting, predict_people
from bitangent.online.gaps import step_allowed
from bitangent.run import execute_online
from test_crowds import crossing_doc, on_steps, run_and_judge, walker


def stream(n, spacing=1.0, speed=1.2, y=0.0):
    """A single file of n people walking head-on along y from x = 3, `spacing` apart: no gap
    the robot could pass through, and they do not give way."""
    rows = []
    for i in range(n):
        rows += walker(i, 0, 14, (3 + i * spacing, y), (-speed, 0))
    return rows


ROOM = walker(98, 0, 14, (9, 9), (0, 0)) + walker(99, 0, 14, (-9, -9), (0, 0))  # far away
HEAD_ON = {
    # two people abreast, 1 m apart, walking at a robot standing between their lines
    "abreast": walker(1, 0, 14, (3, 0.5), (-1.0, 0)) + walker(2, 0, 14, (3, -0.5), (-1.0, 0)),
    # a group of six, three abreast, two deep
    "group": sum([walker(i, 0, 14, (3 + 0.9 * (i // 3), -0.9 + 0.9 * (i % 3)), (-1.1, 0))
                  for i in range(6)], []),
}


@pytest.mark.parametrize("case", HEAD_ON)
@pytest.mark.parametrize("predictor", sorted(PREDICTORS))
def test_a_robot_in_the_way_of_people_walking_at_it_steps_aside_and_is_not_hit(case, predictor):
    # standing still would be walked into; the robot has room to step out of the way (the
    # first version stood between the two lines, every move tied at the shared start, and
    # was walked into by two people in both cases)
    doc = crossing_doc("t,id,x,y\n" + "\n".join(HEAD_ON[case] + ROOM) + "\n",
                       start=(0.0, 0.0), goal=(5.0, 0.0))
    result, gap, _ = run_and_judge(doc, predictor)
    assert result.status == "arrived"
    assert result.crowd["caused_collisions"] == 0 and result.crowd["suffered_collisions"] == 0
    assert gap >= -1e-6  # the tests' own judge agrees
    assert result.crowd["time_to_goal"] < 12.0  # it went round them, not waited for them to go


def test_every_step_of_a_run_keeps_clear_of_the_full_predicted_discs():
    # plans are checked against capped discs; the step the robot takes must still be allowed
    # by the full ones (`step_allowed`), at every step of a crowded run
    doc = crossing_doc("t,id,x,y\n" + "\n".join(stream(4, y=0.4) + walker(9, 0, 14, (1.0, -3), (0, 1.0))) + "\n",
                       start=(0.0, 0.0), goal=(4.0, 0.0))
    scenario = bitangent.Scenario.from_dict(doc)
    result = execute_online(scenario, record_predictions=True)
    rows = np.array(result.rows())
    knots = {round(t / scenario.robot.dt): xy
             for t, *xy in rows[on_steps(rows[:, 0], scenario.robot.dt)]}  # not corners
    steps = 0
    for k, people in enumerate(result.predictions):
        if k + 1 in knots and len(people):
            here, there = np.asarray(knots[k]), np.asarray(knots[k + 1])
            assert step_allowed(here, there[None], people, k * 0.1, 0.1, 0.3)[0]
            steps += not np.allclose(here, there)
    assert steps > 20  # it moved among them, so the check above tested something


def test_a_capped_disc_stops_growing_and_the_full_one_does_not():
    s = Sighting("p", 0.25, np.array([0.0, 0.4]), np.array([[0.0, 0.0], [0.4, 0.0]]))
    people = predict_people([s], 0.4, PREDICTORS["last2"])
    t = np.array([[0.4, 1.4, 3.4]])
    full, capped = people.radii(t)[0], people.capped(1.0).radii(t)[0]
    sigma = PREDICTORS["last2"].sigma
    assert full.tolist() == pytest.approx([0.25, 0.25 + sigma, 0.25 + 3 * sigma])
    assert capped.tolist() == pytest.approx([0.25, 0.25 + sigma, 0.25 + sigma])
    assert people.capped(1.0).centres(t).tolist() == people.centres(t).tolist()


@pytest.mark.parametrize("extra, kept", [(0.3, True), (3.0, False)])
def test_a_clear_plan_is_kept_unless_a_new_one_arrives_switch_seconds_sooner(extra, kept):
    # the robot follows a plan that still keeps clear; a new plan replaces it only when it
    # arrives more than SWITCH (0.5 s) sooner (the first version kept any clear plan, so a
    # long detour once chosen was driven to its end)
    from bitangent.online.chooser import SWITCH, Chooser, Plan
    from bitangent.online.wavefront import static_test
    doc = {"workspace": {"min": [-10, -10], "max": [10, 10]},
           "robot": {"start": [0, 0], "goal": [8, 0]}}
    scenario = bitangent.Scenario.from_dict(doc)
    prepared = bitangent.get_planner("visibility").prepare(scenario)
    choose = Chooser(prepared, np.array([8.0, 0.0]), 1.2, 0.3, 0.1, 3.0,
                      PREDICTORS["smooth"], 0.0, static_test(prepared))
    # a detour whose extra length is `extra` seconds at 1.2 m/s
    half = np.hypot(4.0, 0.0)
    side = np.sqrt(((2 * half + 1.2 * extra) / 2) ** 2 - half ** 2)
    detour = Plan(np.array([[0, 0], [4, side], [8, 0]], float), 0.0, 1.2)
    assert (SWITCH > extra) == kept
    plan, how = choose([], 0.0, np.zeros(2), detour)
    assert (how == "kept") == kept
    assert len(plan.path) == (3 if kept else 2)


PASSING = {
    # someone standing just off the robot's line, halfway: passed within the polyline
    # through a point 1.6 m beside them, 2 * hypot(3, 1.6) = 6.8 m
    "standing": (walker(1, 0, 20, (3, 0.1), (0, 0)), 6.8, 6.5),
    # someone walking the robot's way at 0.5 m/s, 1.5 m ahead: overtaken, not followed
    # (behind them until they are past the goal would take 10 s)
    "walking away": (walker(1, 0, 20, (1.5, 0.0), (0.5, 0)), 7.5, 7.5),
}


@pytest.mark.parametrize("case", PASSING)
def test_a_robot_passes_a_person_at_about_a_metre_not_round_the_disc_of_its_horizon(case):
    # detours go round the blocking disc grown for at most DETOUR_CAP (1 s): the full disc
    # 3 s ahead is 2 m wider than the person, and the first version went that far round
    # them (standing: 7.3 m and 6.1 s; walking away: 10.9 s)
    rows, longest, latest = PASSING[case]
    doc = crossing_doc("t,id,x,y\n" + "\n".join(rows + walker(99, 0, 20, (-9, -9), (0, 0)))
                       + "\n", start=(0.0, 0.0), goal=(6.0, 0.0))
    result, gap, _ = run_and_judge(doc)
    assert result.status == "arrived" and gap >= -1e-6  # the tests' own judge agrees
    assert result.crowd["caused_collisions"] == result.crowd["suffered_collisions"] == 0
    assert result.crowd["path_length"] <= longest
    assert result.crowd["time_to_goal"] <= latest
