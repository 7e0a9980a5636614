"""Shared maps, scene builders and an independent (shapely-only) collision checker.

Every planner test reuses the same named scenes, and every returned path is checked by
`assert_collision_free`, which knows nothing about the planners' inflated models: it measures
the path against the *raw* obstacle polygons with shapely.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, settings
from shapely.geometry import LineString, Point, Polygon, box

import bitangent

settings.register_profile(
    "bitangent", deadline=None, max_examples=40, derandomize=True, database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
settings.load_profile("bitangent")

PLANNER_NAMES = ("pst", "vct", "visibility")
REL = 1e-9  # relative agreement of two lengths that should be equal


# -- building scenarios --------------------------------------------------------------------

def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def make_scenario(obstacles=(), start=(0.0, 0.0), goal=(10.0, 0.0), lo=(-20.0, -20.0),
                  hi=(30.0, 20.0), radius=0.0, margin=0.0):
    """A Scenario from plain polygons, or from dicts {"polygon": ..., "holes": ...}."""
    obs = []
    for i, o in enumerate(obstacles):
        d = dict(o) if isinstance(o, dict) else {"polygon": o}
        d.setdefault("id", f"o{i}")
        d["polygon"] = [list(map(float, p)) for p in d["polygon"]]
        if "holes" in d:
            d["holes"] = [[list(map(float, p)) for p in h] for h in d["holes"]]
        obs.append(d)
    return bitangent.Scenario.from_dict({
        "workspace": {"min": list(lo), "max": list(hi)},
        "robot": {"start": list(start), "goal": list(goal), "radius": radius,
                  "static_margin": margin},
        "obstacles": obs,
    })


def raw_union(scenario):
    shapes = [Polygon(o.polygon, o.holes) for o in scenario.obstacles]
    return shapely.union_all(shapes) if shapes else Polygon()


def scale_of(scenario) -> float:
    return scenario.workspace.diagonal


# -- the independent checker ---------------------------------------------------------------

def assert_collision_free(path, scenario, radius=None):
    """The path keeps `radius` (default: the robot's) from every raw obstacle and the walls.

    Independent of bitangent: shapely distance to the union of the raw polygons, and
    containment in the workspace rectangle shrunk by the radius.
    """
    r = scenario.robot.radius if radius is None else radius
    tol = 1e-7 * scale_of(scenario)
    assert len(path) >= 2, f"path too short: {path}"
    for p in path:
        assert all(math.isfinite(v) for v in p), path
    line = LineString(path)
    union = raw_union(scenario)
    if not union.is_empty:
        if r > 0:
            d = line.distance(union)
            assert d >= r - tol, f"path comes within {d} of an obstacle (radius {r}): {path}"
        core = union.buffer(-tol)  # a point robot may touch, not enter
        assert not line.intersects(core), f"path enters an obstacle: {path}"
    ws = scenario.workspace
    room = box(ws.min[0] + r, ws.min[1] + r, ws.max[0] - r, ws.max[1] - r).buffer(tol)
    assert room.covers(line), f"path leaves the workspace shrunk by {r}: {path}"


def brute_force_length(region, start, goal, scale):
    """Dijkstra (networkx) over S, G and every vertex of `region`, edges checked by covers."""
    import networkx as nx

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


def point_free_space(scenario):
    """The exact free space of a point robot: the workspace minus the raw obstacles."""
    ws = scenario.workspace
    return box(*ws.min, *ws.max).difference(raw_union(scenario))


# -- random scenes -------------------------------------------------------------------------

def random_star(rng, centre, radius, n=None):
    """A star-shaped (often non-convex) polygon around `centre`."""
    n = n or int(rng.integers(3, 8))
    # evenly spread angles with jitter: consecutive gaps stay below pi, so the ring is simple
    angles = (np.arange(n) + rng.uniform(-0.2, 0.2, n)) * 2 * math.pi / n
    rad = radius * rng.uniform(0.5, 1.0, n)
    return [(centre[0] + r * math.cos(a), centre[1] + r * math.sin(a)) for a, r in zip(angles, rad)]


def random_disjoint_scene(rng, n_obstacles, radius=0.0, start=(0.0, 0.0), goal=(20.0, 0.0),
                          gap=0.05):
    """Up to n disjoint random star-shaped obstacles near the start-goal line.

    S and G keep `radius` + `gap` from every obstacle's convex hull, so that they are valid
    for every planner's model.
    """
    placed = []
    clear = radius + gap
    for _ in range(200 * max(n_obstacles, 1)):
        if len(placed) >= n_obstacles:
            break
        c = (rng.uniform(2, 18), rng.uniform(-4, 4))
        poly = random_star(rng, c, rng.uniform(1.0, 3.5))
        shape = Polygon(poly)
        if not shape.is_valid or shape.area < 0.2:
            continue
        if any(shape.convex_hull.distance(Point(p)) <= clear for p in (start, goal)):
            continue
        if any(shape.distance(q) <= gap for q in placed):
            continue
        placed.append(shape)
    polys = [list(p.exterior.coords)[:-1] for p in placed]
    return make_scenario(polys, start, goal, lo=(-8, -14), hi=(28, 14), radius=radius)


def random_mixed_scene(rng, radius=0.0, n_max=8):
    """Non-convex, overlapping, touching obstacles and rings with holes on an integer grid
    (plus a few float stars); S and G sampled in the free space of a disc of `radius`."""
    lo, hi = (-3.0, -10.0), (23.0, 10.0)
    obs = []
    for _ in range(int(rng.integers(1, n_max + 1))):
        kind = int(rng.integers(0, 4))
        x, y = int(rng.integers(0, 16)), int(rng.integers(-6, 6))
        w, h = (int(v) for v in rng.integers(2, 6, 2))
        if kind == 0:
            obs.append(rect(x, y, x + w - 1, y + h - 1))
        elif kind == 1:   # an L
            obs.append([(x, y), (x + w, y), (x + w, y + 1), (x + 1, y + 1), (x + 1, y + h),
                        (x, y + h)])
        elif kind == 2:
            obs.append(random_star(rng, (x + rng.uniform(), y + rng.uniform()),
                                   rng.uniform(1, 3)))
        else:             # a ring
            w, h = w + 1, h + 1
            obs.append({"polygon": rect(x, y, x + w, y + h),
                        "holes": [rect(x + 1, y + 1, x + w - 1, y + h - 1)]})
    blocked = raw_union(make_scenario(obs, lo=lo, hi=hi))
    room = box(lo[0] + radius, lo[1] + radius, hi[0] - radius, hi[1] - radius).buffer(-0.05)
    ends = []
    while len(ends) < 2:
        p = (float(rng.uniform(lo[0], hi[0])), float(rng.uniform(lo[1], hi[1])))
        if room.contains(Point(p)) and blocked.distance(Point(p)) > radius + 0.05:
            ends.append(p)
    return make_scenario(obs, ends[0], ends[1], lo=lo, hi=hi, radius=radius)


# -- named scenes --------------------------------------------------------------------------

@pytest.fixture
def empty_scene():
    return make_scenario([], (1, 2), (9, 7), lo=(0, 0), hi=(10, 10))


@pytest.fixture
def square_scene():
    """A 2x2 square centred on the line S-G; the shortest path is analytic."""
    return make_scenario([rect(4, -1, 6, 1)], (0, 0), (10, 0), lo=(-5, -5), hi=(15, 5))


@pytest.fixture
def nonconvex_scene():
    """A U-shaped obstacle opening towards the start, and a star beyond it."""
    u = [(4, -3), (7, -3), (7, 3), (4, 3), (4, 2), (6, 2), (6, -2), (4, -2)]
    star = [(12, -1), (13, -3), (14, -1), (16, 0), (14, 1), (13, 3), (12, 1), (10, 0)]
    return make_scenario([u, star], (0, 0.3), (18, 0.2), lo=(-2, -8), hi=(20, 8))


@pytest.fixture
def touching_scene():
    """Squares sharing an edge and a corner, plus two overlapping rectangles."""
    return make_scenario([rect(4, -2, 6, 0), rect(4, 0, 6, 2), rect(6, 2, 8, 4),
                          rect(10, -3, 13, 1), rect(12, -1, 14, 3)],
                         (0, 0.5), (18, 0.5), lo=(-2, -8), hi=(20, 8))


@pytest.fixture
def holes_scene():
    """A square ring (polygon with a hole) in the way, and a goal inside a second ring."""
    ring = {"polygon": rect(4, -3, 10, 3), "holes": [rect(5, -2, 9, 2)]}
    return make_scenario([ring], (0, 0), (14, 1), lo=(-2, -8), hi=(18, 8))


@pytest.fixture
def enclosed_goal_scene():
    """The goal sits in the hole of a closed ring: no path exists."""
    ring = {"polygon": rect(8, -3, 14, 3), "holes": [rect(9, -2, 13, 2)]}
    return make_scenario([ring, rect(3, -1, 4, 1)], (0, 0), (11, 0), lo=(-2, -8), hi=(18, 8))
