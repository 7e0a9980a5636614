"""The online mode at any scale: a crowd in millimetres runs as the same crowd in metres once
the workspace says how long its unit is (`workspace.metres_per_unit`). People walk at metres
per second whatever the map's units, so the model of people is the one thing that needs it."""

from __future__ import annotations

import numpy as np
import pytest

import bitangent
from bitangent import ScenarioError
from bitangent.scenario.crowd import crowd_scenario_dict, read_recording, scene_walls

from test_crowds import OBSMAT, WALLS


def scaled(doc: dict, k: float) -> dict:
    """The document with every length times k (times unchanged), its unit said."""
    def pts(ps):
        return [[k * x, k * y] for x, y in ps]
    robot = {**doc["robot"], "start": [k * v for v in doc["robot"]["start"]],
             "goal": [k * v for v in doc["robot"]["goal"]]}
    for key in ("radius", "max_speed", "speed", "static_margin", "people_margin", "max_accel"):
        if robot.get(key) is not None:
            robot[key] = k * robot[key]
    moving = [{**m, "radius": k * m["radius"],
               "track": [[t, k * x, k * y] for t, x, y in m["track"]]} for m in doc["moving"]]
    obstacles = [{**o, "polygon": pts(o["polygon"])} for o in doc["obstacles"]]
    return {**doc, "robot": robot, "moving": moving, "obstacles": obstacles,
            "workspace": {"min": [k * v for v in doc["workspace"]["min"]],
                          "max": [k * v for v in doc["workspace"]["max"]],
                          "metres_per_unit": 1.0 / k}}


def zara01(max_accel=None) -> dict:
    doc = crowd_scenario_dict(read_recording(OBSMAT), (-6, 12), (0.5, 12), 1.0,
                              walls=scene_walls(WALLS))
    if max_accel is not None:
        doc["robot"]["max_accel"] = max_accel
    return doc


def online(doc: dict):
    return online_of(bitangent.Scenario.from_dict(doc))


def online_of(scenario):
    return bitangent.simulate(scenario, policy="replan")


@pytest.mark.parametrize("k", [1000.0, 1e-3])
@pytest.mark.parametrize("max_accel", [None, 1.0])
def test_a_crowd_in_millimetres_or_kilometres_runs_as_it_does_in_metres(k, max_accel):
    """The same knots to 1e-9 of the extent. (At 1e-3 the limited robot's look-ahead meets
    five ways that tie exactly at 2.7 s; its ranking takes ties within 1e-6 of a step as
    ties, so rounding noise does not pick another of them.)"""
    metres, other = online(zara01(max_accel)), online(scaled(zara01(max_accel), k))
    assert metres.status == other.status == "arrived"
    here = np.asarray(metres.schedule.trajectory.positions)
    there = np.asarray(other.schedule.trajectory.positions) / k
    assert here.shape == there.shape
    assert np.abs(here - there).max() <= 1e-9 * metres.scenario.workspace.diagonal
    a, b = metres.crowd, other.crowd
    assert b["personal_space_time"] == pytest.approx(a["personal_space_time"], abs=1e-9)
    assert b["min_people_clearance"] / k == pytest.approx(a["min_people_clearance"], rel=1e-6)
    assert b["caused_collisions"] == a["caused_collisions"] == 0


@pytest.mark.parametrize("max_accel", [None, 1.0])
def test_a_crowd_in_survey_coordinates_runs_as_it_does_at_the_origin(max_accel):
    """The same crowd moved to UTM-like coordinates: the same knots, moved, to 1e-9 of the
    extent (the look-ahead's rollouts run from the robot, not from the map's origin)."""
    from bitangent.scenario import translated
    here = bitangent.Scenario.from_dict(zara01(max_accel))
    by = (500000.0, 4200000.0)
    a, b = online_of(here), online_of(translated(here, by))
    assert a.status == b.status == "arrived"
    moved = np.asarray(b.schedule.trajectory.positions) - np.asarray(by)
    assert moved.shape == np.asarray(a.schedule.trajectory.positions).shape
    assert np.abs(moved - a.schedule.trajectory.positions).max() <= 1e-9 * here.workspace.diagonal


def test_without_its_unit_a_map_in_millimetres_is_a_crowd_of_slow_certain_people():
    """The unit is read: left out, the people's doubt grows 0.72 mm/s, not 0.72 m/s."""
    doc = scaled(zara01(), 1000.0)
    del doc["workspace"]["metres_per_unit"]
    metres, unsaid = online(zara01()), online(doc)
    here = np.asarray(metres.schedule.trajectory.positions)
    there = np.asarray(unsaid.schedule.trajectory.positions) / 1000.0
    assert here.shape != there.shape or np.abs(here - there).max() > 1e-3


def test_a_map_that_looks_like_millimetres_without_its_unit_is_warned_about(tmp_path, capsys):
    import json
    from bitangent.cli import main
    doc = scaled(zara01(), 1000.0)
    del doc["workspace"]["metres_per_unit"]
    path = tmp_path / "mm.json"
    path.write_text(json.dumps(doc))
    assert main(["simulate", str(path), "--online", "--json"]) == 0
    out = capsys.readouterr()
    warning = "workspace.metres_per_unit"
    assert warning in out.err and warning in " ".join(json.loads(out.out)["warnings"])
    path.write_text(json.dumps(scaled(zara01(), 1000.0)))  # said: no warning
    assert main(["simulate", str(path), "--online", "--json"]) == 0
    out = capsys.readouterr()
    assert warning not in out.err and "warnings" not in json.loads(out.out)


@pytest.mark.parametrize("bad", [0, -1.0, 1e-13, 1e13, float("nan"), "1"])
def test_a_bad_unit_is_refused_by_name(bad):
    doc = {"workspace": {"min": [0, 0], "max": [10, 10], "metres_per_unit": bad},
           "robot": {"start": [1, 1], "goal": [9, 9]}}
    with pytest.raises(ScenarioError, match="workspace.metres_per_unit"):
        bitangent.Scenario.from_dict(doc)


def test_the_unit_is_written_back_and_survives_a_translation():
    doc = scaled(zara01(), 1000.0)
    scenario = bitangent.Scenario.from_dict(doc)
    assert scenario.to_dict()["workspace"]["metres_per_unit"] == 1e-3
    assert bitangent.Scenario.from_dict(scenario.to_dict()).workspace.metre == 1000.0
    from bitangent.scenario import translated
    assert translated(scenario, (5e5, 0.0)).workspace.metres_per_unit == 1e-3
    assert "metres_per_unit" not in bitangent.Scenario.from_dict(zara01()).to_dict()["workspace"]


def test_a_map_from_shapely_or_geojson_says_its_unit():
    from shapely.geometry import box
    mm = bitangent.Scenario.from_shapely([box(4000, -1000, 6000, 1000)], (0, 0), (10000, 0),
                                         radius=300).with_workspace(metres_per_unit=0.001)
    assert mm.workspace.metre == 1000.0 and mm.obstacles and mm.robot.radius == 300
    with pytest.raises(ScenarioError, match="workspace.metres_per_unit"):
        mm.with_workspace(metres_per_unit=-1)
    doc = {"type": "FeatureCollection", "metres_per_unit": 0.001, "features": [
        {"type": "Feature", "properties": {"role": role},
         "geometry": {"type": "Point", "coordinates": xy}}
        for role, xy in (("start", [0, 0]), ("goal", [10000, 0]))]}
    assert bitangent.Scenario.from_geojson(doc).workspace.metres_per_unit == 0.001
