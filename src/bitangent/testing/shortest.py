"""Reference shortest lengths, found by brute force without bitangent's planners."""

from __future__ import annotations

import math

from shapely.geometry import LineString, box

from ..errors import require
from .collision import raw_union

__all__ = ["brute_force_length", "point_free_space"]


def point_free_space(scenario):
    """The exact free space of a point robot: the workspace minus the raw obstacles."""
    ws = scenario.workspace
    return box(*ws.min, *ws.max).difference(raw_union(scenario))


def brute_force_length(region, start, goal, scale) -> float:
    """Shortest length from `start` to `goal` inside the shapely `region` (inf if none).

    Dijkstra (networkx, from the dev extra, imported here) over S, G and every vertex of
    `region`, with an edge wherever the region grown by 1e-9 * `scale` covers the segment.
    Quadratically many covers tests: for scenes of a few dozen vertices.
    """
    nx = require("networkx", "dev", "brute_force_length")
    tol = 1e-9 * scale
    fat = region.buffer(tol)
    pts = [tuple(start), tuple(goal)]
    for poly in getattr(region, "geoms", [region]):
        for ring in [poly.exterior, *poly.interiors]:
            pts += [tuple(c) for c in list(ring.coords)[:-1]]
    pts = list(dict.fromkeys(pts))
    g = nx.Graph()
    g.add_nodes_from(range(len(pts)))
    for i in range(len(pts)):
        for j in range(i + 1, len(pts)):
            if fat.covers(LineString([pts[i], pts[j]])):
                g.add_edge(i, j, weight=math.dist(pts[i], pts[j]))
    try:
        return nx.dijkstra_path_length(g, 0, 1)
    except nx.NetworkXNoPath:
        return math.inf
