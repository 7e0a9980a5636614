"""Simulated runs (issue 3): every run is verified again, independently of bitangent.motion."""

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString, Point

import bitangent
from bitangent.cli import main
from bitangent.scenario import builtin_scenario
from bitangent import simulate

from judge import Walk, signed_distances

EXAMPLES = Path(__file__).parents[1] / "examples"


def scene(moving=(), obstacles=(), start=(0, 0), goal=(20, 0), radius=1.0, dt=0.5):
    return bitangent.Scenario.from_dict({
        "workspace": {"min": [-5, -12], "max": [25, 12]},
        "robot": {"start": list(start), "goal": list(goal), "radius": radius, "speed": 1.0,
                  "dt": dt},
        "obstacles": [{"polygon": p} for p in obstacles], "moving": list(moving)})


def true_position(m, t):
    """Where a scenario person's collision disc is at times t (seconds); NaN when absent."""
    times, pts = np.asarray(m.times), np.asarray(m.positions) + np.asarray(m.offset)
    xy = np.stack([np.interp(t, times, pts[:, k]) for k in (0, 1)], axis=-1)
    if m.extrapolate:
        v0 = (pts[1] - pts[0]) / (times[1] - times[0])
        v1 = (pts[-1] - pts[-2]) / (times[-1] - times[-2])
        xy += np.minimum(t - times[0], 0)[:, None] * v0 + np.maximum(t - times[-1], 0)[:, None] * v1
        return xy
    return np.where(((t >= times[0]) & (t <= times[-1]))[:, None], xy, np.nan)


def person_gaps(here, m, t, radius):
    """Gaps from the robot at `here` (times t) to a scenario person: its disc, or its polygon
    footprint translating with its reference point (shapely, by the judge)."""
    if m.footprint is None:
        return np.linalg.norm(here - true_position(m, t), axis=1) - radius - m.radius
    rel = here - (true_position(m, t) - np.asarray(m.offset))  # in the polygon's frame
    seen = np.isfinite(rel).all(axis=1)
    gaps = np.full(len(t), np.nan)
    walk = Walk(m.id, 0.0, np.zeros(1), np.zeros((1, 2)), True, m.footprint)
    gaps[seen] = signed_distances(walk, rel[seen]) - radius
    return gaps


def check_run(result, scenario):
    """Properties every run must have, checked from the JSON rows and the scenario alone."""
    out = json.loads(json.dumps(result.to_json(), allow_nan=False))
    if out["status"] == "arrived" and out["policy"] in ("delay", "wait"):
        assert not out["collided"]
    rows = np.array(out["trajectory"])
    robot, dt = scenario.robot, scenario.robot.dt
    assert rows[0, 0] == 0 and rows[0, 1:].tolist() == pytest.approx(robot.start)
    assert rows[-1, 0] == pytest.approx(out["arrival_time"])
    assert rows[-1, 1:].tolist() == pytest.approx(robot.goal)
    steps = np.arange(math.floor(out["arrival_time"] / dt + 1e-9) + 1) * dt
    assert np.all(np.min(np.abs(rows[:, 0][None] - steps[:, None]), axis=1) < 1e-9)
    gaps_t = np.diff(rows[:, 0]) / dt
    moved = np.linalg.norm(np.diff(rows[:, 1:], axis=0), axis=1)
    assert np.all(gaps_t > 0) and np.all(moved <= robot.speed * gaps_t * (1 + 1e-9) + 1e-12)
    path = LineString(out["path"])
    assert max(path.distance(Point(p)) for p in rows[:, 1:]) < 1e-7  # rows stay on the path
    t = np.linspace(0, out["arrival_time"], 20001)
    here = np.stack([np.interp(t, rows[:, 0], rows[:, k]) for k in (1, 2)], axis=-1)
    gaps = [person_gaps(here, m, t, robot.radius) for m in scenario.moving]
    sampled = np.nanmin(gaps) if scenario.moving and not np.all(np.isnan(gaps)) else None
    tol = 1e-7 * scenario.workspace.diagonal
    if sampled is None:
        assert out["min_people_clearance"] is None
    else:
        assert sampled >= out["min_people_clearance"] - tol  # exact is a true minimum
        assert sampled <= out["min_people_clearance"] + 0.01  # and sampling gets close to it
    static = static_gap(path, scenario)
    assert out["min_static_clearance"] == pytest.approx(static, abs=tol)
    overall = min(g for g in (sampled, static) if g is not None)
    assert out["min_clearance"] == pytest.approx(overall, abs=0.01 + tol)
    assert out["collided"] == (out["min_clearance"] < -tol)
    return out


def static_gap(path, scenario) -> float:
    """Independent: the path's distance to each raw obstacle and to the border, less r."""
    from shapely.geometry import Polygon, box

    ws, r = scenario.workspace, scenario.robot.radius
    gaps = [box(*ws.min, *ws.max).exterior.distance(path)]
    gaps += [path.distance(Polygon(o.polygon, o.holes)) for o in scenario.obstacles]
    return min(gaps) - r


CROSSER = {"id": "p", "radius": 1.0, "start": [10, -10], "velocity": [0, 1]}


def test_delay_waits_for_a_crossing_person_and_matches_the_analytic_schedule():
    s = scene([CROSSER])
    r = simulate(s, policy="delay")
    out = check_run(r, s)
    assert (out["status"], out["delay_steps"], out["arrival_step"]) == ("arrived", 3, 23)
    assert out["arrival_time"] == pytest.approx(11.5) and out["min_clearance"] >= 0
    assert out["planner"] == "pst" and out["length"] == pytest.approx(20)


@pytest.mark.parametrize("planner", ["pst", "vct", "visibility"])
@pytest.mark.parametrize("policy", ["paper", "delay", "wait"])
def test_builtin_crossing_every_planner_and_policy(planner, policy):
    s = builtin_scenario("crossing")
    check_run(simulate(s, planner, policy), s)


def test_wait_is_never_later_than_delay_and_paper_collisions_are_reported():
    s = builtin_scenario("crossing")
    runs = {p: simulate(s, "pst", p) for p in ("paper", "delay", "wait")}
    assert runs["wait"].arrival_time <= runs["delay"].arrival_time
    assert runs["wait"].arrival_time < runs["delay"].arrival_time  # this scene is built so
    paper = runs["paper"]
    assert paper.collided and not paper.ok and paper.min_clearance < 0


def test_track_people_are_absent_outside_their_span():
    # stands on the path at x = 10 during [0, 2] s only: the robot gets there at 5 s
    gone = {"id": "gone", "radius": 1.0, "track": [[0, 10, 0], [2, 10, 0]]}
    s = scene([gone])
    out = check_run(simulate(s), s)
    assert out["delay_steps"] == 0 and not out["collided"]
    # appears there at 3 s and leaves at 6 s: the robot may reach x = 8 at 6 s, at step 12
    later = {"id": "later", "radius": 1.0, "track": [[3, 10, 0], [6, 10, 0]]}
    s = scene([later])
    out = check_run(simulate(s), s)
    assert out["delay_steps"] == 4 and not out["collided"]


def test_collision_disc_is_centred_at_position_plus_footprint_offset():
    # the footprint's enclosing circle sits 3 m above the reference point, off the path
    square = [[-1, 2], [1, 2], [1, 4], [-1, 4]]
    person = {"id": "sq", "polygon": square, "start": [10, -6], "velocity": [0, 1]}
    s = scene([person])
    assert s.moving[0].offset == pytest.approx((0, 3))
    for policy in ("delay", "wait", "paper"):
        check_run(simulate(s, policy=policy), s)


def test_observed_people_and_a_bent_path():
    person = {"id": "o", "radius": 0.8, "observed": [[14, 8], [14, 7]]}
    s = scene([person], obstacles=[[[8, -2], [12, -2], [12, 2], [8, 2]]])
    for policy in ("delay", "wait"):
        out = check_run(simulate(s, "visibility", policy), s)
        assert len(out["path"]) > 2 and out["status"] == "arrived"


def test_without_people_the_run_is_free_and_json_has_no_infinity():
    s = scene()
    out = check_run(simulate(s, policy="wait"), s)
    assert out["min_people_clearance"] is None and out["delay_steps"] == 0
    assert out["min_static_clearance"] >= 0 and out["min_clearance"] >= 0


def test_planning_failure_is_a_status_with_no_trajectory():
    s = scene(obstacles=[[[18, -3], [23, -3], [23, 3], [18, 3]]])
    r = simulate(s)
    assert r.status == "invalid_goal" and r.schedule is None and not r.ok
    out = r.to_json()
    assert out["trajectory"] == [] and out["collided"] is False and out["min_clearance"] is None


def test_misuse_raises():
    with pytest.raises(bitangent.MotionError, match="unknown policy"):
        simulate(scene(), policy="fast")
    with pytest.raises(bitangent.PlannerError, match="unknown option"):
        simulate(scene(), colour="red")
    with pytest.raises(bitangent.MotionError, match="d_max"):
        simulate(scene(), d_max=-1)
    for cap in ({"d_max": 10**8}, {"max_delay": 1e12}, {"policy": "wait", "max_delay": 1e6}):
        with pytest.raises(bitangent.MotionError, match="steps, more than 1000000"):
            simulate(scene(), **cap)  # ran for minutes, or hung


def test_a_plan_made_for_another_scenario_is_refused():
    # a path to (95, 90) timed for a robot going to (9, 7) was reported "arrived"
    crate = bitangent.load(EXAMPLES / "crate.json")
    other = crate.with_robot(start=(crate.robot.start[0] + 1, crate.robot.start[1]))
    with pytest.raises(bitangent.MotionError, match="the plan's path starts at .* but this "
                                                    "scenario's robot start is"):
        bitangent.execute(other, bitangent.plan(crate, "pst"), "delay")
    assert bitangent.execute(crate, bitangent.plan(crate, "pst"), "delay").status == "arrived"


@pytest.mark.parametrize("start, named", [((math.nan, 1.0), "start: coordinates must be finite"),
                                          ((1, 2, 3), "start: expected a point [x, y]"),
                                          ("ab", "start: expected a point [x, y]")])
def test_a_prepared_map_names_a_bad_query_point(start, named):
    # NaN gave "start lies nan from the workspace border", three numbers a bare ValueError
    prepared = bitangent.get_planner("visibility").prepare(bitangent.load(EXAMPLES / "crate.json"))
    with pytest.raises(bitangent.ScenarioError, match=re.escape(named)):
        prepared.query(start, (2.0, 2.0))


def test_zara01_example_with_wait(capsys):
    path = EXAMPLES / "zara01_crossing.json"
    s = bitangent.load(path)
    assert 0 < len(s.moving) <= 30 and all(m.form == "track" for m in s.moving)
    assert "Lerner" in json.loads(path.read_text())["description"]
    assert main(["simulate", str(path), "--policy", "wait", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "arrived" and not out["collided"]
    check_run(simulate(s, policy="wait"), s)


def test_cli_exit_codes_and_one_json_object(tmp_path, capsys):
    good = tmp_path / "good.json"
    good.write_text(json.dumps(scene([CROSSER]).to_dict()))
    assert main(["simulate", str(good), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"status", "planner", "policy", "path", "length", "delay_steps",
                        "arrival_step", "arrival_time", "collided", "min_clearance",
                        "trajectory"}
    assert main(["simulate", str(good)]) == 0
    assert "arrived" in capsys.readouterr().out
    crossing = Path(bitangent.__file__).parent / "data" / "crossing.json"
    assert main(["simulate", str(crossing), "--policy", "paper"]) == 1  # it collides
    assert "COLLIDED" in capsys.readouterr().out
    blocked = tmp_path / "blocked.json"
    blocked.write_text(json.dumps(scene(obstacles=[[[18, -3], [23, -3], [23, 3], [18, 3]]])
                                  .to_dict()))
    assert main(["simulate", str(blocked), "--json"]) == 1
    assert json.loads(capsys.readouterr().out)["status"] == "invalid_goal"
    bad = tmp_path / "bad.json"
    bad.write_text('{"workspace": {}}')
    assert main(["simulate", str(bad)]) == 2


def test_a_point_robot_plan_grazing_walls_is_reported_as_a_collision():
    # inflate=False plans for a point robot (the paper's literal model); the real disc then
    # overlaps the square's corners, and the run must say so (spec §3.3)
    s = scene(obstacles=[[[8, -2], [12, -2], [12, 2], [8, 2]]])
    literal = simulate(s, "pst", "delay", inflate=False)
    assert literal.status == "arrived" and literal.collided and not literal.ok
    assert literal.to_json()["static_clearance_to"] == "obstacle-0"
    assert literal.summary().splitlines()[0].endswith("COLLIDED: into obstacle-0")
    assert literal.min_clearance == pytest.approx(-1.0, abs=1e-9)
    inflated = check_run(simulate(s, "pst", "delay"), s)
    assert not inflated["collided"] and inflated["min_static_clearance"] >= -1e-9


def test_crowd_fields_are_computed_once_and_handed_out_as_copies(monkeypatch):
    # summary() and to_json() both read the crowd fields; a caller editing them edits a copy
    import bitangent.run.result as result_module
    calls = []
    real = result_module.crowd_metrics
    monkeypatch.setattr(result_module, "crowd_metrics",
                        lambda *a, **k: calls.append(1) or real(*a, **k))
    result = simulate(builtin_scenario("crossing"), "visibility", "delay")
    result.summary(), result.to_json(), result.summary()
    fields = result.crowd
    fields["caused_by"].append("nobody")
    assert result.crowd["caused_by"] == [] and result.to_json()["crowd"]["caused_by"] == []
    assert len(calls) == 1
