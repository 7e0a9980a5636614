"""The paper's study, replanned: on a study scene where no start delay is safe (people walk
head-on along the path), the online policy still arrives, clear of everyone by the tests' own
exact gap, with and without an acceleration limit; and with the limit, on three scenes where
people walk through the robot's way, it gets out of it (the rule before the look-ahead
evasion was walked into on all three). benchmarks/dynamic_quality.py measures all 1,000
scenes."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import bitangent
import bitangent.run
from bitangent.errors import ConfigError
from bitangent.study.config import ExperimentConfig
from bitangent.study.runner import scene_for, seed_rows
from bitangent.study.scenes import study_scenes
from bitangent.study.sensing import sensed_every_step
from judge import exact_gap, static_gap, walks_of_document

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
NO_SAFE_DELAY = 22  # the first of the 33 such scenes of seed 20210001 (4 static, 6 people)


@pytest.fixture(scope="module")
def scene():
    return list(study_scenes(20210001, NO_SAFE_DELAY + 1))[-1].scenario(4, 6)


@pytest.mark.parametrize("max_accel", [None, 33.3])  # 33.3 px/s²: 1 m/s² at 0.3 m = 10 px
def test_replan_arrives_clear_where_no_start_delay_is_safe(scene, max_accel):
    assert bitangent.simulate(scene, "pst", "delay").status == "no_safe_schedule"
    s = scene.with_robot(max_accel=max_accel)
    result = bitangent.simulate(s, policy="replan")
    assert result.status == "arrived" and not result.collided
    rows, doc = np.array(result.rows()), s.to_dict()
    gap, _, _ = exact_gap(rows[:, 0], rows[:, 1:], walks_of_document(doc), s.robot.radius)
    assert gap >= -1e-6 and static_gap(rows[:, 1:], doc)[0] >= -1e-6
    assert np.hypot(*(rows[-1, 1:] - s.robot.goal)) < 1e-6


WALKED_INTO = (14, 37, 40)  # study scenes whose limited robot was walked into before the
# look-ahead evasion (accel._evade), 2026-12-24: one step then braking could not see that
# it had to start moving out of the way


@pytest.mark.parametrize("index", WALKED_INTO)
def test_with_the_limit_the_robot_gets_out_of_the_way_of_people_walking_through(index):
    s = list(study_scenes(20210001, index + 1))[-1].scenario(4, 6).with_robot(max_accel=33.3)
    result = bitangent.simulate(s, policy="replan")
    assert result.status == "arrived"
    rows, doc = np.array(result.rows()), s.to_dict()
    gap, _, _ = exact_gap(rows[:, 0], rows[:, 1:], walks_of_document(doc), s.robot.radius)
    assert gap >= -1e-6, gap
    assert static_gap(rows[:, 1:], doc)[0] >= -1e-6


BOUNCED = 11  # seed whose people bounce into the way: the straight prediction misses it


def test_the_study_drives_replan_among_the_true_people_seen_every_step():
    """With `bounce` the offline policies are given people who walk straight and are judged
    against people who reflect off the border. The online robot sees only the past, so its
    run is among the true people, sensed at every step: its row's clearance is the tests'
    own exact gap against the truth, and it keeps clear. Driven among the straight walkers,
    it was judged against them (a clear row; against the truth it collides); sensing a
    track only at its knots (the bounces), it collides."""
    cfg = ExperimentConfig(seeds=BOUNCED + 1, n_static=(4,), n_dynamic=(6,),
                           planners=("visibility",), policies=("delay", "replan"),
                           scene={"bounce": True})
    row = next(r for r in seed_rows(BOUNCED, cfg) if r["policy"] == "replan")
    study = scene_for(BOUNCED, cfg)
    scenario, truth = study.scenario(4, 6), study.truth(4, 6)
    assert all(m.form == "velocity" for m in scenario.moving)  # the prediction: straight
    result = bitangent.run.execute(scenario, None, "replan", truth=sensed_every_step(truth))
    assert result.arrival_time == row["T_arr_s"]
    rows = np.array(result.rows())
    gap, _, _ = exact_gap(rows[:, 0], rows[:, 1:], walks_of_document(truth.to_dict()),
                          truth.robot.radius)
    assert row["dynamic_status"] == "arrived" and not row["collided"]
    assert gap >= -1e-6 and abs(gap - row["min_dyn_clearance"]) < 1e-6, (gap, row)


def test_sensed_every_step_keeps_the_motion_and_its_knots():
    study = scene_for(BOUNCED, ExperimentConfig(seeds=BOUNCED + 1, scene={"bounce": True}))
    truth = study.truth(4, 6)
    dense, dt = sensed_every_step(truth), truth.robot.dt
    rng = np.random.default_rng(5)
    for m, d in zip(truth.moving, dense.moving):
        t, td = np.asarray(m.times), np.asarray(d.times)
        assert set(t) <= set(td) and np.diff(td).max() <= dt * (1 + 1e-9)
        probe = rng.uniform(t[0], t[-1], 200)
        for i in (0, 1):
            want = np.interp(probe, t, np.asarray(m.positions)[:, i])
            assert np.allclose(np.interp(probe, td, np.asarray(d.positions)[:, i]), want,
                               rtol=0, atol=1e-9 * (1 + np.abs(want).max()))


def test_the_study_gives_replan_the_configured_acceleration_limit(tmp_path):
    """`replan_max_accel` in an experiment config: the replan rows are the limited robot's
    run (its arrival time, not the unlimited one's); refused without a replan policy, and
    when not a positive number, naming the key."""
    cfg = ExperimentConfig(seeds=NO_SAFE_DELAY + 1, n_static=(4,), n_dynamic=(6,),
                           planners=("visibility",), policies=("replan",),
                           replan_max_accel=33.3)
    row = seed_rows(NO_SAFE_DELAY, cfg)[0]
    scene = scene_for(NO_SAFE_DELAY, cfg).scenario(4, 6)
    limited = bitangent.simulate(scene.with_robot(max_accel=33.3), policy="replan")
    free = bitangent.simulate(scene, policy="replan")
    assert row["T_arr_s"] == limited.arrival_time != free.arrival_time
    assert row["dynamic_status"] == "arrived" and not row["collided"]
    with pytest.raises(ConfigError, match="replan_max_accel.*no 'replan'"):
        ExperimentConfig(replan_max_accel=1.0)
    with pytest.raises(ConfigError, match="replan_max_accel: must be a finite positive"):
        ExperimentConfig(policies=("replan",), replan_max_accel=0)
    config = tmp_path / "c.yaml"
    config.write_text("policies: [replan]\nreplan_max_accel: fast\n")
    out = subprocess.run([sys.executable, "-m", "bitangent", "experiment", "--config",
                          str(config), "--out", str(tmp_path / "o")],
                         capture_output=True, text=True)
    assert out.returncode == 2 and "replan_max_accel: expected a number" in out.stderr
    assert "Traceback" not in out.stderr


def test_replan_runs_once_a_cell_in_the_exact_planners_rows():
    """The online policy plans its own paths with the exact planner, whatever was planned:
    one replan row per seed and cell, the exact planner's default one (with PST's and VCT's
    it was the same run three times, compared as PST against VCT); refused, naming the
    planner, when the exact planner is not among the planners."""
    cfg = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2,),
                           planners=("pst", "vct", "visibility"), policies=("delay", "replan"),
                           ablations=("model=hull",))
    rows = [r for i in range(2) for r in seed_rows(i, cfg)]
    online = [(r["seed"], r["planner"], r["variant"]) for r in rows if r["policy"] == "replan"]
    assert online == [(0, "visibility", "default"), (1, "visibility", "default")]
    assert {(r["planner"], r["variant"]) for r in rows if r["policy"] == "delay"} >= {
        ("pst", "default"), ("vct", "default"), ("visibility", "default"),
        ("pst", "model=hull")}
    with pytest.raises(ConfigError, match="replan.*'visibility'.*\\['pst', 'vct'\\]"):
        ExperimentConfig(planners=("pst", "vct"), policies=("delay", "replan"))


def test_the_bounce_example_runs_delay_against_replan_among_people_who_bounce():
    """examples/study_bounce.yaml (docs/crowds.md): the exact planner's delay and replan
    rows among people who bounce off the border, the online robot judged against them."""
    cfg = ExperimentConfig.from_file(EXAMPLES / "study_bounce.yaml")
    assert cfg.scene == {"bounce": True} and cfg.policies == ("delay", "replan")
    assert (cfg.seeds, cfg.n_static, cfg.n_dynamic) == (100, (4,), (6,))
    rows = seed_rows(BOUNCED, cfg)  # people bounce into the way: delay's straight guess fails
    assert sorted(r["policy"] for r in rows) == ["delay", "replan"]
    replan = next(r for r in rows if r["policy"] == "replan")
    delay = next(r for r in rows if r["policy"] == "delay")
    assert replan["dynamic_status"] == "arrived" and not replan["collided"]
    assert delay["collided"] or delay["dynamic_status"] != "arrived"


def test_replan_among_several_people_counts_keeps_the_length_invariant():
    """The path-length invariant compares the plans made among the fewest and the most
    people; replan's rows hold the path driven round them, which differs by people count,
    and are left out of it (a healthy run with replan and n_dynamic [2, 4] reported it
    violated and exited 1). A planner's rows that differ still break it."""
    from bitangent.study.invariants import check_invariants, length_invariant
    cfg = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2, 4),
                           planners=("visibility",), policies=("delay", "replan"))
    rows = [r for i in range(2) for r in seed_rows(i, cfg)]
    driven = {(r["seed"], r["n_dynamic"]): r["path_length"] for r in rows
              if r["policy"] == "replan"}
    assert any(driven[(s, 2)] != driven[(s, 4)] for s in range(2))  # the case at stake
    check = check_invariants(rows, 1e-9)["length_independent_of_people"]
    assert check["holds"] and check["checked"] == 2
    delay = [dict(r) for r in rows if r["policy"] == "delay"]
    delay[0]["path_length"] += 1.0
    assert not length_invariant(delay)["holds"]
