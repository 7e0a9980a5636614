"""The command line, thin over the API.

Exit codes: 0 a path was found, 1 planning failed (no path, invalid start or goal),
2 the input was malformed (the message names what and where), 3 an internal error.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys

from .. import __version__, plan
from ..errors import BitangentError, MotionError
from ..motion import POLICIES, POLICY_HELP
from ..planners import PLANNERS
from ..run import simulate
from ..scenario import load

__all__ = ["main"]

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3


def _planner_options(pairs: list[str]) -> dict:
    """`--option key=value` pairs; values are read as JSON where they parse, else strings."""
    out = {}
    for pair in pairs or []:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise BitangentError(f"--option expects key=value, got {pair!r}")
        try:
            out[key] = json.loads(value)
        except json.JSONDecodeError:
            out[key] = value
    return out


def _summary(result) -> str:
    if not result.path:
        return f"{result.planner}: {result.status.value} ({result.cpu_seconds * 1e3:.2f} ms)"
    return (f"{result.planner}: {result.status.value}, length {result.length:.7g}, "
            f"{len(result.path)} waypoints, {result.nodes_expanded} nodes, "
            f"{result.cpu_seconds * 1e3:.2f} ms")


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
    viz = _viz() if args.plot else None
    scenario = load(args.scenario)
    result = plan(scenario, planner=args.planner, **_planner_options(args.option))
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
    return EXIT_OK if result.path else EXIT_FAILED


def cmd_simulate(args) -> int:
    if args.d_max < 0:
        raise MotionError(f"--d-max must be >= 0, got {args.d_max}")
    viz = _viz() if args.gif or args.frames else None
    result = simulate(load(args.scenario), args.planner, args.policy, d_max=args.d_max,
                      **_planner_options(args.option))
    pictures = []
    if viz and result.schedule is not None:
        pictures += [viz.animate(result, args.gif)] if args.gif else []
        pictures += [viz.frames_figure(result, args.frames)] if args.frames else []
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        print(result.summary())
        for picture in pictures:
            print(f"picture: {picture}")
    return EXIT_OK if result.ok else EXIT_FAILED


def cmd_demo(args) -> int:
    from .demo import run_demo  # draws pictures: the plot extra

    return run_demo(args.out, quiet=args.json)


def cmd_experiment(args) -> int:
    from ..study import main_experiment  # the study extra

    return main_experiment(args.config, args.seeds, args.jobs, args.out, args.ablations)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bitangent", description="Tangent-based path planning among polygon obstacles.")
    parser.add_argument("--version", action="version", version=f"bitangent {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    def with_scenario(name, help_text, func):
        """A subcommand on a scenario file, with the planner choice, options and --json."""
        p = sub.add_parser(name, help=help_text)
        p.add_argument("scenario", help="scenario file (.json, .yaml)")
        p.add_argument("--planner", choices=sorted(PLANNERS), default="pst")
        p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
        p.add_argument("--option", "-o", action="append", metavar="KEY=VALUE",
                       help="planner option, e.g. -o tangent_rule=paper_perpendicular")
        p.set_defaults(func=func)
        return p

    p = with_scenario("plan", "plan a path around a scenario's static obstacles", cmd_plan)
    p.add_argument("--plot", metavar="PNG", help="draw the workspace and the path")
    p.add_argument("--tree", action="store_true", help="with --plot, draw the explored tree")

    s = with_scenario("simulate", "plan a path and time it among moving people", cmd_simulate)
    s.add_argument("--policy", choices=POLICIES, default="delay",
                   help="; ".join(f"{k}: {v}" for k, v in POLICY_HELP.items()))
    s.add_argument("--d-max", type=int, default=2000, help="largest start delay, in steps")
    s.add_argument("--gif", metavar="GIF", help="write an animation of the run")
    s.add_argument("--frames", metavar="PNG", help="write a panel of six instants of the run")

    d = sub.add_parser("demo", help="plan a built-in scenario with every planner and draw it")
    d.add_argument("--out", default="bitangent_demo", help="folder for the pictures")
    d.add_argument("--json", action="store_true", help="print the results as JSON")
    d.set_defaults(func=cmd_demo)

    e = sub.add_parser("experiment", help="the paper's study: PST vs VCT over seeded scenes")
    e.add_argument("--config", metavar="FILE", help="YAML or JSON experiment configuration")
    e.add_argument("--seeds", type=int, help="scenes per cell (default 200)")
    e.add_argument("--jobs", type=int, help="worker processes (default: all cores)")
    e.add_argument("--out", default="study_results", help="folder for rows, stats, figures")
    e.add_argument("--ablations", action="store_true", help="also run the ablations")
    e.set_defaults(func=cmd_experiment)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return args.func(args)
    except BitangentError as e:
        print(f"bitangent: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `bitangent ... | head`: the reader left, which is fine
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_OK
    except Exception as e:  # a bug: say so plainly rather than dump a traceback on users
        print(f"bitangent: internal error ({type(e).__name__}: {e}); "
              "please report it with the input file", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
