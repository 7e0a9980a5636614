"""Among real people: online replanning against plan-once, a straight drive, ORCA and social
forces, on UCY recordings, every run judged by the same exact clearance against the recording.

    python benchmarks/crowds.py --pairs 100 --out docs/crowds.csv

Pairs are seeded (the seed is printed and written): a recording time t0 and a start and goal
at least 6 m apart in the crowd's box; a pair is kept only when a straight drive at top speed
would come within 0.5 m of at least two people. Robot radius 0.3 m, top speed 1.2 m/s, person
radius 0.25 m, dt 0.1 s, 40 s of recording. ORCA (`pyrvo`) and social forces
(`pysocialforce`) run when installed (`pip install -e '.[crowds]'`, adapters in
crowd_peers.py); the recorded people are replayed, and do not react to the robot. Planning
milliseconds are CPU time per step (the machine may be shared). A run succeeds when it
arrives touching no person and no wall (its disc overlapping one by more than WALL_TOL).

`--recording FILE [--map MAP_XML] [--fps F]` runs the same on a recording of your own (obsmat,
or CSV t,id,x,y in seconds and metres) in place of UCY's scenes.

`--max-accel none 1.0` runs every pair without and with a limit of 1.0 m/s² (one CSV, a
`max_accel` column, one table each): the online modes honour it (`online/accel.py`), the
straight drive speeds up at it, ORCA's and social forces' chosen velocities are clipped to it;
the plan-once rule refuses it.

Data: UCY "Crowds by Example" (Lerner, Chrysanthou, Lischinski, Eurographics 2007), obsmat and
walls from OpenTraj (Amirian et al., ACCV 2020); /work/shared/data/README.md.
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import numpy as np

import bitangent
from bitangent.motion import Trajectory
from bitangent.errors import MissingExtraError, ScenarioError, require
from bitangent.run import execute_online
from bitangent.run.crowd_metrics import crowd_metrics
from bitangent.run.people import movers_of
from bitangent.run.verify import static_clearance
from bitangent.scenario import ucy
from bitangent.scenario.crowd import (CROWD_DEFAULTS, crowd_scenario_dict, read_recording,
                                      scene_walls, walls_far_from_people)

sys.path.insert(0, str(Path(__file__).parent))
from crowd_peers import PEERS  # noqa: E402
from crowd_report import (against_peers, crowded_planning, pair_of, succeeded,  # noqa: E402
                          table)

DATA = Path("/work/shared/data/ucy")
SCENES = {"zara01": "zara01.map.xml", "zara02": "zara02.map.xml", "students03": None}
DURATION, MIN_APART, NEAR = 40.0, 6.0, 0.5
SPEED = CROWD_DEFAULTS["robot_speed"]
OFFLINE = ("plan-once delay",)  # refuses an acceleration limit (run.simulation)


def pairs(name: str, rng, wanted: int, tries: int, data=DATA):
    """Seeded crowded scenarios of one UCY scene (its files in `data`): (t0, scenario)."""
    rec = read_recording(Path(data) / f"{name}.obsmat.txt")
    walls = scene_walls(Path(data) / SCENES[name]) if SCENES[name] else []
    return recording_pairs(rec, walls, name, rng, wanted, tries)


def recording_pairs(rec, walls, name: str, rng, wanted: int, tries: int):
    """Seeded crowded scenarios of a recording: (t0, scenario). Each runs DURATION seconds of
    it, or all of a shorter one; start and goal lie in the box of the middle 90 % of its
    samples, MIN_APART apart (or half the box's diagonal, in a smaller room)."""
    rows = rec.rows
    lo, hi = np.percentile(rows[:, 2:4], 5, axis=0), np.percentile(rows[:, 2:4], 95, axis=0)
    duration = min(DURATION, float(np.ptp(rows[:, 0])))
    first, last = rows[:, 0].min(), rows[:, 0].max() - duration
    apart = min(MIN_APART, float(np.hypot(*(hi - lo))) / 2)
    out = []
    for _ in range(tries):
        if len(out) == wanted:
            break
        t0 = float(rng.uniform(first, last))
        start, goal = rng.uniform(lo, hi), rng.uniform(lo, hi)
        if np.linalg.norm(goal - start) < apart:
            continue
        doc = crowd_scenario_dict(rec, start.round(3), goal.round(3), t0, duration=duration,
                                  walls=walls, name=name)
        scenario = bitangent.Scenario.from_dict(doc)
        if crowded(scenario):
            out.append((t0, scenario))
    return out


def crowded(scenario) -> bool:
    """A straight drive at top speed comes within NEAR of two people, and starts clear."""
    r = scenario.robot
    plan = bitangent.plan(scenario, "visibility")
    if not plan.path:
        return False
    traj = Trajectory.along([r.start, r.goal], r.speed)
    movers = movers_of(scenario)
    near = 0
    for m in movers:
        c = bitangent.motion.clearance(traj, [m], r.radius)
        near += c.min_gap < NEAR
        if bitangent.motion.clearance(traj, [m], r.radius, 0.0, 0.0).min_gap < 0.2:
            return False  # someone on the start: nothing to plan
    return near >= 2


def straight(scenario):
    """Full speed on the line from start to goal; with a limit, speeding up at it."""
    r = scenario.robot
    if r.max_accel is None:
        return Trajectory.along([r.start, r.goal], r.speed), True, [0.0]
    line = np.subtract(r.goal, r.start)
    length = float(np.hypot(*line))
    n = int(length / r.speed + r.max_speed / (r.max_accel * r.dt)) + 2  # enough steps
    steps = np.minimum(r.speed, r.max_accel * r.dt ** 2 * np.arange(1, n + 1))  # m a step
    cum = np.concatenate([[0.0], np.cumsum(steps)])
    cum = np.append(cum[cum < length], length)
    knots = np.arange(len(cum), dtype=float)  # in steps; the last one partial
    knots[-1] = len(cum) - 2 + (length - cum[-2]) / steps[len(cum) - 2]
    return Trajectory(knots, np.asarray(r.start) + cum[:, None] / length * line), True, [0.0]


def plan_once(scenario):
    result = bitangent.simulate(scenario, "visibility", "delay", max_delay=DURATION)
    ms = [result.plan.cpu_seconds * 1e3]
    return result.schedule.trajectory, result.status == "arrived", ms


def online(predictor):
    """The online mode with `predictor`; after each call, `run.in_view` holds how many people
    the robot predicted at each step (the target's "people in view"; the trace only refers
    to what the robot had, so recording it changes nothing it decides or times)."""
    def run(scenario):
        result = execute_online(scenario, predictor, record_predictions=True)
        run.in_view = [len(step.people) for step in result.trace]
        return result.schedule.trajectory, result.status == "arrived", list(result.planning_ms)
    run.in_view = []
    return run


def judged(scenario, traj, arrived, ms) -> dict:
    path = traj.positions
    static = static_clearance(scenario, path).gap
    movers = movers_of(scenario)
    return crowd_metrics(traj, movers, scenario.robot.radius, scenario.robot.dt, arrived,
                         static, ms)  # with `appeared_into`: tracks that began at the robot


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", type=positive, default=100,
                    help="pairs per scene (default 100; 40 times as many tried)")
    ap.add_argument("--seed", type=int, default=20240011)
    ap.add_argument("--scenes", nargs="+", choices=list(SCENES),
                    help=f"UCY's scenes to run (default: all, {', '.join(SCENES)})")
    ap.add_argument("--data", default=DATA, help=f"the folder of UCY's files (default {DATA})")
    ap.add_argument("--recording", metavar="FILE",
                    help="run on this recording (obsmat, or CSV t,id,x,y in seconds and "
                         "metres) in place of UCY's scenes")
    ap.add_argument("--map", metavar="MAP_XML", help="the recording's walls (map.xml)")
    ap.add_argument("--fps", type=float, default=ucy.FPS,
                    help=f"the recording's frame rate, for obsmat frames (default {ucy.FPS:g})")
    ap.add_argument("--out", default="crowds.csv",
                    help="the CSV of every run (default crowds.csv)")
    ap.add_argument("--max-accel", nargs="+", type=acceleration, default=[None], metavar="A",
                    help="the robot's acceleration limits to run, m/s², each on the same "
                         "pairs ('none': instant speed changes; default none)")
    args = ap.parse_args(argv)
    try:  # the report's intervals, checked before the runs rather than after them
        require("scipy", "crowds", "benchmarks/crowds.py's report")
    except MissingExtraError as e:
        print(f"crowds.py: error: {e}", file=sys.stderr)
        return 2
    if args.recording and args.scenes:
        ap.error("give --recording or --scenes, not both")
    if args.map and not args.recording:
        ap.error("--map goes with --recording (UCY's scenes have their own)")
    rng = np.random.default_rng(args.seed)
    try:
        scenes = _scenes(args, rng)
        rows = _runs(scenes, args.max_accel)
    except ScenarioError as e:
        print(f"crowds.py: error: {e}", file=sys.stderr)
        return 2
    if not rows:
        print(f"crowds.py: no crowded pair in {40 * args.pairs} tries: a pair is kept when a "
              f"straight drive at {SPEED} m/s would come within {NEAR} m of two people "
              f"(and starts clear of everyone)", file=sys.stderr)
        return 1
    keys = [k for k in rows[0] if not k.startswith("_")] + ["seed"]
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for r in rows:
            w.writerow({**{k: r[k] for k in keys if k != "seed"}, "seed": args.seed})
    kept = len(set(map(pair_of, rows)))
    print(f"seed {args.seed}, {args.pairs} pairs per scene asked, {kept} kept; scenes "
          f"{', '.join(name for name, _ in scenes)}")
    for accel in args.max_accel:
        print(f"\nmax_accel {'none (instant speed changes)' if accel is None else accel}"
              + ("" if accel is None else f"; not run: {', '.join(OFFLINE)} (refused: "
                                          f"its schedule changes speed at once)"))
        mine = [r for r in rows if r["max_accel"] == ("" if accel is None else accel)]
        print(table(mine))
        print(against_peers(mine))
        print(crowded_planning(mine))
    return 0


def _runs(scenes, accels) -> list[dict]:
    """Every method on every pair of every scene, with each acceleration limit: one row a
    run (the metrics of `judged`, and the planning times and people in view per step)."""
    methods = {"online-smooth": online("smooth"), "online-last2": online("last2"),
               "plan-once delay": plan_once, "straight": straight, **PEERS}
    rows = []
    for scene, found in scenes:
        for t0, scenario in found():
            for accel in accels:
                limited = scenario.with_robot(max_accel=accel)
                mine = {k: v for k, v in methods.items() if accel is None or k not in OFFLINE}
                for method, run in mine.items():
                    traj, arrived, ms = run(limited)
                    m = judged(limited, traj, arrived, ms)
                    rows.append({"scene": scene, "t0": round(t0, 3), "method": method,
                                 "max_accel": "" if accel is None else accel,
                                 "start": scenario.robot.start, "goal": scenario.robot.goal,
                                 **m, "_ms": ms, "_in_view": getattr(run, "in_view", None)})
                print(f"{scene} t0={t0:.1f} max_accel {accel}: " + ", ".join(
                    f"{r['method']} {_outcome(r)}" for r in rows[-len(mine):]), file=sys.stderr)
    return rows


def _outcome(r) -> str:
    """A run in a word or two, for the progress lines."""
    if succeeded(r):
        return "clean"
    hits = [f"{r[k + '_collisions']} {k}" for k in ("caused", "suffered") if r[k + "_collisions"]]
    return ("arrived" if r["arrived"] else "not arrived") + (f" ({', '.join(hits)})" if hits
                                                             else ", hit a wall")


def _scenes(args, rng):
    """(name, a function giving its pairs) for each scene: the recording's, or UCY's. The
    pairs are drawn in order, scene by scene, from the one seeded generator."""
    tries = 40 * args.pairs
    if not args.recording:
        return [(name, lambda name=name: pairs(name, rng, args.pairs, tries, args.data))
                for name in args.scenes or SCENES]
    rec = read_recording(args.recording, args.fps)
    for warning in rec.warnings:
        print(f"crowds.py: warning: {warning}", file=sys.stderr)
    walls = scene_walls(args.map) if args.map else []
    far = walls_far_from_people(rec, walls)
    if far:
        print(f"crowds.py: warning: {far}", file=sys.stderr)
    name = Path(args.recording).name.split(".")[0]
    return [(name, lambda: recording_pairs(rec, walls, name, rng, args.pairs, tries))]


def positive(text: str) -> int:
    """A whole number > 0."""
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a whole number > 0, got {text!r}")
    return value


def acceleration(text: str):
    """`none` (instant speed changes) or a limit in m/s² > 0."""
    if text.lower() == "none":
        return None
    value = float(text)
    if not (np.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected 'none' or a number > 0, got {text!r}")
    return value


if __name__ == "__main__":
    sys.exit(main())
