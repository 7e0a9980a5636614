"""The scenario's moving obstacles as the motion layer's movers, timed in robot steps."""

from __future__ import annotations

import numpy as np

from ..motion import Mover
from ..scenario import Scenario

__all__ = ["movers_of"]


def movers_of(scenario: Scenario) -> tuple[Mover, ...]:
    """Each moving obstacle as a Mover in steps of the robot's `dt`, its disc at position +
    offset (a polygon footprint is planned as its enclosing disc)."""
    dt = scenario.robot.dt
    return tuple(Mover(m.id, m.radius, np.asarray(m.times, float) / dt,
                       np.asarray(m.positions, float) + np.asarray(m.offset, float),
                       m.extrapolate)
                 for m in scenario.moving)
