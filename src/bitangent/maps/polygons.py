"""Blocked cells to polygons, in cell units (a cell is the unit square [c, c+1] x [i, i+1],
row i counted from the bottom).

`cell_union`: the exact union of the blocked cells. Each row's runs of blocked cells become
rectangles, which shapely unites; every coordinate is a whole number and every edge is
axis-parallel, so the overlay is exact: the result *is* the cells, nothing added or lost.

`simplified`: fewer vertices, within a bounded error, still holding every blocked cell:

1. grow the exact union by `GROW` x tol (mitre joins, so a square corner stays one vertex:
   every cell is then at least GROW x tol inside the grown boundary, which is nowhere
   further than GROW x tol x sqrt(2) from the cells);
2. simplify that by `SIMPLIFY` x tol < GROW x tol (Douglas-Peucker, topology kept), which
   moves the boundary by less than the growth, so the cells stay inside;
3. where a simplified polygon is found (by shapely's exact predicate) not to contain its
   cells, unite it with them;
4. check that it stays within BOUND x tol (0.95 tol) of its cells: it must lie inside the
   cells grown by that (shapely's buffer, whose arcs are inscribed chords, so lying inside
   it is stricter than lying within that distance). Where it does not, the exact cells are kept instead.

So both halves of the guarantee are checked, not hoped for: every blocked cell is inside a
polygon, and every point of a polygon is within tol of a blocked cell (the Hausdorff
distance between the two, as the cells lie inside). Growing first is what lets the
simplified boundary cut corners without cutting cells; it also closes gaps between blocked
cells narrower than 2 x GROW x tol = 0.8 tol (a conservative change: free space only
shrinks). A polygon that simplifying would not make smaller is kept exact.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon

from ..errors import ScenarioError

__all__ = ["cell_union", "simplified", "polygons_of", "row_runs", "GROW", "SIMPLIFY",
           "MAX_RUNS", "BOUND", "tiled"]

GROW, SIMPLIFY = 0.4, 0.38  # SIMPLIFY < GROW keeps the cells in
BOUND = GROW * 2 ** 0.5 + SIMPLIFY  # a mitre corner is GROW x sqrt(2) out: 0.946
MAX_RUNS = 200_000  # as many as the scenario's vertex cap: more is refused, never left to hang


def row_runs(mask: np.ndarray) -> np.ndarray:
    """(row, first column, column after the last) of every run of True cells."""
    padded = np.zeros((mask.shape[0], mask.shape[1] + 2), np.int8)
    padded[:, 1:-1] = mask
    steps = np.diff(padded, axis=1)
    rows, starts = np.nonzero(steps == 1)
    _, ends = np.nonzero(steps == -1)
    return np.column_stack([rows, starts, ends])


def cell_union(mask: np.ndarray) -> list[Polygon]:
    """The exact union of the True cells of `mask` (row 0 at the bottom), one polygon per
    connected part (cells touching only at a corner are joined), without collinear
    vertices."""
    runs = row_runs(mask)
    if len(runs) > MAX_RUNS:
        raise ScenarioError(f"{len(runs)} runs of blocked cells exceed the limit of "
                            f"{MAX_RUNS}; use a coarser map (fewer, larger cells)", "image")
    if not len(runs):
        return []
    boxes = shapely.box(runs[:, 1], runs[:, 0], runs[:, 2], runs[:, 0] + 1)
    return polygons_of(shapely.union_all(boxes).simplify(0))


def polygons_of(geometry) -> list[Polygon]:
    """The polygons of a geometry (a Polygon, MultiPolygon or collection), empty ones out."""
    parts = shapely.get_parts(geometry)
    return [p for p in parts if isinstance(p, Polygon) and not p.is_empty] + [
        q for p in parts if isinstance(p, MultiPolygon) for q in p.geoms]


def simplified(exact: list[Polygon], tol: float) -> tuple[list[Polygon], float]:
    """The polygons simplified within `tol` (cell units), each containing its exact cells
    and inside them grown by `BOUND` x tol; touching results are united. Also the largest
    distance from a simplified vertex to the cells (a lower bound on the error, which the
    check bounds above by BOUND x tol)."""
    if tol <= 0 or not exact:
        return exact, 0.0
    out, vertex_error = [], 0.0
    for cells in exact:
        grown = cells.buffer(GROW * tol, join_style="mitre", mitre_limit=1.5)
        simple = shapely.make_valid(grown.simplify(SIMPLIFY * tol, preserve_topology=True))
        if not simple.contains(cells):
            simple = simple.union(cells)
        if not cells.buffer(BOUND * tol).contains(simple):  # not seen to happen
            simple = cells
        if shapely.get_num_coordinates(simple) >= shapely.get_num_coordinates(cells):
            simple = cells  # nothing gained (a rectangle would only lose its corners)
        vertices = shapely.points(shapely.get_coordinates(simple))
        vertex_error = max(vertex_error, float(shapely.distance(vertices, cells).max()))
        out.append(simple)
    return polygons_of(shapely.union_all(out)), vertex_error


def tiled(polygons: list[Polygon], size: float, metres: float = 1.0) -> list[Polygon]:
    """The polygons cut along a square grid of `size` (cell units) into pieces, which cover
    exactly what the polygons did. The hull-based planners (PST, VCT) plan round each piece's
    hull, so walls cut into pieces stay walls, where a wall round a room would fill it. More
    than MAX_RUNS tiles are refused, naming (in `metres` per cell) a size that fits."""
    if size <= 0 or not polygons:
        return polygons
    x0, y0, x1, y1 = shapely.total_bounds(polygons)
    count = math.ceil((x1 - x0) / size + 1) * math.ceil((y1 - y0) / size + 1)
    if count > MAX_RUNS:
        fits = size * math.sqrt(count / MAX_RUNS) * 1.1 * metres
        raise ScenarioError(f"a tile of {size * metres:g} m cuts the map into about {count} "
                            f"tiles, more than {MAX_RUNS}; give a tile of at least "
                            f"{fits:.3g} m", "tile")
    xs = np.arange(np.floor(x0 / size) * size, x1, size)
    ys = np.arange(np.floor(y0 / size) * size, y1, size)
    gx, gy = (a.ravel() for a in np.meshgrid(xs, ys))
    tiles = shapely.box(gx, gy, gx + size, gy + size)
    tree = shapely.STRtree(tiles)
    pieces = []
    for polygon in polygons:
        for tile in tiles[tree.query(polygon, predicate="intersects")]:
            pieces += polygons_of(shapely.intersection(polygon, tile))
    return [p for p in pieces if p.area > 0]
