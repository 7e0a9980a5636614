"""Tests written against mutmut's surviving mutants of bitangent.cli (docs/testing.md,
"Mutation testing", cli).

docs/cli.md is the command line's reference: every subcommand with its description, each
argument with its metavar, default, choices and help, and the epilogs. It is committed and
reviewed; the test says when the parser no longer matches it. After a deliberate change,
rewrite it with `python tests/test_mutants_cli.py` and review the diff.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
from pathlib import Path

import bitangent
from bitangent.cli import main
from bitangent.cli.main import _parser

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "cli.md"
CRATE = str(ROOT / "examples" / "crate.json")  # 100 x 100: a diagonal of 141, four decimals
CROSSING = str(Path(bitangent.__file__).parent / "data" / "crossing.json")
HEAD = ("# Command-line reference\n\nEvery `bitangent` subcommand and its arguments, as the "
        "parser defines them (`bitangent COMMAND --help` prints the same, formatted). "
        "Checked by tests/test_mutants_cli.py; rewrite with `python tests/test_mutants_cli.py`.\n")


def _argument(action: argparse.Action) -> str:
    flags = ", ".join(f"`{f}`" for f in action.option_strings) or f"`{action.dest}`"
    facts = [f"metavar {action.metavar}"] if action.metavar else []
    if action.nargs not in (None, 0):
        facts.append(f"nargs {action.nargs}")
    if action.choices:
        facts.append("one of " + ", ".join(map(str, action.choices)))
    if action.default not in (None, False, argparse.SUPPRESS):
        facts.append(f"default {action.default!r}")
    if action.required and action.option_strings:
        facts.append("required")
    if isinstance(action, argparse._VersionAction):
        facts.append("prints " + action.version.replace(bitangent.__version__, "VERSION"))
    if isinstance(action, argparse._StoreTrueAction):
        facts.append("a switch")
    elif isinstance(action, argparse._AppendAction):
        facts.append("repeatable")
    if action.type is not None:
        probe = [v for v in ("-1", "0", "0.5", "1", "x") if _reads(action.type, v)]
        facts.append("reads " + (", ".join(probe) or "none of -1, 0, 0.5, 1, x"))
    extra = f" ({'; '.join(facts)})" if facts else ""
    return f"- {flags}{extra}: {action.help or '(no help text)'}"


def _reads(kind, text: str) -> bool:
    try:
        kind(text)
    except (argparse.ArgumentTypeError, ValueError, TypeError):
        return False
    return True


def _block(title: str, parser: argparse.ArgumentParser, summary: str | None) -> list[str]:
    lines = ["", f"## {title}", ""]
    lines += [f"Usage starts `{parser.prog}`; flags may "
              + ("be abbreviated" if parser.allow_abbrev else "not be abbreviated") + ".", ""]
    if summary:
        lines += [f"Summary: {summary}", ""]
    if parser.description:
        lines += [parser.description, ""]
    for action in parser._actions:
        if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
            continue
        lines.append(_argument(action))
    groups = [g for g in parser._mutually_exclusive_groups]
    for g in groups:
        lines.append("- not together: " + ", ".join(f"`{a.option_strings[0]}`"
                                                     for a in g._group_actions))
    if parser.epilog:
        lines += ["", "```text", parser.epilog, "```"]
    return lines


def reference() -> str:
    parser = _parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    helps = {c.dest: c.help for c in sub._choices_actions}
    lines = _block("bitangent", parser, None)
    lines += ["", f"A subcommand ({'required' if sub.required else 'optional'}; `{sub.dest}`): "
              + ", ".join(sub.choices) + "."]
    for name, command in sub.choices.items():
        lines += _block(f"bitangent {name}", command, helps[name])
    return HEAD + "\n".join(lines) + "\n"


def test_the_parser_is_the_documented_reference():
    assert reference() == DOC.read_text(encoding="utf-8"), (
        "the parser and docs/cli.md differ: if the change is meant, run "
        "`python tests/test_mutants_cli.py` and review the diff")



def _run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out.splitlines(), out.err


def test_plan_prints_a_summary_and_the_path_to_a_millionth_of_the_extent(capsys):
    code, lines, _ = _run(capsys, "plan", CRATE)
    _, js, _ = _run(capsys, "plan", CRATE, "--json")
    result = json.loads(js[0])
    assert code == 0 and len(lines) == 2
    assert re.fullmatch(rf"pst: solved, length {result['length']:.7g}, 7 waypoints, \d+ nodes, "
                        r"\d+\.\d\d ms", lines[0]), lines[0]
    assert lines[1].startswith("path: (5.0000, 5.0000) -> (19.5000, 30.3090) -> ")
    assert lines[1] == "path: " + " -> ".join(f"({x:.4f}, {y:.4f})" for x, y in result["path"])


def test_a_failed_plan_prints_its_status_and_reason_on_one_line(capsys):
    argv = ("plan", CRATE, "--planner", "vct", "-o", "max_nodes=1")
    code, lines, _ = _run(capsys, *argv)
    _, js, _ = _run(capsys, *argv, "--json")
    reason = json.loads(js[0])["info"]["reason"]
    assert code == 1 and len(lines) == 1 and "node budget ran out" in reason
    assert re.fullmatch(r"vct: budget_exhausted \(\d+\.\d\d ms\): " + re.escape(reason), lines[0])


def test_plan_draws_and_exports_and_names_both_unless_json(tmp_path, capsys):
    png, geojson = tmp_path / "plan.png", tmp_path / "plan.geojson"
    code, lines, _ = _run(capsys, "plan", CRATE, "--plot", png, "--tree", "--export", geojson)
    assert code == 0 and lines[-2:] == [f"picture: {png}", f"export: {geojson}"]
    assert png.read_bytes().startswith(b"\x89PNG") and json.loads(geojson.read_text())
    png.unlink()
    code, lines, _ = _run(capsys, "plan", CRATE, "--plot", png, "--export", geojson, "--json")
    assert code == 0 and len(lines) == 1 and json.loads(lines[0])["status"] == "solved"
    assert png.exists()


def test_simulate_writes_the_frames_the_animation_and_the_export_it_names(tmp_path, capsys,
                                                                           monkeypatch):
    import bitangent.viz as viz

    full = viz.animate  # a few frames: the animation itself is test_animation's
    monkeypatch.setattr(viz, "animate", lambda *a, **kw: full(*a, **{**kw, "max_frames": 3}))
    gif, png, csv = tmp_path / "run.gif", tmp_path / "frames.png", tmp_path / "run.csv"
    code, lines, err = _run(capsys, "simulate", CROSSING, "--gif", gif, "--frames", png,
                            "--export", csv)
    assert code == 0 and err == ""
    assert gif.read_bytes().startswith(b"GIF8") and png.read_bytes().startswith(b"\x89PNG")
    assert csv.read_text().splitlines()[0] == "kind,id,t,x,y"
    assert lines[-3:] == [f"picture: {gif}", f"picture: {png}", f"export: {csv}"]


def test_simulate_zooms_and_leaves_the_names_out_when_asked(tmp_path, capsys, monkeypatch):
    import bitangent.viz as viz

    full, seen = viz.animate, []

    def few_frames(*a, **kw):
        seen.append({k: kw.get(k) for k in ("labels", "around")})
        return full(*a, **{**kw, "max_frames": 2})

    monkeypatch.setattr(viz, "animate", few_frames)
    gifs = [tmp_path / "whole.gif", tmp_path / "zoomed.gif"]
    assert _run(capsys, "simulate", CROSSING, "--gif", gifs[0])[0] == 0
    assert _run(capsys, "simulate", CROSSING, "--gif", gifs[1], "--zoom", "1.5",
                "--no-names")[0] == 0
    assert seen == [{"labels": True, "around": None}, {"labels": False, "around": 1.5}]
    assert gifs[0].read_bytes() != gifs[1].read_bytes()


def test_simulate_with_no_run_to_draw_says_so_and_draws_nothing(tmp_path, capsys):
    png = tmp_path / "frames.png"
    code, _, err = _run(capsys, "simulate", CRATE, "--planner", "vct", "-o", "max_nodes=1",
                        "--frames", png)
    assert code == 1 and not png.exists()
    assert err == ("bitangent: warning: no picture written: there is no run to draw "
                   "(status budget_exhausted)\n")



def test_main_reads_the_command_line_after_the_program_name(capsys, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["bitangent", "plan", CRATE, "--json"])
    assert main() == 0 and json.loads(capsys.readouterr().out)["status"] == "solved"


def test_json_errors_follow_a_json_flag_only_before_the_first_double_dash(capsys):
    """After `--` every word is a file name, `--json` too: an error is JSON only if the
    flag came before it."""
    code, lines, _ = _run(capsys, "plan", "--json", "--", "nonexistent.json")
    assert code == 2 and json.loads(lines[0])["status"] == "error"
    code, lines, err = _run(capsys, "plan", "--", "--json", "--")
    assert code == 2 and lines == [] and err.startswith("bitangent: error: ")


def test_a_reader_that_leaves_early_is_fine_and_stdout_goes_nowhere(tmp_path, monkeypatch):
    """`bitangent plan ... | head`: a BrokenPipeError exits 0, stdout then points to devnull."""
    cli = sys.modules["bitangent.cli.main"]  # (bitangent.cli.main is also the function)

    def leave(args):
        raise BrokenPipeError

    monkeypatch.setattr(cli, "cmd_plan", leave)
    with open(tmp_path / "out", "w") as out:
        monkeypatch.setattr(sys, "stdout", out)
        assert cli.main(["plan", CRATE]) == 0
        os.write(out.fileno(), b"after")
    assert (tmp_path / "out").read_bytes() == b""


if __name__ == "__main__":
    DOC.write_text(reference(), encoding="utf-8")
    sys.exit(0)
