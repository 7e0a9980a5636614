"""MovingObstacle: a disc or polygon translating along a piecewise-linear motion.

>>> m = MovingObstacle("p", 0.3, times=(0.0, 0.1), positions=((0, 0), (0.1, 0)))
>>> m.positions, m.form
(((0.0, 0.0), (0.1, 0.0)), 'velocity')
>>> MovingObstacle("p", -1.0, times=(0.0, 0.1), positions=((0, 0), (0.1, 0)))
Traceback (most recent call last):
...
bitangent.errors.ScenarioError: moving obstacle 'p'.radius: must be a finite non-negative number up to 1e+12, got -1.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ScenarioError
from ..geometry import min_enclosing_circle
from .checks import MAX_MAGNITUDE, is_number, point, ring, size

__all__ = ["MovingObstacle", "FORMS"]

FORMS = ("velocity", "observed", "track")  # how the motion was given (kept for to_dict)

Point = tuple[float, float]


@dataclass(frozen=True)
class MovingObstacle:
    """A shape translating along a piecewise-linear motion of its reference point.

    `times` are seconds; the collision disc (radius `radius`) is centred at the position plus
    `offset`. With a polygon `footprint` (relative to the reference point), `radius` and
    `offset` are its enclosing circle's, whatever was passed. With `extrapolate` the motion
    goes on at constant velocity beyond the samples; otherwise the obstacle is absent
    outside them.
    """
    id: str
    radius: float
    times: tuple[float, ...]
    positions: tuple[Point, ...]
    extrapolate: bool = True
    footprint: tuple[Point, ...] | None = None
    offset: Point = (0.0, 0.0)
    form: str = "velocity"

    def __post_init__(self):
        name = str(self.id)
        own = f"moving obstacle {name!r}"
        set_ = object.__setattr__
        set_(self, "id", name)
        times = tuple(_time(t, f"{own}.times[{k}]") for k, t in enumerate(self.times))
        if len(times) < 2 or any(b <= a for a, b in zip(times, times[1:])):
            raise ScenarioError(f"needs at least 2 strictly increasing times, got "
                                f"{list(times)!r:.80}", f"{own}.times")
        positions = tuple(point(p, f"{own}.positions[{k}]") for k, p in enumerate(self.positions))
        if len(positions) != len(times):
            raise ScenarioError(f"{len(times)} times but {len(positions)} positions", own)
        if self.form not in FORMS:
            raise ScenarioError(f"form must be one of {', '.join(FORMS)}, got {self.form!r}",
                                f"{own}.form")
        set_(self, "times", times)
        set_(self, "positions", positions)
        set_(self, "extrapolate", bool(self.extrapolate))
        if self.footprint is not None:
            footprint = ring(self.footprint, f"{own}.polygon")
            c = min_enclosing_circle(footprint)
            set_(self, "footprint", footprint)
            set_(self, "radius", c.r)
            set_(self, "offset", (c.x, c.y))
        else:
            set_(self, "radius", size(self.radius, f"{own}.radius", allow_zero=True))
            set_(self, "offset", point(self.offset, f"{own}.offset"))

    # -- documents -------------------------------------------------------------------------
    @classmethod
    def from_dict(cls, d: dict, oid: str, dt: float) -> MovingObstacle:
        """One entry of a scenario file's `moving` list (its structure already checked)."""
        if ("radius" in d) == ("polygon" in d):
            raise ScenarioError("give exactly one of 'radius' or 'polygon'")
        shape = {"footprint": d["polygon"]} if "polygon" in d else {"radius": d["radius"]}
        if "observed" in d:
            a, b = (point(p, f"observed[{k}]") for k, p in enumerate(d["observed"]))
            motion = {"times": (-dt, 0.0), "positions": (a, b), "form": "observed"}
        elif "start" in d:
            p, v = point(d["start"], "start"), point(d["velocity"], "velocity")
            motion = {"times": (0.0, dt), "positions": (p, (p[0] + v[0], p[1] + v[1]))}
        else:
            rows = [(_sample_time(r, f"track[{k}]"), point(r[1:], f"track[{k}]"))
                    for k, r in enumerate(d["track"])]
            ts = [t for t, _ in rows]
            if any(b <= a for a, b in zip(ts, ts[1:])):
                raise ScenarioError("times must be strictly increasing", "track")
            motion = {"times": tuple(ts), "positions": tuple(p for _, p in rows),
                      "extrapolate": False, "form": "track"}
        return cls(oid, shape.get("radius", 0.0), **motion,
                   **({"footprint": shape["footprint"]} if "footprint" in shape else {}))

    def to_dict(self) -> dict:
        shape = ({"polygon": [list(p) for p in self.footprint]} if self.footprint
                 else {"radius": self.radius})
        if self.form == "track":
            motion = {"track": [[t, *p] for t, p in zip(self.times, self.positions)]}
        elif self.form == "observed":
            motion = {"observed": [list(p) for p in self.positions]}
        else:
            (x0, y0), (x1, y1) = self.positions[:2]
            motion = {"start": [x0, y0], "velocity": [x1 - x0, y1 - y0]}
        return {"id": self.id, **shape, **motion}


def _time(t, where: str) -> float:
    if not is_number(t) or not math.isfinite(float(t)) or abs(float(t)) > MAX_MAGNITUDE:
        raise ScenarioError(f"a time must be a finite number up to ±{MAX_MAGNITUDE:g}, "
                            f"got {t!r:.40}", where)
    return float(t)


def _sample_time(row, where: str) -> float:
    if not isinstance(row, (list, tuple)) or len(row) != 3 or not is_number(row[0]) \
            or not abs(float(row[0])) <= MAX_MAGNITUDE:
        raise ScenarioError(f"expected a sample [t, x, y] of three numbers "
                            f"(|t| up to {MAX_MAGNITUDE:g}), got {row!r:.60}", where)
    return float(row[0])
