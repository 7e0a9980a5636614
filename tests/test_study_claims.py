"""The claims' tests follow the design (paired where nested, unpaired where independent), say
'no change' only when every paired difference is zero, and agree with scipy; CPU is paired."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from bitangent.study import ExperimentConfig
from bitangent.study.claims import claims, cpu_paired


def _rows(design, length, seeds=30, time=lambda ns, nd, s: 200.0 + nd):
    """Synthetic rows: path length length(n_static, n_dynamic, seed), arrival time(...)."""
    return [{"seed": s, "n_static": ns, "n_dynamic": nd, "planner": p, "variant": "default",
             "policy": "delay", "path_length": length(ns, nd, s), "dynamic_status": "arrived",
             "T_arr_steps": time(ns, nd, s), "cpu_ms_static": (2.0 if p == "vct" else 1.0) + s % 3}
            for s in range(seeds) for ns in (2, 4) for nd in (2, 6) for p in ("pst", "vct")]


def _cfg(design):
    return ExperimentConfig(seeds=30, n_dynamic=(2, 6), design=design, bootstrap=500)


def _one(found, claim, planner="pst", level=2):
    return next(c for c in found if (c["claim"], c["planner"], c["level"]) == (claim, planner, level))


def test_nested_claims_are_paired_and_a_constant_length_is_no_change():
    noise = np.random.default_rng(1).normal(0, 3, 200)
    rows = _rows("nested", lambda ns, nd, s: 800 + 5 * ns + noise[s])
    found = claims(rows, _cfg("nested"))
    grows = _one(found, "length_grows_with_static")
    assert grows["verdict"] == "grows" and grows["test"] == "wilcoxon"
    assert grows["mean_diff"] == pytest.approx(10.0)  # paired: the scene noise cancels
    assert _one(found, "length_grows_with_people")["verdict"] == "no change"
    assert _one(found, "time_grows_with_people")["verdict"] == "grows"


def test_independent_claims_are_unpaired_and_agree_with_scipy():
    rng = np.random.default_rng(2)
    draws = {(ns, nd, s): 800 + rng.normal(0, 3) for ns in (2, 4) for nd in (2, 6) for s in range(30)}
    rows = _rows("independent", lambda ns, nd, s: draws[ns, nd, s])
    found = claims(rows, _cfg("independent"))
    c = _one(found, "length_grows_with_people")
    assert c["test"] == "mann-whitney" and c["verdict"] in ("no evidence", "grows", "falls")
    more = [draws[2, 6, s] for s in range(30)]
    fewer = [draws[2, 2, s] for s in range(30)]
    assert c["p"] == pytest.approx(stats.mannwhitneyu(more, fewer).pvalue)
    share = np.mean([(a > b) + 0.5 * (a == b) for a in more for b in fewer])
    assert c["p_one_scene"] == pytest.approx(share)
    assert c["ci95"][0] < np.mean(more) - np.mean(fewer) < c["ci95"][1]


def test_a_design_mixed_up_is_caught():
    """Paired on independent scenes would cancel nothing; the entry says which test ran."""
    rows = _rows("independent", lambda ns, nd, s: 800 + ns)
    assert all(c["test"] == "mann-whitney" for c in claims(rows, _cfg("independent")))
    assert all(c["test"] == "wilcoxon" for c in claims(rows, _cfg("nested")))


def test_cpu_is_compared_paired_with_a_ratio():
    rows = _rows("nested", lambda ns, nd, s: 800.0)
    found = cpu_paired(rows, _cfg("nested"))
    vct = next(c for c in found if c["planner"] == "vct" and c["n_static"] == 2)
    assert vct["n"] == 30 and vct["mean_diff_ms"] == pytest.approx(1.0)
    assert vct["ci95"] == [1.0, 1.0] and vct["share_slower"] == 1.0
    pst = np.array([1.0 + s % 3 for s in range(30)])
    assert vct["median_ratio"] == pytest.approx(np.median((pst + 1) / pst))
    assert vct["wilcoxon_p"] == pytest.approx(stats.wilcoxon(np.ones(30), method="asymptotic").pvalue)
