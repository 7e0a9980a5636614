"""Adapters that run third-party 2D shortest-path planners on one scene.

Install (Python 3.11, Debian 12; tested versions in brackets; see
docs/performance_peers.md for details and measured numbers):

    apt-get update && apt-get install -y swig          # VisiLibity's build needs it
    pip install 'extremitypathfinder[numba]' pyvisgraph ompl visilibity
    #   extremitypathfinder 2.7.2 (+ numba 0.68.1, llvmlite 0.50.0, networkx, scipy)
    #   pyvisgraph 0.2.1 (pure Python, built from its sdist), ompl 2.0.1 (manylinux
    #   wheel with nanobind bindings), visilibity 1.0.10 (sdist compiled with swig+g++)
    # CAUTION: extremitypathfinder 2.7.x pins numpy<2, so this DOWNGRADES numpy
    # (2.4.6 -> 1.26.4 here).  shapely 2.2, scipy 1.17 and matplotlib 3.11 still
    # import and work; use a separate venv if the project must stay on numpy 2.

    # Optional, quiet VisiLibity (its shortest_path prints a debug trace of every
    # A* node: const bool PRINTING_DEBUG_DATA = true in the released source):
    pip download --no-deps --no-binary :all: visilibity==1.0.10 -d /tmp/vl
    cd /tmp/vl && tar xzf VisiLibity-1.0.10.tar.gz && cd VisiLibity-1.0.10
    sed -i '2136s/PRINTING_DEBUG_DATA = true/PRINTING_DEBUG_DATA = false/' visilibity.cpp
    pip install --force-reinstall --no-deps .

Every adapter has the signature ``run_<peer>(box, holes, start, goal, **kw)``
and returns a :class:`PeerResult`; preparation (graph building) and one query
are timed separately with ``time.perf_counter``.  Peers are imported lazily: a
missing one gives a result with ``error`` set instead of an exception.
Inputs follow the benchmark convention: ``box = (xmin, ymin, xmax, ymax)``,
holes simple, pairwise disjoint, counter-clockwise; each peer's own orientation
convention is applied here.
"""

from __future__ import annotations

import contextlib
import ctypes
import importlib
import math
import os
import sys
import time
from dataclasses import dataclass, field

from bitangent.testing import obstacle_core, polyline_length

PEER_MODULES = {
    "extremitypathfinder": "extremitypathfinder",
    "pyvisgraph": "pyvisgraph",
    "visilibity": "visilibity",
    "ompl_rrtstar": "ompl.geometric",
    "ompl_prmstar": "ompl.geometric",
}
EXACT_PEERS = ("extremitypathfinder", "pyvisgraph", "visilibity")


@dataclass
class PeerResult:
    name: str
    prepare_s: float
    query_s: float
    path: list = field(default_factory=list)
    length: float = math.inf
    error: str | None = None
    info: dict = field(default_factory=dict)  # peer-specific extras (graph size...)


def available_peers() -> list[str]:
    """Names of the peers whose module imports in this interpreter."""
    return [name for name in PEER_MODULES if peer_import_error(name) is None]


def peer_import_error(name: str) -> str | None:
    """Why ``name`` cannot be imported (``None`` if it can)."""
    try:
        importlib.import_module(PEER_MODULES[name])
    except Exception as exc:  # ImportError, or a broken binary extension
        return f"{type(exc).__name__}: {exc}"
    return None


def run_peer(name: str, box, holes, start, goal, **kw) -> PeerResult:
    """Dispatch by name; an exception inside a peer becomes ``error``."""
    runner = globals()[f"run_{name}"]
    try:
        return runner(box, holes, start, goal, **kw)
    except Exception as exc:
        return PeerResult(name, math.nan, math.nan, error=f"{type(exc).__name__}: {exc}")


# ---------------------------------------------------------------- helpers


def _ring(points, ccw: bool) -> list[tuple[float, float]]:
    """Vertices as float tuples, no closing duplicate, in the asked orientation."""
    ring = [(float(x), float(y)) for x, y in points]
    if ring[0] == ring[-1]:
        ring.pop()
    signed_area = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(ring, ring[1:] + ring[:1]))
    return ring if (signed_area > 0) == ccw else ring[::-1]


def _box_ring(box) -> list[tuple[float, float]]:
    xmin, ymin, xmax, ymax = map(float, box)
    return [(xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax)]  # CCW


def _missing(name: str) -> PeerResult | None:
    reason = peer_import_error(name)
    if reason is None:
        return None
    return PeerResult(name, math.nan, math.nan, error=f"not installed ({reason})")


def _result(name, prepare_s, query_s, path, **info) -> PeerResult:
    path = [(float(x), float(y)) for x, y in path]
    return PeerResult(name, prepare_s, query_s, path, polyline_length(path), None, info)


# ---------------------------------------------------- extremitypathfinder

_warmed_up: set[str] = set()


def _warm_up(name: str, runner) -> None:
    """Run a tiny scene once per process so JIT compilation / cache loading
    (numba for extremitypathfinder) is not charged to the first timed scene."""
    if name not in _warmed_up:
        _warmed_up.add(name)
        runner((0, 0, 4, 4), [[(1, 1), (3, 1), (3, 3), (1, 3)]], (0.5, 2), (3.5, 2), warmup=False)


def run_extremitypathfinder(box, holes, start, goal, warmup=True, validate=False, **_) -> PeerResult:
    """Reduced visibility graph (extremities only) + A* per query.

    Convention: boundary CCW, holes CW.  In 2.7.x ``store()`` already calls
    ``prepare()`` (a second ``prepare()`` only warns), so both are timed together.
    """
    name = "extremitypathfinder"
    if (missing := _missing(name)) is not None:
        return missing
    from extremitypathfinder import PolygonEnvironment

    if warmup:
        _warm_up(name, run_extremitypathfinder)
    boundary = _box_ring(box)
    cw_holes = [_ring(h, ccw=False) for h in holes]
    t0 = time.perf_counter()
    env = PolygonEnvironment()
    env.store(boundary, cw_holes, validate=validate)
    if not env.prepared:  # older releases need the explicit call
        env.prepare()
    t1 = time.perf_counter()
    path, length = env.find_shortest_path(tuple(start), tuple(goal))
    t2 = time.perf_counter()
    if not path:  # ([], None) when no path exists
        return PeerResult(name, t1 - t0, t2 - t1)
    return _result(name, t1 - t0, t2 - t1, path, reported_length=length, graph_edges=env.graph.number_of_edges())


# ------------------------------------------------------------- pyvisgraph


def run_pyvisgraph(box, holes, start, goal, **_) -> PeerResult:
    """Full visibility graph (rotational sweep, pure Python) + Dijkstra.

    pyvisgraph has no workspace boundary: it plans in the plane minus the holes.
    That gives the same optimum only while every obstacle lies strictly inside
    the box (true for ``bitangent.testing.benchmark_scene``); ``info['left_box']``
    flags it.
    It also hard-codes a sweep ray to x = 10000, so coordinates must stay below.
    """
    name = "pyvisgraph"
    if (missing := _missing(name)) is not None:
        return missing
    import pyvisgraph as vg

    polygons = [[vg.Point(x, y) for x, y in _ring(h, ccw=True)] for h in holes]
    t0 = time.perf_counter()
    graph = vg.VisGraph()
    graph.build(polygons, workers=1, status=False)  # status=False: no tqdm bar
    t1 = time.perf_counter()
    path = graph.shortest_path(vg.Point(*map(float, start)), vg.Point(*map(float, goal)))
    t2 = time.perf_counter()
    xy = [(p.x, p.y) for p in path]
    xmin, ymin, xmax, ymax = box
    left_box = any(not (xmin <= x <= xmax and ymin <= y <= ymax) for x, y in xy)
    return _result(name, t1 - t0, t2 - t1, xy, left_box=left_box, graph_edges=len(graph.visgraph.get_edges()))


# ------------------------------------------------------------- VisiLibity


@contextlib.contextmanager
def _stdout_to_devnull():
    """Point OS-level fd 1 at /dev/null, so C++ std::cout output is dropped.

    A Python-level redirect (contextlib.redirect_stdout) does not catch C++
    output.  The C stdio buffer is flushed before fd 1 is restored, otherwise
    buffered trace text would be written to the real stdout afterwards.  The
    trace is still formatted, so the query time includes that cost; install the
    quiet build (see the header) to remove it.
    """
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    libc.fflush(None)
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        libc.fflush(None)
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def run_visilibity(box, holes, start, goal, epsilon=None, **_) -> PeerResult:
    """Visibility graph of the environment + A* per query (C++ via SWIG).

    Convention: outer boundary CCW, holes CW, and an ``epsilon`` for its robust
    predicates (default 1e-9 times the box diagonal).  Both the query and its
    fd redirection are inside the timed region (the redirect costs ~10 us).
    """
    name = "visilibity"
    if (missing := _missing(name)) is not None:
        return missing
    import visilibity as vis

    if epsilon is None:
        epsilon = 1e-9 * math.hypot(box[2] - box[0], box[3] - box[1])
    rings = [_box_ring(box)] + [_ring(h, ccw=False) for h in holes]
    t0 = time.perf_counter()
    env = vis.Environment([vis.Polygon([vis.Point(x, y) for x, y in r]) for r in rings])
    graph = vis.Visibility_Graph(env, epsilon)
    t1 = time.perf_counter()
    if not env.is_valid(epsilon):  # checked outside the timing: it is O(n^2)
        return PeerResult(name, t1 - t0, math.nan, error="Environment.is_valid(epsilon) is False")
    p_start, p_goal = vis.Point(*map(float, start)), vis.Point(*map(float, goal))
    t2 = time.perf_counter()
    with _stdout_to_devnull():
        polyline = env.shortest_path(p_start, p_goal, graph, epsilon)
    t3 = time.perf_counter()
    xy = [(p.x(), p.y()) for p in polyline.path()]
    return _result(name, t1 - t0, t3 - t2, xy, reported_length=polyline.length(), graph_vertices=graph.n())


# ------------------------------------------------------------------- OMPL


def _ompl_planner(box, holes, start, goal, planner_name, time_limit, seed):
    """Build an OMPL problem whose collision model is the exact obstacle union.

    States are valid outside the obstacles eroded by tol (the oracle's
    ``obstacle_core``, so OMPL and the oracle agree on what is inside); a motion
    is valid if the whole straight segment misses them, tested by shapely instead
    of OMPL's default discretised checker, so no returned edge can cut a corner.
    """
    from ompl import base as ob, geometric as og, util as ou
    from shapely.geometry import LineString, Point

    ou.setLogLevel(ou.LogLevel.LOG_WARN)  # RRT*/PRM* log progress at INFO
    if seed is not None and "ompl_seeded" not in _warmed_up:
        # Only honoured before OMPL creates its first RNG, i.e. once per process;
        # OMPL rejects 0 (and would warn and use 1), so map 0 to 1 ourselves.
        ou.RNG.setSeed(int(seed) or 1)
        _warmed_up.add("ompl_seeded")
    xmin, ymin, xmax, ymax = map(float, box)
    obstacles = obstacle_core(holes, 1e-9 * math.hypot(xmax - xmin, ymax - ymin))

    class SegmentValidator(ob.MotionValidator):
        calls = 0  # OMPL's own counters stay 0 for a Python override, so count here

        def checkMotion(self, a, b, *_):
            self.calls += 1
            return not obstacles.intersects(LineString([(a[0], a[1]), (b[0], b[1])]))

    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, xmin), bounds.setHigh(0, xmax), bounds.setLow(1, ymin), bounds.setHigh(1, ymax)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(lambda s: not obstacles.intersects(Point(s[0], s[1])))
    validator = SegmentValidator(si)
    si.setMotionValidator(validator)
    si.setup()
    pdef = ob.ProblemDefinition(si)
    s, g = si.allocState(), si.allocState()
    s[0], s[1] = map(float, start)
    g[0], g[1] = map(float, goal)
    pdef.setStartAndGoalStates(s, g)
    pdef.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    planner = getattr(og, planner_name)(si)
    planner.setProblemDefinition(pdef)
    planner.setup()
    # Keep every object alive until the query ends (nanobind holds no strong refs).
    return planner, pdef, (space, si, validator, s, g)


def _run_ompl(name, planner_name, box, holes, start, goal, time_limit=0.5, seed=None, **_):
    if (missing := _missing(name)) is not None:
        return missing
    t0 = time.perf_counter()
    planner, pdef, keep_alive = _ompl_planner(box, holes, start, goal, planner_name, time_limit, seed)
    t1 = time.perf_counter()
    status = planner.solve(float(time_limit))  # anytime planners: runs the whole budget
    t2 = time.perf_counter()
    validator = keep_alive[2]
    info = {"status": status.asString(), "motions_checked": validator.calls}
    if not pdef.hasExactSolution():  # an approximate solution does not reach the goal
        return PeerResult(name, t1 - t0, t2 - t1, info=info)
    solution = pdef.getSolutionPath()
    xy = [(solution.getState(i)[0], solution.getState(i)[1]) for i in range(solution.getStateCount())]
    return _result(name, t1 - t0, t2 - t1, xy, **info)


def run_ompl_rrtstar(box, holes, start, goal, time_limit=0.5, seed=None, **kw) -> PeerResult:
    """OMPL RRT* for a fixed ``time_limit`` (seconds); asymptotically optimal."""
    return _run_ompl("ompl_rrtstar", "RRTstar", box, holes, start, goal, time_limit, seed, **kw)


def run_ompl_prmstar(box, holes, start, goal, time_limit=0.5, seed=None, **kw) -> PeerResult:
    """OMPL PRM* for a fixed ``time_limit`` (seconds); asymptotically optimal."""
    return _run_ompl("ompl_prmstar", "PRMstar", box, holes, start, goal, time_limit, seed, **kw)
