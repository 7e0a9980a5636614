"""The study's invariant checks (spec §7.6), from its rows; each one can fail.

A check that is *asserted* makes `bitangent experiment` exit 1 when it is violated; the others
are reported with their counts. Every check says how many cases it looked at, so one that
looked at nothing is visible as "0 of 0".

>>> rows = [{"seed": 0, "n_static": 2, "n_dynamic": nd, "planner": "pst", "variant": "default",
...          "policy": "delay", "path_length": length, "n_waypoints": 3}
...         for nd, length in ((2, 10.0), (6, 10.5))]
>>> check = length_invariant(rows)
>>> check["holds"], check["violations"], check["checked"]
(False, 1, 1)
"""

from __future__ import annotations

from collections import defaultdict

from ..run import REPLAN

__all__ = ["check_invariants", "length_invariant", "monotone_invariant", "optimum_invariant",
           "groups_by"]

SCENE = ("seed", "n_static", "planner", "variant")  # one static plan, every people count


def groups_by(rows, keys) -> dict:
    """{key values: the rows with them}, sorted by key."""
    out = defaultdict(list)
    for r in rows:
        out[tuple(r[k] for k in keys)].append(r)
    return dict(sorted(out.items()))


def _check(name, violations, checked, asserted=True) -> dict:
    return {"holds": not violations or not asserted, "asserted": asserted, "checked": checked,
            "violations": len(violations), "examples": violations[:5], "name": name}


def check_invariants(rows, tol: float, point_robot=lambda variant: variant == "inflate=false",
                     policies=("delay", "wait", "paper"), nested: bool = True,
                     exact_sensing: bool = True, bounded=lambda planner, variant: True) -> dict:
    """The §7.6 checks; `tol` is the scenes' tolerance (lengths within it are equal);
    `point_robot(variant)` says whether a variant's paths were planned for a point. The
    people-count checks need the nested design (one scene across people counts); with an
    inexact prediction (noise, bounce) collisions are what is measured, not asserted.
    `bounded(planner, variant)`: does the planner's model contain the exact planner's in that
    variant (every tree planner under model=hull_cut; PST alone under model=hull, whose mitre
    spikes reach beyond VCT's 64-gon)? The optimum is asserted a lower bound for those rows,
    reported for the rest."""
    out = {}
    if nested:
        out["length_independent_of_people"] = length_invariant(rows)
        for policy in policies:  # asserted for delay; reported for the others
            out[f"T_arr_monotone_{policy}"] = monotone_invariant(rows, policy)
    # a point-robot plan (inflate=false) grazes the walls by design, and a path that crosses
    # an obstacle (the paper's tangent rule as printed) runs into it: their collisions are
    # real and reported in their cells, but say nothing about the timing policies
    exact = [r for r in rows if r["policy"] in ("delay", "wait")
             and r["dynamic_status"] == "arrived" and not point_robot(r["variant"])
             and not r.get("n_crossings")]
    out["no_collision_when_arrived"] = _check(
        "no collision when arrived (delay, wait)"
        + ("" if exact_sensing else ", people predicted inexactly: not asserted"),
        [_where(r) for r in exact if r["collided"]], len(exact), exact_sensing)
    trees = [r for r in rows if r["planner"] != "visibility"]
    out["tree_not_shorter_than_optimum"] = optimum_invariant(
        [r for r in trees if bounded(r["planner"], r["variant"])], tol)
    others = [r for r in trees if not bounded(r["planner"], r["variant"])]
    if others:
        out["unbounded_not_shorter_than_optimum"] = optimum_invariant(others, tol, False)
    return out


def length_invariant(rows) -> dict:
    """The path does not depend on the people: the runner plans every static scene among the
    fewest and again among the most people of the grid, so rows of different people counts
    come from different plans, which must agree in length and waypoints exactly. The
    `replan` policy's rows are left out: theirs is the path driven round the people."""
    rows = [r for r in rows if r.get("policy") != REPLAN]
    groups = {k: g for k, g in groups_by(rows, SCENE).items()
              if len({r["n_dynamic"] for r in g}) > 1}
    bad = [list(k) for k, g in groups.items()
           if len({(r["path_length"], r["n_waypoints"]) for r in g}) > 1]
    return _check("Λ identical across n_dynamic (planned among the fewest and the most people)",
                  bad, len(groups))


def monotone_invariant(rows, policy: str) -> dict:
    """T_arr never falls as people are added (the scenes are nested); asserted for delay."""
    bad, checked = [], 0
    for key, g in groups_by([r for r in rows if r["policy"] == policy], SCENE).items():
        arrived = sorted((r["n_dynamic"], r["T_arr_steps"]) for r in g
                         if r["dynamic_status"] == "arrived")
        for (n0, t0), (n1, t1) in zip(arrived, arrived[1:]):
            checked += 1
            if t1 < t0:
                bad.append([*key, n0, t0, n1, t1])
    return _check(f"T_arr non-decreasing in n_dynamic ({policy})", bad, checked, policy == "delay")


def optimum_invariant(rows, tol: float, asserted: bool = True) -> dict:
    """No tree planner's path is shorter than the exact planner's (beyond `tol`)."""
    trees = [r for r in rows if r["planner"] != "visibility" and r["variant"] != "inflate=false"
             and r["opt_gap"] is not None and not r.get("n_crossings")]
    # Λ − Λ_opt, recovered from the row's gap Λ/Λ_opt − 1
    bad = [_where(r) for r in trees
           if r["path_length"] - r["path_length"] / (1 + r["opt_gap"]) < -tol]
    names = ", ".join(f"Λ_{p.upper()}" for p in sorted({r["planner"] for r in trees}))
    return _check(f"{names or 'Λ_PST, Λ_VCT'} ≥ Λ_opt − eps" + (
        "" if asserted else ", not asserted: the optimum's mitre hull reaches beyond VCT's "
        "64-gon"), bad, len(trees), asserted)


def _where(r) -> list:
    return [r["seed"], r["n_static"], r["n_dynamic"], r["planner"], r["variant"], r["policy"]]
