"""The flat public surface, guarded: adding or removing a name must be a deliberate change."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

import bitangent

PUBLIC = {
    "load", "loads", "plan", "simulate", "execute", "SimulationResult", "POLICIES",
    "Scenario", "Workspace", "Robot", "Obstacle", "MovingObstacle",
    "PlanResult", "Status", "PLANNERS", "get_planner",
    "from_occupancy", "load_map", "OccupancyMap",
    "BitangentError", "ScenarioError", "PlannerError", "MotionError", "GeometryError",
    "ConfigError", "OutputError", "MissingExtraError",
}


def test_all_is_exactly_the_guarded_set():
    assert len(bitangent.__all__) == len(set(bitangent.__all__)), "duplicates in __all__"
    assert set(bitangent.__all__) == PUBLIC


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_every_public_name_is_importable(name):
    namespace: dict = {}
    exec(f"from bitangent import {name}", namespace)
    assert namespace[name] is getattr(bitangent, name)


@pytest.mark.parametrize("name", ["ScenarioError", "PlannerError", "MotionError",
                                  "GeometryError", "ConfigError", "OutputError"])
def test_exception_tree(name):
    error = getattr(bitangent, name)
    assert issubclass(error, bitangent.BitangentError) and issubclass(error, ValueError)


def test_a_missing_extra_is_an_import_error_naming_the_extra():
    assert issubclass(bitangent.MissingExtraError, ImportError)
    with pytest.raises(bitangent.MissingExtraError, match=r"pip install 'bitangent\[plot\]'"):
        from bitangent.errors import require
        require("no_such_module_for_bitangent", "plot", "drawing")


def test_planner_registry_and_statuses():
    assert set(bitangent.PLANNERS) == {"pst", "vct", "visibility"}
    assert {s.value for s in bitangent.Status} >= {
        "solved", "no_path", "invalid_start", "invalid_goal", "budget_exhausted"}
    assert str(bitangent.Status.SOLVED) == "solved"


def test_version_is_a_string():
    assert isinstance(bitangent.__version__, str)


def _fresh(code: str) -> str:
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60, check=True)
    return out.stdout.strip()


def test_import_does_not_pull_in_matplotlib():
    assert _fresh("import bitangent, sys; print('matplotlib' in sys.modules)") == "False"


def test_planning_does_not_pull_in_matplotlib():
    code = ("import bitangent, sys\n"
            "s = bitangent.Scenario.from_dict({'workspace': {'min': [0, 0], 'max': [10, 10]},"
            " 'robot': {'start': [1, 5], 'goal': [9, 5]},"
            " 'obstacles': [{'polygon': [[4, 4], [6, 4], [6, 6], [4, 6]]}]})\n"
            "for p in ('pst', 'vct', 'visibility'): bitangent.plan(s, p)\n"
            "bitangent.simulate(s, 'pst', 'wait')\n"
            "print(sorted({m.split('.')[0] for m in sys.modules} & OPTIONAL))")
    assert _fresh("OPTIONAL = {'matplotlib', 'PIL', 'scipy', 'tqdm'}\n" + code) == "[]"


@pytest.mark.parametrize("given, hint", [
    ({"robot": {}}, "got dict; make one with Scenario.from_dict(d)"),
    ("s.json", "got str; make one with bitangent.load(path)"),
    (((0, 0, 10, 10), [], (1, 5), (9, 5)), "got tuple; make one with Scenario.from_dict"),
])
def test_what_is_not_a_scenario_is_refused_by_name_not_an_attribute_error(given, hint):
    # bitangent.testing.benchmark_scene returns a tuple; a dict or a path is a near miss
    from bitangent.run import execute_online
    plan = bitangent.plan(bitangent.loads('{"workspace": {"min": [0, 0], "max": [3, 3]}, '
                                          '"robot": {"start": [1, 1], "goal": [2, 2]}}'))
    for call in (lambda: bitangent.plan(given, "visibility"), lambda: bitangent.simulate(given),
                 lambda: bitangent.execute(given, plan), lambda: execute_online(given),
                 lambda: bitangent.get_planner("vct").prepare(given)):
        with pytest.raises(bitangent.ScenarioError, match=re.escape("expected a Scenario, " + hint)):
            call()


def test_readmes_option_table_lists_every_planner_option_with_its_values():
    # the table is what a user reads; the planners' option_specs are what they accept: a
    # value or an option missing from the table went unnoticed (paper_printed, arcs, ...)
    from pathlib import Path
    readme = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")
    table = {m.group(1): m.group(0) for m in re.finditer(r"^\| `(\w+)` \|.*$", readme, re.M)}
    for name in sorted(bitangent.PLANNERS):
        for option in bitangent.get_planner(name).option_specs:
            row = table.get(option.name)
            assert row is not None, f"README's option table lacks {option.name}"
            planners = row.split("|")[2]
            assert name in planners or "all" in planners, (option.name, name)
            for value in option.choices:
                assert f"`{value}`" in row, (option.name, value)


@pytest.mark.parametrize("planner", sorted(bitangent.PLANNERS))
def test_a_start_on_the_goal_is_the_same_path_from_every_planner(planner):
    # PST and VCT gave one point and an int length 0; the exact planner two points and 0.0
    for x in (3.0, 5e5 + 3):
        s = bitangent.Scenario.from_dict({"workspace": {"min": [x - 3, 0], "max": [x + 7, 10]},
                                          "robot": {"start": [x, 3], "goal": [x, 3]}})
        result = bitangent.plan(s, planner)
        assert result.path == ((x, 3.0), (x, 3.0)) and result.status.value == "solved"
        assert isinstance(result.length, float) and result.length == 0.0
        assert bitangent.simulate(s, planner).status == "arrived"
