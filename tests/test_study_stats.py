"""The study's statistics against references: scipy, and numbers worked out by hand.

The bootstrap is checked against `scipy.stats.bootstrap(method="percentile")`, the Wilson
interval against `scipy.stats.binomtest(k, n).proportion_ci(method="wilson")`, the Wilcoxon
p against scipy and against the normal approximation written out here. Paired differences
are VCT − PST: positive means PST is shorter (or quicker). Then a known-answer summary: five
hand-made seeds whose means, shares, collision counts and success rates are computed below
by hand, not by the code under test.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from scipy import stats as scipy_stats

from bitangent.study import COLUMNS, ExperimentConfig
from bitangent.study import stats as study_stats
from bitangent.study.stats import (bootstrap_ci, describe, headline, paired, summarise,
                                   summary_markdown, wilson)

RESAMPLES = 20_000


def _scipy_ci(values, level=0.95):
    res = scipy_stats.bootstrap((np.asarray(values, float),), np.mean, n_resamples=RESAMPLES,
                                confidence_level=level, method="percentile",
                                rng=np.random.default_rng(7))
    return np.array([res.confidence_interval.low, res.confidence_interval.high])


@pytest.fixture(scope="module")
def skewed():
    """200 values shaped like the study's length differences: many small, a few large."""
    rng = np.random.default_rng(20210001)
    return np.round(rng.exponential(2.0, 200) * (rng.random(200) < 0.8) - 0.3, 3)


# -- the bootstrap and its confidence level ----------------------------------------------------

def _agrees_with_scipy(ours, values, level=0.95) -> bool:
    """Within Monte Carlo error: the two use different resamples. 0.1 standard error is
    about 5 of the Monte Carlo errors at 20,000 resamples, and a third of the distance
    from a 95 % end to a 90 % one."""
    se = np.std(values, ddof=1) / math.sqrt(len(values))
    return bool(np.all(np.abs(np.asarray(ours) - _scipy_ci(values, level)) < 0.1 * se))


def test_bootstrap_matches_scipy_percentile(skewed):
    ours = bootstrap_ci(skewed, np.random.default_rng(1), RESAMPLES)
    assert _agrees_with_scipy(ours, skewed)
    assert _agrees_with_scipy(bootstrap_ci(skewed, np.random.default_rng(1), RESAMPLES, 0.8),
                              skewed, 0.8)


def test_the_check_tells_90_from_95_percent(skewed):
    """The comparison above has the power to see a wrong level."""
    ninety = bootstrap_ci(skewed, np.random.default_rng(1), RESAMPLES, level=0.90)
    assert not _agrees_with_scipy(ninety, skewed, 0.95)


def test_what_is_labelled_ci95_is_a_95_percent_interval(skewed):
    """`describe` and `paired` write `ci95`: at their defaults it must be scipy's 95 %."""
    cell = describe(skewed, np.random.default_rng(2), RESAMPLES)
    assert _agrees_with_scipy(cell["ci95"], skewed)
    pst = np.full(len(skewed), 800.0)
    diff = paired(pst + skewed, pst, np.random.default_rng(3), RESAMPLES)
    assert _agrees_with_scipy(diff["ci95"], skewed)


def test_bootstrap_is_seeded_and_degenerate_cases_are_exact():
    x = [3.0, 1.0, 4.0, 1.0, 5.0]
    assert bootstrap_ci(x, np.random.default_rng(5), 500) == bootstrap_ci(
        x, np.random.default_rng(5), 500)
    assert bootstrap_ci([2.5] * 7, np.random.default_rng(0), 100) == [2.5, 2.5]
    assert bootstrap_ci([], np.random.default_rng(0), 100) == [None, None]


# -- Wilson ------------------------------------------------------------------------------------

@pytest.mark.parametrize("n", [1, 2, 5, 20, 200, 2400])
def test_wilson_matches_scipy(n):
    for k in sorted({0, 1, n // 3, n // 2, n - 1, n}):
        ref = scipy_stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
        assert wilson(k, n) == pytest.approx([ref.low, ref.high], abs=1e-12), (k, n)


def test_wilson_at_another_level_is_not_the_95_percent_one():
    ref = scipy_stats.binomtest(12, 72).proportion_ci(confidence_level=0.95, method="wilson")
    ninety = wilson(12, 72, z=scipy_stats.norm.ppf(0.95))
    assert ninety != pytest.approx([ref.low, ref.high], abs=1e-3)
    assert wilson(0, 0) == [None, None]


# -- Wilcoxon: zeros dropped, ties averaged, the method stated ---------------------------------

def _normal_approximation_p(diff) -> float:
    """Wilcoxon's test written out: drop zeros, average ranks of |d|, tie-corrected variance,
    no continuity correction, two-sided normal tail."""
    d = np.asarray([x for x in diff if x != 0], float)
    ranks = scipy_stats.rankdata(np.abs(d))  # 'average' ranks for ties
    n, r_plus = len(d), ranks[d > 0].sum()
    _, counts = np.unique(np.abs(d), return_counts=True)
    var = n * (n + 1) * (2 * n + 1) / 24 - np.sum(counts**3 - counts) / 48
    z = (r_plus - n * (n + 1) / 4) / math.sqrt(var)
    return math.erfc(abs(z) / math.sqrt(2))


def test_wilcoxon_with_zeros_and_ties_is_the_tie_corrected_normal_approximation():
    """Three nonzero differences 3, -1, 3: ranks 2.5, 1, 2.5, W+ = 5, mean 3, variance
    3·4·7/24 − (2³ − 2)/48 = 3.375, z = 2/√3.375, p = 0.2763."""
    p = paired([10, 13, 9, 13], [10, 10, 10, 10], np.random.default_rng(0), 10)["wilcoxon_p"]
    assert p == pytest.approx(math.erfc(2 / math.sqrt(3.375) / math.sqrt(2)), rel=1e-12)
    assert p == pytest.approx(0.27630, abs=1e-5)


def test_wilcoxon_against_scipy_on_study_like_data(skewed):
    integer_steps = np.round(skewed)  # T_arr differences: whole steps, ties and zeros galore
    for diff in (skewed, integer_steps):
        ours = paired(diff, np.zeros(len(diff)), np.random.default_rng(0), 10)["wilcoxon_p"]
        ref = scipy_stats.wilcoxon(diff, zero_method="wilcox", correction=False,
                                   method="asymptotic").pvalue
        assert ours == pytest.approx(ref, rel=1e-9)
        assert ours == pytest.approx(_normal_approximation_p(diff), rel=1e-9)


def test_wilcoxon_is_exact_for_few_distinct_nonzero_differences():
    diff = np.array([0.5, -1.25, 2.0, 3.5, -0.75, 4.0, 1.5, 2.75, 5.0, -0.25, 6.0, 3.25])
    ours = paired(diff, np.zeros(len(diff)), np.random.default_rng(0), 10)["wilcoxon_p"]
    assert ours == pytest.approx(scipy_stats.wilcoxon(diff, method="exact").pvalue, rel=1e-12)


def test_wilcoxon_zeros_are_within_the_tolerance():
    """A rounding difference is a tie, for the test as for the shares."""
    rounded = paired([10 + 1e-12, 13, 9, 13], [10, 10, 10, 10], np.random.default_rng(0), 10)
    exact = paired([10, 13, 9, 13], [10, 10, 10, 10], np.random.default_rng(0), 10)
    assert rounded["wilcoxon_p"] == exact["wilcoxon_p"] and rounded["equal"] == 0.25
    assert paired([1.0, 2.0], [1.0, 2.0], np.random.default_rng(0), 10)["wilcoxon_p"] == 1.0


def test_wilcoxon_silences_no_warning(monkeypatch):
    """No blanket filter: a warning from the test itself reaches the caller."""
    real = scipy_stats.wilcoxon

    def warns(*args, **kwargs):
        warnings.warn("something scipy wants said", RuntimeWarning)
        return real(*args, **kwargs)

    monkeypatch.setattr(scipy_stats, "wilcoxon", warns)
    with pytest.warns(RuntimeWarning, match="something scipy wants said"):
        study_stats._wilcoxon_p(np.array([1.0, -2.0, 3.0]), 1e-9)


# -- the sign convention -----------------------------------------------------------------------

def test_paired_is_vct_minus_pst():
    """VCT longer than PST: a positive difference, and PST better."""
    d = paired(vct=[102.0, 105.0, 100.0], pst=[100.0, 100.0, 100.0],
               rng=np.random.default_rng(0), resamples=1000)
    assert d["mean_diff"] == pytest.approx(7 / 3) and d["median_diff"] == 2.0
    assert (d["pst_better"], d["equal"], d["pst_worse"]) == (pytest.approx(2 / 3),
                                                            pytest.approx(1 / 3), 0.0)
    assert 0 <= d["ci95"][0] <= d["ci95"][1] <= 5


# -- a known-answer summary ----------------------------------------------------------------------

CFG = ExperimentConfig(seeds=5, n_static=(2,), n_dynamic=(2, 4), policies=("delay",),
                       bootstrap=500, figures=False)
STEP = CFG.scene_config.step  # 4 px per step
# path lengths per seed; VCT finds no path in seed 4
LENGTH = {"visibility": [100, 100, 100, 100, 110], "pst": [100, 100, 102, 101, 110],
          "vct": [100, 103, 101, 104, None]}
BASE = {"visibility": [25, 25, 25, 25, 28], "pst": [25, 25, 26, 26, 28], "vct": [25, 26, 26, 26]}
DELAY = {(2, "visibility"): [0, 0, 0, 0, 0], (2, "pst"): [0, 0, 1, 0, 2], (2, "vct"): [0, 2, 0, 1],
         (4, "visibility"): [0, 1, 0, 2, 0], (4, "pst"): [1, 0, 1, 3, 2], (4, "vct"): [1, 2, 2, 1]}
BLOCKED = [False, True, True, True, False]  # S→G blocked, by PST's model


def _row(seed, people, planner) -> dict:
    """One hand-made row; seed 3 with 4 people has no safe delay (a collision, every planner)."""
    length = LENGTH[planner][seed]
    row = {**dict.fromkeys(COLUMNS), "base_seed": CFG.base_seed, "seed": seed, "n_static": 2,
           "n_dynamic": people, "planner": planner, "variant": "default", "policy": "delay",
           "cpu_ms_static": 1.0, "n_paper_rule_repairs": 0, "direct_blocked": BLOCKED[seed]}
    if length is None:
        return {**row, "static_status": "no_path", "n_waypoints": 0, "dynamic_status": "not_run",
                "opt_gap": None}
    delay = DELAY[(people, planner)][seed]
    stuck = (seed, people) == (3, 4)
    return {**row, "static_status": "solved", "path_length": float(length), "n_waypoints": 3,
            "opt_gap": length / LENGTH["visibility"][seed] - 1, "delay_steps": delay,
            "T_arr_steps": BASE[planner][seed] + delay, "collided": stuck,
            "dynamic_status": "no_safe_schedule" if stuck else "arrived", "cpu_ms_dynamic": 1.0,
            "min_dyn_clearance": -3.0 if stuck else 5.0, "min_static_clearance": 1.0}


@pytest.fixture  # per test: mutmut runs a mutant only under the tests that call it
def summary():
    rows = [_row(s, nd, p) for s in range(5) for nd in (2, 4) for p in LENGTH]
    return summarise(rows, CFG)


def _cell(summary, people, planner):
    (cell,) = [c for c in summary["cells"] if (c["n_dynamic"], c["planner"]) == (people, planner)]
    return cell


def _pair(summary, people, metric, subset="all"):
    (p,) = [p for p in summary["paired_vct_minus_pst"]
            if (p["n_dynamic"], p["metric"], p["subset"]) == (people, metric, subset)]
    return p


def test_known_cells(summary):
    pst = _cell(summary, 4, "pst")
    assert (pst["n"], pst["static_success"], pst["success"]) == (5, 1.0, 0.8)  # seed 3 collided
    length = pst["path_length"]  # 100, 100, 102, 101, 110
    assert (length["n"], length["median"]) == (5, 101.0)
    assert length["mean"] == pytest.approx(102.6)
    # squared deviations 6.76, 6.76, 0.36, 2.56, 54.76: 71.2 over 4 degrees of freedom
    assert length["sd"] == pytest.approx(math.sqrt(71.2 / 4))
    assert 100 <= length["ci95"][0] < 102.6 < length["ci95"][1] <= 110
    arrival = pst["T_arr_steps"]  # arrived: seeds 0, 1, 2, 4 -> 26, 25, 27, 30
    assert (arrival["n"], arrival["mean"], pst["delay_steps_mean"]) == (4, 27.0, 1.0)
    assert pst["collisions"]["k"] == 1 and pst["collisions"]["n"] == 5
    ref = scipy_stats.binomtest(1, 5).proportion_ci(method="wilson")
    assert pst["collisions"]["rate"] == 0.2
    assert pst["collisions"]["wilson95"] == pytest.approx([ref.low, ref.high], abs=1e-12)


def test_known_cells_with_a_failed_plan(summary):
    vct = _cell(summary, 4, "vct")  # no path in seed 4; seed 3 collided
    assert (vct["n"], vct["static_success"], vct["success"]) == (5, 0.8, 0.6)
    assert vct["collisions"]["k"] == 1 and vct["collisions"]["n"] == 4  # only runs that ran
    assert vct["path_length"]["mean"] == 102.0  # 100, 103, 101, 104
    assert _cell(summary, 2, "vct")["collisions"]["k"] == 0
    assert _cell(summary, 2, "visibility")["success"] == 1.0


def test_known_paired_lengths(summary):
    """VCT − PST over seeds 0-3 (VCT fails in 4): 0, +3, −1, +3."""
    p = _pair(summary, 2, "path_length")
    assert (p["n"], p["mean_diff"], p["median_diff"]) == (4, 1.25, 1.5)
    assert (p["pst_better"], p["equal"], p["pst_worse"]) == (0.5, 0.25, 0.25)
    assert p["wilcoxon_p"] == pytest.approx(0.27630, abs=1e-5)  # worked out above
    blocked = _pair(summary, 2, "path_length", "direct_blocked")  # seeds 1, 2, 3: +3, −1, +3
    assert blocked["n"] == 3 and blocked["mean_diff"] == pytest.approx(5 / 3)


def test_known_paired_arrival_and_its_two_parts(summary):
    p = _pair(summary, 2, "T_arr_steps")  # PST 25, 25, 27, 26; VCT 25, 28, 26, 27
    assert (p["n"], p["mean_diff"]) == (4, 0.75)
    assert (p["pst_better"], p["equal"], p["pst_worse"]) == (0.5, 0.25, 0.25)
    assert p["length_part"] == 1.25 / STEP and p["delay_part"] == 0.5  # delays 0, 2, −1, 1
    crowded = _pair(summary, 4, "T_arr_steps")  # both arrive in seeds 0-2: 0, +3, +1
    assert crowded["n"] == 3 and crowded["mean_diff"] == pytest.approx(4 / 3)


def test_known_optimality_gaps(summary):
    gaps = {g["planner"]: g for g in summary["opt_gap"]}
    assert gaps["visibility"]["max"] == 0.0 and gaps["visibility"]["share_optimal"] == 1.0
    pst = gaps["pst"]  # 0, 0, 0.02, 0.01, 0
    assert (pst["n"], pst["median"], pst["share_optimal"]) == (5, 0.0, 0.6)
    assert pst["mean"] == pytest.approx(0.006) and pst["max"] == pytest.approx(0.02)
    assert pst["p90"] == pytest.approx(0.016)  # between 0.01 and 0.02, six tenths of the way
    assert gaps["vct"]["n"] == 4 and gaps["vct"]["mean"] == pytest.approx(0.02)


def test_known_invariant_counts(summary):
    inv = summary["invariants"]
    assert all(i["holds"] and not i["violations"] for i in inv.values())
    assert inv["length_independent_of_people"]["checked"] == 15  # 5 seeds x 3 planners
    assert inv["T_arr_monotone_delay"]["checked"] == 4 + 3 + 4  # PST, VCT, exact: both arrived
    assert inv["no_collision_when_arrived"]["checked"] == 9 + 7 + 9
    assert inv["tree_not_shorter_than_optimum"]["checked"] == 10 + 8
    assert inv["T_arr_monotone_wait"]["checked"] == 0  # no wait policy in this grid


def test_the_summary_has_every_section_and_reading_the_report_reads(summary):
    """study.document reads these by name; the reading says how the study was configured."""
    assert {"base_seed", "seeds", "design", "reading", "claims", "cpu_paired",
            "collisions_by_policy", "bootstrap", "cells", "paired_vct_minus_pst", "opt_gap",
            "invariants", "cpu"} == set(summary)
    sc = CFG.scene_config
    assert summary["reading"] == {"paper_literal": False, "pst_model": None,
                                  "obs_noise_px": sc.obs_noise_px, "bounce": sc.bounce,
                                  "random_sg": sc.random_sg, "placement": sc.placement,
                                  "people_shape": sc.people_shape}
    (pst,) = [c for c in summary["collisions_by_policy"] if c["planner"] == "pst"]
    assert (pst["policy"], pst["k"], pst["n"], pst["rate"]) == ("delay", 1, 10, 0.1)


def test_known_numbers_reach_the_markdown_and_the_headline(summary):
    text = summary_markdown(summary)
    assert "| 2 | 4 | pst | default | delay | 0.800 | 102.6 [" in text
    assert "| 1/5 [0.036, 0.624] |" in text
    assert "| 2 | 2 | default | delay | all | path_length | 4 | 1.25 [" in text
    assert "0.50 / 0.25 / 0.25 |" in text
    head = headline(summary)
    assert "2 static: VCT − PST path_length +1.25" in head
    assert head.endswith("invariants: all hold")
