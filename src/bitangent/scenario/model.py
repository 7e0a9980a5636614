"""Workspace, Robot, Obstacle, Scenario: immutable values, valid once they exist.

Each value checks itself on creation, so a `Scenario` built in code is as safe as one read
from a file; reading a document is a thin mapping onto these constructors that only adds
where in the document a refused value stood.

>>> s = Scenario.from_dict({"workspace": {"min": [0, 0], "max": [10, 10]},
...                         "robot": {"start": [1, 1], "goal": [9, 9]},
...                         "obstacles": [{"polygon": [[4, 4], [6, 4], [5, 6]]}]})
>>> s.obstacles[0].id, s.robot.radius
('obstacle-0', 0.0)
>>> Robot((1, 1), (9, 9), radius=-5)
Traceback (most recent call last):
...
bitangent.errors.ScenarioError: robot.radius: must be a finite non-negative number up to 1e+12, got -5.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

from ..errors import ScenarioError
from ..geometry import REL_EPS, extent_tolerance
from .checks import MAX_MAGNITUDE, holes_inside, point, ring, sequence, show, size
from .geojson import geojson_document, shapely_collection
from .moving import MovingObstacle
from .robot import Robot
from .schema import structure_errors

__all__ = ["Workspace", "Robot", "Obstacle", "MovingObstacle", "Scenario", "MAX_VERTICES",
           "Box", "scenario_given"]

MAX_VERTICES = 200_000  # all polygons together; larger maps are refused, not left to hang
MAX_ASPECT = 1e6        # a workspace's long side over its short side
MIN_SIDE = 1e-12        # a workspace's shortest side: below ~1e-80, products of four lengths
#                         underflow and the heuristic planners return paths through walls

Point = tuple[float, float]
Box = tuple[float, float, float, float]  # (xmin, ymin, xmax, ymax)


@dataclass(frozen=True)
class Workspace:
    """The box the robot works in. `metres_per_unit` says how long one unit of its
    coordinates is (1, the default: metres; 0.001: millimetres). Only what is physical in
    metres reads it: the online mode's model of people (how fast a person seen once may walk,
    how fast a prediction's doubt grows), the distances it keeps from people, and the
    personal-space distance of the crowd metrics. Planning and every tolerance are relative
    to the scene's extent and need no unit."""
    min: Point
    max: Point
    metres_per_unit: float = 1.0

    def __post_init__(self):
        lo, hi = point(self.min, "workspace.min"), point(self.max, "workspace.max")
        unit = size(self.metres_per_unit, "workspace.metres_per_unit", allow_zero=False)
        if unit < 1 / MAX_MAGNITUDE:
            raise ScenarioError(f"must be at least {1 / MAX_MAGNITUDE:g}, got {show(unit)}",
                                "workspace.metres_per_unit")
        if not (hi[0] > lo[0] and hi[1] > lo[1]):
            raise ScenarioError(f"max {list(hi)} must exceed min {list(lo)} in x and y",
                                "workspace")
        width, height = hi[0] - lo[0], hi[1] - lo[1]
        if min(width, height) < MIN_SIDE:
            raise ScenarioError(f"{width:g} x {height:g} is too small (a side under "
                                f"{MIN_SIDE:g}): give the coordinates in a smaller unit "
                                f"(and say it in metres_per_unit)", "workspace")
        if max(width, height) > MAX_ASPECT * min(width, height):
            raise ScenarioError(f"{width:g} x {height:g} is too thin (sides more than "
                                f"{MAX_ASPECT:g} apart): the tolerance, {REL_EPS:g} of the "
                                f"diagonal, would swallow the short side", "workspace")
        object.__setattr__(self, "min", lo)
        object.__setattr__(self, "max", hi)
        object.__setattr__(self, "metres_per_unit", unit)

    @property
    def diagonal(self) -> float:
        return math.dist(self.min, self.max)

    @property
    def metre(self) -> float:
        """One metre in the workspace's units."""
        return 1.0 / self.metres_per_unit

    @property
    def tolerance(self) -> float:
        """The scene tolerance (spec §0): REL_EPS times the diagonal, whatever the origin."""
        return extent_tolerance((self.min, self.max))

    def to_dict(self) -> dict:
        d = {"min": list(self.min), "max": list(self.max)}
        if self.metres_per_unit != 1.0:  # metres, the default, is left unsaid
            d["metres_per_unit"] = self.metres_per_unit
        return d

    def shrunk(self, by: float) -> Box:
        """The box a disc of radius `by` keeps its centre in (may be empty: min > max)."""
        return (self.min[0] + by, self.min[1] + by, self.max[0] - by, self.max[1] - by)

    def contains(self, p: Point, margin: float = 0.0) -> bool:
        x0, y0, x1, y1 = self.shrunk(margin)
        return x0 <= p[0] <= x1 and y0 <= p[1] <= y1


@dataclass(frozen=True)
class Obstacle:
    """A static simple polygon (CCW once created), optionally with holes."""
    id: str
    polygon: tuple[Point, ...]
    holes: tuple[tuple[Point, ...], ...] = ()

    def __post_init__(self):
        name = str(self.id)
        own = f"obstacle {name!r}"
        shell = ring(self.polygon, f"{own}.polygon")
        holes = tuple(ring(h, f"{own}.holes[{k}]")
                      for k, h in enumerate(sequence(self.holes, f"{own}.holes", "rings")))
        if holes:
            holes_inside(shell, holes, f"{own}.holes")
        set_ = object.__setattr__
        set_(self, "id", name)
        set_(self, "polygon", shell)
        set_(self, "holes", holes)

    @property
    def n_vertices(self) -> int:
        return len(self.polygon) + sum(map(len, self.holes))

    def to_dict(self) -> dict:
        out = {"id": self.id, "polygon": [list(p) for p in self.polygon]}
        if self.holes:
            out["holes"] = [[list(p) for p in h] for h in self.holes]
        return out


@dataclass(frozen=True)
class Scenario:
    workspace: Workspace
    robot: Robot
    obstacles: tuple[Obstacle, ...] = ()
    moving: tuple[MovingObstacle, ...] = ()
    name: str = "scenario"
    source: str = field(default="", compare=False)

    def __post_init__(self):
        for key, kind in (("workspace", Workspace), ("robot", Robot)):
            if not isinstance(getattr(self, key), kind):
                raise ScenarioError(f"expected a {kind.__name__}, got "
                                    f"{type(getattr(self, key)).__name__}", key)
        for key, kind in (("obstacles", Obstacle), ("moving", MovingObstacle)):
            items = tuple(sequence(getattr(self, key), key, f"{kind.__name__} values"))
            for i, item in enumerate(items):
                if not isinstance(item, kind):
                    raise ScenarioError(f"expected a {kind.__name__}, got "
                                        f"{type(item).__name__}", f"{key}[{i}]")
            _unique_ids(items, key)
            object.__setattr__(self, key, items)
        for i, m in enumerate(self.moving):
            _one_step(m, self.robot.dt, f"moving[{i}] (id {m.id!r})")
        n = sum(o.n_vertices for o in self.obstacles) + sum(
            len(m.times) + len(m.footprint or ()) for m in self.moving)
        if n > MAX_VERTICES:
            raise ScenarioError(_too_many(n))
        object.__setattr__(self, "name", str(self.name))

    @property
    def tolerance(self) -> float:
        """The scene tolerance: REL_EPS times the workspace diagonal."""
        return self.workspace.tolerance

    @classmethod
    def from_shapely(cls, geometries, start, goal, workspace=None, name: str = "scenario",
                     **robot) -> Scenario:
        """A robot going from `start` to `goal` among shapely Polygons and MultiPolygons
        (holes kept), as obstacles.
        `workspace` is (xmin, ymin, xmax, ymax), by default the bounds of everything, padded
        (see `scenario.geojson`); `robot` takes Robot's other fields.

        >>> from shapely.geometry import box
        >>> s = Scenario.from_shapely([box(4, -1, 6, 1)], (0, 0), (10, 0), radius=0.5)
        >>> len(s.obstacles), s.workspace.max
        (1, (11.0, 2.0))
        """
        return cls.from_dict(geojson_document(shapely_collection(geometries, workspace, name),
                                              start, goal, check_degrees=False, **robot))

    @classmethod
    def from_geojson(cls, data, start=None, goal=None, **robot) -> Scenario:
        """A parsed GeoJSON FeatureCollection (`scenario.geojson` says how it is read);
        `start`, `goal` and the robot's fields given here win over the file's."""
        return cls.from_dict(geojson_document(data, start, goal, **robot))

    def with_robot(self, **changes) -> Scenario:
        return replace(self, robot=replace(self.robot, **changes))

    def with_workspace(self, **changes) -> Scenario:
        """The same scenario with workspace fields changed, e.g. `metres_per_unit=0.001` for
        a map in millimetres (checked as on creation)."""
        return replace(self, workspace=replace(self.workspace, **changes))

    # -- documents -------------------------------------------------------------------------
    @classmethod
    def from_dict(cls, data, source: str = "") -> Scenario:
        """A scenario from a parsed document; a refused value is named by its place in it."""
        try:
            return _from_document(data)
        except ScenarioError as e:
            if not source:
                raise
            raise ScenarioError(e.problem, f"{source}: {e.where}" if e.where else source) \
                from None

    def to_dict(self) -> dict:
        return {"name": self.name,
                "workspace": self.workspace.to_dict(),
                "robot": self.robot.to_dict(),
                "obstacles": [o.to_dict() for o in self.obstacles],
                "moving": [m.to_dict() for m in self.moving]}


def _unique_ids(items, key: str) -> None:
    seen: set[str] = set()
    for i, item in enumerate(items):
        if item.id in seen:
            raise ScenarioError(f"duplicate id {item.id!r}", f"{key}[{i}]")
        seen.add(item.id)


def _one_step(m: MovingObstacle, dt: float, where: str) -> None:
    """The 'velocity' and 'observed' forms are two samples one robot step apart (that is
    what a file's `velocity` and `observed` mean), so that to_dict writes this motion."""
    k = 1 if m.form == "velocity" else 0
    if m.form != "track" and m.times[1] - m.times[0] != dt:
        raise ScenarioError(f"form {m.form!r} takes samples one step (robot.dt = {show(dt)}) "
                            f"apart, got times {list(m.times)}", f"{where}.times[{k}]")


def _too_many(n: int) -> str:
    return (f"{n} vertices and samples exceed the limit of {MAX_VERTICES}; "
            f"simplify the map first")


def _count_vertices(data) -> int:
    """Points in all polygons and tracks; tolerant of a malformed document (counted first,
    so that a huge file is refused before any slower check)."""
    def count(value) -> int:  # as the values count: a ring's closing repeats dropped
        n = len(value) if isinstance(value, list) else 0
        while n > 1 and value[0] == value[n - 1]:
            n -= 1
        return n

    def items(key):
        value = data.get(key) if isinstance(data, dict) else None
        return [x for x in value if isinstance(x, dict)] if isinstance(value, list) else []

    n = 0
    for o in items("obstacles"):
        holes = o.get("holes")
        n += count(o.get("polygon")) + sum(map(count, holes if isinstance(holes, list) else []))
    for m in items("moving"):
        n += count(m.get("polygon")) + (len(m["track"]) if isinstance(m.get("track"), list)
                                        else 2)
    return n


def _from_document(data) -> Scenario:
    n = _count_vertices(data)
    if n > MAX_VERTICES:
        raise ScenarioError(_too_many(n))
    errors = structure_errors(data)
    if errors:
        more = f" (and {len(errors) - 3} more)" if len(errors) > 3 else ""
        raise ScenarioError("; ".join(errors[:3]) + more)
    robot = Robot.from_dict(data["robot"])
    obstacles = [_located(lambda o=o, oid=oid: Obstacle(oid, o["polygon"], o.get("holes", ())),
                          f"obstacles[{i}] (id {oid!r})", f"obstacle {oid!r}")
                 for i, (o, oid) in enumerate(_with_ids(data, "obstacles", "obstacle"))]
    moving = [_located(lambda m=m, oid=oid: MovingObstacle.from_dict(m, oid, robot.dt),
                       f"moving[{i}] (id {oid!r})", f"moving obstacle {oid!r}")
              for i, (m, oid) in enumerate(_with_ids(data, "moving", "moving"))]
    ws = data["workspace"]
    workspace = Workspace(ws["min"], ws["max"], ws.get("metres_per_unit", 1.0))
    return Scenario(workspace, robot, tuple(obstacles), tuple(moving),
                    name=str(data.get("name", "scenario")))


def _with_ids(data: dict, key: str, prefix: str):
    """(item, id) pairs of the list `key`, the id defaulting to `<prefix>-<index>`; duplicates
    are refused here so that the message names the document's list."""
    pairs = [(o, str(o.get("id", f"{prefix}-{i}"))) for i, o in enumerate(data.get(key, []))]
    seen: set[str] = set()
    for i, (_, oid) in enumerate(pairs):
        if oid in seen:
            raise ScenarioError(f"duplicate id {oid!r}", f"{key}[{i}]")
        seen.add(oid)
    return pairs


def _located(build, where: str, own: str):
    try:
        return build()
    except ScenarioError as e:
        raise e.within(where, own) from None


def scenario_given(value, where: str = "scenario"):
    """`value` when it is a Scenario; else a ScenarioError naming what it is and how to make
    one (a dict, a file, `bitangent.testing.benchmark_scene`'s tuple: AttributeError, once)."""
    if isinstance(value, Scenario):
        return value
    hint = {dict: "Scenario.from_dict(d)", str: "bitangent.load(path)"}.get(
        type(value), "Scenario.from_dict({...}) or bitangent.load(path)")
    raise ScenarioError(f"expected a Scenario, got {type(value).__name__}; make one with "
                        f"{hint}", where)
