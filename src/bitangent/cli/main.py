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
from ..errors import BitangentError, OutputError
from ..exports import export_path, export_plan, export_run
from ..planners import PLANNERS, Planner, Status, get_planner
from ..online import PREDICTORS
from ..run import (FOOTPRINTS, PAPER_LITERAL_POLICY, POLICIES, POLICY_HELP, REPLAN,
                   literal_options, simulate)
from ..scenario import load
from .crowds import add_crowd_commands
from .import_map import add_import_map
from .view import cmd_serve, cmd_view

__all__ = ["main"]

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_BUDGET = 0, 1, 2, 3, 4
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


def _planner(name: str, pairs: list[str] | None,
             literal: bool = False) -> tuple[Planner, dict]:
    """The planner configured by `-o KEY=VALUE` pairs, each value read and checked by the
    planner's option specs (before any work), and the options it was given; with `literal`
    (--paper-literal) over the paper's literal choices."""
    texts: dict[str, str] = {}
    for pair in pairs or []:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise BitangentError(f"--option expects KEY=VALUE, got {pair!r}")
        if key in texts:
            raise BitangentError(f"--option {key} is given twice")
        texts[key] = value
    options = {**(literal_options(name) if literal else {}),
               **PLANNERS[name].read_options(texts)}
    return get_planner(name, **options), options


def _warn(warnings) -> None:
    for warning in warnings:
        print(f"bitangent: warning: {warning}", file=sys.stderr)


def _summary(result) -> str:
    reason = result.info.get("reason")
    if not result.path:
        head = f"{result.planner}: {result.status.value} ({result.cpu_seconds * 1e3:.2f} ms)"
        return f"{head}: {reason}" if reason else head
    line = (f"{result.planner}: {result.status.value}, length {result.length:.7g}, "
            f"{len(result.path)} waypoints, {result.nodes_expanded} nodes, "
            f"{result.cpu_seconds * 1e3:.2f} ms")
    return f"{line}\nwarning: {reason}" if reason else line


def _exit_code(plan_result, ok: bool = True) -> int:
    """0 solved, 4 a path found before a budget ran out, 1 no path (or the run failed)."""
    if not plan_result.path or not ok:
        return EXIT_FAILED
    return EXIT_BUDGET if plan_result.status is Status.BUDGET_EXHAUSTED else EXIT_OK


def _path_text(path, extent: float) -> str:
    """The waypoints to a millionth of the scene's extent, wherever and however large it is
    (three decimals for a map of a thousand units, eleven for one of ten micrometres)."""
    decimals = max(0, 6 - math.floor(math.log10(extent)))
    return " -> ".join(f"({x:.{decimals}f}, {y:.{decimals}f})" for x, y in path)


def _viz():
    """`bitangent.viz`, imported only when a picture is asked for, and before any work: its
    import is what checks for the plot extra."""
    from .. import viz

    return viz


def cmd_plan(args) -> int:
    if args.tree and not args.plot:
        raise BitangentError("--tree draws the explored tree on the --plot picture; "
                             "give --plot FILE too")
    viz = _viz() if args.plot else None
    if viz:
        viz.picture_path(args.plot, "--plot")
    if args.export:
        export_path(args.export)
    planner, _ = _planner(args.planner, args.option, args.paper_literal)
    scenario = load(args.scenario)
    result = planner.plan(scenario)
    if args.export:
        export_plan(scenario, result, args.export)
    _warn(result.info.get("warnings", ()))
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        print(_summary(result))
        if result.path:
            print("path:", _path_text(result.path, scenario.workspace.diagonal))
    if viz:
        viz.compare_figure(scenario, [result], args.plot, tree=args.tree)
        if not args.json:
            print(f"picture: {args.plot}")
    if args.export and not args.json:
        print(f"export: {args.export}")
    return _exit_code(result)


def cmd_simulate(args) -> int:
    viz = _viz() if args.gif or args.frames else None
    if args.gif:
        viz.animation_path(args.gif, "--gif")
    if args.frames:
        viz.picture_path(args.frames, "--frames")
    if args.export:
        export_path(args.export)
    _, options = _planner(args.planner, args.option, args.paper_literal)
    if args.online and args.policy not in (None, REPLAN):
        raise BitangentError(f"--online replans every step: it is --policy {REPLAN}, not "
                             f"--policy {args.policy}")
    policy = (REPLAN if args.online else
              args.policy or (PAPER_LITERAL_POLICY if args.paper_literal else "delay"))
    if args.predictor and policy != REPLAN:
        raise BitangentError("--predictor is for the online mode; give --online too")
    scenario = load(args.scenario)
    if args.max_accel is not None:
        scenario = scenario.with_robot(max_accel=args.max_accel)
    result = simulate(scenario, args.planner, policy, d_max=args.d_max,
                      max_delay=args.max_delay, people_margin=args.people_margin,
                      predictor=args.predictor or "smooth", footprints=args.footprints,
                      record_predictions=bool(viz), **options)
    _warn(result.plan.info.get("warnings", ()))
    pictures = []
    if viz and result.schedule is None:
        _warn([f"no picture written: there is no run to draw (status {result.status})"])
    elif viz:
        view = {"labels": not args.no_names, "around": args.zoom}
        pictures += [viz.animate(result, args.gif, **view)] if args.gif else []
        pictures += [viz.frames_figure(result, args.frames)] if args.frames else []
    if args.export:
        export_run(result, args.export)
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        print(result.summary())
        for picture in pictures:
            print(f"picture: {picture}")
        if args.export:
            print(f"export: {args.export}")
    return _exit_code(result.plan, result.ok)


def cmd_demo(args) -> int:
    out = args.out
    if os.path.exists(out) and not os.path.isdir(out):
        raise OutputError(f"--out {out}: is a file, not a folder")
    parent = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(parent):
        raise OutputError(f"--out {out}: its parent folder {parent} does not exist")
    from .demo import run_demo  # draws pictures: the plot extra

    return run_demo(out, quiet=args.json)


def cmd_experiment(args) -> int:
    from ..study import main_experiment  # the study extra

    return main_experiment(args.config, args.seeds, args.jobs, args.out, args.ablations,
                           paper_literal=args.paper_literal, executor=args.executor,
                           scheduler=args.scheduler, design=args.design, quiet=args.quiet)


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
        p.add_argument("--planner", choices=sorted(PLANNERS), default="pst")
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
                         help="largest start delay, in steps (default 2000)")
    horizon.add_argument("--max-delay", type=_number(0), metavar="SECONDS",
                         help="largest start delay, in seconds (rounded down to a step)")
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
    _literal_flag(e)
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
    w.add_argument("scenario", help="scenario file (.json, .yaml)")
    w.add_argument("--html", required=True, metavar="HTML", help="the file to write (.html)")
    w.add_argument("--planner", choices=sorted(PLANNERS), default="pst",
                   help="the planner whose path the embedded run follows")
    add_crowd_commands(command, _number)
    return parser


def _literal_flag(p) -> None:
    p.add_argument("--paper-literal", action="store_true",
                   help="the paper as printed: every option's literal choice (docs/method.md, "
                        "the departures) and, for timing, the paper's rule on the straight "
                        "start-goal line; -o still overrides")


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
