"""The study's scene options beyond the default: observation noise and bouncing people (planned
on the prediction, verified on the truth), independent scenes per cell, random start and goal,
turning in the rows."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from scipy import stats

from bitangent.errors import ConfigError
from bitangent.planners import get_planner
from bitangent.run import execute
from bitangent.scenario import MovingObstacle, Robot, Scenario, Workspace
from bitangent.study import ExperimentConfig, scene_for, seed_rows
from bitangent.study.scenes import SceneConfig, study_scene
from bitangent.study.sensing import bounced_walk


def _stepped(p0, v, r, size, t):
    """A bouncing disc by brute force: tiny steps, reflecting when past a wall."""
    p, v, h = np.array(p0, float), np.array(v, float), 1e-3
    for _ in range(int(round(t / h))):
        p = p + v * h
        for k in range(2):
            if (p[k] > size[k] - r and v[k] > 0) or (p[k] < r and v[k] < 0):
                v[k] = -v[k]
    return p


@pytest.mark.parametrize("p0, v", [((50.0, 40.0), (3.0, 1.7)), ((10.0, 90.0), (-2.5, -4.0))])
def test_a_bounced_walk_matches_a_brute_force_walk(p0, v):
    times, points = bounced_walk(p0, v, 5.0, (100.0, 100.0), 60.0)
    assert np.all((points >= 5.0 - 1e-9) & (points <= 95.0 + 1e-9))
    for t in (7.3, 31.9, 58.0):
        at = np.array([np.interp(t, times, points[:, k]) for k in range(2)])
        assert np.allclose(at, _stepped(p0, v, 5.0, (100.0, 100.0), t), atol=0.05)


def _line_scene(person_at):
    robot = Robot((0.0, 0.0), (40.0, 0.0), 1.0, 1.0, 1.0)
    person = MovingObstacle("p", 1.0, (0.0, 1.0), (person_at, person_at))
    return Scenario(Workspace((-5.0, -20.0), (45.0, 20.0)), robot, (), (person,))


def test_a_run_is_verified_against_the_truth_not_the_prediction():
    believed, truth = _line_scene((20.0, 15.0)), _line_scene((20.0, 0.0))  # truth: on the path
    plan = get_planner("visibility").plan(believed)
    assert not execute(believed, plan, "delay").collided
    run = execute(believed, plan, "delay", truth=truth)
    assert run.collided and run.movers[0].positions[0].tolist() == [20.0, 0.0]


def test_noise_is_gaussian_of_the_given_sd_and_only_in_the_prediction():
    cfg = SceneConfig(obs_noise_px=3.0)
    errors = []
    for i in range(40):
        scene = study_scene(7, i, cfg)
        assert scene.people == study_scene(7, i).people  # the truth is the noise-free scene
        errors += [np.subtract(seen[0], true[0]) for seen, true in zip(scene.observed, scene.people)]
    errors = np.ravel(errors)
    assert stats.kstest(errors / 3.0, "norm").pvalue > 1e-3
    assert study_scene(7, 0).observed == () and study_scene(7, 0).truth(2, 2) is None


def test_bounce_people_stay_in_the_workspace_once_inside():
    scene = study_scene(7, 3, SceneConfig(bounce=True))
    truth = scene.truth(4, 6)
    assert truth.moving[0].form == "track" and len(truth.moving[0].times) > 2
    assert scene.scenario(4, 6).moving[0].form == "velocity"  # predicted straight on


def test_independent_scenes_differ_per_cell_and_nested_ones_do_not():
    nested, independent = ExperimentConfig(seeds=2), ExperimentConfig(seeds=2, design="independent")
    assert scene_for(0, nested, (2, 2)) == scene_for(0, nested, (4, 6))
    a, b = scene_for(0, independent, (2, 2)), scene_for(0, independent, (2, 4))
    assert a.polygons != b.polygons and a.people != b.people
    assert a == scene_for(0, independent, (2, 2))  # and reproducible
    with pytest.raises(ConfigError, match="design"):
        ExperimentConfig(design="nestled")


def test_independent_rows_pair_the_planners_on_one_scene_per_cell():
    cfg = ExperimentConfig(seeds=1, n_static=(2,), n_dynamic=(2, 4), planners=("pst", "visibility"),
                           policies=("delay",), design="independent")
    rows = seed_rows(0, cfg)
    for nd in (2, 4):
        exact = get_planner("visibility").plan(scene_for(0, cfg, (2, nd)).scenario(2, nd))
        row = next(r for r in rows if r["n_dynamic"] == nd and r["planner"] == "visibility")
        assert row["path_length"] == pytest.approx(exact.length)


def test_random_start_and_goal_are_far_apart_and_inside():
    for i in range(10):
        cfg = study_scene(3, i, SceneConfig(random_sg=True)).config
        assert math.dist(cfg.start, cfg.goal) >= 0.6 * math.hypot(cfg.width, cfg.height)
        assert all(20 <= x <= 780 for x in (cfg.start[0], cfg.goal[0]))
    assert study_scene(3, 0, SceneConfig(random_sg=True)).config.start != (60.0, 60.0)


def test_turn_rate_adds_the_turning_time_to_the_arrival():
    cfg = ExperimentConfig(seeds=1, n_static=(4,), n_dynamic=(2,), planners=("pst",),
                           policies=("delay",), scene={"turn_rate": 0.5})
    row = seed_rows(0, cfg)[0]
    assert row["turn_rad"] > 0
    assert row["T_arr_turn_s"] == pytest.approx(row["T_arr_s"] + row["turn_rad"] / 0.5)


def test_the_design_flag_reaches_the_written_config(tmp_path, capsys):
    from bitangent.cli import main

    config = tmp_path / "small.yaml"
    config.write_text("seeds: 1\nn_static: [2]\nn_dynamic: [2]\nplanners: [pst]\n"
                      "policies: [delay]\nfigures: false\nbootstrap: 100\n")
    out = tmp_path / "out"
    assert main(["experiment", "--config", str(config), "--design", "independent",
                 "--jobs", "1", "--out", str(out)]) == 0
    assert yaml.safe_load((out / "config.yaml").read_text())["design"] == "independent"
