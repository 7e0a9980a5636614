"""The paper's study, replanned: on a study scene where no start delay is safe (people walk
head-on along the path), the online policy still arrives, clear of everyone by the tests' own
exact gap, with and without an acceleration limit; and with the limit, on three scenes where
people walk through the robot's way, it gets out of it (the rule before the look-ahead
evasion was walked into on all three). benchmarks/dynamic_quality.py measures all 1,000
scenes."""

import numpy as np
import pytest

import bitangent
from bitangent.study.scenes import study_scenes
from judge import exact_gap, static_gap, walks_of_document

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
