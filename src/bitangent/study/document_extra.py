"""docs/study.md's sections on the large sweep (docs/study/sweep, a study run with a `grid`)
and on OMPL RRT* (docs/study/rrtstar, made by `python -m bitangent.study.rrtstar`), each
written only when its run is committed, every number read from the committed files."""

from __future__ import annotations

import json
import os

import yaml

__all__ = ["load_run", "load_rrtstar", "load_sweep_timing", "sweep_section", "rrtstar_section", "timing_sentences"]


def load_run(path) -> dict | None:
    """{"summary", "config", "commit", "timing"} of the run committed in `path`, or None if
    it has no summary (not run, or not yet)."""
    if not os.path.isfile(os.path.join(path, "summary.json")):
        return None
    run = {}
    for key, file, read in (("summary", "summary.json", json.load),
                            ("config", "config.yaml", yaml.safe_load),
                            ("timing", "timing.json", json.load)):
        with open(os.path.join(path, file), encoding="utf-8") as f:
            run[key] = read(f)
    with open(os.path.join(path, "commit"), encoding="utf-8") as f:
        run["commit"] = f.read().strip()
    return run


def load_rrtstar(folder) -> dict | None:
    """docs/study/rrtstar's run, or None."""
    return load_run(os.path.join(folder, "rrtstar"))


def ci_text(x, digits: int = 2) -> str:
    """A confidence interval as "[lo, hi]"."""
    return f"[{x[0]:.{digits}f}, {x[1]:.{digits}f}]"


def summary_of(runs, name: str, key: str, empty):
    """One section of a committed run's summary, or `empty` if the run or the section is
    not there."""
    return runs.get(name, {}).get("summary", {}).get(key, empty)


def load_sweep_timing(folder) -> dict | None:
    """docs/study/sweep/timing.json: the sweep's measured rate, also while it is not done."""
    path = os.path.join(folder, "sweep", "timing.json")
    if not os.path.isfile(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def timing_sentences(runs, folder) -> list[str]:
    """How long the default study and the sweep take here, measured or extrapolated."""
    out = []
    if "default-200" in runs:
        t = runs["default-200"]["timing"]
        out.append(f"- The default study (`bitangent experiment`, {t['rows']} rows) took "
                   f"{t['wall_s']:.0f} s of wall clock and {t['cpu_s']:.0f} s of CPU here "
                   "(measured).")
    t = load_sweep_timing(folder)
    if t is None:
        return out
    how = (f"with `--jobs {t['jobs']}` under `nice -n {t['nice']}` at a load of "
           f"{t['load'][0]} to {t['load'][1]} beside other work")
    if t["done_scenes"] >= t["scenes"]:
        out.append(f"- The sweep ({t['scenes']} scenes, `docs/study/sweep/config.yaml`) took "
                   f"{t['wall_s']:.0f} s of wall clock here, {t['scenes_per_s']:.1f} scenes/s "
                   f"{how} (measured over the whole run, one interruption and resume "
                   "included).")
    else:
        out.append(f"- The sweep ({t['scenes']} scenes, `docs/study/sweep/config.yaml`) ran "
                   f"{t['done_scenes']} scenes in {t['wall_s']:.0f} s here, "
                   f"{t['scenes_per_s']:.1f} scenes/s {how} (measured, one interruption and "
                   f"resume included), so the whole sweep takes about "
                   f"{t['extrapolated_s']:.0f} s (extrapolated); it is not committed whole.")
    out.append(f"- A slice of the sweep, {t['slice_scenes']} scenes, ran at "
               f"{t['slice_scenes_per_s']:.1f} scenes/s (measured).")
    return out


def sweep_section(runs) -> list[str]:
    """Per grid point and static count: success, VCT − PST length, arrival (delay)."""
    run = runs.get("sweep")
    if run is None:
        return []
    grid = run["summary"].get("grid", [])
    keys = list(run["config"]["grid"])
    out = ["## 6. The large sweep, per grid point", "",
           f"Every grid point of `docs/study/sweep` ({', '.join(f'`{k}`' for k in keys)}), "
           "nested scenes, the delay policy; scenes per row are its seeds times its people "
           "counts. VCT − PST in px paired by scene, 95 % bootstrap CI, Wilcoxon p.", "",
           "| " + " | ".join(keys) + " | static | scenes | solved PST / VCT / exact | "
           "arrived PST / VCT | VCT − PST [95 % CI] | p |",
           "|" + "---|" * (len(keys) + 6)]
    for g in grid:
        d, ok, arrived = g["vct_minus_pst"], g["static_success"], g["arrived_delay"]
        values = " | ".join(_value(g["point"][k]) for k in keys)
        diff = (f"{d['mean_diff']:+.2f} {ci_text(d['ci95'])} | {d['wilcoxon_p']:.2g}" if d["n"]
                else "– | –")
        out.append(f"| {values} | {g['n_static']} | {g['scenes']} | "
                   f"{100 * ok['pst']:.1f} / {100 * ok['vct']:.1f} / "
                   f"{100 * ok['visibility']:.1f} % | {100 * arrived['pst']:.1f} / "
                   f"{100 * arrived['vct']:.1f} % | {diff} |")
    return out + ["", "At every grid point PST's lead over VCT grows with the static "
                  "obstacles. People's speed changes no path (the planners ignore people and "
                  "a seed's obstacles are the same at every point), only how often a safe "
                  "start delay exists within the cap (more often with faster people). The "
                  "robot's radius moves the gap little: with the smaller robot it is smaller "
                  "among few obstacles and larger among many.", ""]


def _value(v) -> str:
    return "–".join(f"{x:g}" for x in v) if isinstance(v, list) else f"{v:g}"


def rrtstar_section(run) -> list[str]:
    """RRT* beside PST, VCT and the exact planner on the same static scenes."""
    if run is None:
        return []
    cfg, s = run["config"], run["summary"]
    out = ["## 7. Against a sampling planner: OMPL RRT*", "",
           f"OMPL's RRT* (`pip install 'bitangent[ompl]'`, `python -m bitangent.study.rrtstar "
           f"docs/study/rrtstar/config.yaml OUT`) on the default study's static scenes "
           f"({cfg['seeds']} seeds), a budget of {cfg['iterations']} iterations and the seed "
           f"{s['seed_rule']} per scene, on the exact planner's obstacles (so the optimum "
           "bounds it). Gap: length / exact length − 1. CPU ms per plan, preparation "
           "included.", "",
           "| static | planner | solved | mean length | gap mean | gap max | CPU ms mean | "
           "CPU ms median |", "|" + "---|" * 8]
    for p in s["planners"]:
        if p["planner"] == "rrtstar_minus_pst":
            continue
        out.append(f"| {p['n_static']} | {p['planner']} | {p['solved']} / {p['n']} | "
                   f"{p['length_mean']:.2f} | {100 * p['gap_mean']:.3f} % | "
                   f"{100 * p['gap_max']:.3f} % | {p['cpu_ms_mean']:.1f} | "
                   f"{p['cpu_ms_median']:.1f} |")
    out.append("")
    for p in s["planners"]:
        if p["planner"] == "rrtstar_minus_pst" and p["n"]:
            out.append(f"- {p['n_static']} static: RRT* − PST {p['mean_diff']:+.2f} px "
                       f"{ci_text(p['ci95'])}, p = {p['wilcoxon_p']:.2g}, PST shorter in "
                       f"{100 * p['pst_better']:.1f} % of {p['n']} scenes.")
    inv = s["invariants"]["rrtstar_not_shorter_than_optimum"]
    out += [f"- {inv['name']}: {inv['violations']} violations in {inv['checked']} paths.", "",
            "At this budget RRT* comes close to the optimum (the gap columns) for about two "
            "orders of magnitude more CPU than PST, and PST is still shorter in almost every "
            "scene: against this sampling planner, on these scenes, the paper's \"better "
            "than other algorithms\" holds for length and time. VCT is the planner PST beats "
            "by the widest margin in length; the exact planner matches PST's length at a "
            "little more CPU.", ""]
    return out
