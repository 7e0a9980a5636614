"""The paper's study (spec §7): seeded, nested scene grids -> one CSV row per run -> statistics.

Each (seed, n_static) static scene is planned once per planner and variant; people never
change a path (spec §7.6.1), so that path is then timed for every n_dynamic and policy.
Seeds are shared out in chunks over processes; rows are sorted, so the CSV does not depend
on the number of jobs.

>>> cfg = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2,), planners=("pst",),
...                        policies=("delay",))
>>> rows = run_experiment(cfg, jobs=1, progress=False)
>>> [(r["seed"], r["planner"], r["policy"], r["static_status"]) for r in rows]
[(0, 'pst', 'delay', 'solved'), (1, 'pst', 'delay', 'solved')]
"""

from __future__ import annotations

import csv
import json
import math
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field, fields

import numpy as np

from . import scenes
from .paper_delay import plan_paper
from .simulate import movers_of
from .errors import ConfigError
from .planners import get_planner
from .schedule import plan_delay, plan_wait

__all__ = ["ExperimentConfig", "ABLATIONS", "run_experiment", "write_csv", "main_experiment",
           "schedule", "scene_for", "seed_rows", "COLUMNS", "CPU_COLUMNS"]

# Ablations of §7.3: name -> planner options (static) or the paper policy's dyn_check.
ABLATIONS = {
    "tangent_rule=paper_perpendicular": {"tangent_rule": "paper_perpendicular"},
    "order=paper_center": {"order": "paper_center"},
    "blocked=drop": {"blocked": "drop"},
    "blocked=wrap_cluster": {"blocked": "wrap_cluster"},
    "shortcut=false": {"shortcut": False},
    "inflate=false": {"inflate": False},
    "dyn_check=paper_fixed": None,  # the 'paper' policy with fixes D2-D5, default paths
}
TREE_PLANNERS = ("pst", "vct")  # the planners the static ablations apply to

COLUMNS = ("base_seed", "seed", "n_static", "n_dynamic", "planner", "variant", "policy",
           "static_status", "path_length", "n_waypoints", "direct_blocked",
           "min_static_clearance", "opt_gap", "delay_steps", "T_arr_steps", "T_arr_s",
           "collided", "min_dyn_clearance", "dynamic_status", "cpu_ms_static",
           "cpu_ms_dynamic", "nodes_expanded", "n_paper_rule_repairs")
CPU_COLUMNS = ("cpu_ms_static", "cpu_ms_dynamic")


@dataclass(frozen=True)
class ExperimentConfig:
    n_static: tuple = (2, 4)
    n_dynamic: tuple = (2, 4, 6)
    seeds: int = 200
    base_seed: int = 20210001
    planners: tuple = ("pst", "vct", "visibility")
    policies: tuple = ("delay", "wait", "paper")
    ablations: tuple = ()
    bootstrap: int = 10_000
    d_max: int = 2000
    dyn_margin: float = 0.0
    figures: bool = True
    scene: dict = field(default_factory=dict)  # SceneConfig overrides

    def __post_init__(self):
        for name in ("n_static", "n_dynamic", "planners", "policies", "ablations"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        unknown = set(self.ablations) - set(ABLATIONS)
        if unknown:
            raise ConfigError(f"unknown ablation(s) {sorted(unknown)}; known: {list(ABLATIONS)}")
        bad = set(self.policies) - {"delay", "wait", "paper", "paper_fixed"}
        if bad:
            raise ConfigError(f"unknown policy(ies) {sorted(bad)}; known: delay, wait, paper")
        sc = self.scene_config
        if max(self.n_static) > sc.max_static or max(self.n_dynamic) > sc.max_people:
            raise ConfigError(f"grid needs up to {max(self.n_static)} obstacles and "
                             f"{max(self.n_dynamic)} people; scene.max_static={sc.max_static}, "
                             f"scene.max_people={sc.max_people}")

    @property
    def scene_config(self) -> scenes.SceneConfig:
        known = {f.name for f in fields(scenes.SceneConfig)}
        unknown = set(self.scene) - known
        if unknown:
            raise ConfigError(f"experiment config: unknown scene key(s) {sorted(unknown)}; "
                              f"known: {sorted(known)}")
        return scenes.SceneConfig(**{k: tuple(v) if isinstance(v, list) else v
                                     for k, v in self.scene.items()})

    @classmethod
    def from_dict(cls, data: dict) -> ExperimentConfig:
        """Flat fields, or the spec §9 layout with an `experiment:` section."""
        data = {**data, **data.get("experiment", {})}
        data.pop("experiment", None)
        data.pop("scene_resolved", None)  # written by to_dict for the record; scene rules
        known = {f.name for f in fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ConfigError(f"experiment config: unknown key(s) {sorted(unknown)}; "
                             f"known: {sorted(known)}")
        return cls(**data)

    @classmethod
    def from_file(cls, path) -> ExperimentConfig:
        import yaml

        try:
            with open(path, encoding="utf-8") as f:
                data = yaml.safe_load(f) or {}
        except OSError as e:
            raise ConfigError(f"{path}: cannot read the file ({e.strerror or e})") from None
        except yaml.YAMLError as e:
            raise ConfigError(f"{path}: not valid YAML or JSON: {e}") from None
        if not isinstance(data, dict):
            raise ConfigError(f"{path}: expected a mapping at the top level")
        try:
            return cls.from_dict(data)
        except TypeError as e:
            raise ConfigError(f"{path}: {e}") from None

    def to_dict(self) -> dict:
        out = {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}
        out["scene_resolved"] = {k: list(v) if isinstance(v, tuple) else v
                                 for k, v in asdict(self.scene_config).items()}
        return out


# --- the two adapters: scenario people -> movers, and a policy -> a schedule ----------------

def schedule(path, length: float, robot, movers, policy: str, cfg: ExperimentConfig,
             by_delay=None):
    """Time a fixed path among movers by one policy; 'paper_fixed' is the paper rule with D2-D5."""
    args = (path, robot.speed, robot.radius, movers)
    if policy == "delay":
        return plan_delay(*args, d_max=cfg.d_max, margin=cfg.dyn_margin)
    if policy == "wait":  # the same time budget as the delay policy
        return plan_wait(*args, t_max=cfg.d_max + length / robot.speed, margin=cfg.dyn_margin,
                         by_delay=by_delay)
    return plan_paper(*args, d_max=cfg.d_max, margin=cfg.dyn_margin, dyn_check=policy)


# --- one seed -------------------------------------------------------------------------------

def scene_for(index: int, cfg: ExperimentConfig) -> scenes.StudyScenes:
    """Seed `index`'s nested scenes alone, equal to study_scenes(base_seed, n)[index]."""
    return scenes.study_scene(cfg.base_seed, index, cfg.scene_config)


def _static_runs(cfg: ExperimentConfig):
    """(planner, variant, options) for every static plan of one scene."""
    runs = [(p, "default", {}) for p in cfg.planners]
    for name in cfg.ablations:
        if ABLATIONS[name] is not None:
            runs += [(p, name, ABLATIONS[name]) for p in cfg.planners if p in TREE_PLANNERS]
    return runs


def _timings(cfg: ExperimentConfig, variant: str):
    """(policy, row variant) pairs to time a path planned under `variant`."""
    pairs = [(policy, variant) for policy in cfg.policies]
    if variant == "default" and "dyn_check=paper_fixed" in cfg.ablations:
        pairs.append(("paper_fixed", "dyn_check=paper_fixed"))
    return pairs


def _static_columns(result, scenario, optimum: float) -> dict:
    from shapely import LineString, MultiPolygon, Polygon

    info, ok = result.info, bool(result.path)
    walls = MultiPolygon([Polygon(o.polygon) for o in scenario.obstacles])
    return {
        "static_status": result.status.value,
        "path_length": result.length if ok else None,
        "n_waypoints": len(result.path),
        "direct_blocked": info.get("direct_blocked", len(result.path) > 2),
        "min_static_clearance": (LineString(result.path).distance(walls) - scenario.robot.radius
                                 if ok and scenario.obstacles else None),
        "opt_gap": result.length / optimum - 1 if ok and math.isfinite(optimum) else None,
        "cpu_ms_static": 1e3 * result.cpu_seconds,
        "nodes_expanded": result.nodes_expanded,
        "n_paper_rule_repairs": info.get("paper_rule_repairs", 0),
    }


def _dynamic_columns(result, robot, movers, policy: str, cfg: ExperimentConfig,
                     delay_run: list) -> dict:
    """One policy's columns; `delay_run` carries the delay policy's (result, cpu ms) on to
    `wait`, which starts from it (its CPU time is counted in wait's too)."""
    if not result.path:
        return {"dynamic_status": "not_run"}
    t0 = time.process_time()
    by_delay, delay_ms = delay_run if (policy == "wait" and delay_run) else (None, 0.0)
    s = schedule(result.path, result.length, robot, movers, policy, cfg, by_delay)
    cpu_ms = 1e3 * (time.process_time() - t0) + delay_ms
    if policy == "delay":
        delay_run[:] = [s, cpu_ms]
    return {"delay_steps": s.delay_steps, "T_arr_steps": s.arrival_step,
            "T_arr_s": s.arrival_step * robot.dt, "collided": s.collided,
            "min_dyn_clearance": s.min_clearance, "dynamic_status": s.status,
            "cpu_ms_dynamic": cpu_ms}


def seed_rows(index: int, cfg: ExperimentConfig) -> list[dict]:
    """Every row of one seed: plan each static scene once, time it for every people count."""
    study, rows = scene_for(index, cfg), []
    for ns in cfg.n_static:
        static = study.scenario(ns, 0)
        plans = {(p, v): get_planner(p, **opts).plan(static) for p, v, opts in _static_runs(cfg)}
        exact = plans.get(("visibility", "default"))
        optimum = exact.length if exact is not None else math.nan
        columns = {k: _static_columns(r, static, optimum) for k, r in plans.items()}
        for nd in cfg.n_dynamic:
            movers = movers_of(study.scenario(ns, nd))
            for (planner, variant), result in plans.items():
                delay_run: list = []
                for policy, row_variant in _timings(cfg, variant):
                    key = {"base_seed": cfg.base_seed, "seed": index, "n_static": ns,
                           "n_dynamic": nd, "planner": planner, "variant": row_variant,
                           "policy": "paper" if policy == "paper_fixed" else policy}
                    dyn = _dynamic_columns(result, static.robot, movers, policy, cfg,
                                           delay_run)
                    rows.append({**dict.fromkeys(COLUMNS), **key, **columns[(planner, variant)],
                                 **dyn})
    return rows


def _chunk_rows(indices, cfg):
    return [row for i in indices for row in seed_rows(i, cfg)]


# --- the grid -------------------------------------------------------------------------------

def _sort_key(row: dict):
    return tuple(row[k] for k in ("seed", "n_static", "n_dynamic", "planner", "variant", "policy"))


def run_experiment(cfg: ExperimentConfig, jobs: int | None = None, out_dir=None,
                   progress: bool = True) -> list[dict]:
    """All rows of the grid, sorted; with `out_dir`, also the CSV, config, summary, figures."""
    from tqdm import tqdm

    jobs = max(1, jobs or os.cpu_count() or 1)
    size = max(1, min(8, cfg.seeds // (4 * jobs)))  # small chunks keep both cores busy to the end
    chunks = [range(a, min(a + size, cfg.seeds)) for a in range(0, cfg.seeds, size)]
    rows = []
    with tqdm(total=cfg.seeds, unit="seed", disable=not progress, desc="study") as bar:
        if jobs == 1:
            for chunk in chunks:
                rows += _chunk_rows(chunk, cfg)
                bar.update(len(chunk))
        else:
            with ProcessPoolExecutor(max_workers=jobs) as pool:
                futures = {pool.submit(_chunk_rows, c, cfg): len(c) for c in chunks}
                for done in as_completed(futures):
                    rows += done.result()
                    bar.update(futures[done])
    rows.sort(key=_sort_key)
    if out_dir is not None:
        write_outputs(rows, cfg, out_dir)
    return rows


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return format(value, ".10g")
    return str(value)


def write_csv(rows: list[dict], path) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(COLUMNS)
        writer.writerows([_cell(row.get(k)) for k in COLUMNS] for row in rows)


def write_outputs(rows: list[dict], cfg: ExperimentConfig, out_dir) -> dict:
    """rows.csv, config.yaml, summary.json, summary.md and (optionally) figures/."""
    import yaml

    from .study_stats import summarise, summary_markdown

    os.makedirs(out_dir, exist_ok=True)
    write_csv(rows, os.path.join(out_dir, "rows.csv"))
    with open(os.path.join(out_dir, "config.yaml"), "w", encoding="utf-8") as f:
        yaml.safe_dump(cfg.to_dict(), f, sort_keys=False)
    summary = summarise(rows, cfg)
    with open(os.path.join(out_dir, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=1, allow_nan=False, default=_json_default)
    with open(os.path.join(out_dir, "summary.md"), "w", encoding="utf-8") as f:
        f.write(summary_markdown(summary))
    if cfg.figures:
        from .study_figures import write_figures

        write_figures(rows, summary, cfg, os.path.join(out_dir, "figures"))
    return summary


def _json_default(value):
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"not JSON serialisable: {value!r}")


def main_experiment(config_path=None, seeds=None, jobs=None, out_dir="study_results",
                    ablations: bool = False) -> int:
    """The `bitangent experiment` command: run, write, print a short summary; exit code 0/1."""
    cfg = ExperimentConfig.from_file(config_path) if config_path else ExperimentConfig()
    changes = {**asdict(cfg), **({"seeds": seeds} if seeds else {}),
               **({"ablations": tuple(ABLATIONS)} if ablations else {})}
    cfg = ExperimentConfig(**changes)
    t0 = time.perf_counter()
    rows = run_experiment(cfg, jobs, out_dir)
    with open(os.path.join(out_dir, "summary.json"), encoding="utf-8") as f:
        summary = json.load(f)
    from .study_stats import headline

    print(headline(summary))
    print(f"{len(rows)} rows in {time.perf_counter() - t0:.1f} s -> {os.path.abspath(out_dir)}")
    return 0 if all(c["holds"] for c in summary["invariants"].values()) else 1
