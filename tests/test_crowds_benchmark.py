"""benchmarks/crowds.py's planning figure for the target's crowd: the online mode's planning
milliseconds over the steps at which the robot predicted 20 or more people."""

import csv
import sys
from pathlib import Path

import numpy as np
import pytest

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


def test_the_benchmark_runs_on_a_users_own_recording(tmp_path, capsys):
    # a 12 s CSV with word ids, shorter than a pair's 40 s: every pair runs all of it (one
    # t0), pairs told apart by their ends; the CSV names the scene after the file
    rows = [r.replace(",1,", ",anna,", 1) for r in walker(1, 0, 12, (-4.0, 0.2), (0.7, 0))]
    rows += [r.replace(",2,", ",ben,", 1) for r in walker(2, 0, 12, (4.0, -0.2), (-0.7, 0))]
    rows += walker(3, 0, 12, (0.3, -4.0), (0, 0.7)) + walker(4, 0, 12, (-0.3, 4.0), (0, -0.7))
    recording = tmp_path / "lab_hall.csv"
    recording.write_text("t,id,x,y\n" + "\n".join(rows) + "\n")
    out = tmp_path / "runs.csv"
    assert crowds.main(["--recording", str(recording), "--pairs", "2", "--seed", "3",
                        "--out", str(out)]) == 0
    text, progress = capsys.readouterr()  # the tables; each run in words on stderr
    with out.open() as f:
        runs = list(csv.DictReader(f))
    methods = {"online-smooth", "online-last2", "plan-once delay", "straight"}
    assert methods <= {r["method"] for r in runs}
    assert {r["scene"] for r in runs} == {"lab_hall"} and len({r["t0"] for r in runs}) == 1
    assert len({(r["start"], r["goal"]) for r in runs}) == 2
    assert "2 kept; scenes lab_hall" in text and "online-smooth: success" in text
    assert progress.count("lab_hall t0=0.0 max_accel None: online-smooth ") == 2


def test_the_benchmark_refuses_a_bad_recording_and_says_when_no_pair_is_crowded(tmp_path,
                                                                                 capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,id,x,y\n0,a,0,0\n0.4,a,1,0\n0,b,5,5\n")
    assert crowds.main(["--recording", str(bad), "--out", str(tmp_path / "o.csv")]) == 2
    assert "person b has a single sample" in capsys.readouterr().err
    empty = tmp_path / "empty_hall.csv"  # two people far from each other: never crowded
    empty.write_text("t,id,x,y\n" + "\n".join(walker(1, 0, 8, (0, 0), (0.5, 0))
                                              + walker(2, 0, 8, (0, 9), (0.5, 0))) + "\n")
    assert crowds.main(["--recording", str(empty), "--pairs", "1",
                        "--out", str(tmp_path / "o.csv")]) == 1
    assert "no crowded pair in 40 tries" in capsys.readouterr().err
    assert not (tmp_path / "o.csv").exists()
    for pairs in ("0", "-3", "two"):
        with pytest.raises(SystemExit) as stop:
            crowds.main(["--recording", str(empty), "--pairs", pairs])
        assert stop.value.code == 2
        assert "--pairs: expected a whole number > 0" in capsys.readouterr().err
