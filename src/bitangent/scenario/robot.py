"""The robot: a disc with a top speed, a time step and the margins it keeps, valid once it
exists (`Scenario` holds one)."""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import ScenarioError
from .checks import point, size

__all__ = ["Robot"]

Point = tuple[float, float]


@dataclass(frozen=True)
class Robot:
    """A disc robot: `speed` is distance per step and `dt` seconds per step (so its top
    speed is `max_speed` = speed / dt per second); `static_margin` is extra clearance kept
    from static obstacles and walls when planning, `people_margin` extra clearance kept from
    moving people when timing. `max_accel` (distance per second squared) limits how fast the
    velocity may change; None, the default, lets it change at once (the paper's robot).

    A file may give `max_speed` (distance per second) instead of `speed`; the value keeps
    one representation, the speed per step, and writes it back as `speed`.
    """
    start: Point
    goal: Point
    radius: float = 0.0
    speed: float = 1.0
    dt: float = 0.1
    static_margin: float = 0.0
    people_margin: float = 0.0
    max_accel: float | None = None

    def __post_init__(self):
        set_ = object.__setattr__
        set_(self, "start", point(self.start, "robot.start"))
        set_(self, "goal", point(self.goal, "robot.goal"))
        for key, allow_zero in (("radius", True), ("speed", False), ("dt", False),
                                ("static_margin", True), ("people_margin", True)):
            set_(self, key, size(getattr(self, key), f"robot.{key}", allow_zero))
        if self.max_accel is not None:
            set_(self, "max_accel", size(self.max_accel, "robot.max_accel", allow_zero=False))

    @property
    def clearance(self) -> float:
        """How far the centre keeps from static obstacles: radius plus static margin."""
        return self.radius + self.static_margin

    @property
    def max_speed(self) -> float:
        """Top speed in distance per second."""
        return self.speed / self.dt

    @classmethod
    def from_dict(cls, d: dict) -> Robot:
        if "margin" in d and "static_margin" in d:
            raise ScenarioError("give 'static_margin' or its older name 'margin', not both",
                                "robot")
        if "speed" in d and "max_speed" in d:
            raise ScenarioError("give 'speed' (distance per step) or 'max_speed' (distance "
                                "per second), not both", "robot")
        margin = d.get("static_margin", d.get("margin", 0.0))
        dt = d.get("dt", 0.1)
        try:
            speed = _per_step(d["max_speed"], dt) if "max_speed" in d else d.get("speed", 1.0)
            return cls(d["start"], d["goal"], d.get("radius", 0.0), speed, dt, margin,
                       d.get("people_margin", 0.0), d.get("max_accel"))
        except ScenarioError as e:
            renamed = {"robot.static_margin": "robot.margin" if "margin" in d else None,
                       "robot.speed": "robot.max_speed" if "max_speed" in d else None}
            if renamed.get(e.where):  # named as the file names it
                raise ScenarioError(e.problem, renamed[e.where]) from None
            raise

    def to_dict(self) -> dict:
        d = {"start": list(self.start), "goal": list(self.goal), "radius": self.radius,
             "speed": self.speed, "dt": self.dt, "static_margin": self.static_margin,
             "people_margin": self.people_margin}
        return d if self.max_accel is None else {**d, "max_accel": self.max_accel}


def _per_step(max_speed, dt) -> float:
    """A speed per second as distance per step; both checked first, by their own names."""
    per_second = size(max_speed, "robot.max_speed", allow_zero=False)
    return per_second * size(dt, "robot.dt", allow_zero=False)
