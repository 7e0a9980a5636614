"""A scene at another scale and place, built so that the comparison is exact.

`moved(scenario, scale, offset)` gives two copies of the scene scaled by `scale`: one whose
workspace starts at the origin and one moved by `offset`. Every coordinate of both is first
rounded to one grid, fine enough for the scene and coarse enough that adding the offset is
exact: the two copies are then the same geometry, to the last bit, in two places, and a
planner's answers on them may differ only by how precisely its output is written down.
`mirrored` negates x, which is exact.

>>> from bitangent.testing import make_scenario, rect
>>> s = make_scenario([rect(4, -1, 6, 1)], (0, 0), (10, 0), lo=(-5, -5), hi=(15, 5))
>>> near, far = moved(s, 0.5, (5e5, 4.2e6))
>>> near.workspace.min, far.workspace.min
((0.0, 0.0), (500000.0, 4200000.0))
>>> far.robot.goal[0] - far.workspace.min[0] == near.robot.goal[0]
True
"""

from __future__ import annotations

import math

from ..scenario import Scenario

__all__ = ["moved", "mirrored", "resolution"]


def resolution(scenario: Scenario) -> float:
    """The spacing of floats at the scene's largest coordinate: how precisely a point of it
    can be written down at all."""
    ws = scenario.workspace
    return math.ulp(max(abs(v) for v in (*ws.min, *ws.max)))


def _grid(magnitude: float) -> float:
    """A power of two g such that a multiple of g below `magnitude` is an exact float."""
    return 2.0 ** (math.frexp(magnitude)[1] - 53)


def moved(scenario: Scenario, scale: float, offset) -> tuple[Scenario, Scenario]:
    """(the scene scaled with its workspace's low corner at 0, the same moved by `offset`)."""
    doc = scenario.to_dict()
    lo = scenario.workspace.min
    size = scale * max(abs(v) for p in _points(doc) for v in (p[0] - lo[0], p[1] - lo[1]))
    g = _grid(2 * (abs(offset[0]) + abs(offset[1]) + size))
    ox, oy = (round(v / g) * g for v in offset)

    def near(p):
        return [round((p[0] - lo[0]) * scale / g) * g, round((p[1] - lo[1]) * scale / g) * g]

    def far(p):
        x, y = near(p)
        return [x + ox, y + oy]

    return (_rebuilt(doc, near, scale), _rebuilt(doc, far, scale))


def mirrored(scenario: Scenario) -> Scenario:
    """The scene reflected in the y axis (x -> -x, exact)."""
    return _rebuilt(scenario.to_dict(), lambda p: [-p[0], p[1]], 1.0)


def _points(doc: dict):
    yield doc["workspace"]["min"]
    yield doc["workspace"]["max"]
    yield doc["robot"]["start"]
    yield doc["robot"]["goal"]
    for o in doc["obstacles"]:
        yield from o["polygon"]
        for h in o.get("holes", []):
            yield from h


def _rebuilt(doc: dict, f, scale: float) -> Scenario:
    """The static scene of `doc` with every point mapped by f and every size scaled."""
    ws = [f(doc["workspace"]["min"]), f(doc["workspace"]["max"])]
    robot = dict(doc["robot"], start=f(doc["robot"]["start"]), goal=f(doc["robot"]["goal"]),
                 radius=doc["robot"]["radius"] * scale,
                 static_margin=doc["robot"]["static_margin"] * scale)
    obstacles = [dict(o, polygon=[f(p) for p in o["polygon"]],
                      **({"holes": [[f(p) for p in h] for h in o["holes"]]}
                         if o.get("holes") else {}))
                 for o in doc["obstacles"]]
    return Scenario.from_dict({"name": doc["name"], "robot": robot, "obstacles": obstacles,
                               "workspace": {"min": [min(ws[0][0], ws[1][0]), ws[0][1]],
                                             "max": [max(ws[0][0], ws[1][0]), ws[1][1]]}})
