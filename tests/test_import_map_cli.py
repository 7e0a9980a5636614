"""`bitangent import-map`: a map_server map to a scenario file; malformed maps exit 2 with a
message naming the file and the key, never a traceback."""

from __future__ import annotations

import json

import numpy as np
import pytest

import bitangent
from bitangent.cli import main
from bitangent.testing import assert_collision_free, grid_violations

from test_maps import FREE_PX, write_map, yard

ARGS = ["--start", "-1.8", "9.8", "--goal", "2.5", "9.6", "--robot-radius", "0.12"]


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_import_then_plan(tmp_path, capsys):
    yaml_path = write_map(tmp_path, yard(), 0.1, (-2.0, 7.0, 0.0))
    out = tmp_path / "s.json"
    code, printed, err = run(capsys, "import-map", yaml_path, *ARGS, "--out", out, "--json")
    assert code == 0, err
    stats = json.loads(printed)
    assert stats["polygons"] == 3 and stats["out"] == str(out)
    scenario = bitangent.load(out)
    assert scenario.robot.radius == 0.12 and len(scenario.obstacles) == 3
    code, printed, err = run(capsys, "plan", out, "--planner", "visibility", "--json")
    assert code == 0, err
    path = json.loads(printed)["path"]
    assert_collision_free(path, scenario)
    grid = np.asarray(yard()) != FREE_PX  # occupied and unknown: both blocked by default
    assert grid_violations(path, grid, 0.1, (-2.0, 7.0, 0.0), radius=0.12) == []


def test_a_point_robot_and_a_blocked_or_outside_start_are_warned_of(tmp_path, capsys):
    # exit 0 (the file is what was asked for), but what plan would trip over is said: a
    # robot without a radius, a start in a block, a goal off the map; the speed is m/s
    yaml_path = write_map(tmp_path, yard(), 0.1, (-2.0, 7.0, 0.0))
    out = tmp_path / "s.json"
    code, _, err = run(capsys, "import-map", yaml_path, "--start", -0.6, 8.5, "--goal", 9, 8,
                       "--out", out)
    assert code == 0 and "no --robot-radius: the scenario's robot is a point" in err
    assert "the robot's disc at the start (-0.6, 8.5) meets obstacle" in err
    assert "the goal (9, 8) lies outside the map, which spans (-2, 7) to (3, 10)" in err
    code, _, err = run(capsys, "import-map", yaml_path, *ARGS, "--robot-speed", 0.5,
                       "--out", out)
    robot = bitangent.load(out).robot
    assert code == 0 and "warning" not in err
    assert robot.max_speed == pytest.approx(0.5) and robot.dt == pytest.approx(0.1)


def test_unknown_free_frees_the_unknown_patch(tmp_path, capsys):
    yaml_path = write_map(tmp_path, yard(), 0.1, (-2.0, 7.0, 0.0))
    out = tmp_path / "s.json"
    assert run(capsys, "import-map", yaml_path, *ARGS, "--out", out, "--unknown", "free")[0] == 0
    assert len(bitangent.load(out).obstacles) == 2


def test_keys_map_server_does_not_know_are_ignored_unless_a_misspelling(tmp_path, capsys):
    yaml_path = write_map(tmp_path, yard(), 0.1, (-2.0, 7.0, 0.0))
    with open(yaml_path, "a") as f:
        f.write("comment: the yard\norigin_x: -2.0\n")  # metadata; origin itself is given
    out = tmp_path / "s.json"
    assert run(capsys, "import-map", yaml_path, *ARGS, "--out", out)[0] == 0
    assert len(bitangent.load(out).obstacles) == 3


def test_planning_a_map_server_map_directly_points_to_import_map(tmp_path, capsys):
    yaml_path = write_map(tmp_path, yard(), 0.1, (-2.0, 7.0, 0.0))
    code, out, err = run(capsys, "plan", yaml_path)
    assert code == 2 and out == "" and "make a scenario of it with `bitangent import-map`" in err


BAD = [
    ("image: map.pgm\nresolution: 0.1\n", "'origin' is missing"),
    ("image: map.pgm\nresolution: -1\norigin: [0, 0, 0]\n", "resolution"),
    ("image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: fancy\n", "mode"),
    ("image: map.pgm\nresolution: 0.1\norigin: [0, 0]\nnegate: 2\n", "negate"),
    ("image: map.pgm\nresolution: 0.1\norigin: [0, 0, x]\n", "origin[2]"),
    ("image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: 0.9\n", "free_thresh"),
    ("image: nowhere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n", "does not exist"),
    ("image: [map.pgm\n", "not valid YAML"),
    ("- just\n- a list\n", "expected a mapping"),
    ("image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_tresh: 0.3\n",
     "'free_tresh' is not a map_server key; did you mean 'free_thresh'?"),
    ("image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegat: 1\n", "mean 'negate'?"),
]


@pytest.mark.parametrize("text, named", BAD)
def test_a_bad_map_exits_2_naming_the_key(tmp_path, capsys, text, named):
    write_map(tmp_path, yard(), 0.1)
    (tmp_path / "map.yaml").write_text(text)
    code, out, err = run(capsys, "import-map", tmp_path / "map.yaml", *ARGS,
                         "--out", tmp_path / "s.json")
    assert code == 2 and out == ""
    assert err.startswith("bitangent: error: ") and err.count("\n") == 1, err
    assert named in err and "map.yaml" in err
    assert not (tmp_path / "s.json").exists()


def import_error(tmp_path, capsys, *extra) -> str:
    """The one line on stderr of an import of the yard that must exit 2."""
    code, _, err = run(capsys, "import-map", tmp_path / "map.yaml", *ARGS,
                       "--out", tmp_path / "s.json", *extra)
    assert code == 2 and err.count("\n") == 1, err
    return err


def test_the_image_given_for_the_yaml_is_told_to_give_the_yaml(tmp_path, capsys):
    write_map(tmp_path, yard(), 0.1)
    code, _, err = run(capsys, "import-map", tmp_path / "map.pgm", *ARGS,
                       "--out", tmp_path / "s.json")
    assert code == 2 and "give the map's YAML (keys image, resolution, origin" in err


def test_an_image_that_is_not_one(tmp_path, capsys):
    write_map(tmp_path, yard(), 0.1)
    (tmp_path / "map.pgm").write_text("not an image")
    assert "cannot read the image" in import_error(tmp_path, capsys)


def test_a_huge_map_is_refused_before_decoding(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr("bitangent.maps.images.MAX_CELLS", 1000)
    write_map(tmp_path, yard(), 0.1)
    assert "30 x 50 cells exceed the limit of 1000" in import_error(tmp_path, capsys)


def test_too_many_vertices_says_simplify(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr("bitangent.maps.occupancy.MAX_VERTICES", 10)
    write_map(tmp_path, yard(), 0.1)
    assert "simplify" in import_error(tmp_path, capsys, "--simplify", "0")


def test_the_out_path_is_checked_first(tmp_path, capsys):
    yaml_path = write_map(tmp_path, yard(), 0.1)
    for out, named in ((tmp_path / "s.yaml", ".json"), (tmp_path / "no" / "s.json", "folder")):
        code, _, err = run(capsys, "import-map", yaml_path, *ARGS, "--out", out)
        assert code == 2 and named in err
