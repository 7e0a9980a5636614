"""The paper's claims retested (§IV: path length and time of arrival grow with the number of
static and of moving obstacles), and CPU time compared between planners, from the rows.

The test follows the design. Nested scenes share a seed across cells, so a claim is a paired
comparison (the larger count minus the smaller, seed by seed): a bootstrap CI of the mean
difference and a Wilcoxon signed-rank p. Independent scenes share nothing, so it is unpaired:
scipy's two-sample percentile bootstrap of the difference of means and a Mann-Whitney U p.
Either way `p_one_scene` is the chance that one scene per count, as the paper ran, shows the
growth: P(X_more > X_fewer), ties counting half (Mann-Whitney's U / (n1 n2)).
"""

from __future__ import annotations

import numpy as np

from ..errors import require
from .invariants import groups_by
from .intervals import bootstrap_ci, cell_rng, wilcoxon_p

__all__ = ["claims", "cpu_paired", "verdict", "CLAIMS"]

# claim name -> (metric, the count that grows, the count held fixed)
CLAIMS = {"length_grows_with_static": ("path_length", "n_static", "n_dynamic"),
          "length_grows_with_people": ("path_length", "n_dynamic", "n_static"),
          "time_grows_with_static": ("T_arr_steps", "n_static", "n_dynamic"),
          "time_grows_with_people": ("T_arr_steps", "n_dynamic", "n_static")}


def verdict(stats: dict, alpha: float = 0.05) -> str:
    """'grows', 'falls', 'no change' (every difference zero: by construction), or 'no
    evidence' (the CI holds 0 or p >= alpha)."""
    if stats["n"] == 0:
        return "not measured"
    if stats.get("all_zero"):
        return "no change"
    lo, hi = stats["ci95"]
    if stats["p"] < alpha and lo > 0:
        return "grows"
    if stats["p"] < alpha and hi < 0:
        return "falls"
    return "no evidence"


def claims(rows, cfg, policy: str = "delay", tol: float = 1e-9) -> list[dict]:
    """One entry per claim, tree planner and level of the count held fixed."""
    out, nested = [], cfg.design == "nested"
    counts = {"n_static": cfg.n_static, "n_dynamic": cfg.n_dynamic}
    for name, (metric, grows, fixed) in CLAIMS.items():
        fewer, more = min(counts[grows]), max(counts[grows])
        if fewer == more:
            continue
        chosen = [r for r in rows if r["variant"] == "default" and r["planner"] in ("pst", "vct")
                  and r["policy"] == (policy if metric == "T_arr_steps" else rows[0]["policy"])
                  and _measured(r, metric)]
        for (planner, level), group in groups_by(chosen, ("planner", fixed)).items():
            by = {n: {r["seed"]: r[metric] for r in group if r[grows] == n} for n in (fewer, more)}
            label = f"claim/{name}/{planner}/{level}"
            test = _paired if nested else _unpaired
            stats = test(by[fewer], by[more], cell_rng(cfg.base_seed, label), cfg.bootstrap, tol)
            out.append({"claim": name, "metric": metric, "planner": planner, "grows": grows,
                        "fewer": fewer, "more": more, "fixed": fixed, "level": level,
                        "policy": policy if metric == "T_arr_steps" else None,
                        "design": cfg.design, **stats, "verdict": verdict(stats)})
    return out


def _measured(r, metric) -> bool:
    if metric == "path_length":
        return r["path_length"] is not None
    return r["dynamic_status"] == "arrived"


def _paired(fewer: dict, more: dict, rng, resamples: int, tol: float) -> dict:
    seeds = sorted(set(fewer) & set(more))
    diff = np.array([more[s] - fewer[s] for s in seeds], float)
    if len(diff) == 0:
        return {"n": 0, "test": "wilcoxon"}
    diff = np.where(np.abs(diff) <= tol, 0.0, diff)
    return {"n": len(diff), "test": "wilcoxon", "mean_diff": float(diff.mean()),
            "ci95": bootstrap_ci(diff, rng, resamples), "p": wilcoxon_p(diff, tol),
            "all_zero": bool(np.all(diff == 0)),
            "p_one_scene": float(np.mean(diff > 0) + 0.5 * np.mean(diff == 0))}


def _unpaired(fewer: dict, more: dict, rng, resamples: int, tol: float) -> dict:
    a, b = np.array(list(more.values()), float), np.array(list(fewer.values()), float)
    if len(a) < 2 or len(b) < 2:
        return {"n": 0, "test": "mann-whitney"}
    stats = require("scipy.stats", "study", "the study's statistics")
    u = stats.mannwhitneyu(a, b, alternative="two-sided")
    ci = stats.bootstrap((a, b), _mean_diff, vectorized=True, n_resamples=resamples,
                         method="percentile", random_state=rng).confidence_interval
    return {"n": len(a) + len(b), "n_more": len(a), "n_fewer": len(b),
            "test": "mann-whitney", "mean_diff": float(a.mean() - b.mean()),
            "ci95": [float(ci.low), float(ci.high)], "p": float(u.pvalue), "all_zero": False,
            "p_one_scene": float(u.statistic / (len(a) * len(b)))}


def _mean_diff(a, b, axis=-1):
    return np.mean(a, axis=axis) - np.mean(b, axis=axis)


def cpu_paired(rows, cfg, baseline: str = "pst") -> list[dict]:
    """Each other planner's static planning CPU time minus `baseline`'s on the same scenes
    (ms): mean with a bootstrap CI, Wilcoxon p, and the median ratio other / baseline."""
    nested = cfg.design == "nested"  # nested: each static scene once (its fewest people)
    once = [r for r in rows if r["variant"] == "default" and r["policy"] == rows[0]["policy"]
            and (not nested or r["n_dynamic"] == rows[0]["n_dynamic"])]
    out = []
    for (ns,), group in groups_by(once, ("n_static",)).items():
        by = groups_by(group, ("planner",))
        base = {(r["seed"], r["n_dynamic"]): r["cpu_ms_static"] for r in by.get((baseline,), [])}
        for (planner,), other in by.items():
            if planner == baseline:
                continue
            pairs = [(r["cpu_ms_static"], base[k]) for r in other
                     if (k := (r["seed"], r["n_dynamic"])) in base]
            if not pairs:
                continue
            x, y = (np.array(v, float) for v in zip(*pairs))
            rng = cell_rng(cfg.base_seed, f"cpu/{ns}/{planner}/{baseline}")
            out.append({"n_static": ns, "planner": planner, "baseline": baseline,
                        "n": len(pairs), "mean_ms": float(x.mean()),
                        "baseline_mean_ms": float(y.mean()), "mean_diff_ms": float((x - y).mean()),
                        "ci95": bootstrap_ci(x - y, rng, cfg.bootstrap),
                        "wilcoxon_p": wilcoxon_p(x - y, 0.0),
                        "median_ratio": float(np.median(x / y)),
                        "share_slower": float(np.mean(x > y))})
    return out
