"""The subcommands' work: each reads its checked arguments, calls the API, prints and returns
the exit code (`main` lists them). Every output path is checked before any work."""

from __future__ import annotations

import json
import math
import os
import sys

from ..errors import BitangentError, OutputError
from ..exports import export_path, export_plan, export_run
from ..planners import DEFAULT_PLANNER, PLANNERS, Planner, Status, get_planner
from ..run import PAPER_LITERAL_POLICY, REPLAN, literal_options, simulate
from ..scenario import load

__all__ = ["cmd_plan", "cmd_simulate", "cmd_demo", "cmd_experiment",
           "EXIT_OK", "EXIT_FAILED", "EXIT_BAD_INPUT", "EXIT_INTERNAL", "EXIT_BUDGET"]

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_BUDGET = 0, 1, 2, 3, 4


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
    """0 solved, 4 a path found before a budget ran out, 1 no path, a path that crosses an
    obstacle's model (tangent_rule=paper_printed), or a run that failed."""
    if not plan_result.path or not ok or plan_result.info.get("crossings"):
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
    planner, _ = _planner(args.planner or DEFAULT_PLANNER, args.option, args.paper_literal)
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
    if (args.zoom is not None or args.no_names) and not (args.gif or args.frames):
        flag = "--zoom" if args.zoom is not None else "--no-names"
        raise BitangentError(f"{flag} is for the pictures of the run; give --gif FILE or "
                             f"--frames FILE too")
    viz = _viz() if args.gif or args.frames else None
    if args.gif:
        viz.animation_path(args.gif, "--gif")
    if args.frames:
        viz.picture_path(args.frames, "--frames")
    if args.export:
        export_path(args.export)
    if args.online and args.policy not in (None, REPLAN):
        raise BitangentError(f"--online replans every step: it is --policy {REPLAN}, not "
                             f"--policy {args.policy}")
    if args.online and args.paper_literal:
        raise BitangentError("--paper-literal is the paper's plan-once method; --online "
                             "replans every step: give one of them")
    _, options = _planner(args.planner or DEFAULT_PLANNER, args.option, args.paper_literal)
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
