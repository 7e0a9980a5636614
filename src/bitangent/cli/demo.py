"""`bitangent demo`: the built-in scenarios, planned by every planner, drawn and summarised."""

from __future__ import annotations

import json
import os

from ..planners import PLANNERS, get_planner
from ..run import simulate
from ..scenario import builtin_scenario
from ..viz import animate, compare_figure, frames_figure

__all__ = ["run_demo"]

CROSSING_POLICIES = ("delay", "wait")


def run_demo(out_dir: str, quiet: bool = False) -> int:
    """Plan, time and draw the built-in scenes into `out_dir` (made if missing, and said so:
    `created folder: ...`, or `"created": true` in the JSON)."""
    created = not os.path.isdir(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    scenario = builtin_scenario("demo")
    results = [get_planner(name).plan(scenario) for name in ("pst", "vct", "visibility")]
    picture = compare_figure(scenario, results, os.path.join(out_dir, "static.png"), tree=True,
                             title=f"{scenario.name}: PST vs VCT vs exact")
    crossing, pictures = run_crossing(out_dir)
    if quiet:
        print(json.dumps({"folder": out_dir, "created": created,
                          "picture": picture, "results": [r.to_json() for r in results],
                          "crossing": {"pictures": pictures,
                                       "runs": [_brief(r) for r in crossing]}}))
        return 0
    if created:
        print(f"created folder: {out_dir}")
    best = min(r.length for r in results if PLANNERS[r.planner].capabilities.exact)
    print(f"scenario: {scenario.name} ({len(scenario.obstacles)} obstacles, "
          f"robot radius {scenario.robot.radius})")
    print(f"{'planner':<11} {'status':<8} {'length':>9} {'vs exact':>9} {'nodes':>6} {'ms':>8}")
    for r in results:
        print(f"{r.planner:<11} {r.status.value:<8} {r.length:>9.3f} "
              f"{(r.length / best - 1) * 100:>8.2f}% {r.nodes_expanded:>6} "
              f"{r.cpu_seconds * 1e3:>8.2f}")
    print(f"picture: {picture}")
    _print_crossing(crossing, pictures)
    return 0


def run_crossing(out_dir: str):
    """The moving-people scene timed by each policy (planner pst); the last is animated."""
    scenario = builtin_scenario("crossing")
    runs = [simulate(scenario, "pst", policy) for policy in CROSSING_POLICIES]
    shown = runs[-1]  # wait: the robot visibly stops mid-way to let people pass
    pictures = [animate(shown, os.path.join(out_dir, "crossing.gif"), fps=10, max_frames=150),
                frames_figure(shown, os.path.join(out_dir, "crossing_frames.png"))]
    return runs, pictures


def _brief(run) -> dict:
    keys = ("status", "policy", "delay_steps", "delay_time", "arrival_step", "arrival_time",
            "min_clearance", "collided")
    return {k: run.to_json()[k] for k in keys}


def _print_crossing(runs, pictures) -> None:
    scenario = runs[0].scenario
    print(f"\nscenario: {scenario.name} ({len(scenario.moving)} people, planner pst, "
          f"dt {scenario.robot.dt} s)")
    print(f"{'policy':<7} {'status':<9} {'delay s':>7} {'arrival s':>10} {'min gap':>8} "
          f"{'collided':>9}")
    for r in runs:
        gap = "-" if r.min_clearance is None else f"{r.min_clearance:.3f}"
        print(f"{r.policy:<7} {r.status:<9} {r.delay_time:>7.2f} {r.arrival_time:>10.2f} "
              f"{gap:>8} {str(r.collided):>9}")
    for picture in pictures:
        print(f"picture: {picture}")
