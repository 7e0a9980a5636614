"""The study's rows (spec §7): seeded scene grids -> one row per run.

Nested design (the default): each (seed, n_static) static scene is planned per planner and
variant among the fewest people of the grid, and again among the most; people never change
a path (spec §7.6.1), so those plans are run for every n_dynamic and policy. Independent
design: every (seed, cell) has a scene of its own, planned once. Every run goes through
`bitangent.run.execute`, the same run-and-verify code as `bitangent simulate`: a row says
what `simulate --json` says for that scene. Seeds are shared out in chunks over processes;
rows are sorted, so the CSV does not depend on the number of jobs.

>>> cfg = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2,), planners=("pst",),
...                        policies=("delay",))
>>> rows = run_experiment(cfg, jobs=1, progress=False)
>>> [(r["seed"], r["planner"], r["policy"], r["static_status"]) for r in rows]
[(0, 'pst', 'delay', 'solved'), (1, 'pst', 'delay', 'solved')]
"""

from __future__ import annotations

import math
import os
import signal
import time
from concurrent.futures import ProcessPoolExecutor, as_completed

from ..errors import ConfigError, require
from ..planners import PLANNERS, get_planner
from ..run import ONLINE_PLANNER, REPLAN, SimulationResult, execute, static_clearance
from . import scenes
from .config import ABLATIONS, TREE_PLANNERS, ExperimentConfig
from .sensing import sensed_every_step

__all__ = ["run_experiment", "seed_rows", "scene_for", "row_of", "check_executor", "COLUMNS",
           "CPU_COLUMNS", "EXECUTORS", "sort_key"]

COLUMNS = ("base_seed", "seed", "n_static", "n_dynamic", "planner", "variant", "policy",
           "static_status", "path_length", "n_waypoints", "direct_blocked",
           "min_static_clearance", "opt_gap", "delay_steps", "T_arr_steps", "T_arr_s",
           "collided", "min_dyn_clearance", "dynamic_status", "cpu_ms_static",
           "cpu_ms_dynamic", "nodes_expanded", "n_paper_rule_repairs", "n_crossings",
           "turn_rad", "T_arr_turn_s", "people_shape", "grid_point")
CPU_COLUMNS = ("cpu_ms_static", "cpu_ms_dynamic")


def scene_for(index: int, cfg: ExperimentConfig, cell=None) -> scenes.StudyScenes:
    """Seed `index`'s nested scenes alone, equal to study_scenes(base_seed, n)[index]; with
    `cell` = (n_static, n_dynamic) under the independent design, that cell's own scene.
    With a grid, index = point x seeds + seed: that point's scene config, that seed's draws."""
    own = cell if cfg.design == "independent" else None
    scene_config, seed = cfg.scene_config_at(index)
    return scenes.study_scene(cfg.base_seed, seed, scene_config, own)


def _static_runs(cfg: ExperimentConfig):
    """(planner, variant, options) for every static plan of one scene. An ablation runs the
    tree planners, and the exact planner too where it takes one of the ablation's options."""
    runs = [(p, "default", cfg.options_for(p)) for p in cfg.planners]
    for name in cfg.ablations:
        changes = ABLATIONS[name]
        if changes is None:
            continue
        runs += [(p, name, cfg.options_for(p, changes)) for p in cfg.planners
                 if p in TREE_PLANNERS or set(changes) & set(PLANNERS[p].specs())]
    return runs


def _timings(cfg: ExperimentConfig, variant: str, planner: str):
    """(policy, row variant) pairs to time a path planned by `planner` under `variant`. The
    online policy plans its own paths with the exact planner, whatever the plan: it runs
    once, in the exact planner's default rows."""
    pairs = [(policy, variant) for policy in cfg.policies
             if policy != REPLAN or (planner, variant) == (ONLINE_PLANNER, "default")]
    if variant == "default" and "dyn_check=paper_fixed" in cfg.ablations:
        pairs.append(("paper_fixed", "dyn_check=paper_fixed"))
    return pairs


def turning(path) -> float:
    """Total |heading change| at the path's inner waypoints, radians (D14).

    >>> round(turning([(0, 0), (1, 0), (1, 1), (2, 1)]), 6)
    3.141593
    """
    turns = 0.0
    for a, b, c in zip(path, path[1:], path[2:]):
        h1 = math.atan2(b[1] - a[1], b[0] - a[0])
        h2 = math.atan2(c[1] - b[1], c[0] - b[0])
        turns += abs(math.remainder(h2 - h1, 2 * math.pi))
    return turns


def row_of(run: SimulationResult, optimum: float, cpu_ms_dynamic: float | None,
           turn_rate: float | None = None) -> dict:
    """The study's columns of one run (the key columns aside), read off the run itself.
    With `turn_rate` (rad/s), `T_arr_turn_s` adds the turning time to the arrival (after
    the fact: the schedule among people is not re-timed)."""
    plan, ok = run.plan, bool(run.plan.path)
    static = run.static_clearance
    turn = turning(plan.path) if ok else None
    out = {
        "static_status": plan.status.value,
        "path_length": run.length,
        "n_waypoints": len(plan.path),
        "direct_blocked": plan.info.get("direct_blocked", len(plan.path) > 2),
        "min_static_clearance": static.gap if static else None,
        "opt_gap": plan.length / optimum - 1 if ok and math.isfinite(optimum) else None,
        "cpu_ms_static": 1e3 * plan.cpu_seconds,
        "nodes_expanded": plan.nodes_expanded,
        "n_paper_rule_repairs": plan.info.get("paper_rule_repairs", 0),
        "n_crossings": len(plan.info.get("crossings", ())),  # tangent_rule=paper_printed
        "turn_rad": turn,
    }
    if run.schedule is None:
        return {**out, "dynamic_status": "not_run"}
    return {**out, "delay_steps": run.delay_steps, "T_arr_steps": run.arrival_step,
            "T_arr_s": run.arrival_time, "collided": run.collided,
            "min_dyn_clearance": run.people_clearance, "dynamic_status": run.status,
            "cpu_ms_dynamic": cpu_ms_dynamic,
            "T_arr_turn_s": (run.arrival_time + turn / turn_rate
                             if turn_rate and run.arrival_time is not None else None)}


def _runs_of_plan(scenario, plan, static, cfg: ExperimentConfig, variant: str, truth=None):
    """(row variant, policy, run, cpu ms) for every timing of one plan; `wait` starts from
    the delay policy's schedule, and its CPU time includes the delay policy's. `truth`: the
    people as they really move, when the robot's prediction is not exact."""
    by_delay, delay_ms = None, 0.0
    for policy, row_variant in _timings(cfg, variant, plan.planner):
        t0 = time.process_time()
        own, seen = (_replanned(scenario, truth, cfg) if policy == REPLAN
                     else (scenario, truth))
        run = execute(own, plan, policy, d_max=cfg.d_max, people_margin=cfg.people_margin,
                      by_delay=by_delay if policy == "wait" else None, static=static,
                      truth=seen)
        cpu_ms = 1e3 * (time.process_time() - t0) + (delay_ms if policy == "wait" else 0.0)
        if policy == "delay":
            by_delay, delay_ms = run.schedule, cpu_ms
        yield row_variant, policy, run, cpu_ms


def _replanned(scenario, truth, cfg: ExperimentConfig):
    """(scenario, truth) for the online policy: its robot with the config's acceleration
    limit, and the truth sensed at every step (`sensing.sensed_every_step`)."""
    if cfg.replan_max_accel is not None:
        scenario = scenario.with_robot(max_accel=cfg.replan_max_accel)
    return scenario, truth if truth is None else sensed_every_step(truth)


def _plans(scenario, cfg: ExperimentConfig, checked: dict) -> dict:
    """{(planner, variant): (plan, its static clearance)} for one scene; `checked` caches the
    clearance by path (it depends on the path and the static obstacles only)."""
    out = {}
    for planner, variant, options in _static_runs(cfg):
        plan = get_planner(planner, **options).plan(scenario)
        if plan.path and plan.path not in checked:
            checked[plan.path] = static_clearance(scenario, plan.path)
        out[(planner, variant)] = plan, checked.get(plan.path)
    return out


def seed_rows(index: int, cfg: ExperimentConfig) -> list[dict]:
    """Every row of one seed. Nested: each static scene is planned among the fewest people
    of the grid and again among the most; the most-people rows use the second plan, every
    other count the first (planners ignore people, so the two must agree: the length
    invariant checks it). Independent: each cell's own scene, planned once."""
    rows, fewest, most = [], min(cfg.n_dynamic), max(cfg.n_dynamic)
    for ns in cfg.n_static:
        checked = {}  # static clearance by path, shared by the plannings of one static scene
        if cfg.design == "nested":
            study = scene_for(index, cfg)
            planned = {nd: _plans(study.scenario(ns, nd), cfg, checked)
                       for nd in sorted({fewest, most})}
        for nd in cfg.n_dynamic:
            if cfg.design == "nested":
                plans = planned[most if nd == most else fewest]
            else:
                study, checked = scene_for(index, cfg, (ns, nd)), {}
                plans = _plans(study.scenario(ns, nd), cfg, checked)
            rows += _cell_rows(index, ns, nd, study, plans, cfg)
    return rows


def _cell_rows(index, ns, nd, study, plans, cfg: ExperimentConfig) -> list[dict]:
    """The rows of one (seed, cell): every plan, timed by every policy."""
    rows, scenario, truth = [], study.scenario(ns, nd), study.truth(ns, nd)
    turn_rate = study.config.turn_rate
    point = index // cfg.seeds if cfg.grid else None
    for (planner, variant), (plan, static) in plans.items():
        exact = plans.get(("visibility", variant), plans.get(("visibility", "default")))
        optimum = exact[0].length if exact is not None else math.nan
        for row_variant, policy, run, cpu_ms in _runs_of_plan(
                scenario, plan, static, cfg, variant, truth):
            key = {"base_seed": cfg.base_seed, "seed": index, "n_static": ns,
                   "n_dynamic": nd, "planner": planner, "variant": row_variant,
                   "policy": "paper" if policy == "paper_fixed" else policy,
                   "people_shape": study.config.people_shape, "grid_point": point}
            rows.append({**dict.fromkeys(COLUMNS), **key,
                         **row_of(run, optimum, cpu_ms if run.schedule else None, turn_rate)})
    return rows


def _chunk_rows(indices, cfg):
    return [row for i in indices for row in seed_rows(i, cfg)]


def sort_key(row: dict):
    return tuple(row[k] for k in ("seed", "n_static", "n_dynamic", "planner", "variant", "policy"))


EXECUTORS = ("local", "dask")


def check_executor(executor: str, scheduler=None) -> None:
    """Refuse an unknown executor, a scheduler without dask, and dask without its extra."""
    if executor not in EXECUTORS:
        raise ConfigError(f"executor {executor!r}: expected one of {', '.join(EXECUTORS)}")
    if scheduler is not None and executor != "dask":
        raise ConfigError("--scheduler needs --executor dask")
    if executor == "dask":
        require("dask.distributed", "dask", "the Dask executor")


def run_experiment(cfg: ExperimentConfig, jobs: int | None = None, progress: bool = True,
                   executor: str = "local", scheduler=None, done=None,
                   skip=frozenset()) -> list[dict]:
    """All rows of the grid, sorted by seed, cell, planner, variant and policy.

    `executor="local"` runs `jobs` processes (None: all cores); `"dask"` sends the same
    chunks of seeds to a Dask cluster: `scheduler` is its address or a `Client` (None: a
    LocalCluster of `jobs` workers). `done(rows)` is called with each chunk's rows as it
    comes in (to save them); the seeds in `skip` are not run (they are done already)."""
    check_executor(executor, scheduler)
    tqdm = require("tqdm", "study", "the study's progress bar").tqdm if progress else _Quiet
    jobs = max(1, jobs or os.cpu_count() or 1)
    todo = [i for i in range(cfg.scene_indices) if i not in skip]
    size = max(1, min(8, len(todo) // (4 * jobs)))  # small chunks keep both cores busy to the end
    chunks = [todo[a:a + size] for a in range(0, len(todo), size)]
    rows = []
    run = _on_dask if executor == "dask" else _on_processes
    # on stderr, only when it is a terminal (disable=None); without progress, _Quiet
    with tqdm(total=cfg.scene_indices, initial=cfg.scene_indices - len(todo), unit="seed",
              disable=None, desc="study", dynamic_ncols=True) as bar:
        for chunk_rows, n in run(chunks, cfg, jobs, scheduler):
            rows += chunk_rows
            if done is not None:
                done(chunk_rows)
            bar.update(n)
    rows.sort(key=sort_key)
    return rows


class _Quiet:
    """tqdm's part the runner uses, doing nothing: --quiet needs no tqdm."""

    def __init__(self, *args, **kwargs):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def update(self, n):
        pass


def _on_processes(chunks, cfg, jobs, _scheduler):
    """(rows, seeds) per chunk, in this process (jobs=1) or a pool of `jobs` processes."""
    if jobs == 1:
        for chunk in chunks:
            yield _chunk_rows(chunk, cfg), len(chunk)
        return
    pool = ProcessPoolExecutor(max_workers=jobs, initializer=_killable)
    try:
        futures = {pool.submit(_chunk_rows, c, cfg): len(c) for c in chunks}
        for finished in as_completed(futures):
            yield finished.result(), futures[finished]
    except BaseException:  # stopped (Ctrl-C, SIGTERM, an error): no worker left running
        workers = list((pool._processes or {}).values())  # 3.11 has no terminate_workers
        pool.shutdown(wait=False, cancel_futures=True)
        for worker in workers:
            worker.terminate()
        raise
    pool.shutdown()


def _killable() -> None:
    """A worker ends at SIGTERM (the command's own handler, inherited, would unwind only
    the task it runs, which the pool catches)."""
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _on_dask(chunks, cfg, jobs, scheduler):
    """(rows, seeds) per chunk, from a Dask cluster (dask.distributed)."""
    distributed = require("dask.distributed", "dask", "the Dask executor")
    owned = []
    if isinstance(scheduler, distributed.Client):
        client = scheduler
    elif scheduler:
        client = distributed.Client(scheduler)
        owned.append(client)
    else:
        cluster = distributed.LocalCluster(n_workers=jobs, threads_per_worker=1,
                                           dashboard_address=None)
        client = distributed.Client(cluster)
        owned += [client, cluster]
    try:
        futures = {client.submit(_chunk_rows, c, cfg, pure=False): len(c) for c in chunks}
        for finished in distributed.as_completed(list(futures)):
            yield finished.result(), futures[finished]
    finally:
        for thing in owned:
            thing.close()
