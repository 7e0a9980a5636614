"""Mutated scenario documents: each is refused with a BitangentError or planned and simulated
with an honest status; nothing else may escape (no traceback for a user)."""

import copy
import json
import pathlib
import random

import bitangent

BASE = json.loads((pathlib.Path(__file__).parents[1] / "examples" / "crate.json").read_text())
BASE["moving"] = [
    {"id": "p", "radius": 0.3, "start": [50, 10], "velocity": [0, 0.5]},
    {"id": "q", "radius": 0.3, "track": [[0, 1, 1], [1, 2, 2], [2, 3, 3]]},
    {"id": "r", "polygon": [[0, 0], [1, 0], [0, 1]], "observed": [[5, 5], [5.1, 5.2]]},
]
ODD_VALUES = [1e-300, 1e-12, 1e11, 1e308, -1e308, None, True, "x", -1, 0, 3.5, float("nan"),
              float("inf"), [], [1], [1, 2, 3], {}, [[1, 2]], [["a", "b"]],
              [[0, 0], [0, 0], [0, 0]], [[1, 1], [2, 2], [3, 3]]]


def _paths(node, prefix=()):
    yield prefix
    children = node.items() if isinstance(node, dict) else (
        enumerate(node) if isinstance(node, list) else ())
    for key, value in children:
        yield from _paths(value, prefix + (key,))


def _mutated(rng, paths):
    doc = copy.deepcopy(BASE)
    for _ in range(rng.randint(1, 3)):
        path = rng.choice(paths[1:])
        try:
            parent = doc
            for key in path[:-1]:
                parent = parent[key]
            if rng.random() < 0.2 and isinstance(parent, dict):
                parent.pop(path[-1], None)
            else:
                parent[path[-1]] = copy.deepcopy(rng.choice(ODD_VALUES))
        except (KeyError, IndexError, TypeError):
            pass  # an earlier mutation removed this place
    return doc


def test_mutated_documents_are_refused_or_planned_honestly():
    rng, paths = random.Random(2021), list(_paths(BASE))
    planned = 0
    for _ in range(1500):
        doc = _mutated(rng, paths)
        try:
            scenario = bitangent.Scenario.from_dict(doc)
        except bitangent.ScenarioError as e:
            assert str(e)
            continue
        for name in ("pst", "visibility"):
            result = bitangent.plan(scenario, planner=name)
            assert result.status in bitangent.Status
        if scenario.moving:
            bitangent.simulate(scenario, planner="pst", policy="delay")
        planned += 1
    assert planned > 40
