"""The command line, thin over the API.

Exit codes: 0 a path was found (and, for `simulate`, the run arrived without collision),
1 planning failed (no path, invalid start or goal, or a budget ran out before any path; the
printed reason says why) or the run did not arrive safely, 2 the input was malformed (the
message names what and where), 3 an internal error, 4 a path was found but a PST/VCT search
budget ran out first (status `budget_exhausted`): the path is collision-free, but may not be
the tree's best. 4 rather than 0 so that a script checking for success does not take a
possibly longer path for the tree's answer unawares; rather than 1 because the path is usable.

Every value is checked before any work: each flag, each planner option (`-o`, read and
checked by the planner's own option specs, as `get_planner` checks them), and each output
path (its folder and its format). An error is one line on stderr, `bitangent: error: ...`;
with --json, stdout holds exactly one object, `{"status": "error", "message": ...}`. Never a
traceback. A result the status does not fully describe (a point robot planned with
inflate=false) is warned about on stderr, `bitangent: warning: ...`, and in the JSON.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import textwrap

from .. import __version__
from ..errors import BitangentError
from ..planners import DEFAULT_PLANNER, PLANNERS
from ..online import PREDICTORS
from ..motion.policies import MAX_D_MAX
from ..run import FOOTPRINTS, PAPER_LITERAL_POLICY, POLICIES, POLICY_HELP, REPLAN
from .commands import (EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_OK, cmd_demo, cmd_experiment,
                       cmd_plan, cmd_simulate)
from .crowds import add_crowd_commands
from .import_map import add_import_map
from .view import cmd_serve, cmd_view

__all__ = ["main"]

EXIT_HELP = ("Exit codes: 0 a path was found (simulate: and the run arrived safely); "
             "1 planning failed, with its reason, or the run did not arrive safely; "
             "2 malformed input; 3 an internal error; 4 a path was found but a search budget "
             "ran out first (it may not be the tree's best).")


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is a BitangentError: one line naming the flag, exit 2,
    and a JSON error object with --json."""

    def error(self, message):
        raise BitangentError(message)


def _number(low: float, whole: bool = False):
    """An argparse type: a finite number (a whole one if `whole`) >= low."""
    what = "an integer" if whole else "a finite number"

    def read(text: str):
        try:
            value = int(text) if whole else float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and value >= low):
            raise argparse.ArgumentTypeError(f"expected {what} >= {low:g}, got {text!r}")
        return value

    return read


def _options_help() -> str:
    """Every planner's options with their defaults, for --help: an option that several
    planners share is listed once, under all their names."""
    owners: dict = {}
    for name, cls in PLANNERS.items():
        for spec in cls.option_specs:
            owners.setdefault(spec, []).append(name)
    groups: dict = {}
    for spec, names in owners.items():
        groups.setdefault(", ".join(names), []).append(spec)
    lines = textwrap.wrap("planner options (-o KEY=VALUE, shown with their defaults; a "
                          "boolean is true/false, yes/no, on/off or 1/0, in any case):", 88)
    for names, specs in groups.items():
        lines.append(f"  {names}:")
        lines += [textwrap.fill(spec.describe(), 88, initial_indent="    ",
                                subsequent_indent="        ") for spec in specs]
    return "\n".join(lines)


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bitangent", allow_abbrev=False, epilog=EXIT_HELP,
                     description="Tangent-based path planning among polygon obstacles.")
    parser.add_argument("--version", action="version", version=f"bitangent {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    def command(name, help_text, func, **kwargs):
        p = sub.add_parser(name, help=help_text, allow_abbrev=False, **kwargs)
        p.set_defaults(func=func)
        return p

    def with_scenario(name, help_text, func):
        """A subcommand on a scenario file, with the planner choice, options and --json."""
        p = command(name, help_text, func, epilog=f"{_options_help()}\n\n{EXIT_HELP}",
                    formatter_class=argparse.RawDescriptionHelpFormatter)
        p.add_argument("scenario",
                       help="scenario file (.json, .yaml, or a .geojson FeatureCollection)")
        p.add_argument("--planner", choices=sorted(PLANNERS),
                       help="default pst (simulate --online always replans with visibility)")
        p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
        p.add_argument("--option", "-o", action="append", metavar="KEY=VALUE",
                       help="planner option (listed below), e.g. -o shortcut=false")
        _literal_flag(p)
        p.add_argument("--export", metavar="FILE",
                       help="write the result for other tools: .geojson (QGIS), .csv "
                            "(kind,id,t,x,y), .mcap (Foxglove; the maps extra)")
        return p

    p = with_scenario("plan", "plan a path around a scenario's static obstacles", cmd_plan)
    p.add_argument("--plot", metavar="PNG", help="draw the workspace and the path (.png, .pdf, "
                                                 ".svg, ...)")
    p.add_argument("--tree", action="store_true", help="with --plot, draw the explored tree")

    s = with_scenario("simulate", "plan a path and time it among moving people", cmd_simulate)
    s.add_argument("--policy", choices=POLICIES,
                   help="; ".join(f"{k}: {v}" for k, v in POLICY_HELP.items())
                   + f" (default: delay; {PAPER_LITERAL_POLICY} with --paper-literal)")
    s.add_argument("--online", action="store_true",
                   help=f"drive online, replanning every step (--policy {REPLAN})")
    s.add_argument("--predictor", choices=sorted(PREDICTORS),
                   help="; ".join(f"{k}: {p.description}" for k, p in PREDICTORS.items()) +
                        " (default smooth)")
    horizon = s.add_mutually_exclusive_group()
    horizon.add_argument("--d-max", type=_number(0, whole=True), metavar="STEPS",
                         help=f"largest start delay, in steps (default 2000, at most "
                              f"{MAX_D_MAX})")
    horizon.add_argument("--max-delay", type=_number(0), metavar="SECONDS",
                         help=f"largest start delay, in seconds (rounded down to a step; "
                              f"at most {MAX_D_MAX} steps)")
    s.add_argument("--people-margin", type=_number(0), metavar="DISTANCE",
                   help="clearance kept from people beyond touching (default: the file's "
                        "robot.people_margin, else 0)")
    s.add_argument("--max-accel", type=_number(1e-9), metavar="A",
                   help="the robot's acceleration limit, distance/s² (default: the file's "
                        "robot.max_accel, else none: instant speed changes); only --online "
                        "honours it")
    s.add_argument("--footprints", choices=FOOTPRINTS, default="polygon",
                   help="a moving polygon is timed and verified as its polygon (default) or "
                        "as its enclosing disc")
    s.add_argument("--gif", metavar="GIF", help="write an animation of the run (.gif; .mp4 "
                                                "with ffmpeg on PATH)")
    s.add_argument("--frames", metavar="PNG", help="write a panel of six instants of the run")
    s.add_argument("--zoom", type=_number(0), metavar="DISTANCE",
                   help="the animation shows only the robot's motion and DISTANCE about it "
                        "(default: the whole workspace)")
    s.add_argument("--no-names", action="store_true",
                   help="the animation does not name the people (for crowds)")

    add_import_map(command, _number)

    d = command("demo", "plan a built-in scenario with every planner and draw it", cmd_demo)
    d.add_argument("--out", default="bitangent_demo",
                   help="folder for the pictures (made if missing; its parent must exist)")
    d.add_argument("--json", action="store_true", help="print the results as JSON")

    e = command("experiment", "the paper's study: PST vs VCT over seeded scenes",
                cmd_experiment)
    e.add_argument("--config", metavar="FILE", help="YAML or JSON experiment configuration")
    e.add_argument("--seeds", type=_number(1, whole=True), help="scenes per cell (default 200)")
    e.add_argument("--jobs", type=_number(1, whole=True),
                   help="worker processes (default: all cores)")
    e.add_argument("--out", default="study_results",
                   help="folder for rows, stats, figures (made if missing; its parent must "
                        "exist)")
    e.add_argument("--ablations", action="store_true", help="also run the ablations")
    _literal_flag(e, "the config's planner_options still override")
    e.add_argument("--executor", choices=("local", "dask"), default="local",
                   help="where the seeds run: local processes (--jobs), or a Dask cluster "
                        "(the dask extra)")
    e.add_argument("--scheduler", metavar="ADDRESS",
                   help="with --executor dask: the scheduler to connect to (default: start "
                        "a LocalCluster)")
    e.add_argument("--design", choices=("nested", "independent"),
                   help="nested scenes (one per seed, the cells inside it; the default) or a "
                        "fresh scene per cell (overrides the config's design)")
    e.add_argument("--quiet", action="store_true",
                   help="no progress bar (it is shown on stderr only when that is a terminal)")

    v = command("serve", "the viewer in the browser: drag, replan, edit, replay", cmd_serve)
    v.add_argument("scenario", nargs="?", help="scenario file to open (.json, .yaml)")
    v.add_argument("--port", type=_number(0, whole=True), default=8765,
                   help="port on 127.0.0.1 (default 8765; 0 takes a free one)")
    v.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default 127.0.0.1, this machine only)")
    v.add_argument("--time-limit", type=_number(1e-3), default=10.0, metavar="S",
                   help="seconds a request may compute before the server stops it "
                        "(default 10; the exact planner has no budget of its own)")
    v.add_argument("--verbose", action="store_true", help="log each request on stderr")

    w = command("view", "write the viewer as one self-contained HTML file", cmd_view)
    w.add_argument("scenario", help="scenario file (.json, .yaml, .geojson)")
    w.add_argument("--html", required=True, metavar="HTML", help="the file to write (.html)")
    w.add_argument("--planner", choices=sorted(PLANNERS), default=DEFAULT_PLANNER,
                   help="the planner whose path the embedded run follows")
    add_crowd_commands(command, _number)
    return parser


def _literal_flag(p, overrides: str = "-o still overrides") -> None:
    p.add_argument("--paper-literal", action="store_true",
                   help="the paper as printed: every option's literal choice (docs/method.md, "
                        "the departures) and, for timing, the paper's rule on the straight "
                        f"start-goal line; {overrides}")


def _fail(message: str, as_json: bool, code: int) -> int:
    """One line on stderr; with --json, also exactly one error object on stdout."""
    line = " ".join(message.split())
    if as_json:
        print(json.dumps({"status": "error", "message": line}))
    print(f"bitangent: error: {line}", file=sys.stderr)
    return code


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]
    as_json = "--json" in argv[:argv.index("--")] if "--" in argv else "--json" in argv
    try:
        args = _parser().parse_args(argv)
        return args.func(args)
    except BitangentError as e:
        return _fail(str(e), as_json, EXIT_BAD_INPUT)
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `bitangent ... | head`: the reader left, which is fine
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except Exception as e:  # a bug: say so plainly rather than dump a traceback on users
        return _fail(f"internal error ({type(e).__name__}: {e}); please report it with the "
                     f"input file", as_json, EXIT_INTERNAL)


if __name__ == "__main__":
    sys.exit(main())
