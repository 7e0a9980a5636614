"""The command line as a user meets it: every subcommand, every exit code README documents,
and the JSON of each checked field by field against judges of the tests' own.

A few runs are real subprocesses (`python -m bitangent ...`), the rest call
`bitangent.cli.main` in-process. Scenario files are written by the tests. Lengths, arrival
times, clearances and `collided` are recomputed independently (`judge`: shapely on the raw
polygons, the people's motion read from the file), never through `bitangent.run.verify`.
"""

from __future__ import annotations

import copy
import csv
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from shapely.geometry import LineString, Point

import bitangent
from bitangent.cli import main
from bitangent.scenario import builtin_scenario
from bitangent.testing import assert_collision_free, make_scenario, rect

from judge import exact_gap, polyline_length, sampled_gap, static_gap, walks_of_document

ROOT = Path(__file__).resolve().parents[1]
PLAN_STATUSES = {"solved", "no_path", "invalid_start", "invalid_goal", "budget_exhausted"}
RUN_STATUSES = {"arrived", "no_safe_schedule"}
BORDER = "workspace border"


def documented_exit_codes() -> dict[int, str]:
    """README's list, 'Exit codes: 0 a path was found, 1 planning failed (...), ...', its
    first sentence read as {code: what it means} (asides in brackets left out), so these
    tests follow the documentation if it grows a code."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    paragraph = re.sub(r"\s+", " ", text.split("Exit codes:", 1)[1].split("\n\n", 1)[0])
    sentence = re.sub(r"\([^)]*\)", "", paragraph).split(". ", 1)[0]
    return {int(code): what.strip()
            for code, what in re.findall(r"(\d+) (.+?)(?=, \d+ |$)", sentence)}


CODES = documented_exit_codes()
# a path that came back although a search budget ran out: its own code, if README gives one
BUDGET_CODE = next((c for c, what in CODES.items() if "budget" in what and "path" in what), 0)


def test_readme_documents_the_exit_codes_the_tests_rely_on():
    assert {0, 1, 2, 3} <= set(CODES), CODES
    assert "path" in CODES[0] and "fail" in CODES[1]
    assert "malformed" in CODES[2] and "internal" in CODES[3]


# -- the files the tests write -------------------------------------------------------------

BASE = {
    "name": "cli test", "workspace": {"min": [0, 0], "max": [20, 10]},
    "robot": {"start": [1, 1], "goal": [19, 9], "radius": 0.5, "speed": 0.5, "dt": 0.2},
    "obstacles": [{"id": "block", "polygon": rect(8, 2, 12, 8)}],
    "moving": [],
}
# One person in each of the file's motion forms; `walker` crosses the path early, so the
# delay policy waits 4 s, and the paper's single-instant rule collides with `tracked`.
PEOPLE = [{"id": "walker", "radius": 0.4, "start": [4, 0.6], "velocity": [0, 0.4]},
          {"id": "watcher", "radius": 0.3, "observed": [[15, 9.6], [15, 9.5]]},
          {"id": "tracked", "radius": 0.3,
           "track": [[0, 19, 9.2], [3, 14, 9.2], [9, 11, 8.6]]}]
SITTER = [{"id": "sitter", "radius": 0.5, "start": [19, 9], "velocity": [0, 0]}]


def document(robot=None, obstacles=None, moving=()) -> dict:
    doc = copy.deepcopy(BASE)
    doc["robot"].update(robot or {})
    if obstacles is not None:
        doc["obstacles"] = obstacles
    doc["moving"] = copy.deepcopy(list(moving))
    return doc


def write(folder: Path, name: str, doc) -> str:
    path = folder / name
    path.write_text(doc if isinstance(doc, str) else json.dumps(doc), encoding="utf-8")
    return str(path)


RING = {"id": "ring", "polygon": rect(15, 5, 19, 9), "holes": [rect(16, 6, 18, 8)]}
FAILURES = {  # status -> (document, planner, options)
    "no_path": (document({"goal": [17, 7]}, [BASE["obstacles"][0], RING]), "visibility", []),
    "invalid_start": (document({"start": [10, 5]}), "pst", []),
    "invalid_goal": (document({"goal": [12.3, 5]}), "pst", []),   # within r of the block
    "budget_exhausted": (document(), "pst", ["-o", "max_nodes=1"]),
}


def run_cli(*args, capsys) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


def run_subprocess(*args, cwd=ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "bitangent", *map(str, args)],
                          capture_output=True, text=True, timeout=300, cwd=cwd, check=False)


# -- judges ----------------------------------------------------------------------------------

def check_plan_json(js: dict, doc: dict, planner: str) -> None:
    """The `plan --json` object, field by field."""
    assert set(js) - {"info"} == {"status", "planner", "path", "length", "cpu_seconds",
                                  "nodes_expanded"}
    assert js["status"] in PLAN_STATUSES and js["planner"] == planner
    assert isinstance(js["cpu_seconds"], float) and js["cpu_seconds"] >= 0
    assert isinstance(js["nodes_expanded"], int) and js["nodes_expanded"] >= 0
    assert isinstance(js.get("info", {}), dict)
    path = js["path"]
    assert isinstance(path, list) and all(
        len(p) == 2 and all(isinstance(v, float) for v in p) for p in path)
    if not path:
        assert js["length"] is None
        return
    assert path[0] == doc["robot"]["start"] and path[-1] == doc["robot"]["goal"]
    assert js["length"] == pytest.approx(polyline_length(path), rel=1e-12)
    scene = make_scenario([{"polygon": o["polygon"], "holes": o.get("holes", [])}
                           for o in doc["obstacles"]], doc["robot"]["start"],
                          doc["robot"]["goal"], lo=doc["workspace"]["min"],
                          hi=doc["workspace"]["max"], radius=doc["robot"]["radius"])
    assert_collision_free(path, scene)


def check_run_json(js: dict, doc: dict, planner: str, policy: str) -> None:
    """The `simulate --json` object, field by field, its verdicts recomputed independently."""
    robot = doc["robot"]
    dt, radius, speed = robot["dt"], robot["radius"], robot["speed"]
    assert js["planner"] == planner and js["policy"] == policy and js["dt"] == dt
    assert js["plan_status"] in PLAN_STATUSES
    assert js["status"] in RUN_STATUSES | PLAN_STATUSES - {"solved"}
    assert isinstance(js["collided"], bool)
    rows = js["trajectory"]
    if js["arrival_time"] is None:  # planning failed: no run at all
        assert js["status"] == js["plan_status"] and rows == [] and js["path"] == []
        assert js["collided"] is False
        assert all(js[k] is None for k in ("length", "delay_steps", "delay_time",
                                           "arrival_step", "min_clearance",
                                           "min_people_clearance", "min_static_clearance"))
        return
    path = js["path"]
    assert js["length"] == pytest.approx(polyline_length(path), rel=1e-12)
    # units: seconds, with the step counts beside them
    assert js["delay_time"] == pytest.approx(js["delay_steps"] * dt, rel=1e-12, abs=1e-12)
    assert isinstance(js["arrival_step"], int)
    assert js["arrival_step"] == math.ceil(round(js["arrival_time"] / dt, 9))
    assert js["arrival_time"] >= polyline_length(path) / speed * dt * (1 - 1e-12)
    if policy in ("delay", "paper", "paper_fixed"):
        assert js["arrival_time"] == pytest.approx(
            (js["delay_steps"] + polyline_length(path) / speed) * dt, rel=1e-12)
    # the trajectory: [t, x, y], from the start at t = 0 to the goal at the arrival time
    t = np.array([r[0] for r in rows])
    xy = np.array([r[1:] for r in rows])
    assert all(len(r) == 3 and all(isinstance(v, float) for v in r) for r in rows)
    assert t[0] == 0.0 and xy[0].tolist() == robot["start"]
    assert t[-1] == js["arrival_time"] and xy[-1].tolist() == robot["goal"]
    assert np.all(np.diff(t) > 0)
    moved = np.hypot(*np.diff(xy, axis=0).T)
    assert np.all(moved <= speed / dt * np.diff(t) * (1 + 1e-9) + 1e-12)  # never too fast
    line = LineString(path)
    assert max(line.distance(Point(p)) for p in xy) < 1e-9 * 30  # on the path
    steps = np.arange(0, math.floor(round(js["arrival_time"] / dt, 9)) + 1) * dt
    assert np.abs(t[:, None] - steps[None]).min(axis=0).max() < 1e-9  # every step is a row
    # clearances, judged: static by shapely on the raw polygons, people by the file's motion
    tol = 1e-9 * math.hypot(*np.subtract(doc["workspace"]["max"], doc["workspace"]["min"]))
    static, enters = static_gap(path, doc)
    assert isinstance(js["min_static_clearance"], float)
    if enters:
        assert js["min_static_clearance"] <= static + tol
    else:
        assert js["min_static_clearance"] == pytest.approx(static, abs=tol)
    assert js["static_clearance_to"] in {o["id"] for o in doc["obstacles"]} | {BORDER}
    walks = walks_of_document(doc)
    people, when, who = exact_gap(t, xy, walks, radius)
    sampled, slack = sampled_gap(t, xy, walks, radius, spacing=dt / 50)
    if math.isinf(people):
        assert math.isinf(sampled)
        assert js["min_people_clearance"] is None and js["clearance_mover"] is None
        assert js["clearance_time"] is None
    else:
        assert people <= sampled + 1e-12 and sampled - people <= slack + 1e-12  # judges agree
        assert js["min_people_clearance"] == pytest.approx(people, abs=1e-9)
        assert 0 <= js["clearance_time"] <= js["arrival_time"]
        if abs(people) > 1e-6:  # a unique closest moment: the same one
            assert (js["clearance_mover"], js["clearance_time"]) == (who, pytest.approx(when))
    gaps = [g for g in (static, None if math.isinf(people) else people) if g is not None]
    assert js["min_clearance"] == pytest.approx(min(gaps), abs=1e-9)
    assert min(abs(g) for g in gaps) > 1e-6, "too close to touching to judge `collided`"
    assert js["collided"] == (enters or min(gaps) < -tol)


def check_run_code(code: int, js: dict) -> None:
    assert code == (0 if js["status"] == "arrived" and not js["collided"] else 1)


# -- plan ----------------------------------------------------------------------------------

@pytest.mark.parametrize("planner", ["pst", "vct", "visibility"])
def test_plan_solved_exits_0_with_one_json_object(planner, tmp_path, capsys):
    doc = document()
    code, out, err = run_cli("plan", write(tmp_path, "s.json", doc), "--planner", planner,
                             "--json", capsys=capsys)
    assert (code, err) == (0, "") and out.count("\n") == 1
    js = json.loads(out)
    assert js["status"] == "solved"
    check_plan_json(js, doc, planner)


def test_plan_as_a_subprocess_human_and_json(tmp_path):
    doc = document()
    path = write(tmp_path, "s.json", doc)
    done = run_subprocess("plan", path, "--json")
    assert (done.returncode, done.stderr) == (0, "")
    js = json.loads(done.stdout)
    check_plan_json(js, doc, "pst")
    human = run_subprocess("plan", path)
    assert human.returncode == 0
    head, waypoints = human.stdout.splitlines()
    assert head.startswith("pst: solved, length ")
    assert float(re.search(r"length ([\d.]+)", head).group(1)) == pytest.approx(js["length"],
                                                                               rel=1e-4)
    assert f"{len(js['path'])} waypoints" in head
    shown = [tuple(map(float, p)) for p in re.findall(r"\(([-\d.]+), ([-\d.]+)\)", waypoints)]
    assert np.allclose(shown, js["path"], atol=5e-4)


@pytest.mark.parametrize("status", sorted(FAILURES))
def test_plan_failure_is_its_status_and_a_documented_nonzero_code(status, tmp_path, capsys):
    doc, planner, options = FAILURES[status]
    code, out, err = run_cli("plan", write(tmp_path, "s.json", doc), "--planner", planner,
                             *options, "--json", capsys=capsys)
    js = json.loads(out)
    assert js["status"] == status and err == ""
    check_plan_json(js, doc, planner)
    assert code in CODES and code != 3
    assert code == 1 and js["path"] == []  # a budget that ran out before any path too


def test_budget_exhausted_after_a_path_was_found_follows_the_documentation(tmp_path, capsys):
    """A search stopped by its budget may still return a path: README's code for that (0, a
    path was found, if it gives none)."""
    doc = document()
    code, out, _ = run_cli("plan", write(tmp_path, "s.json", doc), "-o", "search=exhaustive",
                           "-o", "max_nodes=10", "--json", capsys=capsys)
    js = json.loads(out)
    assert js["status"] == "budget_exhausted" and js["path"]
    check_plan_json(js, doc, "pst")
    assert code == BUDGET_CODE


def test_plan_failure_as_a_subprocess(tmp_path):
    doc, planner, _ = FAILURES["invalid_goal"]
    done = run_subprocess("plan", write(tmp_path, "s.json", doc), "--planner", planner)
    assert done.returncode == 1 and done.stderr == ""
    assert done.stdout.startswith("pst: invalid_goal")


BAD_DOCUMENTS = {  # what is wrong -> (file text or document, a word the message must name)
    "not JSON": ("{workspace: ", None),
    "a missing key": ({k: v for k, v in BASE.items() if k != "robot"}, "robot"),
    "a misspelled key": (document({"raduis": 0.5}), "raduis"),
    "a non-numeric number": (document({"radius": "big"}), "radius"),
    "a non-finite number": (json.dumps(document({"speed": float("nan")})), "speed"),
    "a number beyond 1e12": (document({"goal": [19, 2e13]}), "goal"),
    "a polygon of two points": (document(obstacles=[{"polygon": [[1, 1], [2, 2], [1, 1]]}]),
                                "polygon"),
    "a polygon of zero area": (document(obstacles=[{"polygon": [[3, 3], [4, 4], [5, 5]]}]),
                               "polygon"),
    "crossing edges": (document(obstacles=[{"polygon": [[3, 3], [5, 5], [5, 3], [3, 5]]}]),
                       "polygon"),
    "a hole outside its polygon": (
        document(obstacles=[{"polygon": rect(3, 3, 5, 5), "holes": [rect(6, 6, 7, 7)]}]),
        "holes"),
    "a negative size": (document({"radius": -1}), "radius"),
}


@pytest.mark.parametrize("command", ["plan", "simulate"])
@pytest.mark.parametrize("problem", list(BAD_DOCUMENTS))
def test_malformed_file_exits_2_with_one_line_naming_the_field(problem, command, tmp_path,
                                                               capsys):
    """Each kind of bad file README lists; with --json, stdout holds one error object."""
    text, field = BAD_DOCUMENTS[problem]
    code, out, err = run_cli(command, write(tmp_path, "bad.json", text), "--json",
                             capsys=capsys)
    assert code == 2
    assert err.startswith("bitangent: error: ") and err.count("\n") == 1, err
    assert "Traceback" not in err and "internal error" not in err
    js = json.loads(out)
    assert set(js) == {"status", "message"} and js["status"] == "error"
    assert js["message"] in err
    if field:
        assert field in err, err


def test_a_bad_study_config_exits_2_naming_the_key(tmp_path, capsys):
    """(Bad flags and -o options: tests/test_cli_bad_input.py.)"""
    config = write(tmp_path, "bad.yaml", "seedz: 3\n")
    code, out, err = run_cli("experiment", "--config", config, "--out", tmp_path / "out",
                             capsys=capsys)
    assert code == 2 and out == "" and err.startswith("bitangent: error: ") and "seedz" in err
    assert not (tmp_path / "out" / "rows.csv").exists()


def test_malformed_input_as_a_subprocess(tmp_path):
    done = run_subprocess("plan", write(tmp_path, "bad.json", document({"radius": -1})))
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.startswith("bitangent: error: ") and "radius" in done.stderr


def test_exit_code_3_never_on_mutated_files(tmp_path, capsys):
    """Whatever a file holds, the answer is a status or a message, never an internal error."""
    rng = np.random.default_rng(10)
    odd = [None, True, "x", -1, 0, 1e-300, 1e300, [], [1], {}, [[1, 2]], float("inf")]
    base = document(moving=PEOPLE)
    places = [("robot", k) for k in base["robot"]] + [("workspace", "min"), ("workspace", "max")]
    for k in range(40):
        doc = copy.deepcopy(base)
        for _ in range(int(rng.integers(1, 3))):
            where = places[int(rng.integers(len(places)))]
            doc[where[0]][where[1]] = copy.deepcopy(odd[int(rng.integers(len(odd)))])
        path = write(tmp_path, f"m{k}.json", doc)
        command = "plan" if k % 2 else "simulate"
        code, _, err = run_cli(command, path, "--json", capsys=capsys)
        assert code in (0, 1, 2), (doc, err)


# -- simulate ------------------------------------------------------------------------------

@pytest.mark.parametrize("policy", ["delay", "wait", "paper", "paper_fixed"])
def test_simulate_json_is_judged_independently(policy, tmp_path, capsys):
    doc = document(moving=PEOPLE)
    code, out, err = run_cli("simulate", write(tmp_path, "s.json", doc), "--policy", policy,
                             "--json", capsys=capsys)
    assert err == ""
    js = json.loads(out)
    check_run_json(js, doc, "pst", policy)
    check_run_code(code, js)
    if policy in ("delay", "wait"):
        assert (js["status"], js["collided"], code) == ("arrived", False, 0)
        assert js["delay_time"] > 0  # walker forces a wait: the case means something
    else:
        assert js["status"] == "arrived" and js["collided"] and code == 1


def test_simulate_collided_under_paper_as_a_subprocess(tmp_path):
    doc = builtin_scenario("crossing").to_dict()
    done = run_subprocess("simulate", write(tmp_path, "crossing.json", doc), "--policy",
                          "paper", "--json")
    js = json.loads(done.stdout)
    check_run_json(js, doc, "pst", "paper")
    assert js["status"] == "arrived" and js["collided"] and js["min_people_clearance"] < 0
    assert done.returncode == 1 and done.stderr == ""


@pytest.mark.parametrize("policy", ["delay", "wait"])
def test_no_safe_schedule_exits_1_and_reports_the_collision(policy, tmp_path, capsys):
    doc = document(moving=SITTER)   # someone stands on the goal for ever
    code, out, _ = run_cli("simulate", write(tmp_path, "s.json", doc), "--policy", policy,
                           "--d-max", "10", "--json", capsys=capsys)
    js = json.loads(out)
    check_run_json(js, doc, "pst", policy)
    assert (js["status"], js["collided"], code) == ("no_safe_schedule", True, 1)
    assert js["min_people_clearance"] == pytest.approx(-1.0, abs=1e-9)
    assert js["clearance_mover"] == "sitter"


def test_simulate_planning_failure_exits_1_with_nulls(tmp_path, capsys):
    doc = document({"start": [10, 5]}, moving=PEOPLE)
    code, out, _ = run_cli("simulate", write(tmp_path, "s.json", doc), "--json",
                           capsys=capsys)
    js = json.loads(out)
    check_run_json(js, doc, "pst", "delay")
    assert (js["status"], code) == ("invalid_start", 1)


def test_a_point_robot_plan_touching_the_block_is_a_reported_collision(tmp_path, capsys):
    """inflate=false plans for a point: the disc overlaps the block, and the JSON says so."""
    doc = document()
    code, out, _ = run_cli("simulate", write(tmp_path, "s.json", doc), "-o", "inflate=false",
                           "--json", capsys=capsys)
    js = json.loads(out)
    check_run_json(js, doc, "pst", "delay")
    assert js["collided"] and code == 1
    assert js["static_clearance_to"] == "block"
    assert js["min_static_clearance"] == pytest.approx(-0.5, abs=1e-9)


def test_simulate_human_summary_says_what_the_json_says(tmp_path, capsys):
    path = write(tmp_path, "s.json", document(moving=PEOPLE))
    _, out, _ = run_cli("simulate", path, "--json", capsys=capsys)
    js = json.loads(out)
    code, text, _ = run_cli("simulate", path, capsys=capsys)
    assert code == 0 and text.count("\n") == 1
    assert text.startswith("pst + delay: arrived")
    assert f"at step {js['arrival_step']} ({js['arrival_time']:.2f} s)" in text
    shown = float(re.search(r"min clearance to people ([-\d.e]+)", text).group(1))
    assert shown == pytest.approx(js["min_people_clearance"], abs=5e-4)
    assert "no collision" in text


# -- demo ----------------------------------------------------------------------------------

PNG, GIF = b"\x89PNG\r\n\x1a\n", b"GIF8"


def test_demo_writes_its_pictures_and_prints_a_summary(tmp_path, capsys, monkeypatch):
    """`bitangent demo` in-process, its animation cut to a few frames: the 150-frame GIF
    alone takes some 15 s, and test_animation covers the animation itself."""
    import bitangent.cli.demo as demo

    full, asked = demo.animate, []
    monkeypatch.setattr(demo, "animate", lambda *args, **kw: asked.append(kw) or full(*args, **{
        **kw, "max_frames": 4}))
    out_dir = tmp_path / "demo"
    code, stdout, _ = run_cli("demo", "--out", out_dir, capsys=capsys)
    assert code == 0
    pictures = {"static.png": PNG, "crossing.gif": GIF, "crossing_frames.png": PNG}
    for name, magic in pictures.items():
        data = (out_dir / name).read_bytes()
        assert data.startswith(magic) and len(data) > 1000, name
    lines = stdout.splitlines()
    shown = {Path(line.split("picture: ")[1]).name for line in lines
             if line.startswith("picture: ")}
    assert shown == set(pictures)
    rows = {line.split()[0]: line.split() for line in lines
            if line.split()[:1] in (["pst"], ["vct"], ["visibility"])}
    assert set(rows) == {"pst", "vct", "visibility"}
    exact = bitangent.plan(builtin_scenario("demo"), "visibility").length
    for name, row in rows.items():
        assert row[1] == "solved" and float(row[2]) >= round(exact, 3)
        assert float(row[3].rstrip("%")) == pytest.approx((float(row[2]) / exact - 1) * 100,
                                                          abs=0.01)
    assert rows["visibility"][2:4] == [f"{exact:.3f}", "0.00%"]
    policies = {line.split()[0]: line.split() for line in lines
                if line.split()[:1] in (["delay"], ["wait"])}
    assert set(policies) == {"delay", "wait"}
    assert all(row[1] == "arrived" and row[-1] == "False" for row in policies.values())
    assert float(policies["wait"][3]) <= float(policies["delay"][3])  # arrival, seconds
    assert asked == [{"fps": 10, "max_frames": 150}]  # a GIF of 15 s at the most
    assert "planner     status      length  vs exact  nodes       ms" in lines
    assert "policy  status    delay s  arrival s  min gap  collided" in lines


def test_demo_json_is_judged_independently(tmp_path, capsys, monkeypatch):
    """The same demo with --json; the pictures (checked above) are skipped to keep it quick."""
    import bitangent.cli.demo as demo

    for name in ("compare_figure", "animate", "frames_figure"):
        monkeypatch.setattr(demo, name, lambda *args, **kw: next(
            a for a in args if isinstance(a, str)))
    code, out, _ = run_cli("demo", "--out", tmp_path / "demo", "--json", capsys=capsys)
    assert code == 0
    js = json.loads(out)
    assert Path(js["picture"]).name == "static.png"
    doc = builtin_scenario("demo").to_dict()
    for planner, result in zip(("pst", "vct", "visibility"), js["results"]):
        check_plan_json(result, doc, planner)
        assert result["status"] == "solved"
    exact = js["results"][2]["length"]
    assert all(r["length"] >= exact * (1 - 1e-9) for r in js["results"])
    crossing = builtin_scenario("crossing").to_dict()
    assert [Path(p).name for p in js["crossing"]["pictures"]] == ["crossing.gif",
                                                                  "crossing_frames.png"]
    runs = js["crossing"]["runs"]
    assert [r["policy"] for r in runs] == ["delay", "wait"]
    for run in runs:
        assert set(run) == {"status", "policy", "delay_steps", "delay_time", "arrival_step",
                            "arrival_time", "min_clearance", "collided"}
        assert run["delay_time"] == pytest.approx(run["delay_steps"] * crossing["robot"]["dt"])
        assert (run["status"], run["collided"]) == ("arrived", False)
        assert run["min_clearance"] >= 0
    assert runs[1]["arrival_time"] <= runs[0]["arrival_time"]


# -- experiment ----------------------------------------------------------------------------

TINY = {"seeds": 2, "n_static": [2], "n_dynamic": [2, 4], "planners": ["pst", "visibility"],
        "policies": ["delay", "paper"], "bootstrap": 50}


def test_experiment_writes_its_outputs_and_prints_the_headline(tmp_path):
    """A tiny config, its seeds overridden on the command line, figures and all."""
    config = write(tmp_path, "tiny.yaml", yaml.safe_dump(TINY))
    out_dir = tmp_path / "study"
    done = run_subprocess("experiment", "--config", config, "--seeds", 1, "--jobs", 1,
                          "--out", out_dir)
    assert done.returncode == 0, done.stderr
    assert "invariants: all hold" in done.stdout
    n_rows = 1 * 1 * 2 * 2 * 2   # seeds, n_static, n_dynamic, planners, policies
    assert re.search(rf"^{n_rows} rows in [\d.]+ s -> {re.escape(str(out_dir))}$",
                     done.stdout, re.M), done.stdout
    assert {p.name for p in out_dir.iterdir()} == {"rows.csv", "config.yaml", "summary.json",
                                                   "summary.md", "figures"}
    figures = list((out_dir / "figures").iterdir())
    assert len(figures) >= 5 and all(p.read_bytes().startswith(PNG) for p in figures)
    written = yaml.safe_load((out_dir / "config.yaml").read_text())
    assert {k: written[k] for k in TINY} == {**TINY, "seeds": 1}
    check_rows(read_rows(out_dir / "rows.csv"), n_rows)
    summary = json.loads((out_dir / "summary.json").read_text())
    assert all(i["holds"] for i in summary["invariants"].values())
    assert "# Study summary" in (out_dir / "summary.md").read_text()


def read_rows(path) -> list[dict]:
    return list(csv.DictReader(path.read_text(encoding="utf-8").splitlines()))


def check_rows(rows: list[dict], n_rows: int) -> None:
    """Each row read back from the CSV: one per seed, cell, planner and policy, in the units
    the column names say, the optimality gap against the exact planner's row."""
    assert len(rows) == n_rows
    keys = {(r["seed"], r["n_dynamic"], r["planner"], r["policy"]) for r in rows}
    assert len(keys) == n_rows
    exact = {(r["seed"], r["n_dynamic"], r["policy"]): float(r["path_length"])
             for r in rows if r["planner"] == "visibility"}
    for r in rows:
        assert r["static_status"] == "solved" and r["variant"] == "default"
        dt = 0.1  # the study's scenes
        arrival_s, arrival_steps = float(r["T_arr_s"]), int(r["T_arr_steps"])
        assert arrival_steps == math.ceil(round(arrival_s / dt, 6))
        assert arrival_s >= float(r["path_length"]) / 4.0 * dt * (1 - 1e-9)  # at most speed 4
        gap = float(r["path_length"]) / exact[(r["seed"], r["n_dynamic"], r["policy"])] - 1
        assert float(r["opt_gap"]) == pytest.approx(gap, abs=1e-8)
        assert r["collided"] in ("true", "false")
        collided_by_clearance = min(float(r["min_static_clearance"]),
                                    float(r["min_dyn_clearance"])) < -1e-6
        assert (r["collided"] == "true") == collided_by_clearance
