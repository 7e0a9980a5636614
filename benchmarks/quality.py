"""Path quality of the heuristics against the exact planner on seeded random scenes.

    python benchmarks/quality.py --scenes 100

Two families: the paper-like study scenes (800 x 600 px, 2-4 obstacles, robot radius 10,
bitangent.study.scenes) and the benchmark scenes (N random convex and non-convex polygons,
point robot, bitangent.testing.benchmark_scene). Prints, per family and planner, the success
rate, the median and worst length ratio to the exact optimum, the share of exactly optimal
paths and the median planning time (CPU, preparation included).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from static import scenario_of  # noqa: E402

import bitangent  # noqa: E402
from bitangent.study.scenes import study_scenes  # noqa: E402
from bitangent.testing import benchmark_scene  # noqa: E402


def families(n_scenes: int, seed: int):
    rng_sizes = [2, 4, 8, 16, 32]
    study = [s.scenario(2 + 2 * (i % 2), 0) for i, s in enumerate(study_scenes(seed, n_scenes))]
    bench = [scenario_of(*benchmark_scene(rng_sizes[i % len(rng_sizes)], seed + i))
             for i in range(n_scenes)]
    return {"paper-like (2-4 obstacles, r=10)": study, "random polygons (N=2..32, r=0)": bench}


def evaluate(scenarios):
    rows = {name: [] for name in ("pst", "vct", "visibility")}
    for sc in scenarios:
        results = {name: bitangent.plan(sc, planner=name) for name in rows}
        best = results["visibility"].length
        for name, r in results.items():
            rows[name].append((r.ok, r.length / best if r.ok else None, r.cpu_seconds))
    return rows


def report(title, rows):
    print(f"\n{title}: {len(rows['pst'])} scenes")
    print(f"{'planner':<11} {'found':>6} {'median ratio':>13} {'worst ratio':>12} "
          f"{'optimal':>8} {'median ms':>10}")
    for name, rs in rows.items():
        ratios = [q for ok, q, _ in rs if ok]
        found = sum(ok for ok, _, _ in rs) / len(rs)
        optimal = sum(q <= 1 + 1e-9 for q in ratios) / max(len(ratios), 1)
        print(f"{name:<11} {found:>6.0%} {statistics.median(ratios):>13.5f} "
              f"{max(ratios):>12.5f} {optimal:>8.0%} "
              f"{statistics.median(t for _, _, t in rs) * 1e3:>10.3f}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=100, help="scenes per family")
    ap.add_argument("--seed", type=int, default=20210001)
    args = ap.parse_args(argv)
    print(f"seed {args.seed}")
    for title, scenarios in families(args.scenes, args.seed).items():
        report(title, evaluate(scenarios))
    return 0


if __name__ == "__main__":
    sys.exit(main())
