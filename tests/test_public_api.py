"""The flat public surface, guarded: adding or removing a name must be a deliberate change."""

from __future__ import annotations

import subprocess
import sys

import pytest

import bitangent

PUBLIC = {
    "load", "loads", "plan", "simulate", "SimulationResult",
    "Scenario", "Workspace", "Robot", "Obstacle", "MovingObstacle",
    "PlanResult", "Status", "PLANNERS", "get_planner",
    "BitangentError", "ScenarioError", "PlannerError",
}


def test_all_is_exactly_the_guarded_set():
    assert len(bitangent.__all__) == len(set(bitangent.__all__)), "duplicates in __all__"
    assert set(bitangent.__all__) == PUBLIC


@pytest.mark.parametrize("name", sorted(PUBLIC))
def test_every_public_name_is_importable(name):
    namespace: dict = {}
    exec(f"from bitangent import {name}", namespace)
    assert namespace[name] is getattr(bitangent, name)


def test_exception_tree():
    assert issubclass(bitangent.ScenarioError, bitangent.BitangentError)
    assert issubclass(bitangent.PlannerError, bitangent.BitangentError)
    assert issubclass(bitangent.ScenarioError, ValueError)
    assert issubclass(bitangent.PlannerError, ValueError)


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
            "print('matplotlib' in sys.modules)")
    assert _fresh(code) == "False"
