"""Independent check of a crowds.py CSV's online-smooth rows, without an acceleration limit
or with one (`--max-accel`): rerun each pair, judge the driven motion with the tests' own
exact gap (tests/judge.py), compare with the CSV.

    python benchmarks/crowds_check.py docs/crowds.csv [--pairs 34] [--seed 20240011]
    python benchmarks/crowds_check.py docs/crowds.csv --pairs 100 --max-accel 1.0
"""
import argparse
import csv
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).parent
sys.path[:0] = [str(HERE), str(HERE.parent / "tests")]
import crowds  # noqa: E402
from judge import exact_gap, walks_of_document  # noqa: E402

from bitangent.run import execute_online  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("csv")
ap.add_argument("--pairs", type=int, default=34)
ap.add_argument("--seed", type=int, default=20240011)
ap.add_argument("--max-accel", type=crowds.acceleration, default=None, metavar="A",
                help="the rows run with this limit (m/s²; default none)")
args = ap.parse_args()


def limit_of(row):
    return float(row["max_accel"]) if row.get("max_accel") else None


with open(args.csv) as f:
    rows = {(r["scene"], r["t0"]): r for r in csv.DictReader(f)
            if r["method"] == "online-smooth" and limit_of(r) == args.max_accel}
rng = np.random.default_rng(args.seed)
bad = n = 0
for scene in crowds.SCENES:
    for t0, scenario in crowds.pairs(scene, rng, args.pairs, 40 * args.pairs):
        row = rows[(scene, str(round(t0, 3)))]
        scenario = scenario.with_robot(max_accel=args.max_accel)  # as crowds.py runs it
        knots = np.array(execute_online(scenario, "smooth").rows())
        gap, _, _ = exact_gap(knots[:, 0], knots[:, 1:], walks_of_document(scenario.to_dict()),
                              scenario.robot.radius)
        reported = float(row["min_people_clearance"] or "inf")
        collided = row["caused_collisions"] != "0" or row["suffered_collisions"] != "0"
        n += 1
        if not (abs(gap - reported) < 1e-6 and (gap < 0) == collided):
            bad += 1
            print(f"DISAGREE {scene} t0={t0:.3f}: gap {gap} csv {reported} collided {collided}")
limit = "no limit" if args.max_accel is None else f"max_accel {args.max_accel:g}"
print(f"checked {n} online-smooth runs ({limit}); disagreements {bad}")
sys.exit(1 if bad else 0)
