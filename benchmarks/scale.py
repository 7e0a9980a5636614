"""Seeded random scenes at a survey offset and at micrometres: how many are refused, how many
exact paths are unsafe, how often a heuristic beats the exact planner.

    python benchmarks/scale.py --scenes 200

The figures in docs/robustness.md ("before and after") come from this script, run on the
code before and after the local frame and the relative tolerances.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

import bitangent
from bitangent.testing import assert_collision_free, make_scenario, random_disjoint_scene

PLACES = {"UTM offset": (1.0, (500000.0, 4200000.0)), "micrometres": (1e-6, (0.0, 0.0))}


def moved(scene, scale: float, offset):
    """The scene with its workspace corner at `offset`, scaled by `scale` (plain arithmetic,
    as a user's own conversion would do it)."""
    lo = scene.workspace.min

    def f(p):
        return ((p[0] - lo[0]) * scale + offset[0], (p[1] - lo[1]) * scale + offset[1])

    return make_scenario([[f(p) for p in o.polygon] for o in scene.obstacles],
                         f(scene.robot.start), f(scene.robot.goal), lo=f(scene.workspace.min),
                         hi=f(scene.workspace.max), radius=scene.robot.radius * scale)


def tally(n_scenes: int, seed: int, scale: float, offset) -> dict:
    rng = np.random.default_rng(seed)
    out = {"refused": 0, "exact paths": 0, "unsafe exact paths": 0, "heuristic shorter": 0}
    for _ in range(n_scenes):
        base = random_disjoint_scene(rng, int(rng.integers(1, 7)),
                                     radius=float(rng.choice([0.0, 0.3, 0.5])))
        try:
            scene = moved(base, scale, offset)
        except bitangent.ScenarioError:
            out["refused"] += 1
            continue
        exact = bitangent.plan(scene, "visibility")
        if exact.path:
            out["exact paths"] += 1
            try:
                assert_collision_free(exact.path, scene)
            except AssertionError:
                out["unsafe exact paths"] += 1
        for name in ("pst", "vct"):
            r = bitangent.plan(scene, name)
            out["heuristic shorter"] += r.ok and r.length < exact.length * (1 - 1e-9)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=200)
    ap.add_argument("--seed", type=int, default=99)
    args = ap.parse_args(argv)
    print(f"seed {args.seed}, {args.scenes} scenes each")
    for place, (scale, offset) in PLACES.items():
        counts = tally(args.scenes, args.seed, scale, offset)
        print(f"{place}: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
