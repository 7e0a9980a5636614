"""The viewer's JSON API, apart from HTTP: each call takes the request's parsed body and
returns the reply's body, or raises a BitangentError whose message the page shows.

Requests carry the scenario as the page holds it (the document the CLI reads), so the server
keeps no state but a cache of prepared maps: dragging the start or the goal re-queries the
map prepared for the same obstacles, as `PreparedMap` is meant to be used.
"""

from __future__ import annotations

import json
import math
import threading
import time
from collections import OrderedDict

from ..errors import BitangentError
from ..planners import DEFAULT_PLANNER, PLANNERS, PlanResult, PreparedMap, get_planner
from ..run import POLICIES, execute_online, simulate
from ..scenario import Scenario, loads
from .replay import replay
from .shapes import scene_shapes

__all__ = ["plan", "simulate_run", "load_text", "scene", "scene_of", "error_line", "Prepared"]


def error_line(message: str) -> str:
    """The message as the CLI prints it on stderr."""
    return f"bitangent: error: {' '.join(str(message).split())}"


def _field(body: dict, key: str, kind: type, default=None):
    value = body.get(key, default)
    if not isinstance(value, kind):
        raise BitangentError(f"request field {key!r}: expected {kind.__name__}, got "
                             f"{type(value).__name__}")
    return value


def _scenario(body: dict) -> Scenario:
    return Scenario.from_dict(_field(body, "scenario", dict), "scenario")


def _point(body: dict, key: str, default) -> tuple[float, float]:
    value = body.get(key, default)
    ok = (isinstance(value, list | tuple) and len(value) == 2
          and all(isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v)
                  for v in value))
    if not ok:
        raise BitangentError(f"request field {key!r}: expected [x, y] of finite numbers, "
                             f"got {value!r}")
    return float(value[0]), float(value[1])


def _planners(body: dict) -> list[str]:
    names = _field(body, "planners", list, [DEFAULT_PLANNER])
    unknown = [n for n in names if n not in PLANNERS]
    if unknown or not names:
        raise BitangentError(f"request field 'planners': unknown {unknown or 'none given'}; "
                             f"choose from {', '.join(sorted(PLANNERS))}")
    return names


class Prepared:
    """A few prepared maps, most recently used kept; one lock each, as a map's caches are
    not made for two queries at once."""

    def __init__(self, size: int = 16):
        self.size, self._maps, self._lock = size, OrderedDict(), threading.Lock()

    def get(self, name: str, options: dict, scenario: Scenario) -> tuple[PreparedMap, object,
                                                                         bool]:
        """(map, its lock, whether it was prepared just now)."""
        static = {k: v for k, v in scenario.to_dict().items() if k != "moving"}
        static["robot"] = {k: v for k, v in static["robot"].items() if k not in ("start", "goal")}
        key = json.dumps([name, options, static], sort_keys=True)
        with self._lock:
            if key in self._maps:
                self._maps.move_to_end(key)
                return (*self._maps[key], False)
        planner = get_planner(name, **options)  # checks the options before any work
        entry = (planner.prepare(scenario), threading.Lock())
        with self._lock:
            self._maps[key] = entry
            while len(self._maps) > self.size:
                self._maps.popitem(last=False)
        return (*entry, True)


def _result(result: PlanResult, fresh_prepare: float | None, wall: float) -> dict:
    info = result.info
    return {"status": result.status.value, "length": result.length if result.path else None,
            "path": [list(p) for p in result.path], "reason": info.get("reason"),
            "ms": result.cpu_seconds * 1e3, "wall_ms": wall * 1e3,
            "prepare_ms": None if fresh_prepare is None else fresh_prepare * 1e3,
            "nodes": result.nodes_expanded, "warnings": info.get("warnings", []),
            "tree": {"expanded": [[list(a), list(b)] for a, b in result.tree],
                     "blocked": [[list(a), list(b)] for a, b in result.blocked],
                     "chosen": [list(p) for p in result.tree_path]}}


def plan(body: dict, cache: Prepared) -> dict:
    """{scenario, planners?, start?, goal?, options?: {planner: {key: value}}} ->
    {results: {planner: {status, length, path, reason, ms, tree, ...}}}."""
    scenario = _scenario(body)
    start = _point(body, "start", scenario.robot.start)
    goal = _point(body, "goal", scenario.robot.goal)
    options = _field(body, "options", dict, {})
    results = {}
    for name in _planners(body):
        own = options.get(name, {})
        if not isinstance(own, dict):
            raise BitangentError(f"request field 'options.{name}': expected an object")
        t0 = time.perf_counter()
        prepared, lock, fresh = cache.get(name, own, scenario)
        with lock:
            result = prepared.query(start, goal)
        results[name] = _result(result, prepared.prepare_seconds if fresh else None,
                                time.perf_counter() - t0)
    return {"results": results}


def simulate_run(body: dict) -> dict:
    """{scenario, planner?, policy?} -> the run as frames (see `replay`); policy `replan`
    drives online (the exact planner) and brings the predictions of every step."""
    scenario = _scenario(body)
    planner = _planners({"planners": [_field(body, "planner", str, DEFAULT_PLANNER)]})[0]
    policy = _field(body, "policy", str, "delay")
    if policy not in POLICIES:
        raise BitangentError(f"request field 'policy': unknown {policy!r}; choose from "
                             f"{', '.join(POLICIES)}")
    if policy == "replan":
        return replay(execute_online(scenario, record_predictions=True))
    return replay(simulate(scenario, planner, policy))


def scene(scenario: Scenario) -> dict:
    """{scenario: the document, shapes: what the page draws of it}."""
    return {"scenario": scenario.to_dict(), "shapes": scene_shapes(scenario)}


def load_text(body: dict) -> dict:
    """{text, name} -> the scene, read by the CLI's own loader (JSON or YAML by the name)."""
    name = _field(body, "name", str, "<dropped file>")
    return scene(loads(_field(body, "text", str), name))


def scene_of(body: dict) -> dict:
    """{scenario} -> the scene, checked (after an edit on the page)."""
    return scene(_scenario(body))
