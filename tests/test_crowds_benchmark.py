"""benchmarks/crowds.py's planning figure for the target's crowd: the online mode's planning
milliseconds over the steps at which the robot predicted 20 or more people."""

import sys
from pathlib import Path

import numpy as np

import bitangent
from test_crowds import crossing_doc, walker

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
import crowds  # noqa: E402


def test_an_online_run_counts_the_people_it_predicted_at_each_step():
    # one walker seen from the start, a second whose track begins at 2 s: the count per step
    # is 1 before that and 2 after, one count per planning time
    rows = walker(1, 0, 12, (0.0, -3.0), (0.0, 0.5)) + walker(2, 2.0, 12, (6.0, 3.0), (0, 0))
    scenario = bitangent.Scenario.from_dict(crossing_doc("t,id,x,y\n" + "\n".join(rows)))
    run = crowds.online("smooth")
    traj, arrived, ms = run(scenario)
    assert arrived and len(run.in_view) == len(ms) > 20
    steps = np.arange(len(ms)) * scenario.robot.dt
    assert set(np.array(run.in_view)[steps < 2 - 1e-9]) == {1}
    assert set(np.array(run.in_view)[steps >= 2]) == {2}


def test_crowded_planning_pools_only_the_steps_with_twenty_people_in_view():
    rows = [{"method": "online-smooth", "_ms": [1.0, 9.0, 3.0], "_in_view": [25, 5, 20]},
            {"method": "online-smooth", "_ms": [5.0, 100.0], "_in_view": [30, 19]},
            {"method": "straight", "_ms": [0.0], "_in_view": None}]
    out = crowds.crowded_planning(rows)
    assert out.splitlines() == ["online-smooth: planning with 20 or more people in view: "
                                "3.00 / 4.80 ms (median / p95) over 3 of 5 steps"]
