"""Statistics of the study (spec §7.5), from its rows; the invariant checks (§7.6) are in
`invariants`. Paired differences are always VCT − PST: positive means PST is shorter/quicker.

Every bootstrap draws from a generator seeded by (bootstrap seed, a checksum of the cell's
name), so a cell's interval does not depend on which other cells were computed. The tests
check each statistic against scipy's: `bootstrap(method="percentile")`, `binomtest(k,
n).proportion_ci(method="wilson")` and `wilcoxon`.

>>> wilson(0, 200)[1] < 0.02
True
>>> round(wilson(5, 10)[0], 4), round(wilson(5, 10)[1], 4)
(0.2366, 0.7634)
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from ..geometry import extent_tolerance
from .claims import claims, cpu_paired
from .config import ABLATIONS
from .intervals import bootstrap_ci, wilson
from .intervals import cell_rng as _rng
from .intervals import wilcoxon_p as _wilcoxon_p
from .invariants import check_invariants, groups_by
from .sweep import grid_summary

__all__ = ["bootstrap_ci", "wilson", "describe", "paired", "summarise", "check_invariants",
           "summary_markdown", "headline"]

CELL = ("n_static", "n_dynamic", "planner", "variant", "policy")


def describe(values, rng, resamples: int) -> dict:
    x = np.asarray(values, dtype=float)
    if len(x) == 0:
        return {"n": 0}
    return {"n": len(x), "mean": float(x.mean()), "median": float(np.median(x)),
            "sd": float(x.std(ddof=1)) if len(x) > 1 else 0.0,
            "ci95": bootstrap_ci(x, rng, resamples)}


def paired(vct, pst, rng, resamples: int, tol: float = 1e-9) -> dict:
    """VCT − PST on the same seeds: mean with a 95 % CI, Wilcoxon p, and the shares of pairs
    where PST is better (VCT − PST > tol: PST shorter or quicker), equal, or worse.

    >>> d = paired([12.0, 10.0, 9.0, 10.0], [10.0, 10.0, 10.0, 9.0], np.random.default_rng(0), 100)
    >>> d["mean_diff"], d["pst_better"], d["equal"], d["pst_worse"]
    (0.5, 0.5, 0.25, 0.25)
    """
    diff = np.asarray(vct, float) - np.asarray(pst, float)
    if len(diff) == 0:
        return {"n": 0}
    return {"n": len(diff), "mean_diff": float(diff.mean()), "median_diff": float(np.median(diff)),
            "ci95": bootstrap_ci(diff, rng, resamples), "wilcoxon_p": _wilcoxon_p(diff, tol),
            "pst_better": float(np.mean(diff > tol)), "equal": float(np.mean(abs(diff) <= tol)),
            "pst_worse": float(np.mean(diff < -tol))}


# --- per cell ---------------------------------------------------------------------------------

def _cell_summary(key, rows, seed: int, resamples: int) -> dict:
    label = "/".join(map(str, key))
    ran = [r for r in rows if r["dynamic_status"] != "not_run"]
    arrived = [r for r in ran if r["dynamic_status"] == "arrived"]
    k = sum(bool(r["collided"]) for r in ran)
    return {**dict(zip(CELL, key)), "n": len(rows),
            "static_success": sum(r["path_length"] is not None for r in rows) / len(rows),
            "success": len(arrived) / len(rows),
            # one stream per static scene set, so Λ's interval is the same for every people count
            "path_length": describe([r["path_length"] for r in ran],
                                    _rng(seed, f"{key[0]}/{key[2]}/{key[3]}/L"), resamples),
            "T_arr_steps": describe([r["T_arr_steps"] for r in arrived],
                                    _rng(seed, label + "/T"), resamples),
            "delay_steps_mean": float(np.mean([r["delay_steps"] for r in arrived])) if arrived else None,
            "collisions": {"k": k, "n": len(ran), "rate": k / len(ran) if ran else None,
                           "wilson95": wilson(k, len(ran))},
            "paper_rule_repairs_mean": float(np.mean([r["n_paper_rule_repairs"] for r in rows]))}


def _paired_summaries(rows, seed: int, resamples: int, step: float, tol: float) -> list[dict]:
    out = []
    keys = ("n_static", "n_dynamic", "variant", "policy")
    for key, group in groups_by([r for r in rows if r["planner"] in ("pst", "vct")], keys).items():
        by_seed = defaultdict(dict)
        for r in group:
            by_seed[r["seed"]][r["planner"]] = r
        pairs = [(s["pst"], s["vct"]) for s in by_seed.values() if len(s) == 2]
        for subset in ("all", "direct_blocked"):
            chosen = [(p, v) for p, v in pairs if subset == "all" or p["direct_blocked"]]
            for metric, ok in (("path_length", lambda r: r["path_length"] is not None),
                               ("T_arr_steps", lambda r: r["dynamic_status"] == "arrived")):
                both = [(p, v) for p, v in chosen if ok(p) and ok(v)]
                # Λ does not depend on people or policy: one stream per static count and variant
                ident = key if metric != "path_length" else (key[0], key[2])
                label = "/".join(map(str, (*ident, subset, metric)))
                stats = paired([v[metric] for _, v in both], [p[metric] for p, _ in both],
                               _rng(seed, label), resamples, tol)
                if metric == "T_arr_steps" and both:  # §7.6.6: the two parts of the time gap
                    stats["length_part"] = float(np.mean([v["path_length"] - p["path_length"]
                                                          for p, v in both])) / step
                    stats["delay_part"] = float(np.mean([v["delay_steps"] - p["delay_steps"]
                                                         for p, v in both]))
                out.append({**dict(zip(keys, key)), "subset": subset, "metric": metric, **stats})
    return out


# --- everything --------------------------------------------------------------------------------

def _opt_gaps(rows) -> list[dict]:
    out = []
    once = [r for r in rows if r["policy"] == rows[0]["policy"] and r["opt_gap"] is not None]
    for key, g in groups_by(once, ("n_static", "planner", "variant")).items():
        gaps = np.array([r["opt_gap"] for r in g if r["n_dynamic"] == g[0]["n_dynamic"]])
        out.append({"n_static": key[0], "planner": key[1], "variant": key[2], "n": len(gaps),
                    "mean": float(gaps.mean()), "median": float(np.median(gaps)),
                    "p90": float(np.quantile(gaps, 0.9)), "max": float(gaps.max()),
                    "share_optimal": float(np.mean(gaps <= 1e-9))})
    return out


def _cpu(rows) -> dict:
    static = groups_by([r for r in rows if r["n_dynamic"] == rows[0]["n_dynamic"]
                      and r["policy"] == rows[0]["policy"]], ("planner", "variant"))
    dynamic = groups_by([r for r in rows if r["cpu_ms_dynamic"] is not None], ("policy", "variant"))
    return {"static_ms_mean": {"/".join(k): float(np.mean([r["cpu_ms_static"] for r in g]))
                               for k, g in static.items()},
            "dynamic_ms_mean": {"/".join(k): float(np.mean([r["cpu_ms_dynamic"] for r in g]))
                                for k, g in dynamic.items()}}


def collisions_by_policy(rows) -> list[dict]:
    """Collision rate (Wilson 95 %) per planner and policy over every cell, default paths."""
    out = []
    ran = [r for r in rows if r["variant"] == "default" and r["dynamic_status"] != "not_run"]
    for (planner, policy), g in groups_by(ran, ("planner", "policy")).items():
        k = sum(bool(r["collided"]) for r in g)
        out.append({"planner": planner, "policy": policy, "k": k, "n": len(g),
                    "rate": k / len(g), "wilson95": wilson(k, len(g))})
    return out


def bounded_by_optimum(cfg):
    """bounded(planner, variant): does the planner's obstacle model contain the exact
    planner's, so that the optimum bounds its length? PST's always (the exact model is PST's
    cut by the polygon's mitre offset); VCT's when that is cut by VCT's 64-gon too
    (model=hull_cut), not under model=hull."""
    def bounded(planner: str, variant: str) -> bool:
        exact = cfg.options_for("visibility", ABLATIONS.get(variant)).get("model", "hull_cut")
        return planner == "pst" or exact == "hull_cut"
    return bounded


def summarise(rows, cfg) -> dict:
    """The whole summary.json: cells, paired comparisons, optimality gaps, invariants, CPU,
    the paper's claims retested and CPU compared (`claims`)."""
    seed, resamples = cfg.base_seed, cfg.bootstrap
    sc = cfg.scene_config
    tol = extent_tolerance([(0.0, 0.0), (sc.width, sc.height)])
    return {"base_seed": cfg.base_seed, "seeds": cfg.seeds, "design": cfg.design,
            "reading": {"paper_literal": cfg.paper_literal,
                        "pst_model": cfg.options_for("pst").get("model"),
                        "obs_noise_px": sc.obs_noise_px, "bounce": sc.bounce,
                        "random_sg": sc.random_sg, "placement": sc.placement,
                        "people_shape": sc.people_shape},
            "claims": claims(rows, cfg, tol=tol), "cpu_paired": cpu_paired(rows, cfg),
            "collisions_by_policy": collisions_by_policy(rows),
            "bootstrap": {"resamples": resamples, "seed": seed,
                          "generator": "numpy default_rng([seed, crc32(cell label)])"},
            "cells": [_cell_summary(k, g, seed, resamples)
                      for k, g in groups_by(rows, CELL).items()],
            "paired_vct_minus_pst": _paired_summaries(rows, seed, resamples, sc.step, tol),
            "opt_gap": _opt_gaps(rows), "invariants": check_invariants(
                rows, tol, cfg.point_robot,
                ("delay", "wait", "paper")
                + (("paper_straight",) if "paper_straight" in cfg.policies else ()),
                cfg.design == "nested", sc.exact_sensing, bounded_by_optimum(cfg)),
            "cpu": _cpu(rows),
            **({"grid": grid_summary(rows, cfg, paired, tol)} if cfg.grid else {})}


def _fmt(x, digits=1):
    return "–" if x is None else f"{x:.{digits}f}"


def summary_markdown(s: dict) -> str:
    lines = [f"# Study summary (base seed {s['base_seed']}, {s['seeds']} seeds, "
             f"bootstrap {s['bootstrap']['resamples']} resamples, seed {s['bootstrap']['seed']})",
             "", "## Per configuration", "",
             "| static | people | planner | variant | policy | success | Λ mean [95% CI] | "
             "T_arr mean [95% CI] | delay mean | collisions (Wilson 95%) |", "|" + "---|" * 10]
    for c in s["cells"]:
        L, T, col = c["path_length"], c["T_arr_steps"], c["collisions"]
        lines.append(f"| {c['n_static']} | {c['n_dynamic']} | {c['planner']} | {c['variant']} | "
                     f"{c['policy']} | {c['success']:.3f} | {_ci(L)} | {_ci(T)} | "
                     f"{_fmt(c['delay_steps_mean'])} | {col['k']}/{col['n']} "
                     f"[{_fmt(col['wilson95'][0], 3)}, {_fmt(col['wilson95'][1], 3)}] |")
    lines += ["", "## Paired VCT − PST", "", "| static | people | variant | policy | subset | "
              "metric | n | mean diff [95% CI] | Wilcoxon p | PST better / equal / worse |",
              "|" + "---|" * 10]
    for p in s["paired_vct_minus_pst"]:
        if p["n"]:
            lines.append(f"| {p['n_static']} | {p['n_dynamic']} | {p['variant']} | {p['policy']} | "
                         f"{p['subset']} | {p['metric']} | {p['n']} | {p['mean_diff']:.2f} "
                         f"[{p['ci95'][0]:.2f}, {p['ci95'][1]:.2f}] | {p['wilcoxon_p']:.2g} | "
                         f"{p['pst_better']:.2f} / {p['equal']:.2f} / {p['pst_worse']:.2f} |")
    lines += ["", "## Gap to the exact shortest path (Λ/Λ_opt − 1)", "",
              "| static | planner | variant | n | mean | median | p90 | max | share optimal |",
              "|" + "---|" * 9]
    for g in s["opt_gap"]:
        lines.append(f"| {g['n_static']} | {g['planner']} | {g['variant']} | {g['n']} | "
                     f"{g['mean']:.4f} | {g['median']:.4f} | {g['p90']:.4f} | {g['max']:.4f} | "
                     f"{g['share_optimal']:.3f} |")
    lines += ["", "## Invariants (§7.6)", ""]
    for name, inv in s["invariants"].items():
        verdict = "holds" if not inv["violations"] else (
            "VIOLATED" if inv["asserted"] else "not always (not asserted)")
        lines.append(f"- {inv['name']}: {verdict} ({inv['violations']} of {inv['checked']})")
    return "\n".join(lines) + "\n"


def _ci(d: dict) -> str:
    if not d.get("n"):
        return "–"
    return f"{d['mean']:.1f} [{d['ci95'][0]:.1f}, {d['ci95'][1]:.1f}]"


def headline(s: dict) -> str:
    """A few lines for the terminal: PST vs VCT length, and time under the delay policy."""
    out = []
    for p in s["paired_vct_minus_pst"]:
        if (p["variant"], p["policy"], p["subset"]) != ("default", "delay", "all") or not p["n"]:
            continue
        if p["metric"] == "path_length" and p["n_dynamic"] != min(
                q["n_dynamic"] for q in s["paired_vct_minus_pst"]):
            continue  # Λ is the same for every people count
        where = (f"{p['n_static']} static" if p["metric"] == "path_length"
                 else f"{p['n_static']} static, {p['n_dynamic']} people")
        out.append(f"{where}: VCT − PST {p['metric']} {p['mean_diff']:+.2f} "
                   f"[{p['ci95'][0]:+.2f}, {p['ci95'][1]:+.2f}], PST better / equal / worse "
                   f"{p['pst_better']:.2f} / {p['equal']:.2f} / {p['pst_worse']:.2f} (n={p['n']})")
    bad = [i["name"] for i in s["invariants"].values() if not i["holds"]]
    out.append("invariants: " + ("all hold" if not bad else "VIOLATED: " + "; ".join(bad)))
    return "\n".join(out)
