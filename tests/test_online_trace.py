"""The online run's trace (what the robot predicted and chose at each step): recording it
changes nothing the robot does, each step's predictions come from the samples seen by then
and no later, the recorded plan is the one driven, and the animation draws it."""

import numpy as np
import pytest
from PIL import Image

import bitangent
from bitangent.online import PREDICTORS
from bitangent.run import execute_online
from bitangent.scenario.crowd import crowd_scenario_dict, read_recording
from test_crowds import OBSMAT, crossing_doc, on_steps, walker

T0 = 1.0


def excerpt(rows=None, predictor="smooth", record=True, walls=()):
    rec = read_recording(OBSMAT)
    doc = crowd_scenario_dict(rec if rows is None else type(rec)(rows), (-6, 12), (0.5, 12),
                              T0, duration=10.0, walls=list(walls))
    scenario = bitangent.Scenario.from_dict(doc)
    return scenario, execute_online(scenario, predictor, record_predictions=record)


@pytest.fixture(scope="module")
def recorded():
    return excerpt()


def test_recording_the_trace_changes_no_decision(recorded):
    _, plain = excerpt(record=False)
    _, traced = recorded
    assert plain.trace == () and len(traced.trace) == len(traced.planning_ms) > 10
    assert np.array_equal(np.array(plain.rows()), np.array(traced.rows()))
    assert plain.plan.info["decisions"] == traced.plan.info["decisions"]


@pytest.mark.parametrize("predictor", sorted(PREDICTORS))
def test_each_step_predicts_from_the_last_sample_seen_extrapolated(predictor):
    scenario, result = excerpt(predictor=predictor)
    tracks = {m.id: (np.asarray(m.times), np.asarray(m.positions)) for m in scenario.moving}
    margin, checked, extrapolated = scenario.robot.people_margin, 0, 0
    for step in result.trace:
        centres, radii = step.discs([0.0])
        for pid, c, r, growth in zip(step.people.ids, centres[:, 0], radii[:, 0],
                                     step.people.growth):
            times, xy = tracks[pid]
            n = int(np.searchsorted(times, step.now + 1e-9, side="right"))
            assert n >= 1 and step.now - times[n - 1] <= 2.0  # seen, not forgotten
            v = PREDICTORS[predictor].velocity(times[:n], xy[:n]) if n > 1 else np.zeros(2)
            ahead = step.now - times[n - 1]
            assert c == pytest.approx(xy[n - 1] + ahead * v, abs=1e-9)
            assert r == pytest.approx(0.25 + margin + growth * min(ahead, step.cap), abs=1e-9)
            checked += 1
            extrapolated += ahead > 0.05
    assert checked > 100 and extrapolated > 50  # between samples: the extrapolation counted


def test_the_recorded_plan_is_the_one_driven():
    # a wall across the straight way, so that the plans turn corners within steps
    scenario, result = excerpt(walls=[(-3.0, 11.0, -3.0, 12.6)])
    rows, dt = np.array(result.rows()), scenario.robot.dt
    assert result.status == "arrived"
    on_step = on_steps(rows[:, 0], dt)
    knots = {round(t / dt): xy for t, *xy in rows[:-1][on_step[:-1]]}  # the last: arriving
    moved = corners = 0
    for k, step in enumerate(result.trace[:-1]):  # the last step may end at the goal
        within = rows[(rows[:, 0] > (k + 1e-6) * dt) & (rows[:, 0] < (k + 1 - 1e-6) * dt), 1:]
        if step.path is None:
            assert np.allclose(knots[k + 1], knots[k]) and not len(within)
            continue
        for corner in within:  # between steps, only the plan's corners, in its order
            assert np.isclose(np.linalg.norm(step.path - corner, axis=1), 0, atol=1e-9).any()
            corners += 1
        cum = np.append(0.0, np.cumsum(np.linalg.norm(np.diff(step.path, axis=0), axis=1)))
        s = np.clip((step.now + dt - step.leave) * step.speed, 0.0, cum[-1])
        target = [np.interp(s, cum, step.path[:, i]) for i in (0, 1)]
        assert np.allclose(step.path[0], knots[k]) and np.allclose(knots[k + 1], target)
        moved += not np.allclose(knots[k + 1], knots[k])
    assert moved > 10 and corners > 0  # it turned corners within steps, and followed them


def test_no_step_of_the_trace_uses_the_recording_after_it(recorded):
    _, whole = recorded
    cut = 4.0  # seconds into the run
    rows = read_recording(OBSMAT).rows.copy()
    later = rows[:, 0] > T0 + cut + 1e-9
    rows[later, 2:4] += 2.5  # after the cut everyone is somewhere else
    _, altered = excerpt(rows)
    same = [(a, b) for a, b in zip(whole.trace, altered.trace) if a.now <= cut + 1e-9]
    assert len(same) == round(cut / 0.1) + 1
    for a, b in same:
        assert a.people.ids == b.people.ids and a.how == b.how
        for field in ("last_t", "last_xy", "velocity", "radius", "growth"):
            assert np.array_equal(getattr(a.people, field), getattr(b.people, field))
        assert (a.path is None) == (b.path is None)
        assert a.path is None or np.array_equal(a.path, b.path)
    after = [(a, b) for a, b in zip(whole.trace, altered.trace) if a.now > cut + 0.5]
    assert any(not np.array_equal(a.people.last_xy, b.people.last_xy) for a, b in after)


def test_an_online_run_is_animated_with_its_predictions(tmp_path):
    from bitangent.viz import animate, draw_run

    doc = crossing_doc("t,id,x,y\n" + "\n".join(walker(1, 0, 8, (3, 0.6), (-1.0, 0))) + "\n",
                       start=(-2.0, 0.0), goal=(2.0, 0.0))
    result = execute_online(bitangent.Scenario.from_dict(doc), record_predictions=True)
    path = animate(result, str(tmp_path / "online.gif"), fps=5, max_frames=12, dpi=40,
                   around=1.0)
    with Image.open(path) as im:
        assert im.format == "GIF" and im.n_frames > 1
    ax = draw_run(result, 3.0)  # the walker 1.7 m from the robot
    [discs] = [c for c in ax.collections if type(c).__name__ == "PolyCollection"]
    assert len(discs.get_paths()) == 3  # the walker, 0.5, 1 and 2 s ahead
    assert "plan:" in " ".join(t.get_text() for t in ax.texts)


def test_a_panel_of_an_online_run_has_one_legend_and_maps_a_third_wide(recorded):
    # one legend under each of the six maps squeezed each to about 4 % of the figure's width
    from bitangent.viz.animation import panel_figure

    fig = panel_figure(recorded[1], n=6, ncols=3)
    fig.canvas.draw()  # the constrained layout places the axes when drawn
    maps = [ax for ax in fig.axes if ax.get_visible()]
    assert len(maps) == 6 and len(fig.legends) == 1
    assert not any(ax.get_legend() for ax in maps)
    assert min(ax.get_position().width for ax in maps) > 0.25


def test_predicted_discs_are_drawn_near_the_robot_at_any_scale(recorded):
    # 8 robot radii (2.4 m for the 0.3 m robot), or a tenth of the workspace's diagonal for a
    # point robot; the same scene in millimetres draws the same people
    from bitangent.viz.predictions import near_distance

    scenario = recorded[0]
    assert near_distance(scenario) == pytest.approx(8 * 0.3)
    doc = scenario.to_dict()
    mm = bitangent.Scenario.from_dict({**doc, "workspace": {
        k: [1000 * v for v in doc["workspace"][k]] for k in ("min", "max")},
        "robot": {**doc["robot"], "radius": 300.0}})
    assert near_distance(mm) == pytest.approx(1000 * near_distance(scenario))
    point = scenario.with_robot(radius=0.0)
    (x0, y0), (x1, y1) = scenario.workspace.min, scenario.workspace.max
    assert near_distance(point) == pytest.approx(0.1 * np.hypot(x1 - x0, y1 - y0))


def test_simulate_online_with_a_gif_records_the_trace_it_draws(tmp_path, capsys):
    import json

    from bitangent.cli.main import main

    doc = crossing_doc("t,id,x,y\n" + "\n".join(walker(1, 0, 8, (3, 0.6), (-1.0, 0))) + "\n",
                       start=(-2.0, 0.0), goal=(2.0, 0.0))
    scenario, gif = tmp_path / "s.json", tmp_path / "run.gif"
    scenario.write_text(json.dumps(doc))
    assert main(["simulate", str(scenario), "--online", "--gif", str(gif)]) == 0
    assert f"picture: {gif}" in capsys.readouterr().out and gif.stat().st_size > 0
    traced = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan",
                                record_predictions=True)
    assert len(traced.trace) == len(traced.planning_ms) and traced.predictions[0].ids
