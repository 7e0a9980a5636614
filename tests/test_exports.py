"""Results out: each export read back with its own library (json, csv, mcap's reader) and its
content checked against the result it came from."""

from __future__ import annotations

import csv
import json
import math

import jsonschema
import jsonschema.validators
import pytest
from mcap.reader import make_reader

import bitangent
from bitangent.cli import main
from bitangent.testing import assert_collision_free, grid_violations

from test_maps import FREE_PX, write_map, yard

CROSSING = "src/bitangent/data/crossing.json"


def cli_json(capsys, *argv) -> dict:
    assert main([*map(str, argv), "--json"]) in (0, 4)
    return json.loads(capsys.readouterr().out)


def read_mcap(path) -> dict:
    """topic -> [(log_time, schema name, message)], each message checked by its schema."""
    out: dict = {}
    validators: dict = {}  # one per schema: compiling it per message is slow
    with open(path, "rb") as f:
        for schema, channel, message in make_reader(f).iter_messages():
            body = json.loads(message.data)
            if schema.name not in validators:
                document = json.loads(schema.data)
                validators[schema.name] = jsonschema.validators.validator_for(document)(document)
            validators[schema.name].validate(body)
            assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
            out.setdefault(channel.topic, []).append((message.log_time, schema.name, body))
    return out


@pytest.fixture(scope="module")
def run():
    return bitangent.simulate(bitangent.load(CROSSING), "visibility")


def test_plan_geojson_reads_back_as_the_scenario(tmp_path, capsys):
    out = tmp_path / "plan.geojson"
    result = cli_json(capsys, "plan", "examples/crate.json", "--export", out)
    doc = json.loads(out.read_text())
    path = [f for f in doc["features"] if f["properties"]["role"] == "path"]
    assert len(path) == 1 and path[0]["geometry"]["coordinates"] == result["path"]
    assert path[0]["properties"]["status"] == "solved"
    assert path[0]["properties"]["length"] == pytest.approx(result["length"])
    again, original = bitangent.load(out), bitangent.load("examples/crate.json")
    assert (again.workspace, again.robot, again.obstacles, again.name) == (
        original.workspace, original.robot, original.obstacles, original.name)


def test_a_geojson_export_keeps_the_unit_of_a_map_in_millimetres(tmp_path, capsys):
    with open("examples/crate.json") as f:
        doc = json.load(f)
    doc["workspace"]["metres_per_unit"] = 0.001  # it was dropped: read back in metres
    scenario_path, out = tmp_path / "mm.json", tmp_path / "mm.geojson"
    scenario_path.write_text(json.dumps(doc))
    cli_json(capsys, "plan", scenario_path, "--export", out)
    assert bitangent.load(out).workspace == bitangent.load(scenario_path).workspace
    assert bitangent.load(out).workspace.metres_per_unit == 0.001


def test_run_geojson_has_timed_points(tmp_path, run):
    from bitangent.exports import export_run

    with open(export_run(run, tmp_path / "run.geojson")) as f:
        doc = json.load(f)
    robot = [f for f in doc["features"] if f["properties"]["role"] == "robot"]
    assert [[f["properties"]["t"], *f["geometry"]["coordinates"]] for f in robot] == run.rows()
    people = {f["properties"]["id"] for f in doc["features"]
              if f["properties"]["role"] == "person"}
    assert people == {m.id for m in run.movers}


def test_run_csv_is_one_tidy_table(tmp_path, run):
    from bitangent.exports import export_run

    with open(export_run(run, tmp_path / "run.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["kind", "id", "t", "x", "y"]
    robot = [[float(r["t"]), float(r["x"]), float(r["y"])] for r in rows if r["kind"] == "robot"]
    assert robot == run.rows()
    dt = run.dt
    for r in (r for r in rows if r["kind"] == "person"):
        mover = next(m for m in run.movers if m.id == r["id"])
        want = mover.position(float(r["t"]) / dt)
        assert math.dist(want, (float(r["x"]), float(r["y"]))) < 1e-9


def test_run_mcap_for_foxglove(tmp_path, run):
    from bitangent.exports import export_run

    topics = read_mcap(export_run(run, tmp_path / "run.mcap"))
    assert {t: {s for _, s, _ in m} for t, m in topics.items()} == {
        "/obstacles": {"foxglove.SceneUpdate"}, "/plan": {"foxglove.PosesInFrame"},
        "/robot": {"foxglove.PoseInFrame"}, "/robot/disc": {"foxglove.SceneUpdate"},
        "/people": {"foxglove.SceneUpdate"}}
    robot = [[ns / 1e9, b["pose"]["position"]["x"], b["pose"]["position"]["y"]]
             for ns, _, b in topics["/robot"]]
    assert len(robot) == len(run.rows())
    for got, want in zip(robot, run.rows()):
        assert got == pytest.approx(want, abs=1e-9)
    plan = topics["/plan"][0][2]["poses"]
    assert [(p["position"]["x"], p["position"]["y"]) for p in plan] == list(run.path)
    ids = {e["id"] for _, _, b in topics["/obstacles"] for e in b["entities"]}
    assert ids == {o.id for o in run.scenario.obstacles} | {"workspace"}
    seen = {e["id"] for _, _, b in topics["/people"] for e in b["entities"]}
    assert seen == {m.id for m in run.movers}


def test_a_bad_export_path_costs_nothing(tmp_path, capsys):
    for bad, named in ((tmp_path / "x.txt", "cannot write .txt"),
                       (tmp_path / "no" / "x.csv", "does not exist")):
        assert main(["simulate", CROSSING, "--export", str(bad)]) == 2
        err = capsys.readouterr().err
        assert named in err and err.count("\n") == 1


def test_map_yaml_to_a_foxglove_file_in_two_commands(tmp_path, capsys):
    """The issue's 'done when': import-map, then plan --export .mcap."""
    origin = (-2.0, 7.0, 0.0)
    yaml_path = write_map(tmp_path, yard(), 0.1, origin)
    scenario_path, mcap_path = tmp_path / "s.json", tmp_path / "plan.mcap"
    assert main(["import-map", yaml_path, "--start", "-1.8", "9.8", "--goal", "2.5", "9.6",
                 "--robot-radius", "0.12", "--out", str(scenario_path)]) == 0
    assert main(["plan", str(scenario_path), "--planner", "visibility",
                 "--export", str(mcap_path)]) == 0
    capsys.readouterr()
    poses = read_mcap(mcap_path)["/plan"][0][2]["poses"]
    path = [(p["position"]["x"], p["position"]["y"]) for p in poses]
    assert path[0] == (-1.8, 9.8) and path[-1] == (2.5, 9.6)
    assert_collision_free(path, bitangent.load(scenario_path))
    grid = yard() != FREE_PX
    assert grid_violations(path, grid, 0.1, origin, radius=0.12) == []


def test_mcap_without_the_extra_names_it(tmp_path):
    from test_extras import assert_names_extra, bitangent_without

    out = tmp_path / "x.mcap"
    assert_names_extra(bitangent_without(["mcap"], "plan", "examples/crate.json", "--export",
                                         out), "maps")
    assert not out.exists()


def test_a_map_image_without_the_extra_names_it(tmp_path):
    from test_extras import assert_names_extra, bitangent_without

    yaml_path = write_map(tmp_path, yard(), 0.1)
    assert_names_extra(bitangent_without(["PIL"], "import-map", yaml_path, "--start", 0, 0,
                                         "--goal", 1, 1, "--out", tmp_path / "s.json"), "maps")
