"""The paper, literally: PST's two hull models, the paper's blocking test and tangent rule as
printed, the delay rule on the straight start-goal line, the `--paper-literal` preset, and
docs/method.md's list of departures against the options that implement them."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from shapely.geometry import Polygon

from bitangent import get_planner, simulate
from bitangent.cli import main
from bitangent.motion import POLICIES, Mover, time_path
from bitangent.planners import PLANNERS
from bitangent.run import PAPER_LITERAL, PAPER_LITERAL_POLICY, literal_options
from bitangent.study.config import ExperimentConfig
from bitangent.study.runner import scene_for
from bitangent.testing import assert_collision_free, make_scenario, obstacle_polygons, \
    path_violations, polyline_length, rect

METHOD = Path(__file__).resolve().parents[1] / "docs" / "method.md"
# spec §4.5's counterexample, deeper below the line, so that the way over the top is shorter
COUNTEREXAMPLE = [(2, -3), (8, -3), (8, 1.5), (2, 1)]


def _model(scenario, model):
    """PST's planned-on polygons, as shapely shapes, by prepared map."""
    tmap = get_planner("pst", model=model).prepare(scenario).tmap
    return [Polygon(tmap.polygon(i)) for i in range(tmap.n)]


def test_hull_cut_lies_inside_the_spec_hull_and_both_plan_safe_paths():
    scenario = scene_for(3, ExperimentConfig(seeds=4)).scenario(4, 0)
    cut, plain = _model(scenario, "hull_cut"), _model(scenario, "hull")
    assert all(p.buffer(1e-9).covers(c) for c, p in zip(cut, plain))
    assert sum(p.area - c.area for c, p in zip(cut, plain)) > 1.0  # the mitre spikes
    for model in ("hull_cut", "hull"):
        result = get_planner("pst", model=model).plan(scenario)
        assert result.ok
        assert_collision_free(result.path, scenario)


def test_the_study_measures_the_gap_on_the_model_pst_planned_on():
    cfg = ExperimentConfig(seeds=3, planner_options={"pst": {"model": "hull"}})
    assert cfg.options_for("visibility")["model"] == "hull"
    assert ExperimentConfig(seeds=3).options_for("visibility")["model"] == "hull_cut"
    for seed in range(3):  # the same model: the exact planner is never beaten
        scenario = scene_for(seed, cfg).scenario(4, 0)
        pst = get_planner("pst", **cfg.options_for("pst")).plan(scenario)
        exact = get_planner("visibility", **cfg.options_for("visibility")).plan(scenario)
        assert_collision_free(exact.path, scenario)
        assert pst.length >= exact.length - 1e-9


def test_a_bad_planner_option_in_a_study_config_is_named():
    with pytest.raises(Exception, match=r"planner_options.pst: .*model='round'"):
        ExperimentConfig(planner_options={"pst": {"model": "round"}})


def test_the_paper_line_test_flags_an_obstacle_behind_the_start():
    # a square behind S: the infinite line S-G meets its circle, the segment does not
    scene = make_scenario([rect(-6, -1, -4, 1)], start=(0, 0), goal=(10, 0))
    assert get_planner("pst", inflate=False).plan(scene).path == ((0.0, 0.0), (10.0, 0.0))
    literal = get_planner("pst", inflate=False, blocking="paper_line").plan(scene)
    assert literal.status.value == "no_path"
    assert "paper_line" in literal.info["reason"]


def test_the_paper_line_test_names_an_obstacle_beyond_the_goal_that_blocks_the_line():
    # the segment is free, a square beyond the goal meets the infinite line: no path, and the
    # reason says which circle made the straight way count as blocked
    scene = make_scenario([{"id": "box", "polygon": rect(14, -1, 16, 1)}], start=(0, 0),
                          goal=(10, 0))
    literal = get_planner("pst", inflate=False, blocking="paper_line").plan(scene)
    assert literal.status.value == "no_path" and not literal.info["direct_blocked"]
    assert literal.info["direct_blockers"] == ["box"]
    assert "the circle of 'box' comes nearer than its radius to the infinite line" in \
        literal.info["reason"]


def test_the_paper_line_test_lets_the_circle_decide():
    # a thin diagonal bar whose enclosing circle meets the line S-G though the bar does not
    bar = [(4, 0.5), (5, 0.5), (9, 4.5), (8, 4.5)]
    scene = make_scenario([bar], start=(0, 0), goal=(10, 0))
    assert get_planner("pst", inflate=False).plan(scene).length == pytest.approx(10)
    literal = get_planner("pst", inflate=False, blocking="paper_line",
                          tangent_rule="paper_printed").plan(scene)
    assert literal.length > 10 + 1e-6 or not literal.ok


def test_the_tangent_rule_as_printed_crosses_the_obstacle_and_says_so():
    scene = make_scenario([COUNTEREXAMPLE], start=(0, 0), goal=(10, 0))
    literal = get_planner("pst", inflate=False, tangent_rule="paper_printed").plan(scene)
    assert literal.path[1] == (8.0, 1.5)  # the farthest vertex from the line, as printed
    assert literal.info["crossings"] == [{"segment": 0, "obstacle": "o0"}]
    assert any("paper_printed" in w for w in literal.info["warnings"])
    ws = scene.workspace
    assert path_violations(literal.path, (*ws.min, *ws.max), obstacle_polygons(scene))
    repaired = get_planner("pst", inflate=False, tangent_rule="paper_perpendicular").plan(scene)
    assert repaired.path[1] == (2.0, 1.0) and "crossings" not in repaired.info
    assert_collision_free(repaired.path, scene, radius=0.0)
    run = simulate(scene, "pst", "delay", inflate=False, tangent_rule="paper_printed")
    assert run.collided and run.static.to == "o0"  # the run reports the crossing


def test_plan_exits_1_on_a_path_that_crosses_an_obstacle(tmp_path, capsys):
    # status "solved" is what the tree found; a script testing the exit code must not take
    # the crossing path for a success (it exited 0 with a warning on stderr)
    path = tmp_path / "s.json"
    path.write_text(json.dumps(make_scenario([COUNTEREXAMPLE], start=(0, 0),
                                             goal=(10, 0)).to_dict()))
    argv = ["plan", str(path), "-o", "inflate=false"]
    assert main(argv + ["-o", "tangent_rule=paper_printed"]) == 1
    assert "crosses the convex hull of obstacle(s) o0" in capsys.readouterr().err
    assert main(argv) == 0


def test_the_paper_rule_on_the_straight_line_sees_a_person_the_path_never_meets():
    bent = [(0.0, 0.0), (10.0, 10.0), (20.0, 0.0)]
    person = Mover.linear("p", 1.0, p0=(10.0, -10.0), velocity=(0.0, 1.0))
    per_segment = time_path("paper", bent, 1.0, 1.0, [person])
    straight = time_path("paper_straight", bent, 1.0, 1.0, [person])
    assert per_segment.delay_steps == 0 and straight.delay_steps > 0
    assert straight.policy == "paper_straight"
    line = [(0.0, 0.0), (20.0, 0.0)]  # on a straight path both readings agree
    assert (time_path("paper_straight", line, 1.0, 1.0, [person]).delay_steps
            == time_path("paper", line, 1.0, 1.0, [person]).delay_steps)


def _departures() -> list[tuple[str, list[str], list[str]]]:
    """(what, default option=value tokens, literal tokens) per row of method.md's table."""
    text = METHOD.read_text(encoding="utf-8")
    table = text.split("## Every departure, and its literal reading", 1)[1].split("\n## ")[0]
    rows = [line.split("|")[1:-1] for line in table.splitlines() if line.startswith("| ")]
    token = re.compile(r"`(\w+)=(\w+)`")
    return [(what.strip(), token.findall(ours), token.findall(literal))
            for what, ours, literal in rows[1:]]


def _exists(key: str, value: str) -> bool:
    if key == "policy":
        return value in POLICIES
    for cls in PLANNERS.values():
        spec = cls.specs().get(key)
        if spec is not None:
            try:
                spec.check(spec.read(value), cls.name)
                return True
            except Exception:
                continue
    return False


def _literal_value(key: str):
    return PAPER_LITERAL_POLICY if key == "policy" else PAPER_LITERAL[key]


def test_every_departure_in_method_md_is_an_option_and_the_preset_follows_it():
    rows = _departures()
    assert len(rows) >= 10
    for what, ours, literal in rows:
        assert ours and literal, f"{what}: no option=value in a column"
        for key, value in ours + literal:
            assert _exists(key, value), f"{what}: {key}={value} is no option"
        key, value = literal[0]
        spec = next((c.specs()[key] for c in PLANNERS.values() if key in c.specs()), None)
        read = spec.read(value) if spec else value
        assert _literal_value(key) == read, f"{what}: --paper-literal does not pick {key}={value}"
    named = {key for _, _, literal in rows for key, _ in literal[:1]}
    assert set(PAPER_LITERAL) <= named, "a literal choice of the preset is not in method.md"


def test_the_preset_reaches_every_planner_with_the_options_it_takes():
    for name, cls in PLANNERS.items():
        options = literal_options(name)
        assert set(options) <= set(cls.specs())
        get_planner(name, **options)  # every value allowed
    assert literal_options("pst")["tangent_rule"] == "paper_printed"


def _run(*args, capsys):
    code = main([str(a) for a in args])
    return code, capsys.readouterr().out


def test_cli_paper_literal_plan_and_simulate(tmp_path, capsys):
    scene = tmp_path / "s.json"
    scene.write_text(json.dumps({
        "workspace": {"min": [-20, -20], "max": [30, 20]},
        "robot": {"start": [0, 0], "goal": [10, 0], "radius": 0.5, "speed": 1.0, "dt": 1.0},
        "obstacles": [{"id": "o0", "polygon": [list(map(float, p)) for p in COUNTEREXAMPLE]}],
        "moving": [{"id": "p", "radius": 0.5, "start": [15, -15], "velocity": [0, 1]}]}))
    code, out = _run("plan", scene, "--paper-literal", "--json", capsys=capsys)
    assert json.loads(out)["status"] == "no_path" and code == 1  # as printed, it fails
    code, out = _run("plan", scene, "--paper-literal", "-o", "blocking=segment", "--json",
                     capsys=capsys)
    plan = json.loads(out)
    assert plan["info"]["crossings"] and plan["status"] == "solved"
    assert polyline_length(plan["path"]) == pytest.approx(plan["length"])
    code, out = _run("simulate", scene, "--paper-literal", "-o", "blocking=segment", "--json",
                     capsys=capsys)
    run = json.loads(out)
    assert run["policy"] == PAPER_LITERAL_POLICY and run["collided"] and code == 1
