"""With hindsight: the crowd benchmark's pairs searched knowing the recording ahead.

What a robot that knew the future could do, and where no robot could run clean at all. Not
a method (no robot knows the future): a bound to set the online robot's figures against.

    python benchmarks/hindsight.py --pairs 100 --max-accel none 1.0 --out docs/hindsight.csv \
        --against docs/crowds.csv
    python benchmarks/hindsight.py --from docs/hindsight.csv --against docs/crowds.csv

The same seeded pairs as `crowds.py` (same seed, same generator). For each, a search against
the *true* future of every person (the recording), on a grid of cells CELL apart, clear of
each person's disc by MARGIN more at the middle and the end of each step, and of the walls:

* no limit (`unlimited`): every cell the robot can be in at each step (one step at top speed
  from a cell of the step before, or standing), until one reaches the goal: the earliest
  arrival the grid allows (a breadth-first wave, complete on the grid);
* with a limit (`limited`): ways that keep their velocity (turned by at most max_accel * dt a
  step towards one of 8 directions, braked, or kept), one per square of position and
  velocity, the BEAM nearest the goal at each step (by the grid's distance round the walls);
  incomplete: a pair it fails may still have a clean run. Its last move into the goal is
  made from within ARRIVE at walking pace (at most ARRIVE_SPEED), not held to the limit.

Every way found is then judged as every method is in `crowds.py` (`judged`: the exact gap to
the recording and to the walls), so "clean" here is a checked clean run, not the search's own
word: the count of clean pairs is a lower bound on what any robot could reach. Two proofs
bound it from above, each for a robot that starts at rest: `trapped` (someone reaches the
start before the robot can leave it) and `relaxed` (a robot freer than the real one cannot
stay clear for TRAP_WINDOW seconds). `--against` sets a crowds.py CSV of the same pairs
against the bound; `--from` prints that from a CSV written before, without running.
"""

from __future__ import annotations

import argparse
import csv
import math
import statistics
import sys
from pathlib import Path

import numpy as np
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from bitangent.motion import Trajectory
from bitangent.online.wavefront import static_test
from bitangent.planners import get_planner
from bitangent.run.people import movers_of

sys.path.insert(0, str(Path(__file__).parent))
import crowds  # noqa: E402

CELL = {None: 0.04, "limited": 0.02}  # metres between grid cells, without and with a limit
MARGIN = 0.04  # metres kept from each disc beyond touching (the motion between checks)
BEAM = 6000  # ways kept at each step under a limit
# one way kept per square of position and of velocity (metres, m/s): fine velocities keep
# the first second's ways apart (all within millimetres of the start), coarse ones keep the
# beam spread later; each is tried in turn until one finds a way
KEYS = ((0.12, 0.05), (0.12, 0.2), (0.24, 0.1))
ARRIVE, ARRIVE_SPEED = 0.15, 0.3  # metres, m/s: where a limited way may end its run
_TRIED = 20  # ways within ARRIVE whose approach is tried at each step
MAX_TIME = 60.0  # seconds
RELAXED_CELL = 0.02  # metres, the grid of `relaxed`
WALL_MARGIN = 0.04  # metres: a limited way's cells keep this far inside the free space
SNAP = math.sqrt(2.0)  # cells: a point and its cell's centre are at most half this apart
TRAP_WINDOW = 3.0  # seconds after the start in which `trapped` looks


class Grid:
    """The scene's cells, which are free of the walls, and each one's distance to the goal
    round the walls (8-neighbour, metres)."""

    def __init__(self, scenario, cell: float, erode: float = 0.0):
        r, self.cell = scenario.robot, cell
        free = static_test(get_planner("visibility").prepare(scenario))
        (x0, y0), (x1, y1) = scenario.workspace.min, scenario.workspace.max
        start = np.asarray(r.start, float)  # a cell's centre: the way starts exactly there
        self.origin = start - cell * np.floor((start - [x0, y0]) / cell)
        self.shape = (int((x1 - x0) / cell) + 1, int((y1 - y0) / cell) + 1)
        ij = np.indices(self.shape).reshape(2, -1).T
        self.free = free(self.origin + ij * cell).reshape(self.shape)
        if erode > 0:  # cells this far inside the free space only
            k = int(math.ceil(erode / cell))
            di, dj = np.mgrid[-k:k + 1, -k:k + 1]
            self.free = ndimage.binary_erosion(self.free, np.hypot(di, dj) <= k,
                                               border_value=1)
        self.goal = np.asarray(r.goal, float)
        # the goal's cell counts as free: its centre may lie in a wall's grown outline when
        # the goal is next to it; a way then goes to the goal itself instead (`unlimited`)
        goal_cell = tuple(self.cell_of(self.goal[None])[0])
        self.goal_cell_free = bool(self.free[goal_cell])
        self.free[goal_cell] = True
        self.togo = _distance_field(self.free, goal_cell, cell)

    def cell_of(self, xy) -> np.ndarray:
        return np.rint((np.asarray(xy, float) - self.origin) / self.cell).astype(int)

    def inside(self, ij) -> np.ndarray:
        return (ij >= 0).all(axis=-1) & (ij < self.shape).all(axis=-1)


def _distance_field(free: np.ndarray, goal, cell: float) -> np.ndarray:
    """Metres from every free cell to `goal` (i, j) by 8-neighbour moves among free cells."""
    n = free.size
    idx = np.arange(n).reshape(free.shape)
    rows, cols, w = [], [], []
    for di, dj in ((0, 1), (1, 0), (1, 1), (1, -1)):
        a_, b_ = _shifted(idx, -di, -dj).ravel(), _shifted(idx, di, dj).ravel()
        both = free.ravel()[a_] & free.ravel()[b_]
        rows.append(a_[both])
        cols.append(b_[both])
        w.append(np.full(both.sum(), cell * math.hypot(di, dj)))
    graph = coo_matrix((np.concatenate(w), (np.concatenate(rows), np.concatenate(cols))),
                       shape=(n, n)).tocsr()
    dist = dijkstra(graph, directed=False, indices=int(idx[tuple(goal)]))
    return dist.reshape(free.shape)


def _shifted(a: np.ndarray, di: int, dj: int) -> np.ndarray:
    """`a` without its first di rows and dj columns (its last ones when negative), so that
    `_shifted(a, -di, -dj)` and `_shifted(a, di, dj)` hold each cell and its neighbour
    (di, dj) on, element for element."""
    n0, n1 = a.shape
    return a[max(0, di):n0 + min(0, di), max(0, dj):n1 + min(0, dj)]


class Crowd:
    """Which cells each person's disc, grown by the robot's radius and `grow` metres, covers
    at a time: a stencil stamped at each present person's centre (its cell's centre). The
    searches grow it by MARGIN and the snapping of both centres to cells, so a cell it leaves
    free is clear; `relaxed` shrinks it by that snapping, so a cell it covers is in contact
    wherever in it the robot is."""

    def __init__(self, scenario, grid: Grid, grow: float | None = None):
        self.movers, self.grid = movers_of(scenario), grid
        cell = grid.cell
        grow = MARGIN + SNAP * cell if grow is None else grow
        reach = scenario.robot.radius + max((m.radius for m in self.movers), default=0) + grow
        k = int(math.ceil(max(reach, 0.0) / cell))
        di, dj = np.mgrid[-k:k + 1, -k:k + 1]
        self.radii = {m.id: scenario.robot.radius + m.radius + grow for m in self.movers}
        self.stencils = {}
        for m in self.movers:
            keep = np.hypot(di, dj) * cell <= self.radii[m.id]
            self.stencils[m.id] = (di[keep], dj[keep])

    def blocked(self, step: float) -> np.ndarray:
        """Cells covered at time `step` (in robot steps)."""
        out = np.zeros(self.grid.shape, bool)
        t = np.array([step])
        for m in self.movers:
            if not m.present(t)[0]:
                continue
            c = self.grid.cell_of(m.track(t))[0]
            di, dj = self.stencils[m.id]
            i, j = c[0] + di, c[1] + dj
            ok = (i >= 0) & (j >= 0) & (i < out.shape[0]) & (j < out.shape[1])
            out[i[ok], j[ok]] = True
        return out

    def covers(self, step: float, ij) -> bool:
        """Whether cell `ij` is covered at time `step`: `blocked(step)[ij]`, for one cell."""
        t = np.array([step])
        for m in self.movers:
            if m.present(t)[0]:
                offset = np.asarray(ij) - self.grid.cell_of(m.track(t))[0]
                if np.hypot(*offset) * self.grid.cell <= self.radii[m.id]:
                    return True
        return False


def unlimited(scenario):
    """The earliest way on the grid (no limit): (trajectory, arrived)."""
    r = scenario.robot
    grid = Grid(scenario, CELL[None])
    crowd = Crowd(scenario, grid)
    step_length = r.max_speed * r.dt
    k = int(math.floor(step_length / grid.cell))
    di, dj = np.mgrid[-k:k + 1, -k:k + 1]
    foot = np.hypot(di, dj) * grid.cell <= step_length
    start, goal = grid.cell_of(np.array([r.start]))[0], grid.cell_of(grid.goal[None])[0]
    reached = [np.zeros(grid.shape, bool)]
    reached[0][tuple(start)] = True
    for step in range(1, int(MAX_TIME / r.dt) + 1):
        now = ndimage.binary_dilation(reached[-1], foot) & grid.free
        now &= ~crowd.blocked(step - 0.5) & ~crowd.blocked(step)
        if not now.any():
            break
        reached.append(now)
        if now[tuple(goal)]:
            xy = grid.origin + _backwards(reached, goal, foot) * grid.cell
            if not grid.goal_cell_free:  # from the cell before, straight to the goal
                xy = xy[:-1]
            knots = np.arange(len(xy), dtype=float)
            last = float(np.hypot(*(grid.goal - xy[-1]))) / step_length
            if last > 0:
                knots, xy = np.append(knots, knots[-1] + last), np.vstack([xy, grid.goal])
            return Trajectory(knots, xy), True
    return _stood(r), False


def _stood(robot) -> Trajectory:
    """The way of a search that found none: the robot stands at its start."""
    return Trajectory(np.array([0.0, 1.0]), np.array([robot.start, robot.start], float))


def relaxed(scenario) -> bool:
    """Whether a robot freer than the real one stays clear of everyone for the first
    TRAP_WINDOW seconds (or reaches the goal sooner): False proves that no robot starting at
    rest can. It takes any velocity at once, but no faster than the limit lets it speed up
    from rest (max_accel * dt * n after n steps; top speed without a limit), ignores the
    walls, and meets a person only when its cell lies wholly in their disc at a step's end.
    Each step it may move to any cell within its step plus SNAP cells, and it stays within
    the farthest it could be from the start (`_reach`): every cell a real clean run can be in
    at a step is reached. On a grid of RELAXED_CELL around the start."""
    r, cell = scenario.robot, RELAXED_CELL
    start, goal = np.asarray(r.start, float), np.asarray(r.goal, float)
    steps = int(round(TRAP_WINDOW / r.dt))
    reach = _reach(r, steps)
    k = int(math.ceil(reach[-1] / cell)) + 2
    offsets = cell * np.arange(-k, k + 1)
    grid = start + np.stack(np.meshgrid(offsets, offsets, indexing="ij"), axis=-1)
    from_start = np.hypot(*(grid - start).transpose(2, 0, 1))
    movers = movers_of(scenario)
    reached = np.zeros(from_start.shape, bool)
    reached[k, k] = True
    for n in range(1, steps + 1):
        move = (reach[n] - reach[n - 1]) + SNAP * cell
        reached = ndimage.distance_transform_edt(~reached) * cell <= move + 1e-12
        reached &= from_start <= reach[n] + SNAP / 2 * cell
        t = np.array([float(n)])
        for m in movers:
            inner = r.radius + m.radius - SNAP / 2 * cell  # the whole cell inside
            if m.present(t)[0] and np.hypot(*(m.track(t)[0] - start)) < reach[n] + inner + cell:
                reached &= np.hypot(*(grid - m.track(t)[0]).transpose(2, 0, 1)) > inner
        if not reached.any():
            return False
        if np.hypot(*(goal - start)) <= reach[n] and \
                reached[tuple(np.rint((goal - start) / cell).astype(int) + k)]:
            return True
    return True


def _reach(robot, steps: int) -> np.ndarray:
    """How far from the start a robot that starts at rest can be after 0..steps steps:
    speeding up at the limit every step (at most top speed), dt² a n(n + 1) / 2 early on."""
    accel = math.inf if robot.max_accel is None else robot.max_accel
    speeds = np.minimum(accel * robot.dt * np.arange(1, steps + 1), robot.max_speed)
    return robot.dt * np.concatenate([[0.0], np.cumsum(speeds)])


def _backwards(reached, goal, foot) -> np.ndarray:
    """The cells from the start to `goal`, each a reached cell within one move of the next,
    the one nearest to it (standing when it can)."""
    k = foot.shape[0] // 2
    di, dj = np.nonzero(foot)
    di, dj = di - k, dj - k
    order = np.argsort(np.hypot(di, dj), kind="stable")
    di, dj = di[order], dj[order]
    path = [np.asarray(goal)]
    for mask in reversed(reached[:-1]):
        i, j = path[-1]
        a, b = i + di, j + dj
        ok = (a >= 0) & (b >= 0) & (a < mask.shape[0]) & (b < mask.shape[1])
        hit = np.flatnonzero(ok)[mask[a[ok], b[ok]]]
        path.append(np.array([a[hit[0]], b[hit[0]]]))
    return np.array(path[::-1])


def limited(scenario):
    """A beam of ways that keep their velocity within the limit: (trajectory, arrived), the
    first way found by the beam of each of KEYS in turn."""
    grid = Grid(scenario, CELL["limited"], erode=WALL_MARGIN)
    crowd = Crowd(scenario, grid)
    for key in KEYS:
        traj, arrived = _beam(scenario, grid, crowd, *key)
        if arrived:
            break
    return traj, arrived


def _beam(scenario, grid, crowd, key_size: float, key_speed: float):
    r = scenario.robot
    dv, dt = r.max_accel * r.dt, r.dt
    angles = np.arange(8) * math.pi / 4
    turns = dv * np.column_stack([np.cos(angles), np.sin(angles)])
    xy, v = np.array([r.start], float), np.zeros((1, 2))
    history = []
    for step in range(1, int(MAX_TIME / dt) + 1):
        n = np.linalg.norm(v, axis=1, keepdims=True)
        brake = -v * np.minimum(1.0, dv / np.maximum(n, 1e-300))
        changes = np.concatenate([np.zeros((len(v), 1, 2)), brake[:, None],
                                  np.broadcast_to(turns, (len(v), 8, 2))], axis=1)
        nv = v[:, None] + changes
        speed = np.linalg.norm(nv, axis=-1, keepdims=True)
        nv = nv * np.where(speed > r.max_speed, r.max_speed / np.maximum(speed, 1e-300), 1.0)
        nv = nv.reshape(-1, 2)
        parent = np.repeat(np.arange(len(v)), changes.shape[1])
        nxy = xy[parent] + nv * dt
        mid = grid.cell_of(xy[parent] + nv * dt / 2)
        end = grid.cell_of(nxy)
        ok = grid.inside(mid) & grid.inside(end)
        mid, end = mid[ok], end[ok]
        half, full = crowd.blocked(step - 0.5), crowd.blocked(step)
        good = grid.free[mid[:, 0], mid[:, 1]] & grid.free[end[:, 0], end[:, 1]] & \
            ~half[mid[:, 0], mid[:, 1]] & ~full[end[:, 0], end[:, 1]]
        rows = np.flatnonzero(ok)[good]
        if not len(rows):
            break
        nxy, nv, parent, end = nxy[rows], nv[rows], parent[rows], end[good]
        togo = grid.togo[end[:, 0], end[:, 1]]
        done = np.flatnonzero((np.hypot(*(nxy - grid.goal).T) <= ARRIVE) &
                              (np.linalg.norm(nv, axis=1) <= ARRIVE_SPEED))
        history.append((nxy, parent))
        for row in done[:_TRIED]:
            if _approach_clear(nxy[row], grid, crowd, step, dt):
                return _limited_way(history, int(row), r, grid.goal, dt), True
        order = np.argsort(togo, kind="stable")
        vk = np.floor(nv[order] / key_speed).astype(np.int64) + 64
        pk = end[order] // max(1, round(key_size / grid.cell))
        key = ((pk[:, 0].astype(np.int64) * grid.shape[1] + pk[:, 1]) * 128 +
               vk[:, 0]) * 128 + vk[:, 1]
        _, first = np.unique(key, return_index=True)
        keep = order[np.sort(first)][:BEAM]
        keep = keep[np.isfinite(togo[keep])]
        history[-1] = (nxy[keep], parent[keep])
        xy, v = nxy[keep], nv[keep]
    return _stood(r), False


def _approach_clear(xy, grid, crowd, step: int, dt: float) -> bool:
    """Whether the straight approach from xy to the goal at ARRIVE_SPEED, which a way that
    arrives ends with, keeps clear: its cells at every half step."""
    length = float(np.hypot(*(grid.goal - xy)))
    halves = max(1, int(math.ceil(2 * length / (ARRIVE_SPEED * dt))))
    for h in range(1, halves + 1):
        c = grid.cell_of(xy + (grid.goal - xy) * min(1.0, h * ARRIVE_SPEED * dt / 2 / length))
        if crowd.covers(step + h / 2, c):
            return False
    return True


def _limited_way(history, row, robot, goal, dt):
    points = []
    for positions, parents in reversed(history):
        points.append(positions[row])
        row = parents[row]
    points = [np.asarray(robot.start, float)] + points[::-1]
    last = float(np.hypot(*(goal - points[-1])))
    knots = list(np.arange(len(points), dtype=float))
    knots.append(knots[-1] + last / ARRIVE_SPEED / dt)
    points.append(goal)
    return Trajectory(np.array(knots), np.array(points))


def trapped(scenario):
    """(who, when in seconds) when no robot that starts at rest can avoid someone, else None:
    a person whose centre comes within r + r_p - R(t) of the start, where R(t) bounds how far
    the robot can be from it at time t (top speed times t without a limit; under one, the
    distance of speeding up at the limit every step, dt² a n(n + 1) / 2 after n steps, at
    most top speed a step). The whole disc it can be in is then inside the person's, a proof
    independent of any search. Checked every 0.01 s of the first TRAP_WINDOW seconds."""
    r = scenario.robot
    t = np.arange(0.0, TRAP_WINDOW + 1e-9, 0.01)  # seconds
    n = np.ceil(t / r.dt - 1e-9)  # the step each instant falls in
    reach = _reach(r, int(n.max()))[n.astype(int)]
    start, steps = np.asarray(r.start, float), t / r.dt
    for m in movers_of(scenario):
        here = m.present(steps)
        if not here.any():
            continue
        gap = np.hypot(*(m.track(steps[here]) - start).T) - (r.radius + m.radius - reach[here])
        if (gap < 0).any():
            return m.id, float(t[here][np.argmax(gap < 0)])
    return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", type=int, default=100, help="pairs per scene")
    ap.add_argument("--seed", type=int, default=20240011)
    ap.add_argument("--max-accel", nargs="+", type=crowds.acceleration, default=[None],
                    metavar="A", help="acceleration limits, m/s² ('none': instant)")
    ap.add_argument("--out", type=Path, default=Path("hindsight.csv"))
    ap.add_argument("--against", type=Path, metavar="CROWDS_CSV",
                    help="a crowds.py CSV of the same pairs, to set its methods against")
    ap.add_argument("--from", dest="done", type=Path, metavar="HINDSIGHT_CSV",
                    help="summarise this script's CSV instead of running (its --max-accel "
                         "values)")
    a = ap.parse_args(argv)
    for path in (a.against, a.done):
        if path is not None and not path.is_file():
            ap.error(f"no such file: {path}")
    theirs = _read(a.against) if a.against else []
    if a.done:
        _print_summaries(_read(a.done), theirs)
        return 0
    rng = np.random.default_rng(a.seed)
    rows = []
    for scene in crowds.SCENES:
        for t0, sc in crowds.pairs(scene, rng, a.pairs, 40 * a.pairs):
            for accel in a.max_accel:
                s = sc.with_robot(max_accel=accel)
                traj, arrived = (unlimited if accel is None else limited)(s)
                m = crowds.judged(s, traj, arrived, [0.0])
                trap = trapped(s)
                possible = trap is None and relaxed(s)  # each a proof when it says no
                rows.append({"scene": scene, "t0": round(t0, 3), "method": "hindsight",
                             "max_accel": "" if accel is None else accel,
                             "start": s.robot.start, "goal": s.robot.goal, **m,
                             "trapped_by": trap[0] if trap else "",
                             "trapped_at": trap[1] if trap else "", "possible": possible,
                             "seed": a.seed})
                print(f"{scene} t0={t0:.1f} max_accel {accel}: "
                      f"{'clean' if crowds.succeeded(m) else 'no clean way'}"
                      f"{f', trapped by {trap[0]}' if trap else ''}"
                      f"{'' if possible else ', impossible'}", flush=True)
    with a.out.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {a.out} (seed {a.seed})")
    _print_summaries(rows, theirs)
    return 0


def _print_summaries(rows, theirs) -> None:
    """`summary` for each acceleration limit among the rows ('' for none)."""
    for key in dict.fromkeys(r["max_accel"] for r in rows):
        print(f"\nmax_accel {key or 'none'}:")
        print(summary([r for r in rows if r["max_accel"] == key],
                      [r for r in theirs if r["max_accel"] == key]))


def summary(mine, theirs) -> str:
    """The bound's success and time to goal; with a crowds.py CSV's rows of the same pairs,
    each method's against it (`crowds.against_peers`) and why online-smooth's failed runs
    failed: trapped from the start, or with a clean way that it did not find."""
    pairs = {(r["scene"], r["t0"]) for r in mine}
    theirs = [r for r in theirs if (r["scene"], r["t0"]) in pairs]
    ok = [r for r in mine if crowds.succeeded(r)]
    times = [r["time_to_goal"] for r in ok]
    lines = [f"hindsight: clean {len(ok)} / {len(mine)}; no clean run possible (proved) "
             f"{sum(not r['possible'] for r in mine)}, of them trapped at the start "
             f"{sum(bool(r['trapped_by']) for r in mine)}; time to goal median "
             f"{statistics.median(times) if times else math.nan:.2f} s"]
    if theirs:
        lines.append(crowds.against_peers(theirs + mine, ours="hindsight"))
        bound = {(r["scene"], r["t0"]): r for r in mine}
        failed = [bound[(r["scene"], r["t0"])] for r in theirs
                  if r["method"] == "online-smooth" and not crowds.succeeded(r)
                  and (r["scene"], r["t0"]) in bound]
        lines.append(f"online-smooth failed {len(failed)}: no clean run possible "
                     f"{sum(not r['possible'] for r in failed)}, a clean way with hindsight "
                     f"{sum(map(crowds.succeeded, failed))}")
        clean = {(r["scene"], r["t0"]) for r in theirs + mine if crowds.succeeded(r)}
        proved = sum(not r["possible"] for r in mine)
        lines.append(f"a clean run exists in {len(clean)} of {len(mine)} (hindsight's "
                     f"{len(ok)}, {len(clean) - len(ok)} more run clean by a method of the CSV)"
                     f"; none in {proved}; undecided {len(mine) - len(clean) - proved}")
    return "\n".join(lines)


def _read(path: Path) -> list[dict]:
    """A crowds.py or hindsight.py CSV's rows with the fields the summary reads."""
    out = []
    with path.open() as f:
        for r in csv.DictReader(f):
            accel = float(r["max_accel"]) if r["max_accel"] else ""
            ttg = float(r["time_to_goal"]) if r["time_to_goal"] else None
            out.append({"scene": r["scene"], "t0": float(r["t0"]), "method": r["method"],
                        "max_accel": accel, "arrived": r["arrived"] == "True",
                        "time_to_goal": ttg,
                        "caused_collisions": int(r["caused_collisions"]),
                        "suffered_collisions": int(r["suffered_collisions"]),
                        "min_static_clearance": float(r["min_static_clearance"] or "inf"),
                        "trapped_by": r.get("trapped_by", ""),
                        "possible": r.get("possible", "True") == "True"})
    return out


if __name__ == "__main__":
    raise SystemExit(main())
