"""Tests written against mutmut's surviving mutants of bitangent.cli (docs/testing.md,
"Mutation testing", cli).

docs/cli.md is the command line's reference: every subcommand with its description, each
argument with its metavar, default, choices and help, and the epilogs. It is committed and
reviewed; the test says when the parser no longer matches it. After a deliberate change,
rewrite it with `python tests/test_mutants_cli.py` and review the diff.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import bitangent
from bitangent.cli.main import _parser

DOC = Path(__file__).resolve().parents[1] / "docs" / "cli.md"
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


if __name__ == "__main__":
    DOC.write_text(reference(), encoding="utf-8")
    sys.exit(0)
