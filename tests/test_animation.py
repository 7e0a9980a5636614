"""The run's pictures: a GIF with several frames, a panel of instants (no display needed:
the library draws on an Agg canvas of its own)."""

import pytest
from PIL import Image

import bitangent
from bitangent import simulate
from bitangent.viz.animation import animate, draw_run, frame_times, frames_figure


@pytest.fixture(scope="module")
def run():
    s = bitangent.Scenario.from_dict({
        "name": "short", "workspace": {"min": [-2, -6], "max": [12, 6]},
        "robot": {"start": [0, 0], "goal": [10, 0], "radius": 0.5, "speed": 1.0, "dt": 0.5},
        "obstacles": [{"polygon": [[4, -1], [6, -1], [6, 1], [4, 1]]}],
        "moving": [{"id": "p", "radius": 0.5, "start": [8, -5], "velocity": [0, 0.8]},
                   {"id": "t", "radius": 0.4, "track": [[0, 2, 4], [3, 2, 1], [4, 3, 1]]}]})
    return simulate(s, policy="wait")


def test_gif_is_written_with_several_frames(run, tmp_path):
    path = animate(run, str(tmp_path / "run.gif"), fps=10, max_frames=30)
    with Image.open(path) as im:
        assert im.format == "GIF" and im.n_frames > 1


def test_panel_and_single_instant(run, tmp_path):
    path = frames_figure(run, str(tmp_path / "panel.png"), n=4, ncols=2)
    with Image.open(path) as im:
        assert im.size[0] > 400
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    assert draw_run(run, 2.0, ax=ax) is ax
    plt.close(fig)


def test_frames_are_real_time_until_the_cap_then_sped_up():
    times, speedup = frame_times(10.0, fps=10, max_frames=300)
    assert speedup == 1.0 and times[0] == 0 and times[-1] == 10.0 and len(times) == 111
    times, speedup = frame_times(100.0, fps=10, max_frames=300)
    assert len(times) == 300 and speedup > 3


def test_a_failed_plan_has_nothing_to_draw(tmp_path):
    s = bitangent.Scenario.from_dict({
        "workspace": {"min": [0, 0], "max": [10, 10]}, "robot": {"start": [1, 1], "goal": [5, 5]},
        "obstacles": [{"polygon": [[4, 4], [6, 4], [6, 6], [4, 6]]}]})
    with pytest.raises(ValueError, match="no schedule"):
        animate(simulate(s), str(tmp_path / "x.gif"))


def test_a_polygon_mover_is_drawn_inside_the_disc_it_is_checked_as():
    import numpy as np
    from matplotlib.patches import Circle, Polygon

    s = bitangent.Scenario.from_dict({
        "workspace": {"min": [-2, -6], "max": [12, 6]},
        "robot": {"start": [0, 0], "goal": [10, 0], "radius": 0.5, "speed": 1.0, "dt": 0.5},
        "moving": [{"id": "cart", "polygon": [[0, 0], [1.6, 0], [1.6, 0.8], [0, 0.8]],
                    "start": [8, -5], "velocity": [0, 0.5]},
                   {"id": "p", "radius": 0.3, "start": [2, 5], "velocity": [0, -0.5]}]})
    ax = draw_run(simulate(s, policy="delay"), 2.0)  # step 4: the cart's point at (8, -3)
    discs = {round(p.radius, 9): p for p in ax.patches if isinstance(p, Circle)}
    cart = discs[round(float(np.hypot(0.8, 0.4)), 9)]  # the enclosing disc, dashed
    assert cart.center == pytest.approx((8.8, -2.6)) and not cart.fill
    assert cart.get_linestyle() == "--"
    assert discs[0.3].fill  # a disc mover is drawn as its disc
    footprints = [p.get_xy()[:4] for p in ax.patches if isinstance(p, Polygon)
                  and p.get_fill() and np.isclose(p.get_xy()[:, 0].min(), 8)]
    assert len(footprints) == 1
    assert np.allclose(footprints[0], [[8, -3], [9.6, -3], [9.6, -2.2], [8, -2.2]])


def test_the_pictures_headline_names_each_clearance_as_the_json_does(run):
    # it said "min clearance" for the least gap to anything, where the CLI's summary says
    # "min clearance" for the people's: a run near a wall showed two different numbers
    from bitangent.viz.animation import panel_figure

    fig = panel_figure(run, n=2, ncols=2)
    head = fig.get_suptitle()
    js = run.to_json()
    assert f"{js['min_people_clearance']:.2f} to people" in head
    assert f"{js['min_static_clearance']:.2f} to obstacles" in head
    assert js["min_people_clearance"] != pytest.approx(js["min_static_clearance"], abs=5e-3)
