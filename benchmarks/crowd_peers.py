"""The peers of benchmarks/crowds.py: ORCA (`pyrvo`, RVO2) and the social force model
(`pysocialforce`), each driving the robot as one agent among the recorded people, who are
replayed (set to the recording at every step; they do not react). Both get the people's true
current positions and velocities (more than the online robot sees), the robot's top speed and
radius, and the static obstacles and walls: ORCA as its polygon obstacles, social forces as
its line obstacles. Both steer towards the next corner of the exact shortest static path
from where the robot is (the same exact planner as the online mode), so the walls do not
trap them. A method is in `PEERS` only when its package imports; `UNAVAILABLE` says why not.

Each returns (Trajectory in robot steps, arrived, planning ms per step), like the methods in
crowds.py, and is judged by the same exact clearance check.
"""

from __future__ import annotations

import importlib
import logging
import math
import time
import warnings

import numpy as np

import bitangent
from bitangent.motion import Trajectory
from bitangent.online.accel import clip_length, stopping_speed
from bitangent.run.people import movers_of

PEERS: dict = {}
UNAVAILABLE: dict = {}
FAR = 1e4  # metres: where an absent person is parked (out of every neighbourhood)
MAX_TIME = 40.0  # seconds, the recording's length in crowds.py


def _world(scenario):
    """(people movers, prepared exact map, dt, top speed m/s, radius, goal)."""
    r = scenario.robot
    prepared = bitangent.get_planner("visibility").prepare(scenario)
    return movers_of(scenario), prepared, r.dt, r.max_speed, r.radius, np.asarray(r.goal, float)


def _people_at(movers, k: int, dt: float):
    """Positions (m) and velocities (m/s) of every person at step k; absent ones parked FAR."""
    t = np.array([float(k)])
    xy = np.array([m.track(t)[0] for m in movers]).reshape(-1, 2)
    v = np.array([np.nan_to_num(m.velocity(t)[0]) for m in movers]).reshape(-1, 2) / dt
    present = np.array([bool(m.present(t)[0]) for m in movers], bool)
    far = FAR * (1 + np.arange(len(movers)))[:, None] * np.array([1.0, 1.0])
    return np.where(present[:, None], xy, far), np.where(present[:, None], v, 0.0)


def _toward(prepared, here, goal, speed, accel=None, dt: float = 0.1):
    """The preferred velocity: full speed to the next corner of the exact static path; with
    an acceleration limit, no faster than lets the robot stop at the goal braking at it
    (else it overshoots the goal and circles it, never allowed to stop there): the online
    robot's own cap (`online.accel.stopping_speed`)."""
    result = prepared.query(tuple(here), tuple(goal))
    path = result.path
    target = np.asarray(path[1] if len(path) > 1 else goal, float)
    d = target - here
    n = float(np.hypot(*d))
    if accel is not None and result.length < math.inf:
        speed = min(speed, stopping_speed(result.length, accel, dt))
    return d * (speed / n) if n > 1e-9 else np.zeros(2)


def _drive(scenario, step):
    """Run `step(k, here, pref) -> next position` until the goal or MAX_TIME. With
    `robot.max_accel`, the velocity the method chooses is clipped to within max_accel * dt
    of the last one (the method itself does not plan with the limit)."""
    movers, prepared, dt, speed, radius, goal = _world(scenario)
    accel = scenario.robot.max_accel
    here, velocity = np.asarray(scenario.robot.start, float), np.zeros(2)
    xy, ms = [here], []
    for k in range(int(MAX_TIME / dt)):
        clock = time.process_time()
        last = goal - here
        if np.hypot(*last) <= speed * dt and (accel is None
                                              or np.hypot(*(last / dt - velocity)) <= accel * dt):
            xy.append(goal)
            return Trajectory(np.arange(len(xy), dtype=float), np.array(xy)), True, ms
        nxt = np.asarray(step(k, here, _toward(prepared, here, goal, speed, accel, dt)), float)
        if accel is not None:
            velocity = velocity + clip_length((nxt - here) / dt - velocity, accel * dt)
            nxt = here + velocity * dt
        here = nxt
        ms.append((time.process_time() - clock) * 1e3)
        xy.append(here)
    return Trajectory(np.arange(len(xy), dtype=float), np.array(xy)), False, ms


def orca(scenario):
    """ORCA (van den Berg et al. 2011) through RVO2's Python bindings."""
    import pyrvo

    movers, _, dt, speed, radius, _ = _world(scenario)
    sim = pyrvo.RVOSimulator()
    sim.set_time_step(dt)
    V = lambda x, y: (float(x), float(y))  # noqa: E731 - its vectors are plain pairs
    start = scenario.robot.start
    # neighbour distance 10 m, 20 neighbours, time horizons 2 s (agents) and 1 s (walls)
    robot = sim.add_agent(V(*start), 10.0, 20, 2.0, 1.0, radius, speed, V(0.0, 0.0))
    xy, v = _people_at(movers, 0, dt)
    people = [sim.add_agent(V(*p), 10.0, 20, 2.0, 1.0, m.radius, 3.0, V(0.0, 0.0))
              for p, m in zip(xy, movers)]
    for o in scenario.obstacles:
        sim.add_obstacle([V(*p) for p in o.polygon])
    sim.process_obstacles()

    def step(k, here, pref):
        xy, v = _people_at(movers, k, dt)
        for a, p, u in zip(people, xy, v):
            sim.set_agent_position(a, V(*p))
            sim.set_agent_velocity(a, V(*u))
            sim.set_agent_pref_velocity(a, V(*u))
        sim.set_agent_position(robot, V(*here))
        sim.set_agent_pref_velocity(robot, V(*pref))
        sim.do_step()
        p = sim.get_agent_position(robot)
        return p.x, p.y

    return _drive(scenario, step)


def social_force(scenario):
    """The social force model (Helbing & Molnar 1995, with Moussaid et al.'s extensions) of
    pysocialforce; its step is the robot's dt and its top speed the robot's."""
    import pysocialforce as psf

    movers, _, dt, speed, radius, goal = _world(scenario)
    xy, v = _people_at(movers, 0, dt)
    start = np.asarray(scenario.robot.start, float)
    heading = (goal - start) / max(float(np.hypot(*(goal - start))), 1e-9)
    state = np.vstack([np.r_[start, heading * speed / 1.3, goal],
                       np.column_stack([xy, v, xy + 10 * v])])
    walls = [(a[0], b[0], a[1], b[1]) for o in scenario.obstacles
             for a, b in zip(o.polygon, o.polygon[1:] + o.polygon[:1])
             if np.hypot(a[0] - b[0], a[1] - b[1]) >= 0.2]  # it samples 10 points a metre
    sim = psf.Simulator(state, obstacles=walls or None)
    # 1.1.2 hands its agents the whole config, not its [scene] part, so they fall back to
    # step 0.4 s and radius 0.35 m whatever a config file says: set them here. Its speed cap
    # (and an agent's desired speed) is 1.3 x the agent's initial speed, applied whenever
    # the state is set: the people's pinned to the robot's top speed (they are replayed),
    # the robot's set each step from its preferred velocity.
    sim.peds.step_width, sim.peds.agent_radius = dt, radius
    sim.peds.initial_speeds = np.full(len(state), speed / sim.peds.max_speed_multiplier)

    def step(k, here, pref):
        xy, v = _people_at(movers, k, dt)
        s = sim.peds.state.copy()
        s[0, 0:2], s[0, 4:6] = here, here + 10 * pref / max(speed, 1e-9)
        s[1:, 0:2], s[1:, 2:4], s[1:, 4:6] = xy, v, xy + 10 * v
        # its desired speed is its cap: the preferred speed (lower when braking to the goal)
        sim.peds.initial_speeds[0] = float(np.hypot(*pref)) / sim.peds.max_speed_multiplier
        sim.peds.state = s  # (which sets the caps from the initial speeds)
        with warnings.catch_warnings():  # its speed cap divides by a standing person's 0
            warnings.simplefilter("ignore", RuntimeWarning)
            sim.step_once()
        return sim.peds.state[0, 0:2].copy()

    return _drive(scenario, step)


def _import_quietly(name: str):
    """Import a peer's package. pysocialforce, on import, turns the root logger to DEBUG,
    adds a console handler and opens `file.log` in the working directory; here it does none
    of that (the user's folder and console stay clean)."""
    root, file_handler = logging.getLogger(), logging.FileHandler
    level, handlers = root.level, list(root.handlers)
    logging.FileHandler = lambda *args, **kwargs: logging.NullHandler()
    logging.disable(logging.CRITICAL)
    try:
        return importlib.import_module(name)
    finally:
        logging.disable(logging.NOTSET)
        logging.FileHandler = file_handler
        root.setLevel(level)
        for handler in [h for h in root.handlers if h not in handlers]:
            root.removeHandler(handler)


for _module, _name, _run in (("pyrvo", "orca (pyrvo)", orca),
                             ("pysocialforce", "social force (pysocialforce)", social_force)):
    try:
        _import_quietly(_module)
        PEERS[_name] = _run
    except Exception as e:  # noqa: BLE001 - any failure to import is a reason to report
        UNAVAILABLE[_module] = f"cannot import: {type(e).__name__}: {e}"
