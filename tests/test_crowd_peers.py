"""The peers of benchmarks/crowds.py as the comparison needs them: ORCA (`pyrvo`) and social
forces (`pysocialforce`) each drive the robot to its goal no faster than its top speed, keep
to an acceleration limit and still stop at the goal, go round a wall rather than through it,
respond to the people they are shown, and importing them leaves the user's folder and
logging alone. Judged by the tests' own geometry (shapely, judge.py)."""

import importlib.util
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString

import bitangent
from judge import exact_gap, walks_of_document
from test_crowds import crossing_doc, walker

BENCHMARKS = Path(__file__).parents[1] / "benchmarks"
if not all(importlib.util.find_spec(m) for m in ("pyrvo", "pysocialforce")):
    # (found, not imported: a plain import of pysocialforce writes file.log here)
    pytest.skip("the crowds extra is not installed", allow_module_level=True)
sys.path.insert(0, str(BENCHMARKS))
from crowd_peers import PEERS, UNAVAILABLE  # noqa: E402

FAR = walker(9, 0, 45, (9, 9), (0, 0))  # someone standing far away (a recording needs one)
WALL = (0.0, -0.8, 0.0, 1.5)  # across the straight line from (-4, 0) to (4, 0)


def doc_of(rows, walls=()):
    return crossing_doc("t,id,x,y\n" + "\n".join(rows) + "\n", walls=walls)


def drive(peer, doc, accel=None):
    scenario = bitangent.Scenario.from_dict(doc).with_robot(max_accel=accel)
    traj, arrived, ms = PEERS[peer](scenario)
    return scenario.robot, traj.times * scenario.robot.dt, traj.positions, arrived, ms


def test_both_peers_are_available():
    assert set(PEERS) == {"orca (pyrvo)", "social force (pysocialforce)"}, UNAVAILABLE


@pytest.mark.parametrize("accel", [None, 1.0])
@pytest.mark.parametrize("peer", sorted(PEERS))
def test_a_peer_drives_to_the_goal_within_the_speed_and_acceleration_limits(peer, accel):
    # the first version never arrived under a limit: full speed up to the goal, where one
    # step of braking is not enough, so it overshot and circled the goal for 40 s
    robot, t, xy, arrived, ms = drive(peer, doc_of(FAR), accel)
    assert arrived and np.allclose(xy[-1], robot.goal) and len(ms) >= len(xy) - 2
    velocity = np.diff(xy, axis=0) / np.diff(t)[:, None]
    slack = 1e-5 * robot.max_speed  # RVO2 keeps positions in single precision
    assert np.linalg.norm(velocity, axis=1).max() <= robot.max_speed + slack
    least = 8.0 / robot.max_speed
    if accel is None:
        assert t[-1] <= least + 0.5
    else:
        changes = np.diff(np.vstack([[0.0, 0.0], velocity]), axis=0)
        assert np.linalg.norm(changes, axis=1).max() <= accel * robot.dt + slack
        assert t[-1] <= least + robot.max_speed / accel + 0.5  # speeding up and braking


@pytest.mark.parametrize("peer", sorted(PEERS))
def test_a_peer_goes_round_a_wall_it_is_given(peer):
    doc = doc_of(FAR, walls=[WALL])
    robot, t, xy, arrived, _ = drive(peer, doc)
    wall = LineString([WALL[:2], WALL[2:]])
    assert arrived and not LineString(xy).intersects(wall)
    assert np.abs(xy[:, 1]).max() > 0.8  # round it, not stopped at it


@pytest.mark.parametrize("peer", sorted(PEERS))
def test_a_peer_responds_to_a_person_crossing_its_line(peer):
    # someone crossing the line at x = 0 as the robot gets there: the peer's motion changes
    # with them (it is shown the person) and it keeps further from them than a blind drive
    crossing = walker(1, 0, 45, (0.3, -4.0), (0.0, 1.2))
    doc, blind = doc_of(FAR + crossing), doc_of(FAR)
    _, t, xy, arrived, _ = drive(peer, doc)
    _, t0, xy0, _, _ = drive(peer, blind)
    walks = walks_of_document(doc)
    seen = exact_gap(t, xy, walks, 0.3)[0]
    unseen = exact_gap(t0, xy0, walks, 0.3)[0]
    assert arrived and seen > unseen + 0.1


def test_importing_the_peers_leaves_no_file_and_the_logging_as_it_was(tmp_path):
    # pysocialforce, imported plainly, sets the root logger to DEBUG and opens file.log here
    code = ("import logging, sys; sys.path.insert(0, sys.argv[1]); import crowd_peers; "
            "root = logging.getLogger(); "
            "print(len(crowd_peers.PEERS), root.level, len(root.handlers))")
    out = subprocess.run([sys.executable, "-c", code, str(BENCHMARKS)], cwd=tmp_path,
                         capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["2", str(30), "0"], out.stderr  # WARNING, no handlers
    assert list(tmp_path.iterdir()) == [] and out.stderr == ""
