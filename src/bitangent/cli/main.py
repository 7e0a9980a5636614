"""The command line, thin over the API.

Exit codes: 0 a path was found (and, for `simulate`, the run arrived without collision),
1 planning failed (no path, invalid start or goal, or a budget ran out before any path; the
printed reason says why) or the run did not arrive safely, 2 the input was malformed (the
message names what and where), 3 an internal error, 4 a path was found but a PST/VCT search
budget ran out first (status `budget_exhausted`): the path is collision-free, but may not be
the tree's best. 4 rather than 0 so that a script checking for success does not take a
possibly longer path for the tree's answer unawares; rather than 1 because the path is usable.
"""

from __future__ import annotations

import argparse
import json
import os
import sys

from .. import __version__, plan
from ..errors import BitangentError, MotionError
from ..motion import POLICIES, POLICY_HELP
from ..planners import PLANNERS, Status, budget_help
from ..run import simulate
from ..scenario import load

__all__ = ["main"]

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_BUDGET = 0, 1, 2, 3, 4
EXIT_HELP = ("Exit codes: 0 a path was found (simulate: and the run arrived safely); "
             "1 planning failed, with its reason, or the run did not arrive safely; "
             "2 malformed input; 3 an internal error; 4 a path was found but a search budget "
             "ran out first (it may not be the tree's best).")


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
    reason = result.info.get("reason")
    if not result.path:
        head = f"{result.planner}: {result.status.value} ({result.cpu_seconds * 1e3:.2f} ms)"
        return f"{head}: {reason}" if reason else head
    line = (f"{result.planner}: {result.status.value}, length {result.length:.4f}, "
            f"{len(result.path)} waypoints, {result.nodes_expanded} nodes, "
            f"{result.cpu_seconds * 1e3:.2f} ms")
    return f"{line}\nwarning: {reason}" if reason else line


def _exit_code(plan_result, ok: bool = True) -> int:
    """0 solved, 4 a path found before a budget ran out, 1 no path (or the run failed)."""
    if not plan_result.path or not ok:
        return EXIT_FAILED
    return EXIT_BUDGET if plan_result.status is Status.BUDGET_EXHAUSTED else EXIT_OK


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
            print("path:", " -> ".join(f"({x:.3f}, {y:.3f})" for x, y in result.path))
    if viz:
        viz.compare_figure(scenario, [result], args.plot, tree=args.tree)
        if not args.json:
            print(f"picture: {args.plot}")
    return _exit_code(result)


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
    return _exit_code(result.plan, result.ok)


def cmd_demo(args) -> int:
    from .demo import run_demo  # draws pictures: the plot extra

    return run_demo(args.out, quiet=args.json)


def cmd_experiment(args) -> int:
    from ..study import main_experiment  # the study extra

    return main_experiment(args.config, args.seeds, args.jobs, args.out, args.ablations)


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bitangent", description="Tangent-based path planning among polygon obstacles.",
        epilog=EXIT_HELP)
    parser.add_argument("--version", action="version", version=f"bitangent {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    def with_scenario(name, help_text, func):
        """A subcommand on a scenario file, with the planner choice, options and --json."""
        p = sub.add_parser(name, help=help_text, epilog=f"PST and VCT search budgets "
                           f"(-o KEY=VALUE): {budget_help()}; a path found before one ran "
                           f"out is returned as budget_exhausted. {EXIT_HELP}")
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
