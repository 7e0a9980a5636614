"""Seeded random scenes for the paper's study (spec §7.3) and for tests.

For seed i, `SeedSequence(base_seed).spawn` gives one child per seed, and each child spawns
separate streams for static obstacles, people, observation noise and (with `random_sg`) the
start and goal. Scenes are nested: the 4-obstacle scene holds the 2-obstacle scene's
obstacles, the 6-person scene the 4-person scene's people. People are drawn against the
largest obstacle set, so they do not depend on the static count. An *independent* design
draws a fresh scene per grid cell: `study_scene(..., cell=(n_static, n_dynamic))`.

With `obs_noise_px` or `bounce` (`sensing`), `StudyScenes.scenario` is what the robot is
given (people as predicted) and `StudyScenes.truth` how they really move.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field, replace

import numpy as np
from shapely.geometry import LineString, Point, Polygon, box
from shapely.ops import unary_union

from ..errors import ConfigError, ScenarioError
from ..models import MITRE_LIMIT
from ..scenario import MovingObstacle, Obstacle, Robot, Scenario, Workspace
from ..scenario.checks import point, size
from .people_shapes import person_polygon
from .sensing import bounced_walk, observed_walk

__all__ = ["SceneConfig", "StudyScenes", "study_scene", "study_scenes", "star_polygon",
           "PEOPLE_SHAPES"]

PEOPLE_SHAPES = ("disc", "polygon")


@dataclass(frozen=True)
class SceneConfig:
    width: float = 800.0
    height: float = 600.0
    start: tuple = (60.0, 60.0)
    goal: tuple = (740.0, 540.0)
    robot_radius: float = 10.0
    step: float = 4.0
    dt: float = 0.1
    static_margin: float = 1.0  # the robot's extra clearance from static obstacles
    vertices: tuple = (3, 8)
    radius: tuple = (40.0, 80.0)
    radius_jitter: tuple = (0.6, 1.0)
    along: tuple = (0.2, 0.8)
    cross: tuple = (-110.0, 110.0)
    placement: str = "corridor"      # or "uniform"
    gap_extra: float = 4.0
    sg_clearance: float = 20.0
    person_radius: float = 10.0
    speed_factor: tuple = (0.5, 1.5)
    cross_frac: tuple = (0.1, 0.9)
    cross_time_factor: tuple = (0.2, 1.2)
    people_through_static: bool = False
    d_max: int = 2000
    max_static: int = 4
    max_people: int = 6
    obs_noise_px: float = 0.0        # D12: sd of the noise on each observed position
    bounce: bool = False             # D13: people reflect off the border
    random_sg: bool = False          # start and goal uniform, |SG| >= 0.6 x the diagonal
    turn_rate: float | None = None   # D14: rad/s; adds |turn|/turn_rate to T_arr_turn_s
    people_shape: str = "disc"       # or "polygon": a seeded convex polygon in the disc

    def __post_init__(self):
        """Checked on creation, as the scenario values are: the error names `scene.<key>`."""
        try:
            for key, allow_zero in _SIZES.items():
                size(getattr(self, key), f"scene.{key}", allow_zero)
            for key in ("start", "goal"):
                point(getattr(self, key), f"scene.{key}")
        except ScenarioError as e:
            raise ConfigError(str(e)) from None
        for key, (low, high) in _SPANS.items():
            _span(getattr(self, key), f"scene.{key}", low, high)
        for key, low in _COUNTS.items():
            count(getattr(self, key), f"scene.{key}", low)
        _span(self.vertices, "scene.vertices", 3, 1000, whole=True)
        if self.people_shape not in PEOPLE_SHAPES:
            raise ConfigError(f"scene.people_shape: expected one of {', '.join(PEOPLE_SHAPES)}, "
                              f"got {self.people_shape!r}")
        if self.placement not in ("corridor", "uniform"):
            raise ConfigError(f"scene.placement: expected 'corridor' or 'uniform', "
                              f"got {self.placement!r}")
        for key in ("people_through_static", "bounce", "random_sg"):
            if not isinstance(getattr(self, key), bool):
                raise ConfigError(f"scene.{key}: expected true or false, "
                                  f"got {getattr(self, key)!r}")
        if self.turn_rate is not None:
            config_size(self.turn_rate, "scene.turn_rate", allow_zero=False)
        room = self.robot_radius + self.static_margin  # where a planner takes a start
        for key in ("start", "goal"):
            x, y = getattr(self, key)
            if not (room <= x <= self.width - room and room <= y <= self.height - room):
                raise ConfigError(f"scene.{key}: ({x:g}, {y:g}) must lie in the workspace "
                                  f"{self.width:g} x {self.height:g}, at least the robot's "
                                  f"radius and static margin ({room:g}) from its border")

    @property
    def exact_sensing(self) -> bool:
        """Does the robot predict people exactly (no noise, no bounce)?"""
        return self.obs_noise_px == 0 and not self.bounce


# the checks of SceneConfig: sizes (True: zero allowed), [low, high] pairs, counts (least)
_SIZES = {"width": False, "height": False, "robot_radius": True, "step": False, "dt": False,
          "static_margin": True, "gap_extra": True, "sg_clearance": True,
          "person_radius": True, "obs_noise_px": True}
_SPANS = {"radius": (0, math.inf), "radius_jitter": (0, math.inf), "along": (0, 1),
          "cross": (-math.inf, math.inf), "speed_factor": (0, math.inf),
          "cross_frac": (0, 1), "cross_time_factor": (0, math.inf)}
_COUNTS = {"d_max": 0, "max_static": 0, "max_people": 0}


def config_size(value, key: str, allow_zero: bool) -> float:
    """A finite size (`scenario.checks.size`), or a ConfigError naming `key`."""
    try:
        return size(value, key, allow_zero)
    except ScenarioError as e:
        raise ConfigError(str(e)) from None


def count(value, key: str, low: int) -> int:
    """A whole number >= low (not a bool), or a ConfigError naming `key`."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < low:
        raise ConfigError(f"{key}: expected an integer >= {low}, got {value!r}")
    return int(value)


def _span(value, key: str, low: float, high: float, whole: bool = False) -> None:
    """A pair [a, b] with low <= a <= b <= high (integers if `whole`)."""
    kind = numbers.Integral if whole else numbers.Real
    ok = (isinstance(value, (tuple, list)) and len(value) == 2
          and all(isinstance(v, kind) and not isinstance(v, bool) for v in value)
          and all(math.isfinite(v) for v in value) and low <= value[0] <= value[1] <= high)
    if not ok:
        raise ConfigError(f"{key}: expected [a, b] with {low:g} <= a <= b <= {high:g}, "
                          f"got {value!r}")


def star_polygon(rng: np.random.Generator, centre, cfg: SceneConfig):
    """A star-shaped polygon: k vertices at sorted random angles, jittered radii."""
    k = int(rng.integers(cfg.vertices[0], cfg.vertices[1] + 1))
    r_o = rng.uniform(*cfg.radius)
    angles = np.sort(rng.uniform(0, 2 * np.pi, k)) + rng.uniform(0, 2 * np.pi)
    radii = rng.uniform(*cfg.radius_jitter, k) * r_o
    return [(centre[0] + r * math.cos(a), centre[1] + r * math.sin(a))
            for a, r in zip(angles, radii)]


_RESTARTS = 20  # scenes begun again before the obstacles are said not to fit


def _centre(rng, cfg: SceneConfig):
    if cfg.placement == "uniform":
        return (rng.uniform(0, cfg.width), rng.uniform(0, cfg.height))
    s, g = np.array(cfg.start), np.array(cfg.goal)
    d = g - s
    normal = np.array([-d[1], d[0]]) / np.linalg.norm(d)
    c = s + rng.uniform(*cfg.along) * d + rng.uniform(*cfg.cross) * normal
    return (float(c[0]), float(c[1]))


def _static_obstacles(rng, cfg: SceneConfig, tries: int = 1000):
    """Up to cfg.max_static obstacles, accepted one by one by the rejection rules of §7.3."""
    clearance = cfg.robot_radius + cfg.static_margin
    inner = box(2 * cfg.robot_radius, 2 * cfg.robot_radius,
                cfg.width - 2 * cfg.robot_radius, cfg.height - 2 * cfg.robot_radius)
    ends = [Point(cfg.start), Point(cfg.goal)]
    placed, grown, restarts = [], [], 0
    while len(placed) < cfg.max_static:
        for _ in range(tries):
            poly = star_polygon(rng, _centre(rng, cfg), cfg)
            shape = Polygon(poly)
            if not shape.is_valid or shape.area <= 0:
                continue
            hull = shape.convex_hull.buffer(clearance, join_style="mitre", mitre_limit=MITRE_LIMIT)
            if (inner.contains(hull)
                    and all(hull.distance(e) >= cfg.robot_radius + cfg.sg_clearance for e in ends)
                    and all(hull.distance(o) >= 2 * cfg.robot_radius + cfg.gap_extra
                            for o in grown)):
                placed.append(poly), grown.append(hull)
                break
        else:
            placed, grown = [], []  # this draw cannot be completed: start the scene again
            restarts += 1
            if restarts == _RESTARTS:
                raise ConfigError(f"cannot place {cfg.max_static} static obstacles in "
                                  f"{_RESTARTS * tries} tries: none fits inside the workspace, "
                                  f"clear of start, goal and each other; give smaller "
                                  f"scene.radius, scene.cross, scene.sg_clearance or "
                                  f"scene.max_static")
    return placed, grown


def _people(rng, cfg: SceneConfig, grown, tries: int = 200):
    """cfg.max_people crossing the straight S-G segment; flags those that cross walls."""
    s, g = np.array(cfg.start), np.array(cfg.goal)
    sg = float(np.linalg.norm(g - s))
    horizon = _horizon(cfg)
    walls = unary_union(grown) if grown else None
    people, flagged = [], []
    for _ in range(cfg.max_people):
        for attempt in range(tries):
            speed = rng.uniform(*cfg.speed_factor) * cfg.step
            x = s + rng.uniform(*cfg.cross_frac) * (g - s)
            t_cross = rng.uniform(*cfg.cross_time_factor) * sg / cfg.step
            heading = rng.uniform(0, 2 * np.pi)
            v = speed * np.array([math.cos(heading), math.sin(heading)])
            p0 = x - v * t_cross
            near_start = np.linalg.norm(p0 - s) < cfg.robot_radius + cfg.person_radius + 5
            walk = LineString([p0, p0 + v * horizon])
            through = (walls is not None and not cfg.people_through_static
                       and walk.buffer(cfg.person_radius).intersects(walls))
            if not near_start and (not through or attempt == tries - 1):
                people.append((tuple(map(float, p0)), tuple(map(float, v))))
                flagged.append(bool(through))
                break
    return people, flagged


@dataclass(frozen=True)
class StudyScenes:
    """All nested variants of one seed's scene."""
    seed_index: int
    config: SceneConfig
    polygons: tuple
    people: tuple
    people_through_walls: tuple = field(default=())
    observed: tuple = ()  # people as the robot predicts them; () when it sees them exactly
    shapes: tuple = ()  # each person's polygon about its centre; () for disc people

    def scenario(self, n_static: int, n_dynamic: int) -> Scenario:
        """The scene as the robot is given it: its people are the predicted ones."""
        cfg = self.config
        seen = self.observed or self.people
        moving = tuple(
            MovingObstacle(f"person-{j}", cfg.person_radius, (0.0, cfg.dt),
                           (p0, (p0[0] + v[0], p0[1] + v[1])), True, **self._shape(j))
            for j, (p0, v) in enumerate(seen[:n_dynamic]))
        return self._with(n_static, n_dynamic, moving)

    def truth(self, n_static: int, n_dynamic: int) -> Scenario | None:
        """The scene with people as they really move, or None if the prediction is exact."""
        cfg = self.config
        if cfg.exact_sensing:
            return None
        if not cfg.bounce:
            return replace(self, observed=()).scenario(n_static, n_dynamic)
        horizon = _horizon(cfg)
        moving = []
        for j, (p0, v) in enumerate(self.people[:n_dynamic]):
            times, points = bounced_walk(p0, v, cfg.person_radius, (cfg.width, cfg.height),
                                         horizon)
            moving.append(MovingObstacle(f"person-{j}", cfg.person_radius,
                                         tuple(times * cfg.dt), tuple(map(tuple, points)),
                                         False, form="track", **self._shape(j)))
        return self._with(n_static, n_dynamic, tuple(moving))

    def _shape(self, j: int) -> dict:
        return {"footprint": self.shapes[j]} if self.shapes else {}

    def _with(self, n_static: int, n_dynamic: int, moving: tuple) -> Scenario:
        cfg = self.config
        obstacles = tuple(Obstacle(f"static-{i}", tuple(p))
                          for i, p in enumerate(self.polygons[:n_static]))
        robot = Robot(cfg.start, cfg.goal, cfg.robot_radius, cfg.step, cfg.dt,
                      cfg.static_margin)
        return Scenario(Workspace((0.0, 0.0), (cfg.width, cfg.height)), robot, obstacles,
                        moving, name=f"seed {self.seed_index}: {n_static} static, "
                                     f"{n_dynamic} moving")


def _horizon(cfg: SceneConfig) -> float:
    """Steps people are generated for (spec §7.3): 3 |SG| / D + d_max."""
    return 3 * math.dist(cfg.start, cfg.goal) / cfg.step + cfg.d_max


def study_scene(base_seed: int, index: int, cfg: SceneConfig | None = None,
                cell: tuple[int, int] | None = None) -> StudyScenes:
    """Seed `index`'s nested scenes alone: equal to `study_scenes(base_seed, n)[index]`.
    With `cell` = (n_static, n_dynamic), that cell's own scene, drawn from a stream of its
    own (the independent design): no two cells share a scene."""
    cfg = cfg or SceneConfig()
    entropy = base_seed if cell is None else [base_seed, *cell]
    child = np.random.SeedSequence(entropy, spawn_key=(index,))
    static_seq, people_seq, noise_seq, ends_seq, shape_seq = child.spawn(5)  # the 4 first
    # as before the shapes had a stream: a disc scene is the same as it was
    if cfg.random_sg:
        cfg = replace(cfg, **_ends(np.random.default_rng(ends_seq), cfg))
    polygons, grown = _static_obstacles(np.random.default_rng(static_seq), cfg)
    people, flagged = _people(np.random.default_rng(people_seq), cfg, grown)
    noise = np.random.default_rng(noise_seq)
    observed = (tuple(observed_walk(noise, p0, v, cfg.obs_noise_px) for p0, v in people)
                if cfg.obs_noise_px > 0 else ())
    shaper = np.random.default_rng(shape_seq)
    shapes = (tuple(person_polygon(shaper, cfg.person_radius) for _ in people)
              if cfg.people_shape == "polygon" else ())
    return StudyScenes(index, cfg, tuple(tuple(p) for p in polygons), tuple(people),
                       tuple(flagged), observed, shapes)


def _ends(rng, cfg: SceneConfig) -> dict:
    """Start and goal uniform in the workspace (margin 2 r_R), |SG| >= 0.6 x the diagonal."""
    m = 2 * cfg.robot_radius
    while True:
        s, g = (tuple(float(rng.uniform(m, side - m)) for side in (cfg.width, cfg.height))
                for _ in range(2))
        if math.dist(s, g) >= 0.6 * math.hypot(cfg.width, cfg.height):
            return {"start": s, "goal": g}


def study_scenes(base_seed: int, n_seeds: int, cfg: SceneConfig | None = None):
    """One StudyScenes per seed index, reproducible from `base_seed` alone."""
    return [study_scene(base_seed, i, cfg) for i in range(n_seeds)]
