"""Recorded crowds in: a recording (`recording`: obsmat or `t,id,x,y` CSV) as a scenario
of `track` people, with a scene's walls.

>>> doc = crowd_scenario_dict(parse_recording("t,id,x,y\\n0,1,0,0\\n0.4,1,0.5,0\\n",
...                                           "walk.csv"), (0, 3), (3, 3), 0.0)
>>> [(m["id"], m["track"]) for m in doc["moving"]]
[('ped-1', [[0.0, 0.0, 0.0], [0.4, 0.5, 0.0]])]
"""

from __future__ import annotations

import math
import os

import numpy as np

from ..errors import ScenarioError
from . import ucy
from .model import MAX_VERTICES
from .recording import Recording, parse_recording, read_recording

__all__ = ["Recording", "read_recording", "parse_recording", "crowd_scenario_dict",
           "scene_walls", "walls_far_from_people", "lone_samples", "CROWD_DEFAULTS"]

CROWD_DEFAULTS = {"robot_radius": 0.3, "robot_speed": 1.2, "person_radius": 0.25, "dt": 0.1,
                  "margin": 1.0}
_FAR_WALL = 2.0  # metres: a wall this far from every person is probably in another frame


def scene_walls(path: str | os.PathLike) -> list[tuple[float, float, float, float]]:
    """A map.xml's wall segments in its scene's frame: OpenTraj's zara01 file (known by its
    segments, whatever its name) shifted where it has them in zara02's frame."""
    segments = ucy.read_walls(path)
    return ucy.shop_front_shifted(segments) if ucy.is_zara01_map(segments) else segments


def walls_far_from_people(recording: Recording, walls, far: float = _FAR_WALL) -> str | None:
    """A warning when at least half of the walls (segments) lie more than `far` metres from
    every sample of the recording: they are probably in another frame (another scene's map,
    or one that needs shifting)."""
    if not len(walls):
        return None
    from shapely import LineString, STRtree, points

    samples = points(recording.rows[:, 2:4])
    lines = [LineString([(x1, y1), (x2, y2)]) for x1, y1, x2, y2 in walls]
    _, gaps = STRtree(samples).query_nearest(lines, return_distance=True, all_matches=False)
    n = int((gaps > far).sum())
    if 2 * n < len(lines):
        return None
    return (f"{n} of the {len(lines)} walls lie more than {far:g} m from everyone "
            f"{os.path.basename(recording.source) or 'the recording'} has (the farthest "
            f"{float(gaps.max()):.3g} m): are they in the recording's frame? (another "
            f"scene's map?)")


def crowd_scenario_dict(recording: Recording, start, goal, t0: float, *,
                        duration: float | None = None, walls=(), name: str = "crowd",
                        robot_radius: float = CROWD_DEFAULTS["robot_radius"],
                        robot_speed: float = CROWD_DEFAULTS["robot_speed"],
                        person_radius: float = CROWD_DEFAULTS["person_radius"],
                        dt: float = CROWD_DEFAULTS["dt"],
                        margin: float = CROWD_DEFAULTS["margin"],
                        max_accel: float | None = None) -> dict:
    """A scenario document: the people of [t0, t0 + duration] (default: to the recording's
    end) as tracks with t0 as time 0 (t0 may come before the first sample), the walls as
    thin obstacles, the workspace the box of tracks, walls, start and goal plus `margin`;
    the robot's `max_accel` (m/s²) when given. The Scenario made from it checks the rest."""
    rows = recording.rows
    first, last = float(rows[:, 0].min()), float(rows[:, 0].max())
    if not (math.isfinite(t0) and t0 < last):  # before the first sample: people appear later
        raise ScenarioError(f"t0 = {t0:g} s is outside the recording, which runs from "
                            f"{first:g} to {last:g} s", "--t0")
    explicit = duration is not None
    duration = last - t0 if duration is None else duration
    if not (math.isfinite(duration) and duration > 0):
        raise ScenarioError(f"must be a number of seconds > 0, got {duration:g}", "--duration")
    _refuse_too_many(rows, t0, duration, explicit)
    robot = {"start": list(start), "goal": list(goal), "radius": robot_radius,
             "max_speed": robot_speed, "dt": dt}
    if max_accel is not None:
        robot["max_accel"] = max_accel
    return ucy.scenario_dict(rows, walls, t0, duration, None, robot, name,
                             f"{recording.credit} From t0 = {t0:g} s.", person_radius, margin,
                             recording.names)


def _refuse_too_many(rows: np.ndarray, t0: float, duration: float, explicit: bool) -> None:
    """Refuse a window with more samples than a scenario may hold (`MAX_VERTICES`) before
    building it, naming a --duration that fits."""
    n = int(((rows[:, 0] >= t0) & (rows[:, 0] <= t0 + duration)).sum())
    if n > MAX_VERTICES:
        window = f"in the {duration:g} s from t0" if explicit else "from t0 to the end"
        raise ScenarioError(f"{n} samples of people {window} exceed the limit of "
                            f"{MAX_VERTICES}; give a shorter --duration (about "
                            f"{0.9 * duration * MAX_VERTICES / n:.4g} s fits)", "--duration")


def lone_samples(recording: Recording, t0: float,
                 duration: float | None = None) -> list[tuple[str, float]]:
    """(person, recording time) of the samples of [t0, t0 + duration] (default: to the
    recording's end, as `crowd_scenario_dict`) that no track holds: a person seen once
    between two gaps (`ucy.lone_samples`)."""
    rows = recording.rows
    duration = float(rows[:, 0].max()) - t0 if duration is None else duration
    return ucy.lone_samples(rows, t0, t0 + duration, names=recording.names)
