"""The study against a sampling planner: OMPL's RRT* (the `ompl` extra) on the study's static
scenes, beside PST, VCT and the exact planner, with a fixed budget of iterations and a seed
per scene; path length, gap to the optimum, CPU time.

    python -m bitangent.study.rrtstar docs/study/rrtstar/config.yaml OUT_DIR

OMPL seeds its generators from one process-wide seed that takes effect only before the first
generator is made, so each RRT* plan runs in a process of its own, forked from this one
(which has made none): `ompl.util.RNG.setSeed` then holds for that plan alone, and a plan's
result does not depend on which plans ran before it. The seed of scene (index, n_static) is
base_seed + 100 * index + n_static, written into every row. Collision model: the exact
planner's grown obstacles, tested on whole segments by shapely, so a path cannot cut a
corner between samples.
"""

from __future__ import annotations

import json
import multiprocessing
import os
import sys
import time
from dataclasses import asdict, dataclass

import numpy as np

from ..errors import ConfigError, require
from ..models import inflated_obstacle
from ..planners import get_planner
from .config import ExperimentConfig
from .intervals import cell_rng
from .runner import scene_for
from .scenes import count

__all__ = ["RRTConfig", "rrtstar_plan", "compare", "summarise"]


@dataclass(frozen=True)
class RRTConfig:
    seeds: int = 50
    base_seed: int = 20210001
    n_static: tuple = (2, 4)
    iterations: int = 3000  # RRT*'s budget: iterations, not seconds, so a run repeats
    goal_bias: float = 0.05
    bootstrap: int = 2000

    def __post_init__(self):
        object.__setattr__(self, "n_static", tuple(self.n_static))
        for key, low in (("seeds", 1), ("base_seed", 0), ("iterations", 1), ("bootstrap", 1)):
            count(getattr(self, key), key, low)
        for i, n in enumerate(self.n_static):
            count(n, f"n_static[{i}]", 0)
        if not (isinstance(self.goal_bias, (int, float)) and 0 <= self.goal_bias <= 1):
            raise ConfigError(f"goal_bias: expected a number in [0, 1], got {self.goal_bias!r}")


def _grown(scene):
    """The exact planner's obstacles (each polygon's mitre offset cut by PST's default model),
    as one prepared shapely region: RRT* plans on the model the optimum is measured on, so
    the optimum bounds it and the gap is the sampling's alone."""
    import shapely

    c = scene.robot.clearance
    region = shapely.union_all([inflated_obstacle(o, c) for o in scene.obstacles])
    shapely.prepare(region)
    return region


def rrtstar_plan(scene, iterations: int, seed: int, goal_bias: float = 0.05) -> dict:
    """One RRT* plan in this process: {status, path, length, cpu_ms, iterations, seed}. Call
    it in a process whose OMPL has made no generator yet, or the seed is not honoured."""
    ob, og, ou = (require(f"ompl.{m}", "ompl", "the RRT* comparison") for m in
                  ("base", "geometric", "util"))
    from shapely.geometry import LineString, Point

    ou.setLogLevel(ou.LogLevel.LOG_WARN)
    ou.RNG.setSeed(int(seed) or 1)  # OMPL refuses 0
    t0 = time.process_time()
    walls, (x0, y0), (x1, y1) = _grown(scene), scene.workspace.min, scene.workspace.max
    c = scene.robot.clearance

    class Segments(ob.MotionValidator):
        def checkMotion(self, a, b, *_):
            return not walls.intersects(LineString([(a[0], a[1]), (b[0], b[1])]))

    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, x0 + c), bounds.setHigh(0, x1 - c)
    bounds.setLow(1, y0 + c), bounds.setHigh(1, y1 - c)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: not walls.intersects(Point(s[0], s[1])))
    validator = Segments(si)
    si.setMotionValidator(validator)
    si.setup()
    start, goal = si.allocState(), si.allocState()
    start[0], start[1] = map(float, scene.robot.start)
    goal[0], goal[1] = map(float, scene.robot.goal)
    pdef = ob.ProblemDefinition(si)
    pdef.setStartAndGoalStates(start, goal)
    pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    planner = og.RRTstar(si)
    planner.setGoalBias(goal_bias)
    planner.setProblemDefinition(pdef)
    planner.setup()
    planner.solve(ob.PlannerTerminationCondition(lambda: planner.numIterations() >= iterations))
    row = {"seed": seed, "iterations": planner.numIterations()}
    if not pdef.hasExactSolution():
        return {**row, "status": "no_path", "path": None, "length": None,
                "cpu_ms": 1e3 * (time.process_time() - t0)}
    solution = pdef.getSolutionPath()
    path = [(solution.getState(i)[0], solution.getState(i)[1])
            for i in range(solution.getStateCount())]
    return {**row, "status": "solved", "path": path, "length": solution.length(),
            "cpu_ms": 1e3 * (time.process_time() - t0)}


def _scene_rows(task) -> list[dict]:
    """Every planner's row of one scene; RRT* in this (fresh, forked) process."""
    index, ns, cfg = task
    study_cfg = ExperimentConfig(seeds=cfg.seeds, base_seed=cfg.base_seed)
    scene = scene_for(index, study_cfg).scenario(ns, 0)
    rows = []
    for name in ("pst", "vct", "visibility"):
        r = get_planner(name).plan(scene)
        rows.append({"planner": name, "status": r.status.value, "cpu_ms": 1e3 * r.cpu_seconds,
                     "length": r.length if r.path else None})
    rrt = rrtstar_plan(scene, cfg.iterations, cfg.base_seed + 100 * index + ns, cfg.goal_bias)
    rows.append({"planner": "rrtstar", **{k: v for k, v in rrt.items() if k != "path"}})
    return [{"index": index, "n_static": ns, **r} for r in rows]


def compare(cfg: RRTConfig, jobs: int = 1) -> list[dict]:
    """The rows of every scene, sorted; each scene in a forked process of its own."""
    require("ompl.base", "ompl", "the RRT* comparison")
    tasks = [(i, ns, cfg) for i in range(cfg.seeds) for ns in cfg.n_static]
    context = multiprocessing.get_context("fork")  # each worker a copy of this process
    with context.Pool(jobs, maxtasksperchild=1) as pool:
        rows = [row for scene in pool.imap(_scene_rows, tasks, chunksize=1) for row in scene]
    return rows


def summarise(rows: list[dict], cfg: RRTConfig) -> dict:
    """Per static count and planner: solved, mean length, gap to the optimum, CPU ms; and
    RRT* − PST paired over scenes both solve (bootstrap CI, Wilcoxon p)."""
    from .stats import paired

    out = []
    for ns in cfg.n_static:
        cell = [r for r in rows if r["n_static"] == ns]
        optimum = {r["index"]: r["length"] for r in cell if r["planner"] == "visibility"}
        by = {p: {r["index"]: r for r in cell if r["planner"] == p}
              for p in ("pst", "vct", "visibility", "rrtstar")}
        for planner, got in by.items():
            solved = [r for r in got.values() if r["length"] is not None]
            gaps = [r["length"] / optimum[r["index"]] - 1 for r in solved
                    if optimum.get(r["index"])]
            out.append({"n_static": ns, "planner": planner, "n": len(got),
                        "solved": len(solved),
                        "length_mean": float(np.mean([r["length"] for r in solved])),
                        "gap_mean": float(np.mean(gaps)), "gap_max": float(np.max(gaps)),
                        "cpu_ms_mean": float(np.mean([r["cpu_ms"] for r in got.values()])),
                        "cpu_ms_median": float(np.median([r["cpu_ms"] for r in got.values()]))})
        both = [i for i, r in by["rrtstar"].items()
                if r["length"] is not None and by["pst"][i]["length"] is not None]
        diff = paired([by["rrtstar"][i]["length"] for i in both],
                      [by["pst"][i]["length"] for i in both],
                      cell_rng(cfg.base_seed, f"rrtstar/{ns}"), cfg.bootstrap)
        out.append({"n_static": ns, "planner": "rrtstar_minus_pst", **diff})
    return {"config": asdict(cfg), "seed_rule": "base_seed + 100 * index + n_static",
            "planners": out, "invariants": {"rrtstar_not_shorter_than_optimum": _bounded(rows)}}


def _bounded(rows, tol: float = 1e-6) -> dict:
    """RRT* plans on the exact planner's obstacles, so the optimum bounds it (1e-9 of the
    study scenes' 1000 px diagonal): a check that can fail, as the study's own."""
    optimum = {(r["index"], r["n_static"]): r["length"] for r in rows
               if r["planner"] == "visibility"}
    rrt = [r for r in rows if r["planner"] == "rrtstar" and r["length"] is not None
           and optimum.get((r["index"], r["n_static"])) is not None]
    bad = [[r["index"], r["n_static"]] for r in rrt
           if r["length"] < optimum[(r["index"], r["n_static"])] - tol]
    return {"name": "Λ_RRT* ≥ Λ_opt − eps", "holds": not bad, "asserted": True,
            "checked": len(rrt), "violations": len(bad), "examples": bad[:5]}


def main(argv) -> int:
    config_path, out_dir = argv[1], argv[2]
    yaml = require("yaml", "study", "the config file")
    with open(config_path, encoding="utf-8") as f:
        cfg = RRTConfig(**(yaml.safe_load(f) or {}))
    os.makedirs(out_dir, exist_ok=True)
    t0 = time.perf_counter()
    rows = compare(cfg, jobs=int(argv[3]) if len(argv) > 3 else 1)
    summary = summarise(rows, cfg)
    timing = {"wall_s": time.perf_counter() - t0, "rows": len(rows),
              "cpu_s": sum(r["cpu_ms"] for r in rows) / 1e3}  # the plans' own CPU time
    for name, data in (("rows.json", rows), ("summary.json", summary),
                       ("timing.json", timing), ("config.json", asdict(cfg))):
        with open(os.path.join(out_dir, name), "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1)
    print(json.dumps(summary["planners"], indent=1))
    return 0 if summary["invariants"]["rrtstar_not_shorter_than_optimum"]["holds"] else 1


if __name__ == "__main__":  # pragma: no cover - the command line above
    sys.exit(main(sys.argv))
