"""Running a scenario through time: plan the path, time it among the people, verify it.

The planner fixes *where* the robot goes (static obstacles only); a policy fixes *when*
(spec §6, path-velocity decomposition). Whatever the policy believed, the run is verified with
the exact continuous clearance, so a collision is always reported, never hidden.

Policies: `delay` (default) waits at the start for the smallest whole number of steps with no
conflict anywhere; `wait` may stop or slow down anywhere on the path and never arrives later
than `delay`; `paper` is the paper's single-instant rule (§6.4), `paper_fixed` with D2-D5.

>>> import bitangent
>>> s = bitangent.Scenario.from_dict({"workspace": {"min": [-2, -10], "max": [22, 10]},
...     "robot": {"start": [0, 0], "goal": [20, 0], "radius": 1.0, "speed": 1.0, "dt": 0.5},
...     "moving": [{"id": "p", "radius": 1.0, "start": [10, -10], "velocity": [0, 1]}]})
>>> r = simulate(s, policy="delay")
>>> r.status, r.delay_steps, r.arrival_step, r.arrival_time, r.collided
('arrived', 3, 23, 11.5, False)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .dynamics import Mover
from .errors import PlannerError
from .paper_delay import plan_paper
from .planners import PlanResult, get_planner
from .scenario import Scenario
from .schedule import ScheduleResult, plan_delay, plan_wait

__all__ = ["SimulationResult", "simulate", "movers_of", "POLICIES"]

POLICIES = ("delay", "wait", "paper", "paper_fixed")


def _static_clearance(scenario: Scenario, path) -> tuple[float, str]:
    """Exact smallest gap between the robot's disc along the polyline and the raw static
    obstacles or the workspace border (the box is convex, so its gap is least at a vertex)."""
    import shapely
    from shapely.geometry import LineString, Point, Polygon

    radius, ws = scenario.robot.radius, scenario.workspace
    xy = np.asarray(path, dtype=float).reshape(-1, 2)
    border = min((xy[:, 0] - ws.min[0]).min(), (ws.max[0] - xy[:, 0]).min(),
                 (xy[:, 1] - ws.min[1]).min(), (ws.max[1] - xy[:, 1]).min())
    best = (float(border) - radius, "workspace border")
    if scenario.obstacles:
        line = LineString(xy) if len(xy) > 1 else Point(xy[0])
        polygons = [Polygon(o.polygon, o.holes) for o in scenario.obstacles]
        gaps = shapely.distance(line, polygons)
        k = int(np.argmin(gaps))
        if gaps[k] == 0 and line.relate_pattern(polygons[k], "T********"):
            gaps[k] = -_depth(line.intersection(polygons[k]), polygons[k])  # through it
        best = min(best, (float(gaps[k]) - radius, scenario.obstacles[k].id))
    return best


def _depth(inside, polygon) -> float:
    """How deep the part of the path inside a polygon goes (sampled; only reported when the
    path crosses an obstacle, which is a collision whatever the depth)."""
    pts = [inside.interpolate(f, normalized=True) for f in np.linspace(0, 1, 65)]
    return max(polygon.exterior.distance(p) for p in pts)


def movers_of(scenario: Scenario) -> list[Mover]:
    """The scenario's people as movers timed in robot steps, each disc at position + offset."""
    dt = scenario.robot.dt
    return [Mover(m.id, m.radius, np.asarray(m.times, float) / dt,
                  np.asarray(m.positions, float) + np.asarray(m.offset, float), m.extrapolate)
            for m in scenario.moving]


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """One run: the static plan, its timing (None when planning failed) and the movers used.

    `status` is "arrived", "no_safe_schedule", or the planner's failure ("no_path",
    "invalid_start", ...). `collided` is the exact verdict; `ok` means arrived without collision.
    Times: `arrival_time` and the trajectory rows are in seconds, `*_step(s)` in steps.
    """

    status: str
    planner: str
    policy: str
    plan: PlanResult
    schedule: ScheduleResult | None
    movers: tuple[Mover, ...]
    scenario: Scenario = field(repr=False)

    @property
    def dt(self) -> float:
        return self.scenario.robot.dt

    @property
    def path(self) -> tuple:
        return self.plan.path

    @property
    def length(self) -> float | None:
        return self.plan.length if self.plan.path else None

    @property
    def delay_steps(self) -> float | None:
        return self.schedule.delay_steps if self.schedule else None

    @property
    def arrival_step(self) -> int | None:
        return self.schedule.arrival_step if self.schedule else None

    @property
    def arrival_time(self) -> float | None:
        """Seconds from t = 0 until the robot is at the goal (exact, not rounded to a step)."""
        return self.schedule.arrival_time * self.dt if self.schedule else None

    @property
    def collided(self) -> bool:
        """The robot's disc overlapped a person, a static obstacle or the border (touching
        is allowed)."""
        if self.schedule is None:
            return False
        static = self.static_clearance
        tol = 1e-9 * self.scenario.workspace.diagonal
        return bool(self.schedule.collided or (static is not None and static[0] < -tol))

    @property
    def people_clearance(self) -> float | None:
        """Smallest gap to any person over the whole run, exact in continuous time; None
        without people (or without a run)."""
        if self.schedule is None or not math.isfinite(self.schedule.min_clearance):
            return None
        return self.schedule.min_clearance

    @property
    def static_clearance(self) -> tuple[float, str] | None:
        """(smallest gap, what) between the robot's disc anywhere on its path and the static
        obstacles or the workspace border; None without a run."""
        if self.schedule is None:
            return None
        return _static_clearance(self.scenario, self.path)

    @property
    def min_clearance(self) -> float | None:
        """Smallest gap to anything (people, static obstacles, border) over the whole run."""
        gaps = [g for g in (self.people_clearance,
                            self.static_clearance[0] if self.static_clearance else None)
                if g is not None]
        return min(gaps) if gaps else None

    @property
    def ok(self) -> bool:
        return self.status == "arrived" and not self.collided

    def rows(self) -> list[list[float]]:
        """[[t_seconds, x, y], ...] at every step and every turn between steps, to arrival."""
        return self.schedule.to_rows(self.dt) if self.schedule else []

    def to_json(self) -> dict:
        s = self.schedule
        return {
            "status": self.status, "planner": self.planner, "policy": self.policy,
            "plan_status": self.plan.status.value,
            "path": [list(p) for p in self.path], "length": self.length,
            "delay_steps": self.delay_steps, "arrival_step": self.arrival_step,
            "arrival_time": self.arrival_time, "dt": self.dt, "collided": self.collided,
            "min_clearance": self.min_clearance,
            "min_people_clearance": self.people_clearance,
            "clearance_time": s.clearance_time * self.dt if self.people_clearance is not None
            else None,
            "clearance_mover": s.clearance_mover if self.people_clearance is not None else None,
            "min_static_clearance": self.static_clearance[0] if self.static_clearance else None,
            "static_clearance_to": self.static_clearance[1] if self.static_clearance else None,
            "trajectory": self.rows(),
        }

    def summary(self) -> str:
        head = f"{self.planner} + {self.policy}: {self.status}"
        if self.schedule is None:
            return head
        gap = ("no people" if self.people_clearance is None else
               f"min clearance {self.people_clearance:.3f} ({self.schedule.clearance_mover} "
               f"at {self.schedule.clearance_time * self.dt:.2f} s)")
        return (f"{head} at step {self.arrival_step} ({self.arrival_time:.2f} s), "
                f"path {self.length:.3f}, delay {self.delay_steps:.4g} steps, {gap}, "
                f"{'COLLIDED' if self.collided else 'no collision'}")


def _schedule(policy: str, path, robot, movers, d_max: int, margin: float) -> ScheduleResult:
    args = (path, robot.speed, robot.radius, movers)
    if policy == "delay":
        return plan_delay(*args, d_max=d_max, margin=margin)
    if policy == "wait":  # the same time budget as the delay policy
        free_time = float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1))) / robot.speed
        return plan_wait(*args, t_max=d_max + free_time, margin=margin)
    return plan_paper(*args, d_max=d_max, margin=margin, dyn_check=policy)


def simulate(scenario: Scenario, planner: str = "pst", policy: str = "delay", *,
             d_max: int = 2000, margin: float = 0.0, **planner_options) -> SimulationResult:
    """Plan `scenario` with `planner`, time the path among its people by `policy`, verify it.

    `d_max` caps the start delay (and the wait policy's time budget beyond the free run);
    `margin` is extra clearance demanded from people; other options go to the planner.
    """
    if policy not in POLICIES:
        raise PlannerError(f"unknown policy {policy!r}; choose one of {', '.join(POLICIES)}")
    if not (isinstance(d_max, int) and d_max >= 0):
        raise PlannerError(f"d_max must be an integer >= 0, got {d_max!r}")
    result = get_planner(planner, **planner_options).plan(scenario)
    movers = tuple(movers_of(scenario))
    if not result.path:
        return SimulationResult(result.status.value, planner, policy, result, None, movers,
                                scenario)
    path = np.asarray(result.path, dtype=float)
    timed = _schedule(policy, path, scenario.robot, movers, d_max, float(margin))
    return SimulationResult(timed.status, planner, policy, result, timed, movers, scenario)
