"""bitangent.testing: the collision oracle on paths whose verdict is known, the rule that keeps
it independent of what it judges, and the seeded scene generators."""

from __future__ import annotations

import ast
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

import bitangent.testing
from bitangent.errors import MissingExtraError
from bitangent.testing import (RELATIVE_TOL, assert_collision_free, benchmark_scene,
                               brute_force_length, obstacle_polygons, path_violations,
                               random_disjoint_scene, random_mixed_scene, rect)
from bitangent.testing.scenes import GAP

PACKAGE = pathlib.Path(bitangent.testing.__file__).parent


def violations(path, scenario, radius=0.0):
    ws = scenario.workspace
    return path_violations(path, (*ws.min, *ws.max), obstacle_polygons(scenario), radius)


# -- what it flags -------------------------------------------------------------------------

def test_flags_a_path_through_an_obstacle(square_scene):
    assert violations([(0, 0), (10, 0)], square_scene) == ["path enters obstacle 0"]


def test_names_the_obstacle_entered(touching_scene):
    assert violations([(11, -5), (11, 5)], touching_scene) == ["path enters obstacle 3"]


def test_flags_a_path_into_the_rim_of_a_ring_but_not_one_inside_its_hole(holes_scene):
    assert violations([(6, 0), (12, 0)], holes_scene) == ["path enters obstacle 0"]
    assert violations([(6, 0), (8, 0)], holes_scene) == []
    assert violations([(5, -2), (9, -2), (9, 2)], holes_scene) == []  # along the hole's edge
    assert violations([(6, 0), (8, 0)], holes_scene, radius=0.5) == []
    assert violations([(6, 0), (8, 0)], holes_scene, radius=1.5) == [
        "path comes within 1 of obstacle 0 (radius 1.5)"]


def test_flags_a_path_leaving_the_box(square_scene):
    assert violations([(0, 0), (0, 6)], square_scene) == ["path leaves the box by 1 at vertex 1"]
    assert violations([(0, 0), (0, 4.5)], square_scene, radius=1) == [
        "path leaves the box shrunk by 1 by 0.5 at vertex 1"]


def test_flags_a_path_closer_than_the_radius(square_scene):
    assert violations([(0, 1.4), (10, 1.4)], square_scene, radius=0.5) == [
        "path comes within 0.4 of obstacle 0 (radius 0.5)"]


def test_obstacles_that_touch_count_as_their_union(touching_scene):
    # the two squares share the edge y = 0 for 4 <= x <= 6: along it is inside
    assert violations([(0, 0), (9, 0)], touching_scene) == [
        "path enters the union of touching obstacles (along an edge they share)"]


def test_refuses_what_is_not_a_path(square_scene):
    assert violations([], square_scene) == ["empty path"]
    assert violations([(0, 0), (math.nan, 1)], square_scene) == [
        "path has a non-finite coordinate"]
    with pytest.raises(ValueError, match=r"\(x, y\) points, got shape \(1, 3\)"):
        violations([(0, 0, 0)], square_scene)


# -- what it accepts -----------------------------------------------------------------------

@pytest.mark.parametrize("path, radius", [
    ([(0, 0), (4, 1), (6, 1), (10, 0)], 0.0),       # along an edge, round two vertices
    ([(3, 0), (4, 1), (5, 2)], 0.0),                 # through a vertex only
    ([(0, 0), (0, 5), (10, 5)], 0.0),                # along the wall
    ([(0, 1.5), (10, 1.5)], 0.5),                    # exactly the radius from the square
    ([(0, 0), (0, 4), (10, 4)], 1.0),                # a disc touching the wall
    ([(1, 1)], 0.0),                                 # a point is judged as a point
])
def test_accepts_a_path_that_only_touches(square_scene, path, radius):
    assert violations(path, square_scene, radius) == []


# -- the tolerance model -------------------------------------------------------------------

def _cases(tol):
    """(path, radius, accepted) on the square scene, half a tolerance and two apart."""
    return [
        ([(0, 1 - tol / 2), (10, 1 - tol / 2)], 0.0, True),   # grazes the square's top edge
        ([(0, 1 - 2 * tol), (10, 1 - 2 * tol)], 0.0, False),
        ([(0, 0), (0, 5 + tol / 2)], 0.0, True),              # grazes the wall
        ([(0, 0), (0, 5 + 2 * tol)], 0.0, False),
        ([(0, 1.5 - tol / 2), (10, 1.5 - tol / 2)], 0.5, True),
        ([(0, 1.5 - 2 * tol), (10, 1.5 - 2 * tol)], 0.5, False),
        ([(0, 0), (4, 1), (6, 1), (10, 0)], 0.0, True),
        ([(0, 0), (10, 0)], 0.0, False),
        ([(5, -2), (5, 1), (5, 2)], 0.0, False),               # a vertex inside
    ]


# Float64 carries about 16 digits: at 4.2e6 a coordinate's spacing is ~1e-9, far below the
# tolerance of this 22-wide scene (2e-6), so the oracle can and must give the same verdicts.
@pytest.mark.parametrize("shift, scale", [((0, 0), 1.0), ((5e5, 4.2e6), 1.0), ((0, 0), 1e3),
                                          ((-3e4, 7e3), 1e-2)])
def test_verdicts_do_not_depend_on_the_origin_or_the_unit(square_scene, shift, scale):
    tol = RELATIVE_TOL * square_scene.workspace.diagonal

    def moved(points):
        return [(x * scale + shift[0], y * scale + shift[1]) for x, y in points]

    box = (*moved([(-5, -5)])[0], *moved([(15, 5)])[0])  # square_scene's, without a Scenario
    square = moved(rect(4, -1, 6, 1))
    for path, radius, accepted in _cases(tol):
        problems = path_violations(moved(path), box, [square], radius * scale)
        assert (not problems) == accepted, (path, radius, problems)


# -- assert_collision_free -----------------------------------------------------------------

def test_assert_collision_free_uses_the_robots_radius_and_names_the_problem(square_scene):
    wide = square_scene.with_robot(radius=0.5)
    path = [(0, 1.4), (10, 1.4)]
    with pytest.raises(AssertionError, match=r"within 0\.4 of obstacle 0"):
        assert_collision_free(path, wide)
    assert_collision_free(path, wide, radius=0.0)
    with pytest.raises(AssertionError, match="path too short"):
        assert_collision_free([(0, 0)], square_scene)


# -- the rule: the oracle shares no code with what it judges -------------------------------

ALLOWED_BITANGENT = ("bitangent.scenario", "bitangent.errors", "bitangent.testing")
CORE_THIRD_PARTY = {"numpy", "shapely", "yaml", "jsonschema"}  # bitangent's core dependencies


def _imports(path: pathlib.Path):
    """(absolute module name, imported at module level?) for every import in the file."""
    package = ["bitangent", "testing"]  # what a relative import in the package starts from
    tree = ast.parse(path.read_text())
    top = {id(node) for node in tree.body}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from ((alias.name, id(node) in top) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) + 1 - node.level] if node.level else []
            if node.module:
                yield ".".join([*base, node.module]), id(node) in top
            else:  # from .. import scenario: the names are modules
                yield from ((".".join([*base, a.name]), id(node) in top) for a in node.names)


def test_the_guard_resolves_relative_imports():
    found = dict(_imports(PACKAGE / "scenes.py"))
    assert found["bitangent.scenario"] and found["bitangent.testing.collision"]


@pytest.mark.parametrize("path", sorted(PACKAGE.glob("*.py")), ids=lambda p: p.name)
def test_testing_imports_nothing_it_judges(path):
    for name, at_top in _imports(path):
        root = name.split(".")[0]
        if root == "bitangent":
            assert any(name == m or name.startswith(m + ".") for m in ALLOWED_BITANGENT), \
                f"{path.name} imports {name}"
        elif root not in sys.stdlib_module_names and root != "__future__":
            assert root in CORE_THIRD_PARTY or not at_top, \
                f"{path.name} imports {name} at module level; import it where it is used"


def test_brute_force_length_names_the_dev_extra_without_networkx(monkeypatch):
    monkeypatch.setitem(sys.modules, "networkx", None)  # import networkx now fails
    with pytest.raises(MissingExtraError, match=r"pip install 'bitangent\[dev\]'"):
        brute_force_length(Polygon(rect(0, 0, 1, 1)), (0, 0), (1, 1), 1.0)


def test_importing_testing_pulls_in_no_dev_dependency():
    code = ("import sys, bitangent.testing\n"
            "print(sorted({'networkx', 'pytest', 'hypothesis'} & set(sys.modules)))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60, check=True)
    assert out.stdout.strip() == "[]"


# -- the generators ------------------------------------------------------------------------

def test_benchmark_scene_is_a_pure_function_of_its_seed():
    box, polygons, start, goal = benchmark_scene(16, 0)
    assert box == (0.0, 0.0, 24.0, 24.0) and start == (1.5, 12.0) and goal == (22.5, 12.0)
    assert sum(map(len, polygons)) == 89  # the scene of docs/performance.md's N = 16 row
    again = benchmark_scene(16, np.random.default_rng(0))
    assert all(np.array_equal(a, b) for a, b in zip(polygons, again[1], strict=True))


def test_benchmark_scene_polygons_are_disjoint_ccw_and_clear_of_the_ends():
    box, polygons, start, goal = benchmark_scene(64, 3)
    shapes = [Polygon(p) for p in polygons]
    assert len(shapes) == 64
    assert all(s.is_valid and s.exterior.is_ccw and len(p) in (5, 6)
               for s, p in zip(shapes, polygons))
    gaps = shapely.distance(np.array(shapes)[:, None], np.array(shapes)[None, :])
    assert (gaps[~np.eye(64, dtype=bool)] >= GAP).all()
    assert path_violations([start], box, shapes) == path_violations([goal], box, shapes) == []
    with pytest.raises(ValueError, match="got -1"):
        benchmark_scene(-1, 0)


def test_random_disjoint_scene_keeps_its_obstacles_apart():
    rng = np.random.default_rng(3)
    for _ in range(20):
        scene = random_disjoint_scene(rng, 4, radius=0.2)
        shapes = obstacle_polygons(scene)
        assert all(a.distance(b) > 0.05 for i, a in enumerate(shapes) for b in shapes[i + 1:])


def test_random_mixed_scene_puts_start_and_goal_in_free_space():
    rng = np.random.default_rng(4)
    for _ in range(20):
        scene = random_mixed_scene(rng, radius=0.3)
        for end in (scene.robot.start, scene.robot.goal):
            assert violations([end], scene, radius=0.3) == []
