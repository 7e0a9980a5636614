"""The study's figures, named after the paper's (spec §7.5); they need the `plot` extra.

fig17_vct_time, fig18_pst_time, fig19_vct_length, fig20_pst_length: the metric against the
number of people, one line per static count, 95 % bootstrap intervals as error bars. Then one
PST-versus-VCT figure per metric and example-scene panels like the paper's Figs. 15-16.
"""

from __future__ import annotations

import os

import numpy as np

from ..planners import get_planner
from ..run import execute
from ..viz.canvas import new_figure  # bitangent.viz first checks for the plot extra
from ..viz.plotting import plot_result, plot_scenario
from .runner import scene_for

__all__ = ["write_figures", "metric_figure", "comparison_figure", "example_panels",
           "example_seed"]

PAPER_FIGURES = {"fig17_vct_time": ("vct", "T_arr_steps"), "fig18_pst_time": ("pst", "T_arr_steps"),
                 "fig19_vct_length": ("vct", "path_length"),
                 "fig20_pst_length": ("pst", "path_length")}
LABELS = {"T_arr_steps": "time of arrival T_arr (steps)", "path_length": "path length Λ (px)"}
POLICY = "delay"  # the paper's rule with the exact check: the study's main policy


def _series(summary, planner: str, metric: str, n_static: int):
    cells = sorted((c for c in summary["cells"] if (c["planner"], c["variant"], c["policy"],
                                                     c["n_static"]) == (planner, "default",
                                                                        POLICY, n_static)),
                   key=lambda c: c["n_dynamic"])
    x = np.array([c["n_dynamic"] for c in cells])
    stats = [c[metric] for c in cells]
    mean = np.array([s.get("mean", np.nan) for s in stats])
    ci = np.array([s.get("ci95", [np.nan, np.nan]) for s in stats]).reshape(-1, 2)
    return x, mean, np.abs(ci.T - mean)


def metric_figure(summary, planner: str, metric: str, path, ax=None):
    """One planner's metric against the number of people, one line per static count."""
    fig = None
    if ax is None:
        fig = new_figure(figsize=(5, 4))
        ax = fig.subplots()
    statics = sorted({c["n_static"] for c in summary["cells"]})
    for ns, marker in zip(statics, "os^D"):
        x, mean, err = _series(summary, planner, metric, ns)
        ax.errorbar(x + 0.04 * (ns - statics[0]), mean, yerr=err, marker=marker, capsize=4,
                    label=f"{ns} static obstacles")
    ax.set_xticks(sorted({c["n_dynamic"] for c in summary["cells"]}))
    ax.set(xlabel="number of people", ylabel=LABELS[metric],
           title=f"{planner.upper()}: {LABELS[metric].split(' (')[0]} ({POLICY} policy)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def comparison_figure(summary, metric: str, path):
    """PST and VCT side by side per static count: the metric and the paired VCT − PST gap."""
    fig = new_figure(figsize=(10, 4))
    left, right = fig.subplots(1, 2)
    statics = sorted({c["n_static"] for c in summary["cells"]})
    for planner, ls in (("pst", "-"), ("vct", "--")):
        for ns, marker in zip(statics, "os^D"):
            x, mean, err = _series(summary, planner, metric, ns)
            left.errorbar(x + 0.04 * (ns - statics[0]), mean, yerr=err, marker=marker, ls=ls,
                          capsize=3, label=f"{planner.upper()}, {ns} static")
    for ns, marker in zip(statics, "os^D"):
        rows = sorted((p for p in summary["paired_vct_minus_pst"]
                       if (p["variant"], p["policy"], p["subset"], p["metric"], p["n_static"])
                       == ("default", POLICY, "all", metric, ns) and p["n"]),
                      key=lambda p: p["n_dynamic"])
        x = np.array([p["n_dynamic"] for p in rows])
        mean = np.array([p["mean_diff"] for p in rows])
        err = np.abs(np.array([p["ci95"] for p in rows]).reshape(-1, 2).T - mean)
        right.errorbar(x, mean, yerr=err, marker=marker, capsize=4, label=f"{ns} static")
    right.axhline(0, color="0.5", lw=0.8)
    left.set(xlabel="number of people", ylabel=LABELS[metric], title="PST and VCT")
    right.set(xlabel="number of people", ylabel=f"VCT − PST, {LABELS[metric]}",
              title="paired difference (95 % bootstrap CI)")
    for ax in (left, right):
        ax.set_xticks(sorted({c["n_dynamic"] for c in summary["cells"]}))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return _save(fig, path)


def example_seed(rows) -> int:
    """The first seed where PST and VCT paths differ for every static count and the robot has
    to wait for people in the largest configuration: a scene that shows both effects."""
    lengths, waited = {}, set()
    most = max(r["n_dynamic"] for r in rows)
    for r in rows:
        if r["variant"] != "default" or r["planner"] not in ("pst", "vct") or not r["path_length"]:
            continue
        lengths.setdefault(r["seed"], {}).setdefault(r["n_static"], {})[r["planner"]] = \
            r["path_length"]
        if (r["planner"], r["policy"], r["n_dynamic"]) == ("pst", POLICY, most) and r["delay_steps"]:
            waited.add(r["seed"])
    for seed, per_static in sorted(lengths.items()):
        if seed in waited and all(len(v) == 2 and v["vct"] - v["pst"] > 1.0
                                  for v in per_static.values()):
            return seed
    return min(lengths, default=0)


def example_panels(cfg, seed: int, path, moments: int = 4):
    """Like Figs. 15-16: one scene per configuration; PST (blue) and VCT (orange) paths,
    people drawn at a few times of the PST schedule, fading with time."""
    study = scene_for(seed, cfg)
    fig = new_figure(figsize=(4.2 * len(cfg.n_dynamic), 3.4 * len(cfg.n_static)))
    axes = fig.subplots(len(cfg.n_static), len(cfg.n_dynamic), squeeze=False)
    for i, ns in enumerate(cfg.n_static):
        static = study.scenario(ns, 0)
        plans = [get_planner(p, **cfg.options_for(p)).plan(static) for p in ("pst", "vct")]
        for j, nd in enumerate(cfg.n_dynamic):
            ax, scenario = axes[i, j], study.scenario(ns, nd)
            plot_scenario(static, ax=ax, hulls=False, circles=False, labels=False)
            for r in plans:
                plot_result(r, ax=ax)
            if plans[0].path:
                _draw_people(ax, scenario, plans[0], cfg, moments)
            ax.set_title(f"seed {seed}: {ns} static, {nd} people", fontsize=9)
            ax.legend(fontsize=6, loc="upper left")
    return _save(fig, path)


def _draw_people(ax, scenario, result, cfg, moments: int):
    from matplotlib.patches import Circle  # here, not on top: after viz checked for matplotlib

    run = execute(scenario, result, POLICY, d_max=cfg.d_max, people_margin=cfg.people_margin)
    movers, robot, s = run.movers, scenario.robot, run.schedule
    for m in movers:  # each person's straight walk while the robot is on its way
        xy = m.track(np.array([0.0, s.arrival_time]))
        ax.plot(xy[:, 0], xy[:, 1], ":", color="tab:red", lw=0.8, zorder=5)
    for k, t in enumerate(np.linspace(0, s.arrival_time, moments)):
        alpha = 0.25 + 0.75 * k / max(1, moments - 1)
        for m in movers:
            x, y = m.track(t)
            ax.add_patch(Circle((x, y), m.radius, color="tab:red", alpha=alpha, zorder=6))
        x, y = s.trajectory.position(t)
        ax.add_patch(Circle((x, y), robot.radius, fill=False, ec="tab:blue", alpha=alpha, zorder=6))
        ax.annotate(f"{t * robot.dt:.0f}s", (x, y), fontsize=6, xytext=(4, -8),
                    textcoords="offset points")


def _save(fig, path):
    if fig is None:
        return path
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    return path


def write_figures(rows, summary, cfg, out_dir) -> list[str]:
    """Every figure of the study into out_dir; returns the files written."""
    os.makedirs(out_dir, exist_ok=True)
    written = [metric_figure(summary, planner, metric, os.path.join(out_dir, f"{name}.png"))
               for name, (planner, metric) in PAPER_FIGURES.items()]
    written += [comparison_figure(summary, m, os.path.join(out_dir, f"compare_{m}.png"))
                for m in ("path_length", "T_arr_steps")]
    written.append(example_panels(cfg, example_seed(rows),
                                  os.path.join(out_dir, "fig15_16_examples.png")))
    return written
