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
import statistics
import sys
from pathlib import Path

import numpy as np

import bitangent
from bitangent.motion import Trajectory
from bitangent.run import execute_online
from bitangent.run.crowd_metrics import crowd_metrics
from bitangent.run.people import movers_of
from bitangent.run.verify import static_clearance
from bitangent.scenario.crowd import crowd_scenario_dict, read_recording, scene_walls

sys.path.insert(0, str(Path(__file__).parent))
from crowd_peers import PEERS  # noqa: E402

DATA = Path("/work/shared/data/ucy")
SCENES = {"zara01": "zara01.map.xml", "zara02": "zara02.map.xml", "students03": None}
DURATION, MIN_APART, NEAR = 40.0, 6.0, 0.5
IN_VIEW = 20  # people predicted at a step: the planning target's crowd (issue 11)
WALL_TOL = 1e-6  # metres: a run whose disc overlaps a wall by more has hit it (the exact
#                  planner's paths touch its grown outline to about 1e-11 m)
OFFLINE = ("plan-once delay",)  # refuses an acceleration limit (run.simulation)


def pairs(name: str, rng, wanted: int, tries: int):
    """Seeded crowded scenarios of one scene: (t0, scenario document)."""
    rec = read_recording(DATA / f"{name}.obsmat.txt")
    walls = scene_walls(DATA / SCENES[name]) if SCENES[name] else []
    rows = rec.rows
    lo, hi = np.percentile(rows[:, 2:4], 5, axis=0), np.percentile(rows[:, 2:4], 95, axis=0)
    first, last = rows[:, 0].min(), rows[:, 0].max() - DURATION
    out = []
    for _ in range(tries):
        if len(out) == wanted:
            break
        t0 = float(rng.uniform(first, last))
        start, goal = rng.uniform(lo, hi), rng.uniform(lo, hi)
        if np.linalg.norm(goal - start) < MIN_APART:
            continue
        doc = crowd_scenario_dict(rec, start.round(3), goal.round(3), t0, duration=DURATION,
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


def crowded_planning(rows, most: int = IN_VIEW) -> str:
    """Each online method's planning ms per step (median / p95) over the steps at which it
    predicted at least `most` people, pooled over its runs."""
    lines = []
    for method in dict.fromkeys(r["method"] for r in rows if r.get("_in_view")):
        steps = [(m, n) for r in rows if r["method"] == method
                 for m, n in zip(r["_ms"], r["_in_view"])]
        ms = [m for m, n in steps if n >= most]
        figures = (f"{np.median(ms):.2f} / {np.percentile(ms, 95):.2f} ms (median / p95)"
                   if ms else "no such step")
        lines.append(f"{method}: planning with {most} or more people in view: {figures} "
                     f"over {len(ms)} of {len(steps)} steps")
    return "\n".join(lines)


def judged(scenario, traj, arrived, ms) -> dict:
    path = traj.positions
    static = static_clearance(scenario, path).gap
    movers = movers_of(scenario)
    return crowd_metrics(traj, movers, scenario.robot.radius, scenario.robot.dt, arrived,
                         static, ms)  # with `appeared_into`: tracks that began at the robot


def table(rows) -> str:
    head = ("| method | runs | success | collided (runs) | caused (runs) | suffered (runs) | "
            "walls hit (runs) | time to goal median / p90 s | path m | personal space s | "
            "planning ms median / p95 |")
    lines = [head, "|" + "---|" * 11]
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == method]
        ok = [r for r in mine if succeeded(r)]
        times = [r["time_to_goal"] for r in mine if r["arrived"]]
        ms = [m for r in mine for m in r["_ms"]]
        pct = lambda xs, q: f"{np.percentile(xs, q):.1f}" if xs else "-"  # noqa: E731
        lines.append(
            f"| {method} | {len(mine)} | {100 * len(ok) / len(mine):.0f} % | "
            f"{sum(r['caused_collisions'] + r['suffered_collisions'] > 0 for r in mine)} | "
            f"{sum(r['caused_collisions'] > 0 for r in mine)} | "
            f"{sum(r['suffered_collisions'] > 0 for r in mine)} | "
            f"{sum(map(hit_wall, mine))} | {pct(times, 50)} / {pct(times, 90)} | "
            f"{statistics.median(r['path_length'] for r in mine):.1f} | "
            f"{statistics.mean(r['personal_space_time'] for r in mine):.2f} | "
            f"{np.median(ms):.2f} / {np.percentile(ms, 95):.2f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", type=int, default=100, help="pairs per scene")
    ap.add_argument("--seed", type=int, default=20240011)
    ap.add_argument("--scenes", nargs="+", default=list(SCENES), choices=list(SCENES))
    ap.add_argument("--out", default="crowds.csv")
    ap.add_argument("--max-accel", nargs="+", type=acceleration, default=[None], metavar="A",
                    help="the robot's acceleration limits to run, m/s², each on the same "
                         "pairs ('none': instant speed changes; default none)")
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    methods = {"online-smooth": online("smooth"), "online-last2": online("last2"),
               "plan-once delay": plan_once, "straight": straight, **PEERS}
    rows = []
    for scene in args.scenes:
        for t0, scenario in pairs(scene, rng, args.pairs, 40 * args.pairs):
            for accel in args.max_accel:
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
                    f"{r['method']} {'ok' if r['arrived'] else 'no'}/{r['caused_collisions']}"
                    for r in rows[-len(mine):]), file=sys.stderr)
    keys = [k for k in rows[0] if not k.startswith("_")] + ["seed"]
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for r in rows:
            w.writerow({**{k: r[k] for k in keys if k != "seed"}, "seed": args.seed})
    kept = len({(r["scene"], r["t0"]) for r in rows})
    print(f"seed {args.seed}, {args.pairs} pairs per scene asked, {kept} kept; scenes "
          f"{', '.join(args.scenes)}")
    for accel in args.max_accel:
        print(f"\nmax_accel {'none (instant speed changes)' if accel is None else accel}"
              + ("" if accel is None else f"; not run: {', '.join(OFFLINE)} (refused: "
                                          f"its schedule changes speed at once)"))
        mine = [r for r in rows if r["max_accel"] == ("" if accel is None else accel)]
        print(table(mine))
        print(against_peers(mine))
        print(crowded_planning(mine))
    return 0


def succeeded(r) -> bool:
    """Arrived, touching no person and no wall."""
    return (r["arrived"] and not r["caused_collisions"] and not r["suffered_collisions"]
            and not hit_wall(r))


def hit_wall(r) -> bool:
    return r["min_static_clearance"] < -WALL_TOL


def against_peers(rows, ours: str = "online-smooth") -> str:
    """Each method's success with its Wilson 95 % interval, and our median time to goal
    against each other method's: over all arrived runs (the table's medians), and paired
    over the runs both succeeded in (the same pairs, so a peer's fast collided runs do not
    count)."""
    from scipy.stats import binomtest
    lines, by = [], {}
    for r in rows:
        by.setdefault((r["scene"], r["t0"]), {})[r["method"]] = r
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == method]
        k = sum(map(succeeded, mine))
        ci = binomtest(k, len(mine)).proportion_ci(method="wilson")
        line = (f"{method}: success {k}/{len(mine)} = {100 * k / len(mine):.1f} % "
                f"[{100 * ci.low:.1f}, {100 * ci.high:.1f}]")
        both = [(d[ours]["time_to_goal"], d[method]["time_to_goal"]) for d in by.values()
                if ours in d and method in d and succeeded(d[ours]) and succeeded(d[method])]
        arrived = [r["time_to_goal"] for r in mine if r["arrived"]]
        own = [r["time_to_goal"] for r in rows if r["method"] == ours and r["arrived"]]
        if method != ours and both and arrived and own:
            a = np.array(both)
            line += (f"; {ours} time to goal / its: medians {np.median(own) / np.median(arrived):.2f}"
                     f", paired median {np.median(a[:, 0] / a[:, 1]):.2f} over the {len(a)} "
                     f"pairs both succeeded in")
        lines.append(line)
    return "\n".join(lines)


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
