"""The sweep: a grid of scene values (config `grid`), `seeds` seeds per grid point, each seed
drawing from the same streams at every point; its summary per point; the progress bar on a
terminal only."""

from __future__ import annotations

import io
import sys

import pytest

from bitangent.errors import ConfigError
from bitangent.study import ExperimentConfig, run_experiment, scene_for
from bitangent.study.scenes import SceneConfig, study_scene
from bitangent.study.stats import summarise

GRID = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2,), planners=("pst", "vct"),
                        policies=("delay",), figures=False, bootstrap=100,
                        grid={"speed_factor": [[0.5, 1.0], [1.0, 2.0]]})


def test_each_grid_point_has_its_seeds_and_shares_their_draws():
    assert GRID.scene_indices == 4
    assert [p["speed_factor"] for p in GRID.grid_points] == [[0.5, 1.0], [1.0, 2.0]]
    slow, fast = scene_for(1, GRID), scene_for(3, GRID)  # seed 1 of points 0 and 1
    assert slow == study_scene(GRID.base_seed, 1, SceneConfig(speed_factor=(0.5, 1.0)))
    assert fast == study_scene(GRID.base_seed, 1, SceneConfig(speed_factor=(1.0, 2.0)))
    assert slow.polygons == fast.polygons and slow.people != fast.people


def test_rows_and_summary_per_grid_point():
    rows = run_experiment(GRID, jobs=1, progress=False)
    assert sorted({(r["seed"], r["grid_point"]) for r in rows}) == [(0, 0), (1, 0), (2, 1),
                                                                      (3, 1)]
    grid = summarise(rows, GRID)["grid"]
    assert [(g["index"], g["n_static"], g["scenes"]) for g in grid] == [(0, 2, 2), (1, 2, 2)]
    # the static scenes are the same at both points, so are the paths: speed moves people only
    assert grid[0]["vct_minus_pst"]["mean_diff"] == grid[1]["vct_minus_pst"]["mean_diff"]


@pytest.mark.parametrize("grid, words", [
    ({"robot_size": [1.0]}, "grid: unknown scene key 'robot_size'"),
    ({"robot_radius": []}, "grid.robot_radius: expected a non-empty list"),
    ({"robot_radius": [5.0, -1.0]}, "{'robot_radius': -1.0}"),
    ({"max_static": [2]}, "grid needs up to 4 obstacles"),
    ([1], "grid: expected a mapping"),
])
def test_a_bad_grid_is_refused_by_name(grid, words):
    with pytest.raises(ConfigError) as e:
        ExperimentConfig(n_static=(2, 4), grid=grid)
    assert words in str(e.value)


class _Terminal(io.StringIO):
    def isatty(self):
        return True


@pytest.mark.parametrize("terminal, progress, shown", [
    (True, True, True), (False, True, False), (True, False, False)])
def test_the_progress_bar_shows_on_a_terminal_unless_quiet(monkeypatch, terminal, progress,
                                                           shown):
    err = _Terminal() if terminal else io.StringIO()
    monkeypatch.setattr(sys, "stderr", err)
    cfg = ExperimentConfig(seeds=2, n_static=(2,), n_dynamic=(2,), planners=("pst",),
                           policies=("delay",))
    run_experiment(cfg, jobs=1, progress=progress, skip={0})
    text = err.getvalue()
    assert ("study" in text and "2/2" in text) is shown, text  # the resumed seed counted
    assert bool(text) is shown
