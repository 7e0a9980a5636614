"""The crowd commands: `import-crowd` (a recording to a scenario file) and `predict-eval`
(each predictor's ADE/FDE on a recording)."""

from __future__ import annotations

import json
import os
import sys

from ..errors import OutputError, ScenarioError
from ..run.people import start_note
from ..scenario import Scenario
from ..scenario.crowd import (CROWD_DEFAULTS, crowd_scenario_dict, lone_samples,
                              read_recording, scene_walls, walls_far_from_people)
from ..scenario.ucy import FPS, sample_step

__all__ = ["add_crowd_commands"]


def _warn(lines) -> None:
    for line in lines:
        print(f"bitangent: warning: {line}", file=sys.stderr)


def _out_path(path: str) -> str:
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise OutputError(f"--out {path}: its folder {parent} does not exist")
    if not path.lower().endswith(".json"):
        raise OutputError(f"--out {path}: write the scenario as .json")
    return path


def _recording(args):
    """The recording, its warnings said; --fps given for a CSV (seconds already) too."""
    recording = read_recording(args.file, FPS if args.fps is None else args.fps)
    _warn(recording.warnings)
    if recording.csv and args.fps is not None:
        _warn([f"--fps is for an obsmat file's frames; {args.file} is a CSV, which counts "
               f"seconds: --fps {args.fps:g} is not used"])
    return recording


def cmd_import_crowd(args) -> int:
    out = _out_path(args.out)
    recording = _recording(args)
    walls = scene_walls(args.map) if args.map else []
    _warn(filter(None, [walls_far_from_people(recording, walls)]))
    doc = crowd_scenario_dict(
        recording, args.start, args.goal, args.t0, duration=args.duration, walls=walls,
        name=os.path.splitext(os.path.basename(args.file))[0],
        robot_radius=args.robot_radius, robot_speed=args.robot_speed,
        person_radius=args.person_radius, max_accel=args.max_accel)
    scenario = Scenario.from_dict(doc)  # checks everything before the file is written
    with open(out, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)  # as built: keeps the description, the credit
    people, walls = len(scenario.moving), len(scenario.obstacles)
    print(f"{out}: {people} {'person' if people == 1 else 'people'}, {walls} "
          f"wall{'' if walls == 1 else 's'}, "
          f"t0 = {args.t0:g} s of {args.file}")
    if not scenario.moving:
        until = "its end" if args.duration is None else f"t0 + {args.duration:g} s"
        _warn([f"no one is in {args.file} between t0 = {args.t0:g} s and {until}: the "
               f"scenario has no people"])
    note = start_note(scenario)
    if note:
        _warn([note])
    lone = lone_samples(recording, args.t0, args.duration)
    if lone:
        shown = ", ".join(f"{pid} at {t:g} s" for pid, t in lone[:5])
        more = f" and {len(lone) - 5} more" if len(lone) > 5 else ""
        _warn([f"{len(lone)} sample{'s' if len(lone) > 1 else ''} of a person seen once "
               f"between gaps left out (a track needs two): {shown}{more}"])
    return 0


def cmd_predict_eval(args) -> int:
    from ..online.evaluate import evaluate_predictors

    recording = _recording(args)
    report = evaluate_predictors(recording.rows)
    if not report["windows"]:
        raise ScenarioError(
            f"{args.file}: no person has {report['observed'] + report['predicted']} samples "
            f"{report['step']:g} s apart in a row ({report['observed']} observed + "
            f"{report['predicted']} predicted, the standard split); this recording samples "
            f"every {sample_step(recording.rows):.3g} s (for obsmat frames, check --fps)")
    if args.json:
        print(json.dumps(report))
    else:
        print(f"{args.file}: {report['windows']} windows of {report['observed']} observed + "
              f"{report['predicted']} predicted steps of {report['step']:g} s")
        for name, r in report["predictors"].items():
            print(f"  {name:<8} ADE {r['ade']:.3f} m  FDE {r['fde']:.3f} m  "
                  f"sigma (95 % disc growth) {r['sigma']:.3f} m/s")
    return 0


def add_crowd_commands(command, number) -> None:
    """Add the subcommands; `command(name, help, func)` makes one, `number(low)` is the
    checked number type of the main parser."""
    d = CROWD_DEFAULTS
    c = command("import-crowd", "a recorded crowd (obsmat or t,id,x,y CSV) as a scenario",
                cmd_import_crowd)
    c.add_argument("file", help="obsmat file (frame id x z y vx vz vy) or CSV t,id,x,y")
    c.add_argument("--map", metavar="XML", help="the scene's walls (OpenTraj map.xml)")
    c.add_argument("--fps", type=number(1e-9),
                   help=f"frame rate behind obsmat frame numbers (default {FPS:g})")
    c.add_argument("--start", type=float, nargs=2, metavar=("X", "Y"), required=True)
    c.add_argument("--goal", type=float, nargs=2, metavar=("X", "Y"), required=True)
    c.add_argument("--t0", type=float, required=True, metavar="T",
                   help="recording time (s) that becomes time 0")
    c.add_argument("--duration", type=number(1e-9), metavar="S",
                   help="seconds of recording kept (default: to its end)")
    c.add_argument("--robot-radius", type=number(0), default=d["robot_radius"], metavar="R",
                   help=f"the robot's radius, m (default {d['robot_radius']:g})")
    c.add_argument("--robot-speed", type=number(1e-9), default=d["robot_speed"], metavar="V",
                   help=f"top speed, m/s (default {d['robot_speed']:g})")
    c.add_argument("--person-radius", type=number(0), default=d["person_radius"],
                   metavar="P", help=f"each person's radius, m (default "
                                     f"{d['person_radius']:g})")
    c.add_argument("--max-accel", type=number(1e-9), metavar="A",
                   help="the robot's acceleration limit, m/s² (default: none, instant "
                        "speed changes; only --online honours it)")
    c.add_argument("--out", required=True, metavar="JSON", help="the scenario file to write")
    e = command("predict-eval", "ADE/FDE of each people predictor on a recording",
                cmd_predict_eval)
    e.add_argument("file", help="obsmat file or CSV t,id,x,y")
    e.add_argument("--fps", type=number(1e-9),
                   help=f"frame rate behind obsmat frame numbers (default {FPS:g})")
    e.add_argument("--json", action="store_true", help="print one JSON object on stdout")
