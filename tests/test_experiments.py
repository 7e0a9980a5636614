"""The study runner (spec §7): invariants of §7.6 on a small grid, and CSV determinism (§10.9)."""

import csv

import numpy as np
import pytest

from bitangent import get_planner
from bitangent.study import scenes
from bitangent.study import (ABLATIONS, COLUMNS, CPU_COLUMNS, ExperimentConfig,
                                   run_experiment, run_study, scene_for, write_csv)
from bitangent.study.stats import check_invariants, paired, summarise, wilson

SMALL = ExperimentConfig(seeds=4, figures=False, bootstrap=200)
TOL = 1e-9 * 1000  # the study scenes' tolerance: 1e-9 of the 800 x 600 diagonal


@pytest.fixture(scope="module")
def small_rows():
    return run_experiment(SMALL, jobs=1, progress=False)


def csv_without_cpu(path) -> list[list[str]]:
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    keep = [i for i, name in enumerate(table[0]) if name not in CPU_COLUMNS]
    return [[row[i] for i in keep] for row in table]


def test_scene_for_matches_study_scenes():
    expected = scenes.study_scenes(SMALL.base_seed, SMALL.seeds, SMALL.scene_config)
    assert [scene_for(i, SMALL) for i in range(SMALL.seeds)] == expected


def test_one_row_per_cell(small_rows):
    keys = {(r["seed"], r["n_static"], r["n_dynamic"], r["planner"], r["variant"], r["policy"])
            for r in small_rows}
    assert len(keys) == len(small_rows) == 4 * 2 * 3 * 3 * 3


def test_people_do_not_change_paths():
    """Why one static plan per (seed, n_static) is enough: planners ignore moving obstacles."""
    study = scene_for(1, SMALL)
    for planner in ("pst", "vct", "visibility"):
        alone = get_planner(planner).plan(study.scenario(4, 0))
        crowded = get_planner(planner).plan(study.scenario(4, 6))
        assert alone.path == crowded.path


def test_invariants_hold(small_rows):
    invariants = check_invariants(small_rows, TOL)
    for name, result in invariants.items():
        assert result["checked"] > 0, name
        assert result["holds"], (name, result["examples"])


def test_invariant_checks_catch_violations(small_rows):
    """The checks can fail: a shorter T_arr with more people, a collision, a sub-optimal gap."""
    rows = [dict(r) for r in small_rows]
    delayed = [r for r in rows if (r["policy"], r["dynamic_status"]) == ("delay", "arrived")]
    six = next(r for r in delayed if r["n_dynamic"] == 6)
    six["T_arr_steps"] = -1
    delayed[0]["collided"] = True
    tree = next(r for r in rows if r["planner"] == "pst" and r["opt_gap"] is not None)
    tree["opt_gap"] = -0.01
    broken = check_invariants(rows, TOL)
    assert not broken["T_arr_monotone_delay"]["holds"]
    assert not broken["no_collision_when_arrived"]["holds"]
    assert not broken["tree_not_shorter_than_optimum"]["holds"]


def test_exact_planner_gap_to_itself_is_zero(small_rows):
    exact = [r for r in small_rows if r["planner"] == "visibility"]
    assert exact and all(r["opt_gap"] == 0.0 for r in exact)


def test_opt_gap_is_the_length_over_the_exact_length(small_rows):
    """Recomputed from the rows: Λ / Λ_opt − 1, Λ_opt from the exact planner's row."""
    optimum = {(r["seed"], r["n_static"], r["n_dynamic"]): r["path_length"]
               for r in small_rows if r["planner"] == "visibility"}
    trees = [r for r in small_rows if r["planner"] != "visibility"]
    for r in trees:
        expected = r["path_length"] / optimum[r["seed"], r["n_static"], r["n_dynamic"]] - 1
        assert r["opt_gap"] == pytest.approx(expected, abs=1e-12)
    assert any(r["opt_gap"] > 1e-6 for r in trees)  # VCT is longer somewhere


def test_collided_says_what_the_clearances_say(small_rows):
    """A run collided exactly when the robot's disc overlapped a person or a static obstacle
    (touching, within the tolerance, is allowed); the grid has some of each."""
    ran = [r for r in small_rows if r["dynamic_status"] != "not_run"]
    for r in ran:
        people = r["min_dyn_clearance"] is not None and r["min_dyn_clearance"] < -TOL
        assert r["collided"] == (people or r["min_static_clearance"] < -TOL), r
    assert 0 < sum(r["collided"] for r in ran) < len(ran)


def test_csv_is_deterministic_across_jobs(small_rows, tmp_path):
    write_csv(small_rows, tmp_path / "one.csv")
    write_csv(run_experiment(SMALL, jobs=2, progress=False), tmp_path / "two.csv")
    assert csv_without_cpu(tmp_path / "one.csv") == csv_without_cpu(tmp_path / "two.csv")
    assert len(csv_without_cpu(tmp_path / "one.csv")) == len(small_rows) + 1


def test_outputs_written(tmp_path):
    cfg = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2, 4), planners=("pst", "vct"),
                           policies=("delay", "paper"), bootstrap=100, figures=False)
    run_study(cfg, tmp_path, jobs=1, progress=False)
    assert {p.name for p in tmp_path.iterdir()} == {"rows.csv", "config.yaml", "summary.json",
                                                    "summary.md"}
    text = (tmp_path / "rows.csv").read_text()
    assert text.splitlines()[0].split(",") == list(COLUMNS)
    assert str(cfg.base_seed) in (tmp_path / "config.yaml").read_text()
    reloaded = ExperimentConfig.from_file(tmp_path / "config.yaml")
    assert reloaded == cfg


def test_ablation_rows():
    cfg = ExperimentConfig(seeds=2, n_static=(4,), n_dynamic=(2,), policies=("paper",),
                           ablations=tuple(ABLATIONS), bootstrap=100, figures=False)
    rows = run_experiment(cfg, jobs=1, progress=False)
    variants = {(r["planner"], r["variant"]) for r in rows}
    assert ("visibility", "blocked=drop") not in variants  # static ablations are for trees
    assert ("visibility", "dyn_check=paper_fixed") in variants
    assert {v for p, v in variants if p == "pst"} == {"default", *ABLATIONS}


def test_config_errors_name_the_problem(tmp_path):
    with pytest.raises(ValueError, match="unknown key"):
        ExperimentConfig.from_dict({"seedz": 3})
    with pytest.raises(ValueError, match="unknown ablation"):
        ExperimentConfig(ablations=("blocked=never",))
    spec_layout = {"experiment": {"seeds": 3, "n_static": [2]}}
    assert ExperimentConfig.from_dict(spec_layout).seeds == 3


def test_statistics_helpers():
    same = paired([1.0, 2.0], [1.0, 2.0], np.random.default_rng(0), 10)
    assert same["wilcoxon_p"] == 1.0 and same["equal"] == 1.0  # all-zero differences
    lo, hi = wilson(0, 50)
    assert lo == 0.0 and 0 < hi < 0.08


def test_summary_has_seeded_bootstrap(small_rows):
    a, b = summarise(small_rows, SMALL), summarise(small_rows, SMALL)
    assert a == b and a["bootstrap"]["seed"] == SMALL.base_seed
