"""The robot centre's free space: the workspace box minus the inflated obstacles' union.

Obstacles may be non-convex, have holes, touch or overlap; shapely (GEOS) does the buffering
and the union. What comes out is plain numpy rings with free space on the left of every
edge, which is what the exact planner and the segment test work on.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .obstacles import prepare_obstacle
from .scenario import Scenario

__all__ = ["FreeSpace", "free_space", "inflated_union", "inflated_obstacle", "rings_of"]

MITRE_LIMIT = 2.0


def inflated_obstacle(obstacle, clearance: float):
    """The obstacle grown by `clearance`: the tightest of the conservative models.

    Each model here contains the exact grown shape (obstacle plus disc): the mitre offset of
    the polygon, the mitre offset of its hull (what PST plans on) and the 64-gon around its
    grown enclosing circle (what VCT plans on by default). Their intersection contains it too
    and lies inside each heuristic's model, so no heuristic path can be shorter than the
    exact one; where the circle cuts a mitre spike, the exact path is shorter than PST's.
    """
    from shapely.geometry import Polygon

    shape = Polygon(obstacle.polygon, obstacle.holes)
    if clearance <= 0:
        return shape
    rec = prepare_obstacle(obstacle, clearance)
    grown = shape.buffer(clearance, join_style="mitre", mitre_limit=MITRE_LIMIT)
    return grown.intersection(Polygon(rec.inflated)).intersection(Polygon(rec.vct_ngon(64)))


def inflated_union(scenario: Scenario, clearance: float):
    """Union of every obstacle grown by `clearance`."""
    import shapely
    from shapely.geometry import Polygon

    shapes = [inflated_obstacle(o, clearance) for o in scenario.obstacles]
    return shapely.union_all(shapes) if shapes else Polygon()


@dataclass(frozen=True)
class FreeSpace:
    region: object          # shapely (Multi)Polygon, closed free space of the robot centre
    blocked: object         # shapely union of inflated obstacles
    box: tuple[float, float, float, float]
    eps: float

    def components(self):
        return list(getattr(self.region, "geoms", [self.region]))

    def component_of(self, p):
        from shapely.geometry import Point
        pt = Point(p)
        for comp in self.components():
            if comp.distance(pt) <= self.eps:
                return comp
        return None

    def is_free(self, p) -> bool:
        return self.component_of(p) is not None


def free_space(scenario: Scenario, clearance: float) -> FreeSpace:
    from shapely.geometry import box as shapely_box

    ws = scenario.workspace
    bounds = (ws.min[0] + clearance, ws.min[1] + clearance,
              ws.max[0] - clearance, ws.max[1] - clearance)
    eps = 1e-9 * ws.diagonal
    blocked = inflated_union(scenario, clearance)
    if bounds[0] > bounds[2] or bounds[1] > bounds[3]:
        from shapely.geometry import Polygon
        return FreeSpace(Polygon(), blocked, bounds, eps)
    region = shapely_box(*bounds).difference(blocked)
    return FreeSpace(region, blocked, bounds, eps)


def _drop_repeats(ring: np.ndarray, eps: float) -> np.ndarray:
    """Remove vertices within eps of their predecessor: GEOS can leave near-duplicates, and a
    duplicate would hide the corner's true neighbours from the tangent tests."""
    keep = [ring[0]]
    for v in ring[1:]:
        if np.hypot(*(v - keep[-1])) > eps:
            keep.append(v)
    while len(keep) > 1 and np.hypot(*(keep[0] - keep[-1])) <= eps:
        keep.pop()
    return np.array(keep)


def rings_of(polygon, eps: float = 0.0) -> list[np.ndarray]:
    """A polygon's rings as (n, 2) arrays, oriented so that the polygon lies on their left."""
    from shapely.geometry.polygon import orient

    p = orient(polygon, sign=1.0)  # exterior CCW, interiors CW
    rings = [np.asarray(p.exterior.coords)[:-1]]
    rings += [np.asarray(r.coords)[:-1] for r in p.interiors]
    rings = [_drop_repeats(r, eps) for r in rings if len(r)]
    return [r for r in rings if len(r) >= 3]
