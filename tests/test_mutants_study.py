"""Tests written against mutmut's surviving mutants of bitangent.study (docs/testing.md,
"Mutation testing", study): the summary's Markdown and the terminal headline, each compared
whole with text worked out by hand from a hand-made summary."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from scipy import stats as scipy_stats

from bitangent.study.intervals import wilcoxon_p
from bitangent.study.invariants import length_invariant
from bitangent.study.stats import _paired_summaries, describe, headline, summary_markdown


def _pair(people, metric, n, mean, ci, p, shares, subset="all", variant="default",
          policy="delay"):
    better, equal, worse = shares
    return {"n_static": 2, "n_dynamic": people, "variant": variant, "policy": policy,
            "subset": subset, "metric": metric, "n": n, "mean_diff": mean, "ci95": ci,
            "wilcoxon_p": p, "pst_better": better, "equal": equal, "pst_worse": worse}


def _inv(name, violations, checked, asserted, holds):
    return {"name": name, "violations": violations, "checked": checked, "asserted": asserted,
            "holds": holds}


CELLS = [
    {"n_static": 2, "n_dynamic": 4, "planner": "pst", "variant": "default", "policy": "delay",
     "success": 0.75, "path_length": {"n": 4, "mean": 102.26, "ci95": [100.51, 104.74]},
     "T_arr_steps": {"n": 3, "mean": 26.04, "ci95": [25.01, 27.33]}, "delay_steps_mean": 1.26,
     "collisions": {"k": 1, "n": 4, "wilson95": [0.04559, 0.69936]}},
    # nothing ran: every number is a dash
    {"n_static": 2, "n_dynamic": 4, "planner": "vct", "variant": "default", "policy": "delay",
     "success": 0.0, "path_length": {"n": 0}, "T_arr_steps": {"n": 0}, "delay_steps_mean": None,
     "collisions": {"k": 0, "n": 0, "wilson95": [None, None]}},
]
PAIRS = [
    _pair(2, "path_length", 4, 1.254, [-0.5, 3.0], 0.2763, (0.5, 0.25, 0.25)),
    _pair(4, "path_length", 3, 2.0, [1.0, 3.0], 0.5, (1.0, 0.0, 0.0)),
    _pair(4, "T_arr_steps", 3, 4 / 3, [0.0, 3.0], 0.0123, (2 / 3, 1 / 3, 0.0)),
    _pair(2, "path_length", 2, -0.5, [-1.0, 0.0], 1.0, (0.0, 0.5, 0.5), subset="direct_blocked"),
    _pair(2, "path_length", 2, 7.0, [6.0, 8.0], 0.5, (1.0, 0.0, 0.0), variant="inflate=false"),
    _pair(2, "path_length", 2, 5.0, [4.0, 6.0], 0.5, (1.0, 0.0, 0.0), policy="wait"),
    _pair(2, "T_arr_steps", 0, None, None, None, (None,) * 3),  # no pair: left out
]
SUMMARY = {
    "base_seed": 7, "seeds": 5, "bootstrap": {"resamples": 500, "seed": 11},
    "cells": CELLS, "paired_vct_minus_pst": PAIRS,
    "opt_gap": [{"n_static": 2, "planner": "pst", "variant": "default", "n": 5, "mean": 0.00612,
                 "median": 0.0, "p90": 0.01634, "max": 0.02, "share_optimal": 0.6}],
    "invariants": {"a": _inv("Λ identical", 0, 15, True, True),
                   "b": _inv("T_arr non-decreasing (delay)", 2, 11, True, False),
                   "c": _inv("T_arr non-decreasing (wait)", 1, 9, False, True),
                   "d": _inv("no collision", 3, 20, True, False)},
}

MARKDOWN = """\
# Study summary (base seed 7, 5 seeds, bootstrap 500 resamples, seed 11)

## Per configuration

| static | people | planner | variant | policy | success | Λ mean [95% CI] | \
T_arr mean [95% CI] | delay mean | collisions (Wilson 95%) |
|---|---|---|---|---|---|---|---|---|---|
| 2 | 4 | pst | default | delay | 0.750 | 102.3 [100.5, 104.7] | 26.0 [25.0, 27.3] | 1.3 | \
1/4 [0.046, 0.699] |
| 2 | 4 | vct | default | delay | 0.000 | – | – | – | 0/0 [–, –] |

## Paired VCT − PST

| static | people | variant | policy | subset | metric | n | mean diff [95% CI] | \
Wilcoxon p | PST better / equal / worse |
|---|---|---|---|---|---|---|---|---|---|
| 2 | 2 | default | delay | all | path_length | 4 | 1.25 [-0.50, 3.00] | 0.28 | \
0.50 / 0.25 / 0.25 |
| 2 | 4 | default | delay | all | path_length | 3 | 2.00 [1.00, 3.00] | 0.5 | \
1.00 / 0.00 / 0.00 |
| 2 | 4 | default | delay | all | T_arr_steps | 3 | 1.33 [0.00, 3.00] | 0.012 | \
0.67 / 0.33 / 0.00 |
| 2 | 2 | default | delay | direct_blocked | path_length | 2 | -0.50 [-1.00, 0.00] | 1 | \
0.00 / 0.50 / 0.50 |
| 2 | 2 | inflate=false | delay | all | path_length | 2 | 7.00 [6.00, 8.00] | 0.5 | \
1.00 / 0.00 / 0.00 |
| 2 | 2 | default | wait | all | path_length | 2 | 5.00 [4.00, 6.00] | 0.5 | \
1.00 / 0.00 / 0.00 |

## Gap to the exact shortest path (Λ/Λ_opt − 1)

| static | planner | variant | n | mean | median | p90 | max | share optimal |
|---|---|---|---|---|---|---|---|---|
| 2 | pst | default | 5 | 0.0061 | 0.0000 | 0.0163 | 0.0200 | 0.600 |

## Invariants (§7.6)

- Λ identical: holds (0 of 15)
- T_arr non-decreasing (delay): VIOLATED (2 of 11)
- T_arr non-decreasing (wait): not always (not asserted) (1 of 9)
- no collision: VIOLATED (3 of 20)
"""


def test_the_markdown_summary_is_the_hand_written_text():
    assert summary_markdown(SUMMARY) == MARKDOWN


def test_the_headline_is_lambda_at_the_fewest_people_and_arrival_at_each_count():
    """Only default paths, the delay policy and all pairs; Λ once (at the fewest people, it
    does not depend on them), arrival for every people count; then the broken invariants."""
    assert headline(SUMMARY) == (
        "2 static: VCT − PST path_length +1.25 [-0.50, +3.00], PST better / equal / worse "
        "0.50 / 0.25 / 0.25 (n=4)\n"
        "2 static, 4 people: VCT − PST T_arr_steps +1.33 [+0.00, +3.00], PST better / equal / "
        "worse 0.67 / 0.33 / 0.00 (n=3)\n"
        "invariants: VIOLATED: T_arr non-decreasing (delay); no collision")


def test_a_headline_with_no_pair_still_says_the_invariants_hold():
    holds = {"a": _inv("Λ identical", 0, 15, True, True),
             "c": _inv("T_arr non-decreasing (wait)", 1, 9, False, True)}
    assert headline({"paired_vct_minus_pst": PAIRS[-1:], "invariants": holds}) == \
        "invariants: all hold"


def test_arrival_gaps_have_a_stream_per_people_count_and_lengths_one_for_all():
    """The same VCT − PST differences (0, 1, 2, 0, 1, 2) among 2 and among 4 people: Λ's
    interval is one stream for every people count (equal), the arrival gap's one per count."""
    rows = [{"planner": planner, "seed": s, "n_static": 2, "n_dynamic": people,
             "variant": "default", "policy": "delay", "direct_blocked": False,
             "path_length": 10.0 + extra, "dynamic_status": "arrived", "T_arr_steps": 20 + extra,
             "delay_steps": 0}
            for people in (2, 4) for s in range(6)
            for planner, extra in (("pst", 0), ("vct", s % 3))]
    ci = {(p["n_dynamic"], p["metric"]): p["ci95"]
          for p in _paired_summaries(rows, 7, 200, 4.0, 1e-9) if p["subset"] == "all"}
    assert ci[2, "path_length"] == ci[4, "path_length"]
    assert ci[2, "T_arr_steps"] != ci[4, "T_arr_steps"]


def _normal_p(diff) -> float:
    """Wilcoxon's normal approximation worked out here: average ranks of |d|, the tie-corrected
    variance n(n+1)(2n+1)/24 - sum(t^3 - t)/48, no continuity correction."""
    d = [x for x in diff if x != 0]
    order = sorted(abs(x) for x in d)
    rank = {v: (order.index(v) + 1 + len(order) - order[::-1].index(v)) / 2 for v in order}
    w = sum(rank[abs(x)] for x in d if x > 0)
    n = len(d)
    ties = sum(order.count(v) ** 3 - order.count(v) for v in set(order))
    z = (w - n * (n + 1) / 4) / math.sqrt(n * (n + 1) * (2 * n + 1) / 24 - ties / 48)
    return math.erfc(abs(z) / math.sqrt(2))


def test_wilcoxon_with_ties_but_no_zeros_is_the_normal_approximation_without_a_warning():
    diff = np.array([1.0, 1.0, 2.0, 3.0, -1.0, 4.0, 5.0, 2.0, -6.0, 7.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert wilcoxon_p(diff, 1e-9) == pytest.approx(_normal_p(diff), rel=1e-12)


def test_wilcoxon_is_exact_up_to_50_pairs_and_approximate_beyond():
    fifty = np.array([(k + 1) * (1 if k % 3 else -1) for k in range(50)], dtype=float)
    exact = scipy_stats.wilcoxon(fifty, method="exact").pvalue
    assert abs(exact - _normal_p(fifty)) > 1e-6  # the two methods do differ here
    assert wilcoxon_p(fifty, 1e-9) == pytest.approx(exact, rel=1e-12)
    fifty_one = np.append(fifty, 51.0)
    assert wilcoxon_p(fifty_one, 1e-9) == pytest.approx(_normal_p(fifty_one), rel=1e-12)


def test_describe_of_nothing_and_of_one_value():
    assert describe([], np.random.default_rng(0), 10) == {"n": 0}
    one = describe([5.0], np.random.default_rng(0), 10)
    assert one == {"n": 1, "mean": 5.0, "median": 5.0, "sd": 0.0, "ci95": [5.0, 5.0]}


def test_a_scene_seen_with_one_people_count_is_not_checked_for_length():
    rows = [{"seed": s, "n_static": 2, "n_dynamic": 4, "planner": "pst", "variant": "default",
             "path_length": 10.0 + s, "n_waypoints": 3} for s in range(3)]
    assert length_invariant(rows)["checked"] == 0
