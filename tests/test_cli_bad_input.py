"""Every flag and every planner option, given a bad value: exit 2, one line on stderr naming
the flag or option, nothing on stdout; with --json, exactly one JSON error object. Refused
before any work, never a traceback, never exit 3.

The bulk runs in-process (`bitangent.cli.main`); a handful run as real subprocesses.
"""

from __future__ import annotations

import json
import pathlib
import re
import subprocess
import sys

import pytest

import bitangent
from bitangent.cli import main
from bitangent.planners import PLANNERS
from bitangent.viz import outputs

ROOT = pathlib.Path(__file__).resolve().parents[1]
CRATE = str(ROOT / "examples" / "crate.json")
CROSSING = str(pathlib.Path(bitangent.__file__).parent / "data" / "crossing.json")
MISSING = "/nonexistent-bitangent-folder"


def _bad_texts(spec) -> list[str]:
    """Values typed on a command line that the option must refuse: wrong words, wrong types,
    and one step beyond each end of its range."""
    if spec.kind is bool:
        return ["maybe", "2", "", "truee"]
    if spec.kind is str:
        return ["nope", "", spec.choices[0].upper()]
    beyond = [str(spec.low - 1 if not spec.low_open else spec.low), str(spec.high * 2)]
    words = ["abc", "nan", "inf", "true"] + ([] if spec.none else ["null"])
    return words + beyond + (["2.5"] if spec.kind is int else [])


OPTION_CASES = [(name, spec.name, text) for name, cls in sorted(PLANNERS.items())
                for spec in cls.option_specs for text in _bad_texts(spec)]


# (argv, the word the one-line message must contain); {tmp} is a folder of the test's own,
# {file} a file that exists in it
FLAG_CASES = [
    (["plan", "{tmp}/none.json"], "none.json"),
    (["plan", CRATE, "--planner", "astar"], "--planner"),
    (["plan", CRATE, "-o", "max_nodes"], "--option"),
    (["plan", CRATE, "-o", "=5"], "--option"),
    (["plan", CRATE, "-o", "max_nodes=5", "-o", "max_nodes=6"], "max_nodes"),
    (["plan", CRATE, "-o", "colour=red"], "colour"),
    (["plan", CRATE, "--planner", "visibility", "-o", "sides=64"], "sides"),
    (["plan", CRATE, "--plot", f"{MISSING}/x.png"], "--plot"),
    (["plan", CRATE, "--plot", "{tmp}/out.txt"], "--plot"),
    (["plan", CRATE, "--plot", "{tmp}/noextension"], "--plot"),
    (["plan", CRATE, "--plot", "{tmp}"], "--plot"),
    (["plan", CRATE, "--tree"], "--tree"),
    (["plan", CRATE, "--colour"], "--colour"),
    (["simulate", CROSSING, "--policy", "fast"], "--policy"),
    (["simulate", CROSSING, "--d-max", "-1"], "--d-max"),
    (["simulate", CROSSING, "--d-max", "2.5"], "--d-max"),
    (["simulate", CROSSING, "--d-max", "abc"], "--d-max"),
    (["simulate", CROSSING, "--max-delay", "-1"], "--max-delay"),
    (["simulate", CROSSING, "--max-delay", "nan"], "--max-delay"),
    (["simulate", CROSSING, "--max-delay", "abc"], "--max-delay"),
    (["simulate", CROSSING, "--max-delay", "5", "--d-max", "5"], "--max-delay"),
    (["simulate", CROSSING, "--people-margin", "-0.1"], "--people-margin"),
    (["simulate", CROSSING, "--people-margin", "inf"], "--people-margin"),
    (["simulate", CROSSING, "--gif", f"{MISSING}/x.gif"], "--gif"),
    (["simulate", CROSSING, "--gif", "{tmp}/run.avi"], "--gif"),
    (["simulate", CROSSING, "--frames", "{tmp}/out.txt"], "--frames"),
    (["simulate", CROSSING, "--frames", f"{MISSING}/x.png"], "--frames"),
    (["simulate", CROSSING, "--predictor", "last2"], "--predictor"),
    (["simulate", CROSSING, "-o", "time_limit_s=-1"], "time_limit_s"),
    (["demo", "--out", f"{MISSING}/dir"], "--out"),
    (["demo", "--out", "{file}"], "--out"),
    (["experiment", "--seeds", "0"], "--seeds"),
    (["experiment", "--seeds", "-1"], "--seeds"),
    (["experiment", "--seeds", "abc"], "--seeds"),
    (["experiment", "--jobs", "0"], "--jobs"),
    (["experiment", "--jobs", "1.5"], "--jobs"),
    (["experiment", "--out", "{file}"], "--out"),
    (["experiment", "--out", f"{MISSING}/dir"], "--out"),
    (["experiment", "--config", "{tmp}/none.yaml"], "none.yaml"),
    (["experiment", "--config", "{tmp}/scene.yaml"], "scene.robot_radius"),
    (["experiment", "--config", "{tmp}/twice.yaml"], "seeds"),
    (["experiment", "--config", "{tmp}/far.yaml"], "scene.start: (5000, 5000) must lie in"),
    (["experiment", "--config", "{tmp}/empty.yaml"], "the config is empty"),
    (["experiment", "--config", "{tmp}/edge.yaml"], "scene.goal: (795, 300) must lie in"),
    (["experiment", "--config", "{tmp}/crowded.yaml", "--out", "{tmp}/out"],
     "cannot place 4 static obstacles"),
    (["launch"], "launch"),
    ([], "command"),
]
JSON_COMMANDS = ("plan", "simulate", "demo")


@pytest.fixture
def tmp(tmp_path):
    (tmp_path / "file").write_text("not a folder")
    (tmp_path / "scene.yaml").write_text("seeds: 2\nscene: {robot_radius: -1}\n")
    (tmp_path / "twice.yaml").write_text("seeds: 2\nseeds: 3\n")
    # a start far outside hung the scene generator (no obstacle could ever be placed)
    (tmp_path / "empty.yaml").write_text("# the study's config\n")
    (tmp_path / "far.yaml").write_text("seeds: 1\nscene: {start: [5000, 5000]}\n")
    (tmp_path / "edge.yaml").write_text("seeds: 1\nscene: {goal: [795, 300]}\n")
    (tmp_path / "crowded.yaml").write_text("seeds: 1\nn_static: [4]\nn_dynamic: [2]\n"
                                           "planners: [pst]\npolicies: [delay]\n"
                                           "scene: {sg_clearance: 1000}\n")
    return tmp_path


def _filled(argv, tmp) -> list[str]:
    return [a.replace("{tmp}", str(tmp)).replace("{file}", str(tmp / "file")) for a in argv]


def _refused(capsys, argv) -> str:
    """Run the CLI; check exit 2, nothing on stdout, one error line; return the message."""
    code = main(argv)
    out = capsys.readouterr()
    assert code == 2, (argv, code, out)
    assert out.out == "", out.out
    assert out.err.count("\n") == 1 and out.err.startswith("bitangent: error: "), out.err
    assert "Traceback" not in out.err
    return out.err.removeprefix("bitangent: error: ").rstrip("\n")


def _refused_as_json(capsys, argv) -> str:
    """With --json: stdout holds exactly one object {"status": "error", "message": ...},
    the same message as the one line on stderr."""
    code = main(argv + ["--json"])
    out = capsys.readouterr()
    assert code == 2, (argv, code, out)
    assert out.out.count("\n") == 1
    error = json.loads(out.out)
    assert error == {"status": "error", "message": error["message"]}
    assert out.err == f"bitangent: error: {error['message']}\n"
    return error["message"]


def _no_ffmpeg(monkeypatch):
    monkeypatch.setattr(outputs, "has_ffmpeg", lambda: False)


@pytest.mark.parametrize("argv, named", FLAG_CASES, ids=lambda v: " ".join(v)
                         if isinstance(v, list) else v)
def test_a_bad_flag_is_one_line_naming_it(argv, named, tmp, capsys):
    argv = _filled(argv, tmp)
    whole = re.compile(rf"(?<![\w-]){re.escape(named)}(?![\w-])")  # the flag, as a word
    assert whole.search(_refused(capsys, argv))
    if argv and argv[0] in JSON_COMMANDS:
        assert whole.search(_refused_as_json(capsys, argv))


@pytest.mark.parametrize("planner, option, text", OPTION_CASES)
def test_a_bad_planner_option_is_one_line_naming_it(planner, option, text, capsys):
    argv = ["plan", CRATE, "--planner", planner, "-o", f"{option}={text}"]
    message = _refused(capsys, argv)
    assert f"planner {planner!r}: option {option}=" in message and "expected" in message
    assert _refused_as_json(capsys, argv) == message


def test_an_mp4_without_ffmpeg_says_so(monkeypatch, tmp, capsys):
    _no_ffmpeg(monkeypatch)
    message = _refused(capsys, ["simulate", CROSSING, "--gif", str(tmp / "run.mp4")])
    assert "--gif" in message and "ffmpeg" in message and ".gif" in message


def test_an_mp4_is_taken_when_ffmpeg_is_there(monkeypatch, tmp):
    monkeypatch.setattr(outputs, "has_ffmpeg", lambda: True)
    assert outputs.animation_path(tmp / "run.mp4", "--gif") == str(tmp / "run.mp4")


@pytest.mark.parametrize("planner, option, text, value", [
    ("pst", "max_nodes", "-5", -5), ("pst", "max_nodes", "0", 0),
    ("pst", "max_nodes", "2.5", 2.5), ("pst", "max_depth", "abc", "abc"),
    ("pst", "time_limit_s", "-1", -1), ("pst", "time_limit_s", "nan", float("nan")),
    ("vct", "sides", "1000000", 1_000_000), ("vct", "shortcut", "maybe", "maybe"),
    ("visibility", "inflate", "no way", "no way"),
])
def test_the_api_and_the_cli_refuse_alike(planner, option, text, value, capsys):
    with pytest.raises(bitangent.PlannerError) as refused:
        bitangent.get_planner(planner, **{option: value})
    assert _refused(capsys, ["plan", CRATE, "--planner", planner, "-o",
                             f"{option}={text}"]) == str(refused.value)


def test_an_unknown_option_names_the_valid_ones(capsys):
    message = _refused(capsys, ["plan", CRATE, "-o", "colour=red"])
    assert all(spec.name in message for spec in PLANNERS["pst"].option_specs)


@pytest.mark.parametrize("word, value", [(w, True) for w in ("true", "1", "yes", "on", "TRUE",
                                                             "On")]
                         + [(w, False) for w in ("false", "0", "no", "off", "NO", "Off")])
def test_a_boolean_is_read_from_every_usual_word(word, value):
    assert PLANNERS["pst"].read_options({"shortcut": word}) == {"shortcut": value}
    assert bitangent.get_planner("pst", shortcut=value).options["shortcut"] is value


def test_the_api_takes_only_real_booleans():
    for value in ("no", 0, 1, None):
        with pytest.raises(bitangent.PlannerError, match="shortcut"):
            bitangent.get_planner("pst", shortcut=value)


def test_help_lists_every_option_with_its_default(capsys):
    for command in ("plan", "simulate"):
        with pytest.raises(SystemExit) as done:
            main([command, "--help"])
        assert done.value.code == 0
        text = " ".join(capsys.readouterr().out.split())
        for cls in PLANNERS.values():
            for spec in cls.option_specs:
                assert spec.describe() in text
        assert "time_limit_s=2.0" in text


def test_an_internal_error_with_json_is_one_object(monkeypatch, capsys):
    def broken(*args, **kwargs):
        raise RuntimeError("boom")

    monkeypatch.setattr(sys.modules["bitangent.cli.commands"], "load", broken)
    assert main(["plan", CRATE, "--json"]) == 3
    out = capsys.readouterr()
    assert json.loads(out.out)["status"] == "error" and "boom" in out.err
    assert out.err.count("\n") == 1


# -- what is said rather than refused ------------------------------------------------------

def test_a_point_robot_is_warned_about_on_stderr_and_in_the_json(capsys):
    assert main(["plan", CRATE, "-o", "inflate=false", "--json"]) == 0
    out = capsys.readouterr()
    warnings = json.loads(out.out)["info"]["warnings"]
    assert len(warnings) == 1 and "point robot" in warnings[0]
    assert out.err == f"bitangent: warning: {warnings[0]}\n"
    assert main(["plan", CRATE, "--json"]) == 0
    out = capsys.readouterr()
    assert "warnings" not in json.loads(out.out)["info"] and out.err == ""


def test_a_simulated_point_robot_is_warned_about_too(capsys):
    main(["simulate", CROSSING, "-o", "inflate=off", "--json"])
    out = capsys.readouterr()
    assert "point robot" in json.loads(out.out)["warnings"][0]
    assert out.err.startswith("bitangent: warning: inflate=false")


def test_demo_says_it_made_its_folder(tmp_path, capsys, monkeypatch):
    import bitangent.cli.demo as demo

    monkeypatch.setattr(demo, "run_crossing", lambda out: ([], []))
    monkeypatch.setattr(demo, "_print_crossing", lambda runs, pictures: None)
    assert main(["demo", "--out", str(tmp_path / "new")]) == 0
    assert capsys.readouterr().out.startswith(f"created folder: {tmp_path / 'new'}\n")
    assert main(["demo", "--out", str(tmp_path / "new")]) == 0
    assert "created folder" not in capsys.readouterr().out


# -- as real processes ---------------------------------------------------------------------

def _process(*args):
    return subprocess.run([sys.executable, "-m", "bitangent", *args], capture_output=True,
                          text=True, timeout=120, cwd=ROOT)


@pytest.mark.parametrize("args, named", [
    (["plan", CRATE, "-o", "max_nodes=abc"], "max_nodes"),
    (["plan", CRATE, "--plot", f"{MISSING}/x.png"], "--plot"),
    (["simulate", CROSSING, "--d-max", "-1", "--json"], "--d-max"),
    (["experiment", "--seeds", "0"], "--seeds"),
])
def test_as_a_real_process(args, named):
    done = _process(*args)
    assert done.returncode == 2, done
    assert done.stderr.count("\n") == 1 and named in done.stderr
    if "--json" in args:
        assert json.loads(done.stdout)["status"] == "error"
    else:
        assert done.stdout == ""
