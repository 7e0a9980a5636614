"""Scenario validation and loading: malformed input is refused with a message naming it."""

from __future__ import annotations

import copy
import json
import math

import pytest

import bitangent
from bitangent import ScenarioError

BASE = {
    "workspace": {"min": [0, 0], "max": [10, 10]},
    "robot": {"start": [1, 1], "goal": [9, 9], "radius": 0.5, "speed": 2, "dt": 0.1,
              "margin": 0.1},
    "obstacles": [{"id": "a", "polygon": [[4, 4], [6, 4], [6, 6], [4, 6]]},
                  {"id": "wall", "polygon": [[1, 7], [3, 7], [3, 8]]}],
    "moving": [],
}


def _with(change):
    d = copy.deepcopy(BASE)
    change(d)
    return d


def _set(path, value):
    def change(d):
        *head, last = path
        node = d
        for key in head:
            node = node[key]
        node[last] = value
    return change


def _pop(path):
    def change(d):
        *head, last = path
        node = d
        for key in head:
            node = node[key]
        del node[last]
    return change


def test_a_valid_scenario_round_trips():
    s = bitangent.Scenario.from_dict(BASE)
    assert s.robot.radius == 0.5 and s.robot.speed == 2.0
    assert [o.id for o in s.obstacles] == ["a", "wall"]
    assert bitangent.Scenario.from_dict(s.to_dict()) == s
    assert isinstance(s, bitangent.Scenario) and isinstance(s.workspace, bitangent.Workspace)


def test_scenario_values_are_immutable():
    s = bitangent.Scenario.from_dict(BASE)
    with pytest.raises(AttributeError):
        s.robot.radius = 3  # type: ignore[misc]


def test_polygons_are_stored_counter_clockwise_and_closing_repeat_dropped():
    cw = [[4, 4], [4, 6], [6, 6], [6, 4], [4, 4]]
    s = bitangent.Scenario.from_dict(_with(_set(["obstacles", 0, "polygon"], cw)))
    poly = s.obstacles[0].polygon
    assert len(poly) == 4
    area2 = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(poly, poly[1:] + poly[:1]))
    assert area2 > 0


def test_default_ids_name_the_index():
    d = _with(_pop(["obstacles", 0, "id"]))
    assert bitangent.Scenario.from_dict(d).obstacles[0].id == "obstacle-0"


# (change, words the message must contain)
BAD = [
    (_pop(["robot"]), ["robot", "missing"]),
    (_pop(["workspace"]), ["workspace", "missing"]),
    (_pop(["robot", "goal"]), ["goal", "missing"]),
    (_pop(["obstacles", 1, "polygon"]), ["obstacles[1]", "polygon"]),
    (_set(["robot", "goall"], [1, 1]), ["goall"]),
    (_set(["obstacle"], []), ["obstacle"]),
    (_set(["workspace", "maximum"], [1, 1]), ["maximum"]),
    (_set(["obstacles", 1, "polgon"], [[0, 0], [1, 0], [0, 1]]), ["obstacles[1]", "polgon"]),
    (_set(["robot", "start"], ["a", 1]), ["robot.start", "'a'"]),
    (_set(["robot", "start"], [1]), ["robot.start"]),
    (_set(["robot", "start"], "here"), ["robot.start"]),
    (_set(["robot", "start"], [float("nan"), 1]), ["robot.start", "nan"]),
    (_set(["robot", "goal"], [1, float("inf")]), ["robot.goal", "inf"]),
    (_set(["obstacles", 1, "polygon", 2], [3, float("-inf")]), ["obstacles[1]", "wall"]),
    (_set(["robot", "radius"], -1), ["robot.radius", "-1"]),
    (_set(["robot", "radius"], float("nan")), ["robot.radius"]),
    (_set(["robot", "radius"], "big"), ["robot.radius", "big"]),
    (_set(["robot", "speed"], 0), ["robot.speed"]),
    (_set(["robot", "dt"], -0.1), ["robot.dt"]),
    (_set(["robot", "margin"], -2), ["robot.margin"]),
    (_set(["obstacles", 1, "polygon"], [[1, 1], [2, 2]]), ["obstacles[1]", "polygon"]),
    (_set(["obstacles", 1, "polygon"], [[1, 1], [2, 2], [1, 1]]), ["obstacles[1]", "wall", "3"]),
    (_set(["obstacles", 1, "polygon"], [[1, 1], [1, 1], [1, 1], [1, 1]]), ["wall"]),
    (_set(["obstacles", 1, "polygon"], [[1, 1], [2, 2], [3, 3]]), ["obstacles[1]", "wall"]),
    (_set(["obstacles", 1, "polygon"], [[0, 0], [2, 2], [2, 0], [0, 2]]),
     ["obstacles[1]", "wall", "self-intersection"]),
    (_set(["obstacles", 0, "polygon"], [[0, 0], [4, 0], [4, 4], [2, -1], [0, 4]]),
     ["obstacles[0]", "'a'"]),
    (_set(["obstacles", 1, "polygon", 0], [1, 7, 3]), ["obstacles[1] (id 'wall').polygon[0]"]),
    (_set(["obstacles", 1, "id"], "a"), ["obstacles[1]", "duplicate", "'a'"]),
    (_set(["obstacles", 0, "holes"], [[[5, 5], [5, 5], [5, 5]]]), ["obstacles[0]", "holes[0]"]),
    (_set(["workspace", "max"], [0, 10]), ["workspace", "max"]),
    (_set(["workspace", "min"], [0, None]), ["workspace.min"]),
    (_set(["obstacles"], {"a": 1}), ["obstacles"]),
    # the schema's own messages name an item by its id too, as the values' checks do
    (_pop(["obstacles", 1, "polygon"]), ["obstacles[1] (id 'wall'): 'polygon' is missing"]),
    (_set(["moving"], [{"id": "one", "radius": 0.3, "observed": [[1, 2]]}]),
     ["moving[0] (id 'one').observed: needs at least 2 points"]),
    (_set(["moving"], [{"id": "one", "radius": 0.3}]),
     ["moving[0] (id 'one'): a moving obstacle needs exactly one of"]),
]


@pytest.mark.parametrize("change, words", BAD)
def test_malformed_scenarios_are_refused_with_a_message_naming_the_problem(change, words):
    with pytest.raises(ScenarioError) as info:
        bitangent.Scenario.from_dict(_with(change))
    message = str(info.value)
    for w in words:
        assert w.lower() in message.lower(), f"{w!r} not in {message!r}"
    assert isinstance(info.value, ValueError)


def test_zero_area_polygon_is_refused_naming_the_obstacle():
    flat = _with(_set(["obstacles", 1, "polygon"], [[1, 1], [2, 1], [3, 1], [2, 1.0]]))
    with pytest.raises(ScenarioError, match=r"obstacles\[1\] \(id 'wall'\)"):
        bitangent.Scenario.from_dict(flat)


def test_hole_crossing_its_shell_is_refused():
    d = _with(_set(["obstacles", 0, "holes"], [[[5, 5], [8, 5], [8, 8], [5, 8]]]))
    with pytest.raises(ScenarioError, match=r"obstacles\[0\].*holes\[0\]"):
        bitangent.Scenario.from_dict(d)


def test_hole_outside_its_shell_is_refused():
    d = _with(_set(["obstacles", 0, "holes"], [[[8, 8], [9, 8], [9, 9]]]))
    with pytest.raises(ScenarioError, match=r"holes\[0\]"):
        bitangent.Scenario.from_dict(d)


def test_the_planners_never_leak_geos_errors_for_an_accepted_scenario():
    """Whatever from_dict accepts, the exact planner must plan or return a status."""
    d = _with(_set(["obstacles", 0, "holes"], [[[4.5, 4.5], [5.5, 4.5], [5.5, 5.5]]]))
    s = bitangent.Scenario.from_dict(d)
    assert bitangent.plan(s, "visibility").status == bitangent.Status.SOLVED


def test_top_level_must_be_a_mapping():
    with pytest.raises(ScenarioError):
        bitangent.Scenario.from_dict([1, 2])
    with pytest.raises(ScenarioError, match="mapping"):
        bitangent.loads("[1, 2]", "x.json")


# -- files ---------------------------------------------------------------------------------

def test_json_and_yaml_files_load_the_same_scenario(tmp_path):
    yaml = pytest.importorskip("yaml")
    j, y = tmp_path / "s.json", tmp_path / "s.yaml"
    j.write_text(json.dumps(BASE), encoding="utf-8")
    y.write_text(yaml.safe_dump(BASE), encoding="utf-8")
    a, b = bitangent.load(j), bitangent.load(y)
    assert a == b
    assert bitangent.load(str(j)) == a
    assert bitangent.loads(json.dumps(BASE)) == a


def test_yaml_with_a_misspelled_key_names_it(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("workspace: {min: [0, 0], max: [10, 10]}\n"
                 "robot: {start: [1, 1], gaol: [9, 9]}\n", encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        bitangent.load(p)
    assert "gaol" in str(info.value) and str(p) in str(info.value)


def test_yaml_nan_is_refused(tmp_path):
    p = tmp_path / "nan.yml"
    p.write_text("workspace: {min: [0, 0], max: [10, 10]}\n"
                 "robot: {start: [.nan, 1], goal: [9, 9]}\n", encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"robot\.start"):
        bitangent.load(p)


@pytest.mark.parametrize("constant", ["NaN", "Infinity", "-Infinity"])
def test_json_non_finite_constants_are_refused(tmp_path, constant):
    p = tmp_path / "nan.json"
    p.write_text(json.dumps(BASE).replace("[1, 1]", f"[{constant}, 1]", 1), encoding="utf-8")
    with pytest.raises(ScenarioError) as info:
        bitangent.load(p)
    assert str(p) in str(info.value) and constant.lstrip("-") in str(info.value)


def test_json_nan_message_names_the_source_and_field():
    text = json.dumps(BASE).replace("[1, 1]", "[NaN, 1]", 1)
    with pytest.raises(ScenarioError) as info:
        bitangent.loads(text, "scene.json")
    assert "scene.json" in str(info.value) and "robot.start" in str(info.value)


def test_python_object_tag_is_refused_and_never_executed(tmp_path):
    marker = tmp_path / "pwned"
    p = tmp_path / "evil.yaml"
    p.write_text(f'workspace: !!python/object/apply:os.system ["touch {marker}"]\n'
                 "robot: {start: [1, 1], goal: [9, 9]}\n", encoding="utf-8")
    with pytest.raises(ScenarioError, match="evil.yaml"):
        bitangent.load(p)
    whole = tmp_path / "evil2.yml"
    whole.write_text(f'!!python/object/apply:os.system ["touch {marker}"]\n', encoding="utf-8")
    with pytest.raises(ScenarioError):
        bitangent.load(whole)
    with pytest.raises(ScenarioError):
        bitangent.loads(f'!!python/object/apply:os.system ["touch {marker}"]', "x.yaml")
    assert not marker.exists()


def test_missing_file_and_directory_are_refused(tmp_path):
    with pytest.raises(ScenarioError, match="nope.json"):
        bitangent.load(tmp_path / "nope.json")
    with pytest.raises(ScenarioError):
        bitangent.load(tmp_path)


def test_non_utf8_file_is_refused(tmp_path):
    p = tmp_path / "latin1.json"
    p.write_bytes(json.dumps({"name": "caf\xe9", **BASE}).encode("latin-1").replace(
        b"\\u00e9", b"\xe9"))
    with pytest.raises(ScenarioError, match="UTF-8"):
        bitangent.load(p)
    binary = tmp_path / "blob.yaml"
    binary.write_bytes(bytes(range(256)))
    with pytest.raises(ScenarioError):
        bitangent.load(binary)


def test_invalid_json_names_the_file(tmp_path):
    p = tmp_path / "broken.json"
    p.write_text('{"workspace": ', encoding="utf-8")
    with pytest.raises(ScenarioError, match="broken.json"):
        bitangent.load(p)


def test_empty_yaml_is_refused(tmp_path):
    p = tmp_path / "empty.yaml"
    p.write_text("", encoding="utf-8")
    with pytest.raises(ScenarioError, match="the file is empty"):
        bitangent.load(p)


def test_huge_file_is_refused_before_reading(tmp_path, monkeypatch):
    import bitangent.scenario.files

    p = tmp_path / "big.json"
    p.write_text(json.dumps(BASE), encoding="utf-8")
    monkeypatch.setattr(bitangent.scenario.files, "MAX_FILE_BYTES", 100)
    with pytest.raises(ScenarioError, match="limit"):
        bitangent.load(p)


def test_too_many_vertices_are_refused_via_the_scenario_limit(monkeypatch):
    import bitangent.scenario.model

    monkeypatch.setattr(bitangent.scenario.model, "MAX_VERTICES", 5)
    with pytest.raises(ScenarioError, match="limit"):
        bitangent.Scenario.from_dict(BASE)


def test_coordinates_given_as_strings_are_refused():
    with pytest.raises(ScenarioError, match="robot.goal"):
        bitangent.Scenario.from_dict(_with(_set(["robot", "goal"], ["9", "9"])))


def test_obstacle_may_touch_and_overlap_others():
    d = _with(_set(["obstacles"], [
        {"id": "p", "polygon": [[2, 2], [4, 2], [4, 4], [2, 4]]},
        {"id": "q", "polygon": [[4, 2], [6, 2], [6, 4], [4, 4]]},
        {"id": "r", "polygon": [[5, 3], [7, 3], [7, 5], [5, 5]]}]))
    assert len(bitangent.Scenario.from_dict(d).obstacles) == 3


def test_large_finite_values_are_accepted():
    d = _with(_set(["workspace", "max"], [1e12, 1e12]))
    s = bitangent.Scenario.from_dict(d)
    assert math.isfinite(s.workspace.diagonal)


def test_a_map_of_a_million_vertices_is_refused_before_any_slow_check(monkeypatch):
    import bitangent.scenario.model

    def schema_pass(*_):
        raise AssertionError("the schema pass ran before the size check")

    monkeypatch.setattr(bitangent.scenario.model, "structure_errors", schema_pass)
    ring = [[50 + 40 * math.cos(k * 1e-6), 50 + 40 * math.sin(k * 1e-6)] for k in range(1_000_000)]
    d = _with(_set(["obstacles"], [{"id": "huge", "polygon": ring}]))
    with pytest.raises(ScenarioError, match="1000000 vertices"):
        bitangent.Scenario.from_dict(d)
