"""Why a point or a pair of points has no place in a model's free space: which shapes hold
it, which walls cut it off, which gaps between them the inflation closed.

Only called after a planner has failed, so it may do a little shapely work the planners
avoid (a union, a few distances); the planners turn the facts into words (`planners.reasons`).

>>> from shapely.geometry import box
>>> from bitangent import Scenario
>>> walls = [(0, 0, 1, 10), (1.2, 0, 10, 1), (1.2, 9, 10, 10), (9, 1, 10, 9)]
>>> s = Scenario.from_dict({"workspace": {"min": [-5, -5], "max": [15, 15]},
...     "robot": {"start": [-3, 5], "goal": [5, 5], "radius": 0.3},
...     "obstacles": [{"id": n, "polygon": list(box(*w).exterior.coords)[:-1]}
...                   for n, w in zip("wsne", walls)]})
>>> grown = [box(*w).buffer(0.3, join_style="mitre") for w in walls]
>>> parts = free_parts(s.workspace.shrunk(0.3), grown)
>>> sep = separation(s, 0.3, grown, parts, part_of(parts, (-3, 5), 1e-9),
...                  part_of(parts, (5, 5), 1e-9))
>>> sep.enclosed, sep.walls, sep.border, [(g.between, round(g.width, 3)) for g in sep.gaps]
('goal', ('w', 's', 'n', 'e'), False, [(('w', 's'), 0.2), (('w', 'n'), 0.2)])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Point, Polygon
from shapely.geometry import box as shapely_box

from ..scenario import Scenario

__all__ = ["Gap", "Separation", "BORDER", "as_shapes", "free_parts", "part_of", "holding",
           "separation"]

BORDER = "workspace border"
_TOL_FACTOR = 100  # the rims GEOS computes lie on the shapes within a few ulps of the scene


@dataclass(frozen=True)
class Gap:
    """An opening between two walls (or a wall and the border) that the model closes."""
    between: tuple[str, str]
    width: float              # between the obstacles themselves, before any inflation


@dataclass(frozen=True)
class Separation:
    """Start and goal in different pieces of free space, described by the smaller piece."""
    enclosed: str             # "start" or "goal": whose piece is the smaller
    walls: tuple[str, ...]    # ids of the obstacles whose model bounds that piece
    border: bool              # the workspace border bounds it too
    area: float
    gaps: tuple[Gap, ...]     # the openings its walls closed, widest first


def as_shapes(polygons) -> np.ndarray:
    """Polygons given as vertex lists (convex models) as an array of shapely polygons."""
    out = np.empty(len(polygons), dtype=object)
    out[:] = [Polygon(p) for p in polygons]
    return out


def free_parts(box, shapes) -> list:
    """The connected pieces of the box minus the union of `shapes`, as shapely polygons."""
    if box[0] > box[2] or box[1] > box[3]:
        return []
    region = shapely_box(*box).difference(shapely.union_all(list(shapes)))
    return [g for g in getattr(region, "geoms", [region]) if not g.is_empty and g.area > 0]


def part_of(parts, p, tol: float) -> int | None:
    """Index of the piece holding p (its boundary included, within tol), or None."""
    if not parts:
        return None
    d = shapely.distance(np.asarray(parts, dtype=object), Point(p))
    k = int(np.argmin(d))
    return k if d[k] <= tol else None


def holding(shapes, p, tol: float) -> list[int]:
    """Indices of the shapes that hold p, nearest first: those that meet p, or failing that
    (p lies within tol outside them all) those within tol of it."""
    if len(shapes) == 0:
        return []
    arr = np.asarray(shapes, dtype=object)
    tree = shapely.STRtree(arr)
    pt = Point(p)
    found = tree.query(pt, predicate="intersects")
    if not len(found):
        found = tree.query(pt, predicate="dwithin", distance=tol)
    inside_depth = shapely.distance(shapely.get_exterior_ring(arr[found]), pt)
    return [int(i) for i in found[np.argsort(-inside_depth, kind="stable")]]


def separation(scenario: Scenario, clearance: float, model, parts, start_part: int,
               goal_part: int) -> Separation:
    """The smaller of the two pieces, the model shapes that wall it in and the gaps they
    closed; `model` are the shapes planned on, one per obstacle of the scenario."""
    tol = _TOL_FACTOR * scenario.tolerance
    start_area, goal_area = parts[start_part].area, parts[goal_part].area
    enclosed = "start" if start_area <= goal_area else "goal"
    piece = parts[start_part if enclosed == "start" else goal_part]
    other = parts[goal_part if enclosed == "start" else start_part].representative_point()
    # its outline, and the hole in it that holds the other piece (a ring round a room)
    rim = shapely.union_all([piece.exterior] + [ring for ring in piece.interiors
                                                 if Polygon(ring).contains(other)])
    model = np.asarray(model, dtype=object)
    found = shapely.STRtree(model).query(rim, predicate="dwithin", distance=tol)
    walls = sorted(int(i) for i in found)
    ids = [o.id for o in scenario.obstacles]
    raw = {i: Polygon(scenario.obstacles[i].polygon, scenario.obstacles[i].holes) for i in walls}
    box_rim = shapely_box(*scenario.workspace.shrunk(clearance)).exterior
    border = bool(box_rim.distance(rim) <= tol)
    gaps = _closed_gaps(walls, model, ids, raw, rim, tol)
    workspace_rim = shapely_box(*scenario.workspace.min, *scenario.workspace.max).exterior
    gaps += _border_gaps(walls, model, ids, raw, rim, box_rim, workspace_rim, tol)
    gaps.sort(key=lambda g: -g.width)
    return Separation(enclosed, tuple(ids[i] for i in walls), border, float(piece.area),
                      tuple(gaps))


def _closed_gaps(walls, model, ids, raw, rim, tol) -> list[Gap]:
    """Pairs of walls whose models meet on the piece's rim while the obstacles themselves
    stay apart: an opening the inflation closed."""
    out = []
    for k, a in enumerate(walls):
        for b in walls[k + 1:]:
            if not model[a].intersects(model[b]):
                continue
            if model[a].intersection(model[b]).distance(rim) > tol:
                continue
            width = float(raw[a].distance(raw[b]))
            if width > tol:
                out.append(Gap((ids[a], ids[b]), width))
    return out


def _border_gaps(walls, model, ids, raw, rim, box_rim, workspace_rim, tol) -> list[Gap]:
    """Walls whose model reaches the border of the robot's box on the piece's rim while the
    obstacle itself stays off the workspace's border."""
    out = []
    for a in walls:
        contact = model[a].intersection(box_rim)
        if contact.is_empty or contact.distance(rim) > tol:
            continue
        width = float(raw[a].distance(workspace_rim))
        if width > tol and not raw[a].intersects(workspace_rim):
            out.append(Gap((ids[a], BORDER), width))
    return out
