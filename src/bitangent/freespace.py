"""The robot centre's free space: the workspace box minus the inflated obstacles' union.

Obstacles may be non-convex, have holes, touch or overlap; shapely (GEOS) does the buffering
and the union. What comes out is plain numpy rings with free space on the left of every
edge, which is what the exact planner and the segment test work on.
"""

from __future__ import annotations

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


class FreeSpace:
    """The closed free region (shapely), its box, and the tolerance used on it."""

    def __init__(self, region, box, eps: float, shapes=()):
        self.region, self.box, self.eps = region, box, eps
        self._shapes = shapes

    @property
    def blocked(self):
        """Union of the inflated obstacles (computed on demand)."""
        import shapely
        from shapely.geometry import Polygon
        return shapely.union_all(self._shapes) if len(self._shapes) else Polygon()

    def components(self):
        return list(getattr(self.region, "geoms", [self.region]))


def _disjoint_inside(shapes, inner) -> bool:
    """True if no two shapes meet, none has a hole, and all lie strictly inside `inner`."""
    import shapely

    if any(len(s.interiors) for s in shapes) or not all(s.geom_type == "Polygon" for s in shapes):
        return False
    if not shapely.contains_properly(inner, shapes).all():
        return False
    geoms = np.empty(len(shapes), dtype=object)
    geoms[:] = shapes
    pairs = shapely.STRtree(geoms).query(geoms, predicate="intersects")
    return bool((pairs[0] == pairs[1]).all())


def free_space(scenario: Scenario, clearance: float) -> FreeSpace:
    import shapely
    from shapely.geometry import Polygon
    from shapely.geometry import box as shapely_box

    ws = scenario.workspace
    bounds = (ws.min[0] + clearance, ws.min[1] + clearance,
              ws.max[0] - clearance, ws.max[1] - clearance)
    eps = 1e-9 * ws.diagonal
    if bounds[0] > bounds[2] or bounds[1] > bounds[3]:
        return FreeSpace(Polygon(), bounds, eps)
    inner = shapely_box(*bounds)
    shapes = [inflated_obstacle(o, clearance) for o in scenario.obstacles]
    if _disjoint_inside(shapes, inner):  # the common case: holes in a box, no overlay needed
        region = Polygon(inner.exterior.coords, [s.exterior.coords for s in shapes])
    else:
        region = inner.difference(shapely.union_all(shapes)) if shapes else inner
    return FreeSpace(region, bounds, eps, shapes)


def _drop_repeats(ring: np.ndarray, eps: float) -> np.ndarray:
    """Remove vertices within eps of their predecessor: GEOS can leave near-duplicates, and a
    duplicate would hide the corner's true neighbours from the tangent tests."""
    step = np.hypot(*(ring - np.roll(ring, 1, axis=0)).T)
    keep = step > eps
    return ring[keep] if keep.any() else ring[:1]


def rings_of(polygon, eps: float = 0.0) -> list[np.ndarray]:
    """A polygon's rings as (n, 2) arrays, oriented so that the polygon lies on their left."""
    from shapely.geometry.polygon import orient

    p = orient(polygon, sign=1.0)  # exterior CCW, interiors CW
    rings = [np.asarray(p.exterior.coords)[:-1]]
    rings += [np.asarray(r.coords)[:-1] for r in p.interiors]
    rings = [_drop_repeats(r, eps) for r in rings if len(r)]
    return [r for r in rings if len(r) >= 3]
