"""The answer does not depend on where the origin is or what the unit is.

Generated scenes (`bitangent.testing`) at offsets up to 1e7 and scales from 1e-6 to 1e4:

* the exact planner's length is the same wherever the scene is, and scales with it;
* every path of every planner passes the independent oracle;
* PST and VCT never beat the exact planner;
* a scene and its mirror image give the same exact length.

"The same" is within 1e-9 of the scene's size, plus what the coordinates themselves can
hold: a waypoint at 1e7 is a float 2e-9 apart from the next, whatever the planner computed
(`testing.resolution`). `testing.moved` builds the two copies compared so that they are the
same geometry to the last bit. The random-mixed scenes are full of exact contacts (shared
edges, corridors exactly 2r wide), which a scale that rounds would perturb into other
problems; they are scaled by powers of two, the disjoint ones by any factor.

A small run here; `pytest -m fuzz` runs the same checks on thousands of cases
(docs/robustness.md has its figures).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import event, given, reject, seed, settings
from hypothesis import strategies as st

import bitangent
from bitangent import ScenarioError, Status
from bitangent.testing import (RELATIVE_TOL, mirrored, moved, obstacle_polygons,
                               path_violations, random_disjoint_scene, random_mixed_scene,
                               resolution)

REL = 1e-9
RADII = (0.0, 0.1, 0.25, 0.3, 0.5, 0.75, 1.0)
CI = settings(max_examples=12)
FUZZ = settings.get_profile("bitangent-fuzz")
FUZZ_SEED = 20261225  # the fuzz run's cases (docs/robustness.md): the same on every run


# an offset on each axis: none, any up to 1e7, or of any magnitude from 1e-3 to 1e7
COORDINATES = st.one_of(st.just(0.0), st.floats(-1e7, 1e7),
                        st.builds(lambda e, sign: sign * 10.0 ** e, st.floats(-3.0, 7.0),
                                  st.sampled_from((-1.0, 1.0))))


@st.composite
def cases(draw):
    """(scene, scale, offset): a seeded test scene and where to put it."""
    rng = np.random.default_rng(draw(st.integers(0, 2 ** 32 - 1)))
    radius = draw(st.sampled_from(RADII))
    exponent = draw(st.sampled_from(range(-6, 4))) + draw(st.floats(0.0, 1.0))  # any decade
    offset = (draw(COORDINATES), draw(COORDINATES))
    if draw(st.booleans()):
        scene = random_mixed_scene(rng, radius=radius)
        scale = 2.0 ** round(exponent * 3.3219)  # the power of two nearest 10 ** exponent
    else:
        scene = random_disjoint_scene(rng, int(rng.integers(1, 7)), radius=radius)
        scale = 10.0 ** exponent
    # what the cases covered, in `--hypothesis-show-statistics`
    far = max(map(abs, offset))
    event(f"scale 1e{math.floor(math.log10(scale)):+d}")
    event("offset 0" if far == 0 else "offset below 1" if far < 1 else
          f"offset 1e{math.floor(math.log10(far))}")
    event(f"radius {'0' if radius == 0 else '> 0'}")
    return scene, scale, offset


def _moved(scene, scale, offset):
    try:
        return moved(scene, scale, offset)
    except ScenarioError:  # the grid the offset allows merged two points of a polygon
        reject()


def _slack(scene, path) -> float:
    """How far two lengths of this scene may differ: 1e-9 of its size, and a few floats at
    its coordinates per waypoint."""
    return REL * scene.workspace.diagonal + 4 * (len(path) + 1) * resolution(scene)


def _assert_safe(path, scene) -> None:
    """The oracle's verdict, to its tolerance or to a few floats at the scene's coordinates,
    whichever is coarser (a waypoint cannot be written down more precisely)."""
    ws = scene.workspace
    tol = max(RELATIVE_TOL * ws.diagonal, 4 * resolution(scene))
    problems = path_violations(path, (*ws.min, *ws.max), obstacle_polygons(scene),
                               scene.robot.radius, tol)
    assert not problems, (problems, path)


def _exact(scene):
    return bitangent.plan(scene, "visibility")


def _same_length(a, b, scene) -> None:
    assert a.status == b.status, (a.status, b.status)
    if a.path:
        assert abs(a.length - b.length) <= _slack(scene, a.path), (a.length, b.length)


def check_translation(scene, scale, offset) -> None:
    near, far = _moved(scene, scale, offset)
    _same_length(_exact(near), _exact(far), far)


def check_scaling(scene, scale, offset) -> None:
    unit, _ = _moved(scene, 1.0, (0.0, 0.0))
    scaled, _ = _moved(scene, scale, (0.0, 0.0))
    a, b = _exact(unit), _exact(scaled)
    assert a.status == b.status, (a.status, b.status)
    if a.path:
        assert abs(b.length / scale - a.length) <= _slack(unit, a.path), (a.length, b.length)


def check_paths(scene, scale, offset) -> None:
    _, far = _moved(scene, scale, offset)
    exact = _exact(far)
    assert exact.status in Status
    event(f"exact planner: {exact.status.value}")
    for name in ("pst", "vct", "visibility"):
        result = exact if name == "visibility" else bitangent.plan(far, name)
        if result.path:
            event(f"{name}: a path, checked")
            _assert_safe(result.path, far)
            assert result.length >= exact.length - _slack(far, result.path), (
                name, result.length, exact.length)


def check_mirror(scene, scale, offset) -> None:
    _, far = _moved(scene, scale, offset)
    _same_length(_exact(far), _exact(mirrored(far)), far)


CHECKS = (check_translation, check_scaling, check_paths, check_mirror)


@CI
@given(cases())
def test_exact_length_is_the_same_wherever_the_scene_is(case):
    check_translation(*case)


@CI
@given(cases())
def test_exact_length_scales_with_the_scene(case):
    check_scaling(*case)


@CI
@given(cases())
def test_every_path_is_safe_and_no_heuristic_beats_the_exact_planner(case):
    check_paths(*case)


@CI
@given(cases())
def test_a_scene_and_its_mirror_image_give_the_same_exact_length(case):
    check_mirror(*case)


@pytest.mark.fuzz
@FUZZ
@seed(FUZZ_SEED)
@given(cases())
def test_fuzz_every_scale_property(case):
    for check in CHECKS:
        check(*case)


def test_the_fuzz_run_starts_as_documented_as_a_subprocess():
    # `pytest -m fuzz` as docs/robustness.md gives it, on 3 cases: it once failed before its
    # first case (its profile's derandomize clashed with the per-run seed of conftest.py)
    root = Path(__file__).resolve().parent.parent
    run = subprocess.run(
        [sys.executable, "-m", "pytest", "-m", "fuzz", "-p", "no:cacheprovider",
         "tests/test_scale_invariance.py"], cwd=root, capture_output=True, text=True,
        timeout=300, env={**os.environ, "BITANGENT_FUZZ_EXAMPLES": "3"})
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    assert "1 passed" in run.stdout
