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
The grid and the people on it are in `hindsight_grid.py`, the limited beam in
`hindsight_limited.py`.
"""

from __future__ import annotations

import argparse
import csv
import math
import statistics
import sys
from pathlib import Path

import numpy as np

from bitangent.errors import MissingExtraError, require

try:
    require("scipy", "crowds", "benchmarks/hindsight.py")
except MissingExtraError as e:
    print(f"hindsight.py: error: {e}", file=sys.stderr)
    sys.exit(2)
from scipy import ndimage  # noqa: E402

from bitangent.motion import Trajectory
from bitangent.run.people import movers_of

sys.path.insert(0, str(Path(__file__).parent))
import crowds  # noqa: E402
from crowd_report import against_peers, succeeded  # noqa: E402
from hindsight_grid import CELL, MAX_TIME, SNAP, Crowd, Grid, stood  # noqa: E402
from hindsight_limited import limited  # noqa: E402

RELAXED_CELL = 0.02  # metres, the grid of `relaxed`
TRAP_WINDOW = 3.0  # seconds after the start in which `trapped` looks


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
    return stood(r), False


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
                      f"{'clean' if succeeded(m) else 'no clean way'}"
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
    each method's against it (`against_peers`) and why online-smooth's failed runs
    failed: trapped from the start, or with a clean way that it did not find."""
    pairs = {(r["scene"], r["t0"]) for r in mine}
    theirs = [r for r in theirs if (r["scene"], r["t0"]) in pairs]
    ok = [r for r in mine if succeeded(r)]
    times = [r["time_to_goal"] for r in ok]
    lines = [f"hindsight: clean {len(ok)} / {len(mine)}; no clean run possible (proved) "
             f"{sum(not r['possible'] for r in mine)}, of them trapped at the start "
             f"{sum(bool(r['trapped_by']) for r in mine)}; time to goal median "
             f"{statistics.median(times) if times else math.nan:.2f} s"]
    if theirs:
        lines.append(against_peers(theirs + mine, ours="hindsight"))
        bound = {(r["scene"], r["t0"]): r for r in mine}
        failed = [bound[(r["scene"], r["t0"])] for r in theirs
                  if r["method"] == "online-smooth" and not succeeded(r)
                  and (r["scene"], r["t0"]) in bound]
        lines.append(f"online-smooth failed {len(failed)}: no clean run possible "
                     f"{sum(not r['possible'] for r in failed)}, a clean way with hindsight "
                     f"{sum(map(succeeded, failed))}")
        clean = {(r["scene"], r["t0"]) for r in theirs + mine if succeeded(r)}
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
