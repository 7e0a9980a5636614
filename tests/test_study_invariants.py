"""Every invariant of the study can fail, and a failure is reported.

Each check is broken by editing real rows of a tiny grid and must then show the violation,
in summary.json, summary.md, the headline and (for an asserted one) the exit code. The
length invariant also fails from the runner itself: a planner that looks at the people
gives a different path in the most crowded scene, which the runner plans on its own.
"""

from __future__ import annotations

import dataclasses

import pytest

from bitangent.study import ExperimentConfig, run_experiment, seed_rows
from bitangent.study import main as study_main
from bitangent.study import runner
from bitangent.study.invariants import check_invariants
from bitangent.study.stats import headline, summarise, summary_markdown

CFG = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2, 4), policies=("delay", "wait",
                                                                           "paper"),
                       bootstrap=100, figures=False)
TOL = 1e-9 * 1000  # the study scenes' tolerance: 1e-9 of the 800 x 600 diagonal


@pytest.fixture(scope="module")
def rows():
    return run_experiment(CFG, jobs=1, progress=False)


def _copy(rows):
    return [dict(r) for r in rows]


def _first(rows, **match):
    return next(r for r in rows if all(r[k] == v for k, v in match.items()))


def _broken(rows, name):
    inv = check_invariants(rows, TOL)[name]
    assert inv["violations"] >= 1 and inv["examples"], inv
    return inv


def test_the_tiny_grid_holds_every_invariant_and_checks_each(rows):
    for name, inv in check_invariants(rows, TOL).items():
        assert inv["checked"] > 0 and inv["holds"] and not inv["violations"], name


def test_a_length_that_changes_with_people_is_reported(rows):
    edited = _copy(rows)
    row = _first(edited, seed=1, n_dynamic=4, planner="vct")
    row["path_length"] += 0.5
    inv = _broken(edited, "length_independent_of_people")
    assert not inv["holds"] and inv["examples"] == [[1, 2, "vct", "default"]]


def test_other_waypoints_with_the_same_length_are_reported(rows):
    edited = _copy(rows)
    _first(edited, seed=0, n_dynamic=2, planner="pst")["n_waypoints"] += 1
    assert not _broken(edited, "length_independent_of_people")["holds"]


@pytest.mark.parametrize("policy,asserted", [("delay", True), ("wait", False), ("paper", False)])
def test_an_earlier_arrival_with_more_people_is_reported(rows, policy, asserted):
    edited = _copy(rows)
    crowded = _first(edited, n_dynamic=4, policy=policy, dynamic_status="arrived")
    crowded["T_arr_steps"] = -1
    inv = _broken(edited, f"T_arr_monotone_{policy}")
    assert inv["holds"] is not asserted and inv["asserted"] is asserted
    assert inv["examples"][0][:4] == [crowded["seed"], 2, crowded["planner"], "default"]
    verdict = "VIOLATED" if asserted else "not always (not asserted)"
    assert f"T_arr non-decreasing in n_dynamic ({policy}): {verdict} (1 of" in _markdown(edited)


@pytest.mark.parametrize("policy", ["delay", "wait"])
def test_a_collision_after_arriving_is_reported(rows, policy):
    edited = _copy(rows)
    row = _first(edited, policy=policy, dynamic_status="arrived", planner="visibility")
    row["collided"] = True
    inv = _broken(edited, "no_collision_when_arrived")
    assert not inv["holds"] and inv["examples"][0][3:] == ["visibility", "default", policy]


def test_a_tree_shorter_than_the_optimum_is_reported(rows):
    edited = _copy(rows)
    _first(edited, planner="pst", policy="paper")["opt_gap"] = -0.01
    assert not _broken(edited, "tree_not_shorter_than_optimum")["holds"]


@pytest.mark.parametrize("model, planner, asserted", [
    ("hull_cut", "vct", True), ("hull", "pst", True), ("hull", "vct", False)])
def test_the_optimum_bounds_vct_only_on_the_cut_hull(rows, model, planner, asserted):
    """Under model=hull the exact model's mitre spikes reach beyond VCT's 64-gon: a VCT path
    shorter than that optimum is reported, not a violation; PST's still is."""
    cfg = dataclasses.replace(CFG, planner_options={"pst": {"model": model}})
    edited = _copy(rows)
    _first(edited, planner=planner, policy="delay")["opt_gap"] = -0.01
    inv = summarise(edited, cfg)["invariants"]
    name = "tree_not_shorter_than_optimum" if asserted else "unbounded_not_shorter_than_optimum"
    assert inv[name]["violations"] == 1 and inv[name]["asserted"] is asserted
    assert all(i["holds"] for k, i in inv.items() if k != name) and inv[name]["holds"] != asserted
    assert ("unbounded_not_shorter_than_optimum" in inv) is (model == "hull")


def test_a_violation_reaches_the_headline_and_the_exit_code(rows, monkeypatch, tmp_path):
    edited = _copy(rows)
    _first(edited, seed=1, n_dynamic=4, planner="pst")["path_length"] += 1.0
    summary = summarise(edited, CFG)
    assert headline(summary).endswith("VIOLATED: " + summary["invariants"][
        "length_independent_of_people"]["name"])
    monkeypatch.setattr(study_main, "run_study", lambda *a, **k: (edited, summary))
    assert study_main.main_experiment(out_dir=tmp_path, seeds=2) == 1
    monkeypatch.setattr(study_main, "run_study", lambda *a, **k: (rows, summarise(rows, CFG)))
    assert study_main.main_experiment(out_dir=tmp_path, seeds=2) == 0


def _markdown(rows) -> str:
    return summary_markdown(summarise(rows, CFG))


# -- the length invariant checks the planners, not a copy --------------------------------------

class _PeopleAware:
    """A planner that (wrongly) looks at the people: with 4 or more, a detour via (400, 0)."""

    def __init__(self, planner):
        self.planner = planner

    def plan(self, scenario):
        result = self.planner.plan(scenario)
        if len(scenario.moving) < 4 or not result.path:
            return result
        return dataclasses.replace(result, path=(result.path[0], (400.0, 0.0), *result.path[1:]))


def test_a_planner_that_sees_people_breaks_the_length_invariant(monkeypatch):
    cfg = dataclasses.replace(CFG, planners=("pst", "visibility"), policies=("delay",))
    honest = seed_rows(0, cfg)
    real = runner.get_planner
    monkeypatch.setattr(runner, "get_planner",
                        lambda name, **options: _PeopleAware(real(name, **options)))
    rows = seed_rows(0, cfg)
    inv = check_invariants(rows, TOL)["length_independent_of_people"]
    assert not inv["holds"]
    assert inv["examples"] == [[0, 2, "pst", "default"], [0, 2, "visibility", "default"]]
    assert check_invariants(honest, TOL)["length_independent_of_people"]["holds"]
