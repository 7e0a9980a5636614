"""Safety and arrival times of the timing policies on seeded random scenes.

    python benchmarks/dynamic_quality.py --scenes 1000

Scenes are the paper-like study scenes (bitangent.study.scenes: 4 static obstacles, 6 people who
really walk straight, so the prediction is exact). For each policy it prints how many runs
arrived and how many ended with a collision (verified by the exact continuous clearance), how
many found no safe schedule, the median and p90 arrival time and path length of the runs that
arrived, the arrival-time saving of `wait` over `delay`, and the CPU time of a whole run
(planning included) per policy. `replan` is the online loop (`bitangent.online`): it sees
each person only up to now, at every step, and predicts them at constant velocity, which is
exact here; it replans timing and path every step. `--max-accel A` adds a replan run with
that acceleration limit (`robot.max_accel`).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import bitangent
from bitangent.errors import require
from bitangent.study.scenes import study_scenes

REPLAN = "replan"
POLICIES = ("delay", "wait", "paper", "paper_fixed", REPLAN)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=20210001)
    ap.add_argument("--static", type=int, default=4)
    ap.add_argument("--people", type=int, default=6)
    ap.add_argument("--planner", default="pst")
    ap.add_argument("--max-accel", type=float, metavar="A",
                    help="also run replan with this acceleration limit (scene units/s²; "
                         "33.3 is 1 m/s² at the crowd benchmark's scale, 0.3 m = 10 px)")
    args = ap.parse_args(argv)
    tqdm = require("tqdm", "study", "the progress bar").tqdm

    limited = f"replan a={args.max_accel:g}" if args.max_accel else None
    names = POLICIES + ((limited,) if limited else ())
    runs = {p: [] for p in names}
    cpu = {p: [] for p in names}
    for scene in tqdm(study_scenes(args.seed, args.scenes), desc="scenes", file=sys.stderr):
        scenario = scene.scenario(args.static, args.people)
        for name in names:
            policy, s = ((REPLAN, scenario.with_robot(max_accel=args.max_accel))
                         if name == limited else (name, scenario))
            t0 = time.process_time()
            planner = None if policy == REPLAN else args.planner  # replan: always visibility
            runs[name].append(bitangent.simulate(s, planner=planner, policy=policy))
            cpu[name].append(time.process_time() - t0)
    print(f"seed {args.seed}, {args.scenes} scenes, {args.static} static, {args.people} people, "
          f"planner {args.planner}")
    print(f"{'policy':<14} {'arrived':>8} {'%':>6} {'no safe':>8} {'collided':>9} "
          f"{'arrival s median / p90':>23} {'path median / p90':>19} {'median ms':>10} "
          f"{'p95 ms':>8}")
    for policy, rs in runs.items():
        arrived = [r for r in rs if r.status == "arrived"]
        ms = sorted(1e3 * t for t in cpu[policy])
        times = _quantiles([r.arrival_time for r in arrived])
        lengths = _quantiles([r.length for r in arrived])
        print(f"{policy:<14} {len(arrived):>8} {100 * len(arrived) / len(rs):>6.1f} "
              f"{sum(r.status == 'no_safe_schedule' for r in rs):>8} "
              f"{sum(bool(r.collided) for r in rs):>9} {times:>23} {lengths:>19} "
              f"{statistics.median(ms):>10.2f} {ms[int(0.95 * (len(ms) - 1))]:>8.2f}")
    for name in names[len(POLICIES) - 1:]:
        failed = [(i, r.status) for i, r in enumerate(runs[name]) if r.status != "arrived"]
        print(f"{name} not arrived (scene index, status): {failed}")
    pairs = [(d, w) for d, w in zip(runs["delay"], runs["wait"])
             if d.status == "arrived" and w.status == "arrived"]
    saving = [d.arrival_time - w.arrival_time for d, w in pairs]
    later = sum(s < -1e-9 for s in saving)
    print(f"\nwait vs delay on {len(pairs)} scenes where both arrive: median saving "
          f"{statistics.median(saving):.3f} s, mean {statistics.mean(saving):.3f} s, "
          f"max {max(saving):.2f} s; earlier in {sum(s > 1e-9 for s in saving)}, "
          f"later in {later}")
    rescued = sum(d.status != "arrived" and w.status == "arrived"
                  for d, w in zip(runs["delay"], runs["wait"]))
    print(f"scenes where no start delay is safe but wait arrives safely: {rescued}")
    return 1 if later else 0


def _quantiles(xs) -> str:
    """'median / p90' of the values, '-' without any."""
    if not xs:
        return "-"
    xs = sorted(xs)
    return f"{statistics.median(xs):.2f} / {xs[int(0.9 * (len(xs) - 1))]:.2f}"


if __name__ == "__main__":
    from bitangent.errors import MissingExtraError
    try:
        sys.exit(main())
    except MissingExtraError as e:  # one line, as the CLI says it
        print(f"dynamic_quality.py: error: {e}", file=sys.stderr)
        sys.exit(2)
