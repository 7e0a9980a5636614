"""Focused tests that kill surviving mutants (docs/testing.md, "Mutation testing").

Each checks a behaviour of a small pure function that the rest of the suite left open.
"""

import numpy as np
import pytest

from bitangent.study.stats import (bootstrap_ci, check_invariants, describe, paired, wilson)

scipy_stats = pytest.importorskip("scipy.stats")


# --- study statistics against hand-computed numbers and scipy -----------------------------------

def test_paired_is_vct_minus_pst_with_shares_and_scipy_wilcoxon():
    vct, pst = [3.0, 1.0, 2.0, 2.0, 5.0], [1.0, 2.0, 2.0, 0.0, 1.0]  # diff 2, -1, 0, 2, 4
    s = paired(vct, pst, np.random.default_rng(0), 500)
    assert s["n"] == 5
    assert s["mean_diff"] == pytest.approx(1.4)
    assert s["median_diff"] == pytest.approx(2.0)
    assert (s["pst_better"], s["equal"], s["pst_worse"]) == pytest.approx((0.6, 0.2, 0.2))
    assert s["wilcoxon_p"] == pytest.approx(scipy_stats.wilcoxon([2.0, -1.0, 0.0, 2.0, 4.0]).pvalue)
    lo, hi = s["ci95"]
    assert -1.0 <= lo < 1.4 < hi <= 4.0


def test_paired_tolerance_decides_equal_and_no_differences_give_p_one():
    s = paired([1.0, 2.0], [1.0 + 1e-12, 2.0 - 1e-12], np.random.default_rng(0), 50, tol=1e-9)
    assert (s["pst_better"], s["equal"], s["pst_worse"]) == (0.0, 1.0, 0.0)
    assert paired([1.0, 2.0], [1.0, 2.0], np.random.default_rng(0), 50)["wilcoxon_p"] == 1.0
    assert paired([], [], np.random.default_rng(0), 50) == {"n": 0}


def test_bootstrap_interval_is_95_percent_by_default():
    # mean of 0..99: sd of the mean (population sd / sqrt n) is 2.887, so a 95 % interval is
    # about ±5.66 and a 90 % one ±4.75
    x = np.arange(100.0)
    lo, hi = bootstrap_ci(x, np.random.default_rng(1), 20000)
    assert (hi - lo) / 2 == pytest.approx(1.959964 * x.std() / 10, rel=0.04)
    assert lo < 49.5 < hi
    lo90, hi90 = bootstrap_ci(x, np.random.default_rng(1), 20000, level=0.90)
    assert (hi90 - lo90) / 2 == pytest.approx(1.644854 * x.std() / 10, rel=0.04)


def test_bootstrap_edge_cases():
    assert bootstrap_ci([], np.random.default_rng(0), 10) == [None, None]
    assert bootstrap_ci([2.5, 2.5, 2.5], np.random.default_rng(0), 10) == [2.5, 2.5]
    assert bootstrap_ci([7.0], np.random.default_rng(0), 10) == [7.0, 7.0]


@pytest.mark.parametrize("k,n", [(0, 7), (1, 7), (3, 20), (19, 20), (20, 20), (50, 100)])
def test_wilson_matches_scipy(k, n):
    ref = scipy_stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    assert wilson(k, n) == pytest.approx([ref.low, ref.high], abs=1e-9)


def test_wilson_ends_and_empty():
    assert wilson(0, 10)[0] == 0.0 and wilson(10, 10)[1] == 1.0
    assert wilson(0, 0) == [None, None]


def test_describe_numbers():
    d = describe([1.0, 2.0, 6.0], np.random.default_rng(0), 100)
    assert (d["n"], d["mean"], d["median"]) == (3, 3.0, 2.0)
    assert d["sd"] == pytest.approx(np.std([1.0, 2.0, 6.0], ddof=1))
    assert describe([4.0], np.random.default_rng(0), 10)["sd"] == 0.0
    assert describe([], np.random.default_rng(0), 10) == {"n": 0}


# --- the study's invariants: each one broken on purpose is reported -----------------------------

def _row(**kw):
    row = {"seed": 0, "n_static": 5, "n_dynamic": 0, "planner": "pst", "variant": "default",
           "policy": "delay", "path_length": 10.0, "dynamic_status": "arrived",
           "T_arr_steps": 10, "delay_steps": 0, "collided": False, "opt_gap": 0.0,
           "direct_blocked": False}
    row.update(kw)
    return row


def test_invariants_hold_on_consistent_rows():
    rows = [_row(n_dynamic=n, T_arr_steps=10 + n, policy=p)
            for n in (0, 4) for p in ("delay", "wait", "paper")]
    inv = check_invariants(rows, 1e-6)
    assert all(i["holds"] and i["violations"] == 0 for i in inv.values())
    assert inv["length_independent_of_people"]["checked"] == 1
    assert inv["T_arr_monotone_delay"]["checked"] == 1


def test_length_invariant_reports_a_length_that_changes_with_people():
    inv = check_invariants([_row(n_dynamic=0), _row(n_dynamic=4, path_length=11.0)], 1e-6)
    v = inv["length_independent_of_people"]
    assert not v["holds"] and v["violations"] == 1 and v["examples"] == [[0, 5, "pst", "default"]]


def test_monotone_invariant_is_asserted_for_delay_only():
    rows = [_row(n_dynamic=0, T_arr_steps=12, policy=p) for p in ("delay", "wait")]
    rows += [_row(n_dynamic=4, T_arr_steps=11, policy=p) for p in ("delay", "wait")]
    inv = check_invariants(rows, 1e-6)
    assert not inv["T_arr_monotone_delay"]["holds"]
    assert inv["T_arr_monotone_delay"]["examples"] == [[0, 5, "pst", "default", 0, 12, 4, 11]]
    w = inv["T_arr_monotone_wait"]
    assert w["holds"] and not w["asserted"] and w["violations"] == 1
    # equal times are not a violation
    inv = check_invariants([_row(n_dynamic=0), _row(n_dynamic=4)], 1e-6)
    assert inv["T_arr_monotone_delay"]["violations"] == 0


def test_collision_invariant_counts_delay_and_wait_but_not_paper_or_point_robot():
    rows = [_row(collided=True, policy="wait"), _row(collided=True, policy="paper"),
            _row(collided=True, variant="inflate=false"),
            _row(collided=True, dynamic_status="no_safe_schedule"), _row(seed=1)]
    v = check_invariants(rows, 1e-6)["no_collision_when_arrived"]
    assert (v["holds"], v["violations"], v["checked"]) == (False, 1, 2)


def test_optimum_invariant_reports_a_tree_path_shorter_than_the_optimum():
    rows = [_row(path_length=10.0, opt_gap=-0.01), _row(seed=1, path_length=10.0, opt_gap=0.2),
            _row(seed=2, planner="visibility", opt_gap=-0.5),
            _row(seed=3, opt_gap=None)]
    v = check_invariants(rows, 1e-6)["tree_not_shorter_than_optimum"]
    assert (v["holds"], v["violations"], v["checked"]) == (False, 1, 2)
    # within the tolerance is not a violation
    ok = check_invariants([_row(path_length=10.0, opt_gap=-1e-9)], 1e-6)
    assert ok["tree_not_shorter_than_optimum"]["violations"] == 0


# --- geometry ----------------------------------------------------------------------------------

def test_point_in_convex_eps_is_a_distance_from_each_edge():
    """Inside 'by more than eps' means a distance, whatever the edge's length or direction."""
    from bitangent.geometry.primitives import point_in_convex

    square = [(0.0, 0.0), (8.0, 0.0), (8.0, 8.0), (0.0, 8.0)]   # edges of length 8
    assert not point_in_convex((4.0, 0.25), square, eps=0.25)     # exactly eps: not more
    assert not point_in_convex((4.0, 0.125), square, eps=0.25)
    assert point_in_convex((4.0, 0.375), square, eps=0.25)
    triangle = [(0.0, 0.0), (8.0, 0.0), (8.0, 6.0)]                # hypotenuse of length 10
    inward = (0.6, -0.8)                                           # unit normal into it
    for d, inside in ((0.2, False), (0.225, False), (0.3, True)):
        p = (4.0 + d * inward[0], 3.0 + d * inward[1])
        assert point_in_convex(p, triangle, eps=0.25) is inside, d


# --- run: the static verdict of a path that goes through an obstacle ----------------------------

def _box_scene(radius=1.0):
    import bitangent

    return bitangent.Scenario.from_dict({
        "workspace": {"min": [-5, -12], "max": [25, 12]},
        "robot": {"start": [0, 0], "goal": [20, 0], "radius": radius, "speed": 1.0, "dt": 0.5},
        "obstacles": [{"polygon": [[8, -2], [12, -2], [12, 2], [8, 2]]}], "moving": []})


@pytest.mark.parametrize("y,depth", [(0.0, 2.0), (1.5, 0.5), (-1.0, 1.0)])
def test_static_clearance_through_an_obstacle_is_minus_its_depth(y, depth):
    """A path crossing a box reports how deep it goes (the distance from the box's boundary of
    the deepest point on it), less the radius; to that box, not the border."""
    from bitangent.run.verify import static_clearance

    c = static_clearance(_box_scene(), [(0.0, y), (20.0, y)])
    assert c.to == "obstacle-0"
    assert c.gap == pytest.approx(-depth - 1.0, abs=1e-9)


def test_static_clearance_touching_is_zero_depth_and_outside_is_the_distance():
    from bitangent.run.verify import static_clearance

    assert static_clearance(_box_scene(0.5), [(0.0, 2.0), (20.0, 2.0)]).gap == pytest.approx(-0.5)
    c = static_clearance(_box_scene(0.5), [(0.0, 3.0), (20.0, 3.0)])
    assert (c.to, c.gap) == ("obstacle-0", pytest.approx(0.5))
