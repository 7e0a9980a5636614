"""Turning a parsed scenario document into checked, immutable values (and back)."""

from __future__ import annotations

import math

from .errors import ScenarioError
from . import scenario as _scenario
from .scenario import MovingObstacle, Obstacle, Robot, Scenario, Workspace, check_structure

__all__ = ["scenario_from_dict", "scenario_to_dict"]


def _show(v: float) -> str:
    if math.isnan(v):
        return "NaN"
    return ("-Infinity" if v < 0 else "Infinity") if math.isinf(v) else repr(v)


MAX_MAGNITUDE = 1e12  # beyond this, squared distances lose all precision (or overflow)


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _point(value, where: str) -> tuple[float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 2 or not all(map(_is_number, value)):
        raise ScenarioError(f"{where}: expected a point [x, y] of two numbers, "
                            f"got {value!r:.60}")
    x, y = (float(v) for v in value)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ScenarioError(f"{where}: coordinates must be finite, got [{_show(x)}, {_show(y)}]")
    if max(abs(x), abs(y)) > MAX_MAGNITUDE:
        raise ScenarioError(f"{where}: coordinates must lie within ±{MAX_MAGNITUDE:g}, "
                            f"got [{x:g}, {y:g}]")
    return (x, y)


def _ring(value, where: str) -> tuple[tuple[float, float], ...]:
    from shapely.geometry import LinearRing

    pts = [_point(p, f"{where}[{i}]") for i, p in enumerate(value)]
    while len(pts) > 1 and pts[0] == pts[-1]:
        pts.pop()  # a closing repeat of the first point is common and harmless
    if len(set(pts)) < 3:
        raise ScenarioError(f"{where}: needs at least 3 distinct points, got {len(set(pts))}")
    scale2 = max(1.0, max(abs(v) for p in pts for v in p)) ** 2
    o = pts[0]
    flat = all(abs((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))
               <= 1e-12 * scale2 for a, b in zip(pts[1:], pts[2:]))
    if flat:
        raise ScenarioError(f"{where}: the polygon has zero area (its points are collinear)")
    if not LinearRing(pts).is_simple:
        raise ScenarioError(f"{where}: the polygon's edges cross each other (self-intersection)")
    area2 = sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(pts, pts[1:] + pts[:1]))
    return tuple(pts if area2 > 0 else pts[::-1])  # stored counter-clockwise


def _positive(value, where: str, allow_zero: bool) -> float:
    v = float(value)
    if not math.isfinite(v) or v < 0 or (v == 0 and not allow_zero) or v > MAX_MAGNITUDE:
        need = "non-negative" if allow_zero else "positive"
        raise ScenarioError(f"{where}: must be a finite {need} number up to "
                            f"{MAX_MAGNITUDE:g}, got {_show(v)}")
    return v


def _workspace(d) -> Workspace:
    lo, hi = _point(d["min"], "workspace.min"), _point(d["max"], "workspace.max")
    if not (hi[0] > lo[0] and hi[1] > lo[1]):
        raise ScenarioError(f"workspace: max {list(hi)} must exceed min {list(lo)} in x and y")
    width, height = hi[0] - lo[0], hi[1] - lo[1]
    if max(width, height) > 1e6 * min(width, height):
        raise ScenarioError(f"workspace: {width:g} x {height:g} is too thin (sides more than "
                            f"1e6 apart): the tolerance, 1e-9 of the diagonal, would swallow "
                            f"the short side")
    return Workspace(lo, hi)


def _robot(d) -> Robot:
    return Robot(
        start=_point(d["start"], "robot.start"),
        goal=_point(d["goal"], "robot.goal"),
        radius=_positive(d.get("radius", 0.0), "robot.radius", allow_zero=True),
        speed=_positive(d.get("speed", 1.0), "robot.speed", allow_zero=False),
        dt=_positive(d.get("dt", 0.1), "robot.dt", allow_zero=False),
        margin=_positive(d.get("margin", 0.0), "robot.margin", allow_zero=True),
    )


def _ids(items, prefix: str) -> list[str]:
    ids = [str(o.get("id", f"{prefix}-{i}")) for i, o in enumerate(items)]
    seen: set[str] = set()
    for i, name in enumerate(ids):
        if name in seen:
            raise ScenarioError(f"{prefix}s[{i}]: duplicate id {name!r}")
        seen.add(name)
    return ids


def _obstacle(d, oid: str, i: int) -> Obstacle:
    where = f"obstacles[{i}] (id {oid!r})"
    shell = _ring(d["polygon"], f"{where}.polygon")
    holes = tuple(_ring(h, f"{where}.holes[{k}]") for k, h in enumerate(d.get("holes", ())))
    if holes:
        _check_holes(shell, holes, where)
    return Obstacle(oid, shell, holes)


def _check_holes(shell, holes, where: str) -> None:
    from shapely.geometry import Polygon
    from shapely.validation import explain_validity

    outer = Polygon(shell)
    for k, hole in enumerate(holes):
        if not outer.contains(Polygon(hole)):
            raise ScenarioError(f"{where}.holes[{k}]: the hole must lie inside the polygon")
    whole = Polygon(shell, holes)
    if not whole.is_valid:
        raise ScenarioError(f"{where}.holes: the holes overlap or cross each other "
                            f"({explain_validity(whole)})")


def _moving(d, oid: str, i: int, dt: float) -> MovingObstacle:
    from .circle import min_enclosing_circle

    where = f"moving[{i}] (id {oid!r})"
    footprint, offset = None, (0.0, 0.0)
    if ("radius" in d) == ("polygon" in d):
        raise ScenarioError(f"{where}: give exactly one of 'radius' or 'polygon'")
    if "polygon" in d:
        footprint = _ring(d["polygon"], f"{where}.polygon")
        c = min_enclosing_circle(footprint)
        radius, offset = c.r, (c.x, c.y)
    else:
        radius = _positive(d["radius"], f"{where}.radius", allow_zero=True)
    if "observed" in d:
        a, b = (_point(p, f"{where}.observed[{k}]") for k, p in enumerate(d["observed"]))
        times, positions, extrapolate, form = (-dt, 0.0), (a, b), True, "observed"
    elif "start" in d:
        p = _point(d["start"], f"{where}.start")
        v = _point(d["velocity"], f"{where}.velocity")
        times, positions, extrapolate = (0.0, dt), (p, (p[0] + v[0], p[1] + v[1])), True
        form = "velocity"
    else:
        rows = [(_sample_time(r, f"{where}.track[{k}]"), _point(r[1:], f"{where}.track[{k}]"))
                for k, r in enumerate(d["track"])]
        ts = [t for t, _ in rows]
        if not all(math.isfinite(t) for t in ts) or any(b <= a for a, b in zip(ts, ts[1:])):
            raise ScenarioError(f"{where}.track: times must be finite and strictly increasing")
        times, positions, extrapolate = tuple(ts), tuple(p for _, p in rows), False
        form = "track"
    return MovingObstacle(oid, radius, tuple(times), tuple(positions), extrapolate,
                          footprint, offset, form)


def _sample_time(row, where: str) -> float:
    if not isinstance(row, (list, tuple)) or len(row) != 3 or not _is_number(row[0]) \
            or not abs(float(row[0])) <= MAX_MAGNITUDE:
        raise ScenarioError(f"{where}: expected a sample [t, x, y] of three numbers "
                            f"(|t| up to {MAX_MAGNITUDE:g}), got {row!r:.60}")
    return float(row[0])


def _count_vertices(data) -> int:
    """Points in all polygons and tracks; tolerant of a malformed document (counted first,
    so that a huge file is refused before any slower check)."""
    def size(value) -> int:
        return len(value) if isinstance(value, list) else 0

    def items(key):
        value = data.get(key) if isinstance(data, dict) else None
        return [x for x in value if isinstance(x, dict)] if isinstance(value, list) else []

    count = 0
    for o in items("obstacles"):
        holes = o.get("holes")
        count += size(o.get("polygon")) + sum(map(size, holes if isinstance(holes, list) else []))
    for m in items("moving"):
        count += size(m.get("polygon")) + size(m.get("track"))
    return count


def scenario_from_dict(data, source: str = "") -> Scenario:
    n = _count_vertices(data)
    limit = _scenario.MAX_VERTICES  # read at call time, so the limit can be changed
    if n > limit:
        raise ScenarioError(f"{source or 'scenario'}: {n} vertices and samples exceed the "
                            f"limit of {limit}; simplify the map first")
    check_structure(data, source)
    try:
        robot = _robot(data["robot"])
        statics = data.get("obstacles", [])
        moving = data.get("moving", [])
        return Scenario(
            workspace=_workspace(data["workspace"]),
            robot=robot,
            obstacles=tuple(_obstacle(o, oid, i)
                            for i, (o, oid) in enumerate(zip(statics, _ids(statics, "obstacle")))),
            moving=tuple(_moving(m, oid, i, robot.dt)
                         for i, (m, oid) in enumerate(zip(moving, _ids(moving, "moving")))),
            name=str(data.get("name", "scenario")),
            source=source,
        )
    except ScenarioError as e:
        raise ScenarioError(f"{source}: {e}" if source else str(e)) from None


def scenario_to_dict(s: Scenario) -> dict:
    def pts(seq):
        return [list(p) for p in seq]

    out = {
        "name": s.name,
        "workspace": {"min": list(s.workspace.min), "max": list(s.workspace.max)},
        "robot": {"start": list(s.robot.start), "goal": list(s.robot.goal),
                  "radius": s.robot.radius, "speed": s.robot.speed, "dt": s.robot.dt,
                  "margin": s.robot.margin},
        "obstacles": [{"id": o.id, "polygon": pts(o.polygon),
                       **({"holes": [pts(h) for h in o.holes]} if o.holes else {})}
                      for o in s.obstacles],
        "moving": [],
    }
    for m in s.moving:
        shape = ({"polygon": pts(m.footprint)} if m.footprint else {"radius": m.radius})
        if m.form == "track":
            motion = {"track": [[t, *p] for t, p in zip(m.times, m.positions)]}
        elif m.form == "observed":
            motion = {"observed": pts(m.positions)}
        else:
            (x0, y0), (x1, y1) = m.positions
            motion = {"start": [x0, y0], "velocity": [x1 - x0, y1 - y0]}
        out["moving"].append({"id": m.id, **shape, **motion})
    return out
