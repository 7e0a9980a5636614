"""The robot centre's free space: the workspace box minus the inflated obstacles' union.

Obstacles may be non-convex, have holes, touch or overlap; shapely (GEOS) does the buffering
and the union. What comes out is plain numpy rings with free space on the left of every
edge, which is what the exact planner and the segment test work on.

Touching is allowed, so a passage of zero width in this space is open: a corridor exactly
2r wide (between two obstacles, or an obstacle and a wall), or two obstacles touching at one
vertex for a point robot. A polygon cannot hold a zero-width piece (GEOS drops it), so where
the inflated obstacles meet each other or the box, the union is eroded and the box grown by
a hair (HAIR of the scene tolerance), which turns each such passage into a sliver the
planner can follow. Obstacles that overlap, or share an edge, stay one solid.
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry import box as shapely_box
from shapely.geometry.polygon import orient

from ..scenario import Scenario
from .obstacles import mitre_offset, prepare_obstacle

__all__ = ["FreeSpace", "free_space", "inflated_obstacle", "rings_of", "HAIR"]

HAIR = 1e-3  # of the scene tolerance: how far a zero-width passage is opened


def inflated_obstacle(obstacle, clearance: float, model: str = "hull_cut"):
    """The obstacle grown by `clearance`: the tightest of the conservative models.

    Both models here contain the exact grown shape (obstacle plus disc): the mitre offset of
    the polygon, and PST's convex model `model` (the mitre offset of its hull, cut by the
    64-gon VCT plans on unless `model="hull"`). Their intersection contains it too and lies
    inside PST's model, so no PST path can be shorter than the exact one on the same `model`;
    VCT's 64-gon contains it only under "hull_cut" (the mitre spikes of "hull" reach beyond).
    """
    shape = Polygon(obstacle.polygon, obstacle.holes)
    if clearance <= 0:
        return shape
    rec = prepare_obstacle(obstacle, clearance, model=model)
    grown = mitre_offset(shape, clearance)
    return grown.intersection(Polygon(rec.inflated))


class FreeSpace:
    """The free region as rings per connected component (free space on the left of every
    edge), its box, and the tolerance used on it. The shapely region is made on demand;
    `shapes` are the inflated obstacles it was cut from, one per obstacle (for diagnosis)."""

    def __init__(self, components: list[list[np.ndarray]], box, eps: float, region=None,
                 shapes=()):
        self.component_rings, self.box, self.eps = components, box, eps
        self._region = region
        self.shapes = shapes

    @property
    def parts(self) -> list:
        """Each connected component as a shapely Polygon, in the order of the rings."""
        return [Polygon(rings[0], rings[1:]) for rings in self.component_rings]

    @property
    def region(self):
        """The closed free region as a shapely (Multi)Polygon."""
        if self._region is None:
            polys = self.parts
            self._region = polys[0] if len(polys) == 1 else MultiPolygon(polys)
        return self._region


def _shapes_of(scenario: Scenario, clearance: float, model: str):
    """The inflated obstacles as a shapely array; built in bulk when nothing is inflated."""
    obstacles = scenario.obstacles
    if clearance > 0 or any(o.holes for o in obstacles):
        out = np.empty(len(obstacles), dtype=object)
        out[:] = [inflated_obstacle(o, clearance, model) for o in obstacles]
        return out
    sizes = [len(o.polygon) for o in obstacles]
    if not sizes:
        return np.empty(0, dtype=object)
    coords = np.concatenate([np.asarray(o.polygon, dtype=float) for o in obstacles])
    rings = shapely.linearrings(coords, indices=np.repeat(np.arange(len(sizes)), sizes))
    return shapely.polygons(rings)


def _disjoint_inside(shapes, inner) -> bool:
    """True if no two shapes meet, none has a hole, and all lie strictly inside `inner`."""
    if len(shapes) == 0:
        return True
    if (shapely.get_num_interior_rings(shapes) > 0).any():
        return False
    if not (shapely.get_type_id(shapes) == 3).all():  # 3: Polygon
        return False
    if not shapely.contains_properly(inner, shapes).all():
        return False
    pairs = shapely.STRtree(shapes).query(shapes, predicate="intersects")
    return bool((pairs[0] == pairs[1]).all())


def _hole_rings(shapes, eps: float) -> list[np.ndarray]:
    """Exterior rings of disjoint shapes, clockwise, as holes of the free region (in bulk)."""
    if len(shapes) == 0:
        return []
    exteriors = shapely.get_exterior_ring(shapes)
    coords, index = shapely.get_coordinates(exteriors, return_index=True)
    counts = np.bincount(index, minlength=len(shapes))
    sizes = counts - 1                                    # without the closing point
    owner = np.repeat(np.arange(len(shapes)), sizes)
    first = np.repeat(np.cumsum(sizes) - sizes, sizes)    # each point's ring start, output
    k = np.arange(len(owner)) - first                     # position within its ring
    size = np.repeat(sizes, sizes)
    flip = np.repeat(shapely.is_ccw(exteriors), sizes)    # CCW rings are read backwards
    pts = coords[np.repeat(np.cumsum(counts) - counts, sizes) + np.where(flip, size - 1 - k, k)]
    prev = np.where(k == 0, first + size - 1, np.arange(len(pts)) - 1)
    keep = np.hypot(*(pts - pts[prev]).T) > eps           # drop GEOS near-duplicates
    kept = np.bincount(owner[keep], minlength=len(shapes))
    rings = np.split(pts[keep], np.cumsum(kept)[:-1])
    return [r for r in rings if len(r) >= 3]  # an obstacle below the tolerance cannot block


def free_space(scenario: Scenario, clearance: float, model: str = "hull_cut") -> FreeSpace:
    bounds = scenario.workspace.shrunk(clearance)
    eps = scenario.tolerance
    if bounds[0] > bounds[2] or bounds[1] > bounds[3]:
        return FreeSpace([], bounds, eps)
    inner = shapely_box(*bounds)
    shapes = _shapes_of(scenario, clearance, model)
    if _disjoint_inside(shapes, inner):  # the common case: holes in a box, no overlay needed
        x0, y0, x1, y1 = bounds
        outer = np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], dtype=float)
        return FreeSpace([[outer] + _hole_rings(shapes, eps)], bounds, eps, shapes=shapes)
    region = _opened_box(bounds, eps).difference(_opened_union(shapes, clearance, eps))
    parts = [c for c in getattr(region, "geoms", [region]) if not c.is_empty]
    # a piece thinner than the tolerance has no ring left (`rings_of`): it is not free space
    components = [rings for rings in (rings_of(c, eps) for c in parts) if rings]
    return FreeSpace(components, bounds, eps, region, shapes=shapes)


def _opened_box(bounds, eps: float):
    """The box grown by the hair: a corridor exactly 2r wide along a wall stays open."""
    hair = HAIR * eps
    x0, y0, x1, y1 = bounds
    return shapely_box(x0 - hair, y0 - hair, x1 + hair, y1 + hair)


def _opened_union(shapes, clearance: float, eps: float):
    """The union of the inflated obstacles with every zero-width passage opened by the hair.

    A disc keeps `clearance` from each obstacle, so each grown shape is eroded on its own
    before the union: two shapes that only touch (the obstacles exactly 2r apart) come apart,
    two that overlap stay joined. A point robot (no clearance to speak of) may not run
    between obstacles that share an edge, so there the union comes first and only the points
    where it pinches come apart.
    """
    hair = HAIR * eps
    if clearance > eps:
        return shapely.union_all(shapely.buffer(shapes, -hair, join_style="mitre"))
    return shapely.union_all(shapes).buffer(-hair, join_style="mitre")


def _drop_repeats(ring: np.ndarray, eps: float) -> np.ndarray:
    """Remove vertices within eps of their predecessor: GEOS can leave near-duplicates, and a
    duplicate would hide the corner's true neighbours from the tangent tests."""
    step = np.hypot(*(ring - np.roll(ring, 1, axis=0)).T)
    keep = step > eps
    return ring[keep] if keep.any() else ring[:1]


def rings_of(polygon, eps: float = 0.0) -> list[np.ndarray]:
    """A polygon's rings as (n, 2) arrays, oriented so that the polygon lies on their left:
    the exterior first, or none at all when the exterior has fewer than 3 vertices more than
    `eps` apart (the polygon is below the tolerance)."""
    p = orient(polygon, sign=1.0)  # exterior CCW, interiors CW
    rings = [np.asarray(p.exterior.coords)[:-1]]
    rings += [np.asarray(r.coords)[:-1] for r in p.interiors]
    rings = [_drop_repeats(r, eps) if len(r) else r for r in rings]
    if len(rings[0]) < 3:
        return []
    return [r for r in rings if len(r) >= 3]
