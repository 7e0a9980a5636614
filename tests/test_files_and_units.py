"""Scenario and study files read strictly (a key twice is refused, a byte-order mark is
skipped, YAML takes the numbers a person writes), and the robot's units: speed per second,
people margin in the file, delay caps in seconds; existing files keep their meaning."""

from __future__ import annotations

import json
import math
import re

import pytest
import yaml

import bitangent
from bitangent import Robot, Scenario, ScenarioError, simulate
from bitangent.cli import main
from bitangent.run.simulation import delay_cap
from bitangent.study.config import ExperimentConfig

DOC = {"workspace": {"min": [-2, -10], "max": [22, 10]},
       "robot": {"start": [0, 0], "goal": [20, 0], "radius": 1.0, "speed": 1.0, "dt": 0.5},
       "moving": [{"id": "p", "radius": 1.0, "start": [10, -10], "velocity": [0, 1]}]}


def _doc(**robot) -> dict:
    return {**DOC, "robot": {**DOC["robot"], **robot}}


def _write(tmp_path, name: str, text: str, encoding="utf-8"):
    path = tmp_path / name
    path.write_text(text, encoding=encoding)
    return path


# -- repeated keys -------------------------------------------------------------------------

@pytest.mark.parametrize("text, key", [
    ('{"robot": {"start": [1, 1], "goal": [2, 2]}, ' + json.dumps(DOC)[1:], "robot"),
    (json.dumps(DOC).replace('"radius": 1.0', '"radius": 1.0, "radius": 3'), "radius"),
])
@pytest.mark.parametrize("suffix", [".json", ".txt"])
def test_a_json_key_given_twice_is_refused(tmp_path, text, key, suffix):
    with pytest.raises(ScenarioError, match=f"the key '{key}' appears twice"):
        bitangent.load(_write(tmp_path, "twice" + suffix, text))


def test_a_yaml_key_given_twice_is_refused_with_its_line(tmp_path):
    text = yaml.safe_dump(DOC).replace("robot:\n", "robot:\n  dt: 0.2\n", 1)
    with pytest.raises(ScenarioError, match=r"the key 'dt' appears twice .*\(line \d+"):
        bitangent.load(_write(tmp_path, "twice.yaml", text))


def test_a_study_config_key_given_twice_is_refused(tmp_path):
    with pytest.raises(bitangent.ConfigError, match="the key 'seeds' appears twice"):
        ExperimentConfig.from_file(_write(tmp_path, "c.yaml", "seeds: 2\nseeds: 3\n"))


def test_yaml_merge_keys_are_read_and_their_keys_may_be_overridden(tmp_path):
    # a constructor error for tag:yaml.org,2002:merge before
    text = ("obstacles:\n  - &box {id: a, polygon: [[4, 4], [6, 4], [6, 6], [4, 6]]}\n"
            "  - <<: *box\n    id: b\n" + yaml.safe_dump({k: v for k, v in DOC.items()
                                                         if k != "obstacles"}))
    s = bitangent.load(_write(tmp_path, "merge.yaml", text))
    assert [o.id for o in s.obstacles] == ["a", "b"] and s.obstacles[0].polygon == \
        s.obstacles[1].polygon
    twice = text.replace("    id: b\n", "    id: b\n    id: c\n")
    with pytest.raises(ScenarioError, match="the key 'id' appears twice"):
        bitangent.load(_write(tmp_path, "twice.yaml", twice))


@pytest.mark.parametrize("text, message", [
    ("", "the file is empty"),
    ("# nothing yet\n", "the file is empty"),
    (yaml.safe_dump({**DOC, "moving": None}), "moving: expected array, got nothing: the field is "
                                         "empty (write [] for none)"),
])
def test_an_empty_file_or_field_says_so(tmp_path, text, message):
    with pytest.raises(ScenarioError, match=re.escape(message)):
        bitangent.load(_write(tmp_path, "e.yaml", text))


# -- numbers and byte-order marks ----------------------------------------------------------

@pytest.mark.parametrize("written, value", [("1e-2", 0.01), ("1E-2", 0.01), ("5e-1", 0.5),
                                            ("1.5e-1", 0.15), (".5", 0.5), ("-.5", -0.5),
                                            ("+3", 3), ("1E5", 1e5), ("2.", 2.0)])
def test_yaml_reads_the_numbers_a_person_writes(tmp_path, written, value):
    text = yaml.safe_dump(_doc(radius=0.25)).replace("radius: 0.25", f"radius: {written}")
    if value < 0:
        with pytest.raises(ScenarioError, match="robot.radius"):
            bitangent.load(_write(tmp_path, "n.yaml", text))
        return
    assert bitangent.load(_write(tmp_path, "n.yaml", text)).robot.radius == value


def test_the_issues_dt_is_read(tmp_path):
    text = yaml.safe_dump(DOC).replace("dt: 0.5", "dt: 1e-2")
    assert bitangent.load(_write(tmp_path, "dt.yaml", text)).robot.dt == 0.01


def test_yaml_stays_a_safe_loader(tmp_path):
    evil = "!!python/object/apply:os.system ['echo hacked']\n"
    with pytest.raises(ScenarioError):
        bitangent.load(_write(tmp_path, "evil.yaml", evil))
    text = yaml.safe_dump(DOC) + "name: 1e-2x\n"  # not a number: stays a string
    assert bitangent.load(_write(tmp_path, "w.yaml", text)).name == "1e-2x"


def test_a_study_config_reads_the_numbers_a_person_writes(tmp_path):
    cfg = ExperimentConfig.from_file(_write(tmp_path, "c.yaml",
                                            "seeds: 2\nscene: {dt: 1e-1, step: 4E0}\n"))
    assert (cfg.scene_config.dt, cfg.scene_config.step) == (0.1, 4.0)


@pytest.mark.parametrize("name", ["bom.json", "bom.yaml", "bom.txt"])
def test_a_utf8_byte_order_mark_is_skipped(tmp_path, name):
    text = json.dumps(DOC) if not name.endswith(".yaml") else yaml.safe_dump(DOC)
    loaded = bitangent.load(_write(tmp_path, name, text, encoding="utf-8-sig"))
    assert loaded == Scenario.from_dict(DOC)
    assert bitangent.loads("\ufeff" + json.dumps(DOC)) == loaded


# -- the robot's speed, per step or per second ---------------------------------------------

def test_max_speed_is_distance_per_second():
    given = {k: v for k, v in DOC["robot"].items() if k != "speed"}
    robot = Robot.from_dict({**given, "max_speed": 3.0})
    assert robot.speed == 1.5 and robot.max_speed == 3.0  # dt 0.5


def test_max_speed_round_trips_as_the_one_speed_per_step():
    doc = _doc()
    del doc["robot"]["speed"]
    doc["robot"]["max_speed"] = 2.0
    scenario = Scenario.from_dict(doc)
    back = scenario.to_dict()
    assert back["robot"]["speed"] == 1.0 and "max_speed" not in back["robot"]
    assert Scenario.from_dict(back) == scenario == Scenario.from_dict(DOC)


def test_speed_and_max_speed_together_are_refused():
    with pytest.raises(ScenarioError, match="'speed' .* or 'max_speed' .*not both"):
        Scenario.from_dict(_doc(max_speed=2.0))


@pytest.mark.parametrize("value", [-1, 0, "fast", float("nan")])
def test_a_bad_max_speed_is_named_as_the_file_names_it(value):
    doc = _doc()
    del doc["robot"]["speed"]
    doc["robot"]["max_speed"] = value
    with pytest.raises(ScenarioError, match=r"robot\.max_speed"):
        Scenario.from_dict(doc)


def test_existing_files_keep_their_meaning():
    """`speed` is distance per step and `velocity` displacement per step, as before."""
    scenario = Scenario.from_dict(DOC)
    assert scenario.robot.speed == 1.0 and scenario.robot.max_speed == 2.0
    person = scenario.moving[0]
    assert person.times[1] - person.times[0] == scenario.robot.dt
    assert person.positions[1][1] - person.positions[0][1] == 1.0
    run = simulate(scenario)
    assert (run.delay_steps, run.arrival_step, run.arrival_time) == (3, 23, 11.5)


# -- the people margin, in the file and on the command line --------------------------------

def test_people_margin_in_the_file_is_the_default_of_simulate():
    with_margin = Scenario.from_dict(_doc(people_margin=1.5))
    assert with_margin.robot.people_margin == 1.5
    by_file = simulate(with_margin)
    by_argument = simulate(Scenario.from_dict(DOC), people_margin=1.5)
    assert (by_file.delay_steps, by_file.people_clearance) == \
        (by_argument.delay_steps, by_argument.people_clearance)
    assert by_file.delay_steps > simulate(Scenario.from_dict(DOC)).delay_steps
    assert simulate(with_margin, people_margin=0.0).delay_steps == 3  # the argument wins
    assert Scenario.from_dict(with_margin.to_dict()) == with_margin


@pytest.mark.parametrize("value", [-1, "wide", float("inf")])
def test_a_bad_people_margin_is_refused(value):
    with pytest.raises(ScenarioError, match=r"robot\.people_margin"):
        Scenario.from_dict(_doc(people_margin=value))
    with pytest.raises(bitangent.MotionError, match="people_margin"):
        simulate(Scenario.from_dict(DOC), people_margin=value)


def test_the_cli_people_margin_overrides_the_file(tmp_path, capsys):
    path = _write(tmp_path, "m.json", json.dumps(_doc(people_margin=1.5)))
    main(["simulate", str(path), "--json"])
    from_file = json.loads(capsys.readouterr().out)
    main(["simulate", str(path), "--json", "--people-margin", "0"])
    overridden = json.loads(capsys.readouterr().out)
    assert from_file["delay_steps"] > overridden["delay_steps"] == 3


# -- delay caps in seconds -----------------------------------------------------------------

@pytest.mark.parametrize("seconds, dt, steps", [(0.3, 0.1, 3), (1.0, 0.5, 2), (1.2, 0.5, 2),
                                                (0.0, 0.1, 0), (200.0, 0.1, 2000)])
def test_a_delay_cap_in_seconds_is_whole_steps_rounded_down(seconds, dt, steps):
    assert delay_cap(dt, max_delay=seconds) == steps


def test_a_delay_cap_is_steps_or_seconds_not_both():
    scenario = Scenario.from_dict(DOC)
    with pytest.raises(bitangent.MotionError, match="not both"):
        simulate(scenario, d_max=3, max_delay=1.5)
    for bad in (-1, math.nan, "soon"):
        with pytest.raises(bitangent.MotionError, match="max_delay"):
            simulate(scenario, max_delay=bad)
    assert simulate(scenario, max_delay=1.0).status == "no_safe_schedule"  # 2 steps < 3
    assert simulate(scenario, max_delay=1.5).delay_steps == 3


def test_the_cli_max_delay_is_the_same_as_d_max(tmp_path, capsys):
    path = _write(tmp_path, "d.json", json.dumps(DOC))
    runs = []
    for flag, value in (("--max-delay", "1.5"), ("--d-max", "3")):
        main(["simulate", str(path), "--json", flag, value])
        run = json.loads(capsys.readouterr().out)
        for key in ("prepare_seconds", "query_seconds"):  # CPU timings differ run to run
            run["plan_info"].pop(key)
        runs.append(run)
    assert runs[0] == runs[1]


# -- study configurations, checked on creation -------------------------------------------------

@pytest.mark.parametrize("change, key", [
    ({"seeds": 0}, "seeds"), ({"seeds": 2.5}, "seeds"), ({"seeds": True}, "seeds"),
    ({"n_static": []}, "n_static"), ({"n_static": 2}, "n_static"),
    ({"n_dynamic": [-1]}, "n_dynamic[0]"), ({"people_margin": -1}, "people_margin"),
    ({"bootstrap": 0}, "bootstrap"), ({"d_max": -1}, "d_max"), ({"figures": "yes"}, "figures"),
    ({"planners": ["astar"]}, "astar"), ({"experiment": [1]}, "experiment"),
    ({"scene": {"robot_radius": -1}}, "scene.robot_radius"),
    ({"scene": {"vertices": [2, 5]}}, "scene.vertices"), ({"scene": {"dt": 0}}, "scene.dt"),
    ({"scene": {"along": [0.9, 0.1]}}, "scene.along"),
    ({"scene": {"placement": "random"}}, "scene.placement"),
    ({"scene": {"max_people": -1}}, "scene.max_people"),
])
def test_a_study_config_value_is_checked_on_creation(change, key):
    with pytest.raises(bitangent.ConfigError, match=re.escape(key)):
        ExperimentConfig.from_dict(change)


def test_a_study_is_refused_before_any_work(tmp_path, monkeypatch):
    from bitangent.study import main as study_main

    monkeypatch.setattr(study_main, "run_experiment", lambda *a, **k: pytest.fail("ran"))
    (tmp_path / "file").write_text("")
    for jobs, out in ((0, tmp_path / "out"), (None, tmp_path / "file"),
                      (None, tmp_path / "no" / "out")):
        with pytest.raises(bitangent.BitangentError):
            study_main.run_study(ExperimentConfig(seeds=1), out, jobs)
