"""Real pedestrians: UCY "Crowds by Example" recordings as `track` moving obstacles.

The trajectories are third-party data: Alon Lerner, Yiorgos Chrysanthou, Dani Lischinski,
"Crowds by Example", Computer Graphics Forum 26(3), Eurographics 2007. Credit them in anything
built from these files. The files use the ETH/BIWI "obsmat" layout (Pellegrini et al., ICCV
2009): one row per observation, `frame ped_id x z y vx vz vy`, metres, 25 video frames a second,
a sample every 10 frames (0.4 s). The wall files (`map.xml`) come from the OpenTraj repository.

>>> rows = np.array([[0.0, 1, 0.0, 0.0], [0.4, 1, 1.0, 0.0], [0.8, 1, 2.0, 0.0],
...                  [1.2, 1, 9.0, 0.0], [0.4, 2, 5.0, 5.0], [0.8, 2, 5.0, 5.5]])
>>> [(m.id, m.times) for m in pedestrian_tracks(rows, t0=0.4, t1=2.0, region=(-1, -1, 3, 1))]
[('ped-1', (-0.4, 0.0, 0.4, 0.8))]
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET

import numpy as np

from ..errors import ScenarioError
from .moving import MovingObstacle

__all__ = ["FPS", "CREDIT", "ZARA01_WALL_SHIFT", "read_obsmat", "read_walls", "is_zara01_map",
           "zara01_walls", "shop_front_shifted",
           "sample_step", "pedestrian_tracks", "lone_samples", "wall_obstacles",
           "scenario_dict"]

FPS = 25.0  # video frames per second: time in seconds is frame / 25
CREDIT = ('Pedestrian trajectories: UCY "Crowds by Example" (Lerner, Chrysanthou, Lischinski, '
          'Eurographics 2007), obsmat conversion and walls from OpenTraj (Amirian et al., '
          'ACCV 2020).')
# zara01.map.xml's first 4 segments are a copy of zara02's walls, in zara02's frame; its
# last 3, the parked car, are in zara01's and tell the file apart whatever its name
ZARA01_WALL_SHIFT = (0.013, 15.61)
_ZARA01_CAR = ((-7.0, 11.5, -5.0, 11.5), (-5.0, 11.5, -5.0, 7.0), (-5.0, 7.0, -7.0, 6.5))
_GAP = 1.5  # a jump of more than 1.5 sample intervals splits a track (a missing sample)


def read_obsmat(path: str | os.PathLike, fps: float = FPS) -> np.ndarray:
    """Rows (t seconds, pedestrian id, x, y) sorted by pedestrian, then time (`fps` frames a
    second; `crowd.read_recording` checks a file more closely and says where it is wrong)."""
    try:
        a = np.loadtxt(path, ndmin=2)
    except (OSError, ValueError) as e:
        raise ScenarioError(f"{os.fspath(path)}: cannot read an obsmat file ({e})") from None
    if a.shape[1] != 8 or not np.all(np.isfinite(a)):
        raise ScenarioError(f"{os.fspath(path)}: expected 8 finite columns per row "
                            f"(frame id x z y vx vz vy), got {a.shape[1]}")
    rows = np.column_stack([a[:, 0] / fps, a[:, 1], a[:, 2], a[:, 4]])
    return rows[np.lexsort((rows[:, 0], rows[:, 1]))]


def read_walls(path: str | os.PathLike) -> list[tuple[float, float, float, float]]:
    """The `<Line x1 y1 x2 y2>` wall segments of an OpenTraj map.xml, in file order."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise ScenarioError(f"{os.fspath(path)}: cannot read the wall file ({e})") from None
    return [tuple(float(e.get(k)) for k in ("x1", "y1", "x2", "y2"))
            for e in root.iter() if e.tag.split("}")[-1] == "Line"]


def is_zara01_map(segments) -> bool:
    """Whether wall segments are OpenTraj's zara01 map.xml's: 7, the last 3 its parked car."""
    return len(segments) == 7 and np.allclose(segments[4:], _ZARA01_CAR, rtol=0, atol=1e-9)


def zara01_walls(path: str | os.PathLike) -> list[tuple[float, float, float, float]]:
    """zara01's walls in zara01's frame: the shop front shifted, the parked car as it is."""
    return shop_front_shifted(read_walls(path))


def shop_front_shifted(segments) -> list[tuple[float, float, float, float]]:
    """zara01 map.xml's segments (`read_walls`) in zara01's frame: its first 4 shifted by
    ZARA01_WALL_SHIFT."""
    dx, dy = ZARA01_WALL_SHIFT
    return [(x1 + dx, y1 + dy, x2 + dx, y2 + dy) for x1, y1, x2, y2 in segments[:4]] + segments[4:]


def _runs(keep: np.ndarray, t: np.ndarray, step: float) -> list[np.ndarray]:
    """Index runs of one pedestrian's samples: kept ones, one more either side, no time gap;
    a run of a single sample too, which no track can be made of."""
    grown = keep.copy()
    grown[1:] |= keep[:-1]
    grown[:-1] |= keep[1:]
    cut = np.flatnonzero(np.diff(t) > _GAP * step) + 1
    runs = []
    for block in np.split(np.arange(len(t)), cut):
        idx = block[grown[block]]
        runs += [r for r in np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1) if len(r)]
    return runs


def _person_runs(rows: np.ndarray, t0: float, t1: float, region):
    """Per person of `rows` (t, id, x, y): (id, t, x, y, keep, runs), their samples in time
    order, which lie in [t0, t1] and the region, and `_runs` of them, split where a sample
    is missing: more than _GAP of the recording's `sample_step`, or of the person's own
    median interval when they are sampled less often."""
    lo_x, lo_y, hi_x, hi_y = region if region is not None else (-math.inf,) * 2 + (math.inf,) * 2
    rows = rows[np.lexsort((rows[:, 0], rows[:, 1]))]
    step = _sorted_step(rows)
    ids, starts = np.unique(rows[:, 1], return_index=True)
    for pid, mine in zip(ids, np.split(rows, starts[1:])):  # one block per person
        t, x, y = mine[:, 0], mine[:, 2], mine[:, 3]
        keep = (t >= t0) & (t <= t1) & (x >= lo_x) & (x <= hi_x) & (y >= lo_y) & (y <= hi_y)
        own = np.diff(t)
        own = float(np.median(own[own > 0])) if (own > 0).any() else step
        yield pid, t, x, y, keep, _runs(keep, t, max(step, own))


def _id_text(pid: float, names=None) -> str:
    """A recording's id as written: 7 for 7.0, 1.2 for 1.2 (both int() to 1 once); with
    `names` (a CSV's ids when they are words), the name at that index."""
    if names is not None:
        return names[int(pid)]
    return str(int(pid)) if pid == int(pid) else repr(float(pid))


def _part(k: int) -> str:
    """The suffix of a person's k-th run: none, then b, c, ... z, then _26, _27, ..."""
    return "" if k == 0 else chr(ord("a") + k) if k < 26 else f"_{k}"


def sample_step(rows: np.ndarray) -> float:
    """Seconds between a person's successive samples, the median over the recording (0.4 s
    in UCY's files: every 10th frame at 25 fps); 0.4 s when no one has two samples.

    >>> sample_step(np.array([[0.0, 1, 0, 0], [1.0, 1, 0, 0], [2.0, 1, 0, 0], [0.5, 2, 0, 0]]))
    1.0
    """
    return _sorted_step(rows[np.lexsort((rows[:, 0], rows[:, 1]))])


def _sorted_step(rows: np.ndarray) -> float:
    """`sample_step` of rows already sorted by person, then time."""
    gaps = np.diff(rows[:, 0])[np.diff(rows[:, 1]) == 0]
    gaps = gaps[gaps > 0]
    return float(np.median(gaps)) if len(gaps) else 10 / FPS


def pedestrian_tracks(rows: np.ndarray, t0: float, t1: float, region=None, radius: float = 0.25,
                      prefix: str = "ped", names=None) -> list[MovingObstacle]:
    """People seen in [t0, t1] inside region (xmin, ymin, xmax, ymax), as `track` movers, of
    `rows` (t, id, x, y).

    Time is shifted so that t0 becomes 0. Each run of samples in the window and region keeps
    one sample either side, so people walk in and out rather than pop up; a person who leaves
    and comes back, or is missing for more than _GAP of their sampling interval (the
    recording's `sample_step`, or their own median when they are sampled less often), becomes
    two movers (`ped-7`, `ped-7b`). They are absent outside their runs. With `names`, id k
    is the k-th name (`ped-ped_12`).
    """
    if not t1 > t0:
        raise ScenarioError(f"pedestrian_tracks: t1 must exceed t0, got t0={t0}, t1={t1}")
    out = []
    for pid, t, x, y, _, runs in _person_runs(rows, t0, t1, region):
        for k, run in enumerate(r for r in runs if len(r) >= 2):
            name = f"{prefix}-{_id_text(pid, names)}" + _part(k)
            times = tuple(round(float(v - t0), 6) for v in t[run])
            points = tuple((round(float(a), 4), round(float(b), 4)) for a, b in zip(x[run], y[run]))
            out.append(MovingObstacle(name, radius, times, points, extrapolate=False,
                                      form="track"))
    return out


def lone_samples(rows: np.ndarray, t0: float, t1: float, region=None,
                 prefix: str = "ped", names=None) -> list[tuple[str, float]]:
    """(person, recording time) of the samples in [t0, t1] and the region that
    `pedestrian_tracks` leaves out: each one a run by itself (a person seen once between two
    gaps), which no track can be made of."""
    return [(f"{prefix}-{_id_text(pid, names)}", float(t[run[0]]))
            for pid, t, _, _, keep, runs in _person_runs(rows, t0, t1, region)
            for run in runs if len(run) == 1 and keep[run[0]]]


def wall_obstacles(segments, thickness: float = 0.1, prefix: str = "wall") -> list[dict]:
    """Each wall segment as a thin rectangle (scenario-file dicts), centred on the segment."""
    out = []
    for i, (x1, y1, x2, y2) in enumerate(segments):
        length = math.hypot(x2 - x1, y2 - y1)
        if length == 0:
            continue
        nx, ny = -(y2 - y1) / length * thickness / 2, (x2 - x1) / length * thickness / 2
        corners = [(x1 - nx, y1 - ny), (x2 - nx, y2 - ny), (x2 + nx, y2 + ny), (x1 + nx, y1 + ny)]
        out.append({"id": f"{prefix}-{i}",
                    "polygon": [[round(a, 4), round(b, 4)] for a, b in corners]})
    return out


def scenario_dict(rows: np.ndarray, segments, t0: float, duration: float, region, robot: dict,
                  name: str, description: str = CREDIT, radius: float = 0.25,
                  margin: float = 1.0, names=None) -> dict:
    """A scenario document: walls as thin obstacles, people of [t0, t0 + duration] as tracks.

    The workspace is `region` (xmin, ymin, xmax, ymax); without one, the box of the tracks,
    the walls, the robot's start and goal, grown by `margin`.
    """
    people = pedestrian_tracks(rows, t0, t0 + duration, region, radius, names=names)
    doc = {
        "name": name,
        "description": description,
        "workspace": None,
        "robot": robot,
        "obstacles": wall_obstacles(segments),
        "moving": [{"id": m.id, "radius": m.radius,
                    "track": [[t, *p] for t, p in zip(m.times, m.positions)]} for m in people],
    }
    doc["workspace"] = (_bounding_box(doc, margin) if region is None else
                        {"min": [region[0], region[1]], "max": [region[2], region[3]]})
    return doc


def _bounding_box(doc: dict, margin: float) -> dict:
    points = [doc["robot"]["start"], doc["robot"]["goal"]]
    points += [p for o in doc["obstacles"] for p in o["polygon"]]
    points += [s[1:] for m in doc["moving"] for s in m["track"]]
    xy = np.asarray(points, dtype=float)
    lo, hi = xy.min(axis=0) - margin, xy.max(axis=0) + margin
    return {"min": [round(float(v), 4) for v in lo], "max": [round(float(v), 4) for v in hi]}
