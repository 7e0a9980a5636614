"""`bitangent demo`: the built-in scenarios, planned by every planner, drawn and summarised."""

from __future__ import annotations

import json
import os
from importlib import resources

from .loading import loads
from .planners import PLANNERS, get_planner

__all__ = ["builtin_scenario", "run_demo", "BUILTIN"]

BUILTIN = ("demo",)


def builtin_scenario(name: str = "demo"):
    """A scenario shipped with the package, by name."""
    text = resources.files("bitangent").joinpath("data", f"{name}.json").read_text("utf-8")
    return loads(text, source=f"<builtin {name}>")


def run_demo(out_dir: str, quiet: bool = False) -> int:
    from .plotting import compare_figure

    os.makedirs(out_dir, exist_ok=True)
    scenario = builtin_scenario("demo")
    results = [get_planner(name).plan(scenario) for name in ("pst", "vct", "visibility")]
    picture = compare_figure(scenario, results, os.path.join(out_dir, "static.png"), tree=True,
                             title=f"{scenario.name}: PST vs VCT vs exact")
    if quiet:
        print(json.dumps({"picture": picture, "results": [r.to_json() for r in results]}))
        return 0
    best = min(r.length for r in results if PLANNERS[r.planner].capabilities.exact)
    print(f"scenario: {scenario.name} ({len(scenario.obstacles)} obstacles, "
          f"robot radius {scenario.robot.radius})")
    print(f"{'planner':<11} {'status':<8} {'length':>9} {'vs exact':>9} {'nodes':>6} {'ms':>8}")
    for r in results:
        print(f"{r.planner:<11} {r.status.value:<8} {r.length:>9.3f} "
              f"{(r.length / best - 1) * 100:>8.2f}% {r.nodes_expanded:>6} "
              f"{r.cpu_seconds * 1e3:>8.2f}")
    print(f"picture: {picture}")
    return 0
