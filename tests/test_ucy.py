"""Reading UCY recordings (a short excerpt of zara01 in tests/data) into track movers."""

from pathlib import Path

import numpy as np
import pytest

import bitangent
from bitangent.scenario import ucy
from bitangent import simulate

DATA = Path(__file__).parent / "data"
OBSMAT, WALLS = DATA / "zara01_excerpt.obsmat.txt", DATA / "zara01.map.xml"


@pytest.fixture(scope="module")
def rows():
    return ucy.read_obsmat(OBSMAT)


def test_obsmat_rows_are_seconds_id_x_y_sorted_by_person_then_time(rows):
    raw = np.loadtxt(OBSMAT)
    assert rows.shape == (len(raw), 4)
    assert rows[0].tolist() == pytest.approx([1 / 25, 1, -2.82926, 18.95935])
    order = np.lexsort((rows[:, 0], rows[:, 1]))
    assert np.array_equal(order, np.arange(len(rows)))
    assert set(rows[:, 1]) == {1, 2, 3, 4, 5}


def test_tracks_are_shifted_to_the_window_and_keep_one_sample_either_side(rows):
    people = ucy.pedestrian_tracks(rows, t0=4.0, t1=8.0, radius=0.3)
    assert {m.id for m in people} == {"ped-1", "ped-2", "ped-3", "ped-4", "ped-5"}
    for m in people:
        assert m.form == "track" and not m.extrapolate and m.radius == 0.3
        assert m.times[0] < 0 <= m.times[1] and m.times[-2] <= 4.0 < m.times[-1]
        assert np.allclose(np.diff(m.times), 0.4)


def test_region_clipping_splits_a_person_who_leaves_and_comes_back():
    t = np.arange(8) * 0.4
    x = np.array([0, 1, 2, 9, 9, 9, 2, 1], float)
    rows = np.column_stack([t, np.full(8, 7.0), x, np.zeros(8)])
    runs = ucy.pedestrian_tracks(rows, 0.0, 10.0, region=(-1, -1, 3, 1))
    assert [m.id for m in runs] == ["ped-7", "ped-7b"]
    assert [len(m.times) for m in runs] == [4, 3]  # one outside sample kept at each edge


def test_zara01_walls_move_the_shop_front_into_zara01s_frame():
    raw, walls = ucy.read_walls(WALLS), ucy.zara01_walls(WALLS)
    assert len(raw) == len(walls) == 7
    assert walls[0] == pytest.approx((6.013, 17.61, 0.013, 17.61))
    assert walls[3] == pytest.approx((1.513, 15.61, 1.513, 5.61))
    assert walls[4:] == raw[4:]


def test_zara01s_map_is_known_by_its_walls_not_its_name_and_a_map_far_from_people_is_said(
        tmp_path):
    # OpenTraj's own layout names it zara01/map.xml: shifted all the same; a map in another
    # scene's frame (zara01's unshifted shop front, 3 m and more from everyone in the
    # excerpt) gets a warning, the shifted one none
    from bitangent.scenario.crowd import read_recording, scene_walls, walls_far_from_people
    renamed = tmp_path / "map.xml"
    renamed.write_text(WALLS.read_text())
    assert scene_walls(renamed) == ucy.zara01_walls(WALLS) != ucy.read_walls(WALLS)
    other = tmp_path / "zara02.map.xml"  # zara01's first 4 segments: zara02's walls
    other.write_text("<Map>" + "".join(f'<Line x1="{a}" y1="{b}" x2="{c}" y2="{d}"/>'
                                       for a, b, c, d in ucy.read_walls(WALLS)[:4]) + "</Map>")
    assert scene_walls(other) == ucy.read_walls(WALLS)[:4]
    recording = read_recording(OBSMAT)
    assert walls_far_from_people(recording, scene_walls(WALLS)) is None
    warning = walls_far_from_people(recording, ucy.read_walls(WALLS))
    assert warning.startswith("4 of the 7 walls lie more than 2 m from everyone") \
        and "zara01_excerpt.obsmat.txt" in warning
    assert walls_far_from_people(recording, []) is None


def test_scenario_from_the_excerpt_loads_and_simulates(rows):
    robot = {"start": [-6.0, 12.0], "goal": [0.9, 10.0], "radius": 0.3, "speed": 0.5, "dt": 0.4}
    doc = ucy.scenario_dict(rows, ucy.zara01_walls(WALLS), 0.0, 10.0, (-7.5, 4.8, 6.5, 20.8),
                            robot, "excerpt")
    assert "Lerner" in doc["description"]
    scenario = bitangent.Scenario.from_dict(doc)
    assert len(scenario.obstacles) == 7 and len(scenario.moving) == 5
    result = simulate(scenario, policy="wait")
    assert result.status == "arrived" and not result.collided


def test_bad_files_are_scenario_errors(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("1 2 3\n")
    with pytest.raises(bitangent.ScenarioError, match="8 finite columns"):
        ucy.read_obsmat(bad)
    with pytest.raises(bitangent.ScenarioError, match="cannot read"):
        ucy.read_walls(tmp_path / "missing.xml")
