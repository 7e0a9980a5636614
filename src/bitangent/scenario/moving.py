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
from .checks import MAX_MAGNITUDE, is_number, point, ring, sequence, show, size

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

    `form` says how a file gives the motion, and the samples must fit it: 'velocity', at
    t = 0 and one robot step later (the second rounded as a file's start + velocity reads
    back, by at most an ulp); 'observed', one step earlier and at t = 0; both extrapolated;
    'track', any samples, not extrapolated.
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
        times = _times(self.times, f"{own}.times")
        positions = tuple(point(p, f"{own}.positions[{k}]")
                          for k, p in enumerate(sequence(self.positions, f"{own}.positions",
                                                         "points")))
        if len(positions) != len(times):
            raise ScenarioError(f"{len(times)} times but {len(positions)} positions", own)
        _check_form(self.form, times, bool(self.extrapolate), own)
        if self.form == "velocity":  # as its document reads back: start + (end - start)
            (x0, y0), (x1, y1) = positions
            positions = (positions[0], (x0 + (x1 - x0), y0 + (y1 - y0)))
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
            motion = {"times": (-dt, 0.0), "positions": tuple(d["observed"]), "form": "observed"}
        elif "start" in d:
            p, v = point(d["start"], "start"), point(d["velocity"], "velocity")
            motion = {"times": (0.0, dt), "positions": (p, (p[0] + v[0], p[1] + v[1])),
                      "form": "velocity"}
        else:
            rows = [_sample(r, f"track[{k}]") for k, r in enumerate(d["track"])]
            motion = {"times": tuple(r[0] for r in rows), "positions": tuple(r[1:] for r in rows),
                      "extrapolate": False, "form": "track"}
        own = f"moving obstacle {oid!r}"
        try:
            return cls(oid, shape.get("radius", 0.0), **motion,
                       **({"footprint": shape["footprint"]} if "footprint" in shape else {}))
        except ScenarioError as e:  # name the document's field, not the value's
            field = e.where[len(own):].lstrip(".") if e.where.startswith(own) else e.where
            raise ScenarioError(e.problem, _document_field(field, motion["form"])) from None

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


def _times(values, where: str) -> tuple[float, ...]:
    """At least two finite, strictly increasing times (seconds)."""
    times = tuple(_time(t, f"{where}[{k}]")
                  for k, t in enumerate(sequence(values, where, "times")))
    if len(times) < 2:
        raise ScenarioError(f"needs at least 2 times, got {len(times)}", where)
    for k in range(1, len(times)):
        if times[k] <= times[k - 1]:
            raise ScenarioError(f"times must be strictly increasing, got {show(times[k])} "
                                f"after {show(times[k - 1])}", f"{where}[{k}]")
    return times


def _time(t, where: str) -> float:
    if not is_number(t) or not math.isfinite(float(t)) or abs(float(t)) > MAX_MAGNITUDE:
        shown = show(float(t)) if is_number(t) else f"{t!r:.40}"
        raise ScenarioError(f"a time must be a finite number up to ±{MAX_MAGNITUDE:g}, "
                            f"got {shown}", where)
    return float(t)


def _check_form(form, times, extrapolate: bool, own: str) -> None:
    """The motion fits the form it says it was given in, so that to_dict writes it as it is
    (the step between 'velocity' and 'observed' samples is checked by the Scenario)."""
    if form not in FORMS:
        raise ScenarioError(f"form must be one of {', '.join(FORMS)}, got {form!r}",
                            f"{own}.form")
    if form == "track":
        if extrapolate:
            raise ScenarioError("form 'track' is absent outside its samples: extrapolate "
                                "must be False", f"{own}.extrapolate")
        return
    if len(times) != 2:
        raise ScenarioError(f"form {form!r} takes 2 samples, got {len(times)}; give "
                            f"form='track' for more", f"{own}.times")
    if not extrapolate:
        raise ScenarioError(f"form {form!r} goes on at constant velocity: extrapolate must "
                            f"be True (form 'track' is absent outside its samples)",
                            f"{own}.extrapolate")
    k, at = (0, "starts") if form == "velocity" else (1, "ends")
    if times[k] != 0:
        raise ScenarioError(f"form {form!r} {at} at t = 0, got {show(times[k])}",
                            f"{own}.times[{k}]")


def _sample(row, where: str) -> tuple:
    """A track sample [t, x, y]; its numbers are checked by the value."""
    if isinstance(row, (str, bytes, dict)) or not hasattr(row, "__len__") or len(row) != 3:
        raise ScenarioError(f"expected a sample [t, x, y] of three numbers, got {row!r:.60}",
                            where)
    return tuple(row)


def _document_field(field: str, form: str) -> str:
    """Where a value's field stood in a file's `moving` entry of the given form."""
    head, _, index = field.partition("[")
    if form == "track" and head in ("times", "positions"):
        return "track" + (f"[{index.split(']')[0]}]" if index else "")
    if form == "observed" and head == "positions":
        return f"observed[{index}" if index else "observed"
    if form == "velocity" and head == "positions":  # start, then start + velocity
        return "start" if index.startswith("0") else "velocity"
    return field
