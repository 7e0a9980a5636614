"""No heuristic beats the exact planner, over many scenes and radii; and the two scenes where
PST once did, through a corridor exactly 2r wide that the exact planner's free space dropped.

Touching is allowed, so such a corridor is open for every planner (docs/robustness.md). A few
hundred scenes here; `pytest -m slow` runs thousands.
"""

from __future__ import annotations

import json
import pathlib

import numpy as np
import pytest

import bitangent
from bitangent import Scenario, Status
from bitangent.testing import assert_collision_free, random_disjoint_scene, random_mixed_scene

DATA = pathlib.Path(__file__).parent / "data"
REL = 1e-9
# many radii, among them those that make integer-grid gaps exactly 2r wide (0.5, 1.0)
RADII = (0.0, 0.05, 0.1, 0.2, 0.25, 0.3, 0.35, 0.4, 0.5, 0.6, 0.75, 1.0)


def _check(scene) -> None:
    """Every path is safe by the oracle; no heuristic is shorter than the exact path."""
    exact = bitangent.plan(scene, "visibility")
    slack = REL * scene.workspace.diagonal
    for name in ("pst", "vct"):
        r = bitangent.plan(scene, name)
        if r.path:
            assert_collision_free(r.path, scene)
            assert r.length >= exact.length - slack, (name, r.length, exact.length,
                                                      scene.to_dict())
    if exact.path:
        assert_collision_free(exact.path, scene)


@pytest.mark.parametrize("scene_id, pst_length", [(43, 25.367426628824184),
                                                  (208, 16.355943179689532)])
def test_the_exact_planner_keeps_a_corridor_exactly_2r_wide(scene_id, pst_length):
    scene = Scenario.from_dict(json.loads((DATA / f"corridor_2r_{scene_id}.json").read_text()))
    exact = bitangent.plan(scene, "visibility")
    pst = bitangent.plan(scene, "pst")
    assert exact.status == pst.status == Status.SOLVED
    assert pst.length == pytest.approx(pst_length, rel=1e-12)  # the corridor, at y = 9.5
    assert any(abs(y - 9.5) <= 1e-9 for _, y in pst.path)
    # the exact planner takes it too (it used to go round, 25.735 and 16.793)
    assert exact.length <= pst.length
    assert exact.length == pytest.approx(pst.length, rel=1e-9)
    _check(scene)


@pytest.mark.parametrize("radius", RADII[::3])
def test_on_the_mitre_hull_the_exact_planner_bounds_pst_and_the_cut_one_vct(radius):
    """Each heuristic is bounded by the exact planner on a model inside its own: PST on
    model=hull by the exact planner on model=hull, VCT by the one on hull_cut."""
    rng = np.random.default_rng(21_000 + int(radius * 100))
    for _ in range(10):
        scene = random_mixed_scene(rng, radius=radius)
        slack = REL * scene.workspace.diagonal
        pst = bitangent.plan(scene, "pst", model="hull")
        for result, model in ((pst, "hull"), (bitangent.plan(scene, "vct"), "hull_cut")):
            if result.path:
                assert result.length >= bitangent.plan(scene, "visibility",
                                                       model=model).length - slack


def test_on_the_mitre_hull_vct_can_beat_that_exact_planner():
    """The study's seed 3 (docs/study/hull): the mitre spikes close a way past an obstacle's
    corner that VCT's 64-gon leaves open, so "no heuristic beats the exact planner" holds
    under model=hull for PST only."""
    from bitangent.study import ExperimentConfig, scene_for

    scene = scene_for(3, ExperimentConfig(seeds=4)).scenario(2, 0)
    vct, exact = bitangent.plan(scene, "vct"), bitangent.plan(scene, "visibility", model="hull")
    assert vct.length < exact.length - REL * scene.workspace.diagonal
    assert_collision_free(vct.path, scene)
    assert bitangent.plan(scene, "pst", model="hull").length >= exact.length


@pytest.mark.parametrize("radius", RADII)
def test_no_heuristic_beats_the_exact_planner(radius):
    rng = np.random.default_rng(20_000 + int(radius * 100))
    for _ in range(20):
        _check(random_mixed_scene(rng, radius=radius))


@pytest.mark.slow
@pytest.mark.parametrize("radius", RADII)
def test_no_heuristic_beats_the_exact_planner_on_thousands_of_scenes(radius):
    rng = np.random.default_rng(30_000 + int(radius * 100))
    for k in range(300):
        scene = (random_mixed_scene(rng, radius=radius) if k % 3 else
                 random_disjoint_scene(rng, int(rng.integers(1, 9)), radius=radius))
        _check(scene)
