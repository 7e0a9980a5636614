"""What the online mode takes, refuses and says: options it would ignore are refused by
name, a start on the goal arrives at step 0, a run that does not arrive says why, and a
run that outlives its recording says so."""

import json

import pytest

import bitangent
from bitangent.cli.main import main
from bitangent.scenario.crowd import crowd_scenario_dict, parse_recording

CROSSING = {
    "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"start": [1, 1], "goal": [9, 9], "radius": 0.3, "max_speed": 1.0, "dt": 0.1},
    "obstacles": [{"id": "box", "polygon": [[4, 4], [6, 4], [6, 6], [4, 6]]}],
    "moving": [{"id": "alice", "radius": 0.3, "start": [9, 1], "velocity": [-0.05, 0.05]}],
}


def cli(*args, capsys):
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


def scenario(**robot):
    return bitangent.Scenario.from_dict({**CROSSING, "robot": {**CROSSING["robot"], **robot}})


@pytest.mark.parametrize("extra, named", [
    (["--planner", "vct"], "planner 'vct'"),
    (["-o", "max_nodes=5"], "planner option max_nodes"),
    (["--max-delay", 1], "max_delay (--max-delay)"),
    (["--d-max", 2], "d_max (--d-max)"),
    (["--footprints", "disc"], "footprints 'disc'"),
    (["--paper-literal"], "--paper-literal is the paper's plan-once method"),
])
def test_online_refuses_by_name_what_it_would_ignore(tmp_path, capsys, extra, named):
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scenario().to_dict()))
    code, out, err = cli("simulate", path, "--online", *extra, capsys=capsys)
    assert code == 2 and named in err and out == "" and "Traceback" not in err
    code, out, _ = cli("simulate", path, "--online", "--planner", "visibility", capsys=capsys)
    assert code == 0 and "visibility + replan: arrived" in out


@pytest.mark.parametrize("options, named", [
    ({"max_accel": 1.0}, "planner option max_accel (an acceleration limit is the robot's"),
    ({"foo": 3}, "planner option foo"),
    ({"planner": "pst"}, "planner 'pst'"),
])
def test_the_api_refuses_what_replan_would_ignore(options, named):
    with pytest.raises(bitangent.MotionError, match=named.replace("(", r"\(")):
        bitangent.simulate(scenario(), policy="replan", **options)


def test_a_start_on_the_goal_arrives_at_step_0_online_with_and_without_a_limit():
    for accel in (None, 1.0):
        result = bitangent.simulate(scenario(goal=[1, 1], max_accel=accel), policy="replan")
        assert result.status == "arrived" and result.arrival_time == 0
        assert result.ok and result.length == 0


def test_an_online_run_that_does_not_arrive_says_why(capsys, tmp_path):
    blocked = {"workspace": {"min": [0, 0], "max": [10, 2]},
               "robot": {"start": [1, 1], "goal": [9, 1], "radius": 0.3, "max_speed": 1.0,
                         "dt": 0.1},
               "moving": [{"id": "sitter", "radius": 0.6, "start": [5, 1],
                           "velocity": [0, 0]}]}
    result = bitangent.simulate(bitangent.Scenario.from_dict(blocked), policy="replan")
    assert result.status == "not_arrived"
    assert "not at the goal after 84 s, the online mode's time limit" in result.summary()
    assert result.to_json()["plan_info"]["reason"].startswith("not at the goal after 84 s")


def test_a_run_past_the_end_of_its_recording_says_it_met_no_one_after():
    text = "t,id,x,y\n0,1,5,0\n0.4,1,5,0.5\n0.8,1,5,1\n"
    doc = crowd_scenario_dict(parse_recording(text, "short.csv"), (0, -3), (9, -3), 0.0)
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    assert result.status == "arrived" and result.arrival_time > 5
    notes = result.info["notes"]
    assert any("the recorded people end at 0.8 s" in n and "meets no one" in n for n in notes)
    longer = "t,id,x,y\n" + "".join(f"{0.4 * k:.1f},1,5,{0.1 * k:.1f}\n" for k in range(40))
    doc = crowd_scenario_dict(parse_recording(longer, "long.csv"), (0, -3), (9, -3), 0.0)
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    assert not any("meets no one" in n for n in result.info["notes"])


def test_t0_may_come_before_the_first_sample_and_ids_keep_their_decimals():
    text = "t,id,x,y\n2,1,0,0\n2.4,1,1,0\n2,1.2,0,1\n2.4,1.2,1,1\n"
    doc = crowd_scenario_dict(parse_recording(text, "late.csv"), (0, -3), (3, -3), 0.0)
    assert sorted(m["id"] for m in doc["moving"]) == ["ped-1", "ped-1.2"]
    assert {m["track"][0][0] for m in doc["moving"]} == {2.0}  # they appear at 2 s
    bitangent.Scenario.from_dict(doc)


def test_a_robot_left_at_the_default_speed_of_10_m_s_is_warned_of_online():
    # no speed given: a unit a step, 10 units/s at dt 0.1, read as metres: 10 m/s among
    # people (the warning began above 10)
    robot = {k: v for k, v in CROSSING["robot"].items() if k != "max_speed"}
    result = bitangent.simulate(bitangent.Scenario.from_dict({**CROSSING, "robot": robot}),
                                policy="replan")
    warning = " ".join(result.plan.info.get("warnings", ()))
    assert "top speed is 10 units/s" in warning and "10 units/s at dt 0.1 s" in warning
    assert "warnings" not in bitangent.simulate(scenario(), policy="replan").plan.info


def test_a_run_without_a_wait_reports_no_delay_at_survey_coordinates_too():
    # one walker at x = 5e5: the rounding noise of the sums showed as "delay 5.6e-09 s"
    text = "t,id,x,y\n" + "".join(f"{0.4 * k:.1f},1,{0.5 * k},0\n" for k in range(5))
    doc = crowd_scenario_dict(parse_recording(text, "walk.csv"), (0, 2), (3, -2), 0.0)
    from bitangent.scenario import translated
    here = bitangent.Scenario.from_dict(doc)
    for where in (here, translated(here, (500000.0, 4200000.0))):
        result = bitangent.simulate(where, policy="replan")
        assert result.status == "arrived" and result.delay_time == 0.0, result.delay_time


def test_an_acceleration_limit_no_robot_has_is_warned_of():
    # on a map in millimetres, --max-accel 1 is 1 mm/s²: the robot crawled, not a word said
    doc = {**CROSSING, "workspace": {**CROSSING["workspace"], "metres_per_unit": 1.0}}
    for unit, accel, warned in ((0.001, 1.0, True), (0.001, 1000.0, False), (1.0, 1.0, False)):
        doc["workspace"]["metres_per_unit"] = unit
        scene = bitangent.Scenario.from_dict(doc).with_robot(max_accel=accel)
        result = bitangent.simulate(scene, policy="replan")
        said = " ".join(result.plan.info.get("warnings", ()))
        assert ("0.001 m/s² at 0.001 m a unit" in said) == warned, (unit, accel, said)


@pytest.mark.parametrize("flags", [["--zoom", 2], ["--no-names"]])
def test_the_pictures_options_without_a_picture_are_refused(tmp_path, capsys, flags):
    # accepted and ignored before, where --tree without --plot was refused
    path = tmp_path / "s.json"
    path.write_text(json.dumps(scenario().to_dict()))
    code, out, err = cli("simulate", path, "--online", *flags, capsys=capsys)
    assert code == 2 and f"{flags[0]} is for the pictures of the run" in err and out == ""
