"""What a user reads off a run when things go wrong, against answers worked out by hand.

When no start delay is safe, the run reports the least bad one: here the robot crosses a
person's straight walk, and the smallest gap for a delay of d steps is d/√2 − 2 (below).
`bitangent plan` on a goal inside an obstacle says `invalid_goal` and exits 1, run as a real
subprocess, as a user would.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from bitangent import Scenario
from bitangent.cli import main as cli_main
from bitangent.motion import Mover
from bitangent.motion.delay import plan_delay
from bitangent.run import simulate

# The robot (radius 1, 1 unit per step) goes (0, 0) -> (20, 0) after a delay of d steps; the
# person (radius 1) walks up x = 10 from (10, -10), 1 unit per step. Their offset at time t
# is (t − d − 10, −(t − 10)), smallest at t = 10 + d/2, where it is d/√2: the gap is
# d/√2 − 2, negative up to d = 2, positive from d = 3.
CROSSING = {"workspace": {"min": [-2, -10], "max": [22, 10]},
            "robot": {"start": [0, 0], "goal": [20, 0], "radius": 1.0, "speed": 1.0, "dt": 0.5},
            "moving": [{"id": "p", "radius": 1.0, "start": [10, -10], "velocity": [0, 1]}]}


def gap(delay: int) -> float:
    return delay / math.sqrt(2) - 2


@pytest.mark.parametrize("d_max", [1, 2])
def test_no_safe_delay_reports_the_least_bad_one(d_max):
    walker = Mover.linear("p", 1.0, p0=(10.0, -10.0), velocity=(0.0, 1.0))
    r = plan_delay([(0.0, 0.0), (20.0, 0.0)], speed=1.0, robot_radius=1.0, movers=[walker],
                   d_max=d_max)
    assert (r.status, r.delay_steps, r.collided) == ("no_safe_schedule", d_max, True)
    assert r.min_clearance == pytest.approx(gap(d_max), abs=1e-9)  # not gap(0) = −2


def test_the_json_reports_the_least_bad_clearance():
    js = simulate(Scenario.from_dict(CROSSING), policy="delay", d_max=2).to_json()
    assert (js["status"], js["delay_steps"], js["collided"]) == ("no_safe_schedule", 2, True)
    assert js["min_people_clearance"] == pytest.approx(gap(2), abs=1e-9)
    assert simulate(Scenario.from_dict(CROSSING), d_max=3).people_clearance == pytest.approx(
        gap(3), abs=1e-9)


def _scene_file(tmp_path, goal):
    doc = {"workspace": {"min": [0, 0], "max": [10, 10]},
           "robot": {"start": [1, 1], "goal": goal, "radius": 0.5},
           "obstacles": [{"id": "box", "polygon": [[4, 4], [6, 4], [6, 6], [4, 6]]}]}
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(doc), encoding="utf-8")
    return str(path)


def test_plan_exits_1_on_a_goal_inside_an_obstacle(tmp_path):
    done = subprocess.run([sys.executable, "-m", "bitangent", "plan",
                           _scene_file(tmp_path, [5, 5]), "--json"],
                          capture_output=True, text=True, timeout=120, check=False)
    js = json.loads(done.stdout)
    assert (done.returncode, js["status"], js["path"]) == (1, "invalid_goal", [])


def test_plan_exits_0_on_a_solved_scene(tmp_path, capsys):
    assert cli_main(["plan", _scene_file(tmp_path, [9, 9]), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["status"] == "solved"
