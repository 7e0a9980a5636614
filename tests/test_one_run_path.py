"""One run path: a study row says what `bitangent simulate --json` says for the same scene.

The study plans each static scene once and times the plan through `bitangent.run.execute`;
the command line loads the scene from a file, plans it again and runs `simulate`. Both must
report the same status, length, arrival, delay, collision and clearances, to the last bit:
the code path is the same, so floats are compared exactly. The runs' verdicts are then
judged independently: static clearance by plain shapely on the raw polygons, clearance to
people by sampling the reported trajectory against the file's own straight-line walkers.
"""

from __future__ import annotations

import itertools
import json
import math
import subprocess
import sys

import numpy as np
import pytest
from shapely.geometry import LineString, Polygon, box

from bitangent import Scenario
from bitangent.cli import main as cli_main
from bitangent.study import ABLATIONS, ExperimentConfig, scene_for, seed_rows

CFG = ExperimentConfig(seeds=4, policies=("delay", "wait", "paper"),
                       ablations=("dyn_check=paper_fixed", "inflate=false"))
SEEDS = range(CFG.seeds)
CELLS = list(itertools.product(CFG.n_static, CFG.n_dynamic))
PLANNERS = ("pst", "vct", "visibility")
POLICIES = ("delay", "wait", "paper", "paper_fixed")
# The study scenes' tolerance, 1e-9 of the 800 x 600 diagonal: touching is not colliding
# within it, and the judge's shapely distances (one call per polygon, not run.verify's
# vectorised one) may differ from the run's by rounding, far below it.
TOL = 1e-9 * 1000


def _combos():
    """(seed, n_static, n_dynamic, planner, policy, variant): every cell x planner x policy
    once, seeds in rotation (so seed 1's collisions with people are among them), and the
    uninflated tree planners, whose paths touch or cross obstacles, in every cell."""
    out = []
    for (c, (ns, nd)), (p, planner), (k, policy) in itertools.product(
            enumerate(CELLS), enumerate(PLANNERS), enumerate(POLICIES)):
        variant = "dyn_check=paper_fixed" if policy == "paper_fixed" else "default"
        out.append(((c + p + k) % len(SEEDS), ns, nd, planner, policy, variant))
    for (c, (ns, nd)), planner in itertools.product(enumerate(CELLS), ("pst", "vct")):
        out.append((c % len(SEEDS), ns, nd, planner, "delay", "inflate=false"))
    return out


COMBOS = _combos()


def _name(combo) -> str:
    seed, ns, nd, planner, policy, variant = combo
    return f"seed{seed}-{ns}x{nd}-{planner}-{policy}" + (
        f"-{variant}" if variant.startswith("inflate") else "")


@pytest.fixture(scope="module")
def study_rows():
    """The study's rows of the seeds used, keyed as the CLI is asked."""
    rows = {}
    for seed in SEEDS:
        for r in seed_rows(seed, CFG):
            policy = "paper_fixed" if r["variant"] == "dyn_check=paper_fixed" else r["policy"]
            rows[(r["seed"], r["n_static"], r["n_dynamic"], r["planner"], policy,
                  r["variant"])] = r
    return rows


@pytest.fixture(scope="module")
def scene_files(tmp_path_factory):
    """Every (seed, n_static, n_dynamic) scene as a JSON file, and its document."""
    folder, out = tmp_path_factory.mktemp("scenes"), {}
    for seed, (ns, nd) in itertools.product(SEEDS, CELLS):
        doc = scene_for(seed, CFG).scenario(ns, nd).to_dict()
        path = folder / f"seed{seed}-{ns}x{nd}.json"
        path.write_text(json.dumps(doc), encoding="utf-8")
        out[(seed, ns, nd)] = (path, doc)
    return out


def _cli_args(combo, path) -> list[str]:
    _, _, _, planner, policy, variant = combo
    options = ABLATIONS.get(variant) or {}
    args = ["simulate", str(path), "--planner", planner, "--policy", policy,
            "--d-max", str(CFG.d_max), "--json"]
    for key, value in options.items():
        args += ["-o", f"{key}={json.dumps(value)}"]
    return args


def _run_cli(combo, path, capsys) -> tuple[int, dict]:
    code = cli_main(_cli_args(combo, path))
    out = capsys.readouterr()
    js = json.loads(out.out)
    # stderr holds only the warnings the JSON gives too: a point robot under inflate=false
    assert bool(js.get("warnings")) == (combo[-1] == "inflate=false")
    assert out.err.splitlines() == [f"bitangent: warning: {w}" for w in js.get("warnings", [])]
    return code, js


def assert_row_agrees(row: dict, js: dict) -> None:
    """Every quantity the study and the CLI both report, compared exactly."""
    pairs = {"dynamic_status": "status", "static_status": "plan_status",
             "path_length": "length", "T_arr_steps": "arrival_step", "T_arr_s": "arrival_time",
             "delay_steps": "delay_steps", "collided": "collided",
             "min_static_clearance": "min_static_clearance",
             "min_dyn_clearance": "min_people_clearance"}
    differ = {k: (row[k], js[v]) for k, v in pairs.items() if row[k] != js[v]}
    assert not differ, f"study row vs simulate --json: {differ}"
    assert row["n_waypoints"] == len(js["path"])


def test_the_chosen_runs_cover_the_grid_and_can_collide(study_rows):
    """The agreement below means something: every cell, planner and policy is there, and
    some runs collide with people and some with static obstacles."""
    assert len(COMBOS) >= 50
    assert {(ns, nd) for _, ns, nd, *_ in COMBOS} == set(CELLS)
    assert {(c[3], c[4]) for c in COMBOS} == set(itertools.product(PLANNERS, POLICIES))
    rows = [study_rows[c] for c in COMBOS]
    assert any(r["collided"] and r["min_dyn_clearance"] < -TOL for r in rows)
    assert any(r["collided"] and r["min_static_clearance"] < -TOL for r in rows)
    assert any(not r["collided"] for r in rows)


@pytest.mark.parametrize("combo", COMBOS, ids=map(_name, COMBOS))
def test_study_row_equals_simulate_json(combo, study_rows, scene_files, capsys):
    path, doc = scene_files[combo[:3]]
    assert Scenario.from_dict(doc) == scene_for(combo[0], CFG).scenario(*combo[1:3])
    code, js = _run_cli(combo, path, capsys)
    row = study_rows[combo]
    assert_row_agrees(row, js)
    assert (js["planner"], js["policy"]) == combo[3:5]
    assert code == (0 if js["status"] == "arrived" and not js["collided"] else 1)
    assert_verdict_is_independent(js, doc)


@pytest.mark.parametrize("combo", [(1, 4, 6, "vct", "paper", "default"),
                                   (2, 2, 2, "pst", "wait", "default")], ids=_name)
def test_a_real_subprocess_says_the_same(combo, study_rows, scene_files):
    path, _ = scene_files[combo[:3]]
    done = subprocess.run([sys.executable, "-m", "bitangent", *_cli_args(combo, path)],
                          capture_output=True, text=True, timeout=120, check=False)
    js = json.loads(done.stdout)
    assert_row_agrees(study_rows[combo], js)
    assert done.returncode == (0 if js["status"] == "arrived" and not js["collided"] else 1)


# -- the independent judge -----------------------------------------------------------------

def static_gap(path, doc) -> float:
    """Smallest gap between the robot's disc along the path and the raw polygons or the box
    border; -radius where the centre's path touches or enters an obstacle (the overlap is
    at least that deep)."""
    radius, ws = doc["robot"]["radius"], doc["workspace"]
    line = LineString(path)
    room = box(*ws["min"], *ws["max"])
    assert room.covers(line), "the path leaves the workspace"
    gaps = [line.distance(room.exterior)]
    gaps += [line.distance(Polygon(o["polygon"], o.get("holes", ()))) for o in doc["obstacles"]]
    return min(gaps) - radius


def people_gap(trajectory, doc, per_step: int = 200) -> tuple[float, float]:
    """(smallest sampled gap to a person, how much the exact gap may lie below it).

    The robot moves straight between trajectory rows; each person walks `velocity` per step
    from `start` at t = 0. Sampling can only miss a closer moment by half a sample times
    their greatest relative speed.
    """
    dt, radius = doc["robot"]["dt"], doc["robot"]["radius"]
    rows = np.array(trajectory)
    t = np.union1d(rows[:, 0], np.arange(0.0, rows[-1, 0], dt / per_step))
    robot = np.stack([np.interp(t, rows[:, 0], rows[:, i]) for i in (1, 2)], axis=1)
    best, fastest = math.inf, 0.0
    for person in doc["moving"]:
        start, step = np.array(person["start"]), np.array(person["velocity"])
        where = start + np.outer(t / dt, step)
        gaps = np.linalg.norm(robot - where, axis=1) - radius - person["radius"]
        best, fastest = min(best, float(gaps.min())), max(fastest, float(np.linalg.norm(step)))
    relative = (doc["robot"]["speed"] + fastest) / dt  # distance per second
    return best, relative * dt / per_step / 2


def assert_verdict_is_independent(js: dict, doc: dict) -> None:
    """The run's clearances and its `collided` agree with a judge of our own."""
    if js["arrival_time"] is None:
        return
    gap = static_gap(js["path"], doc)
    if gap > -doc["robot"]["radius"] + TOL:
        assert js["min_static_clearance"] == pytest.approx(gap, abs=TOL)
    else:  # touching or crossing: the reported overlap is at least a radius deep
        assert js["min_static_clearance"] <= gap + TOL
    sampled, slack = people_gap(js["trajectory"], doc)
    assert js["trajectory"][-1][0] == pytest.approx(js["arrival_time"], abs=1e-9)
    assert sampled - slack - TOL <= js["min_people_clearance"] <= sampled + TOL
    assert abs(sampled) > slack + TOL, "too close to touching for the sampled judge"
    assert js["collided"] == (gap < -TOL or sampled < -TOL)
