"""The scenario's moving obstacles as the motion layer's movers, timed in robot steps.

A mover is a disc. A moving obstacle given as a polygon footprint is timed and verified as
its enclosing disc (conservative: every overlap with the polygon is an overlap with the disc,
not the other way round); `discs_for_footprints` says which, and `disc_note` says so in words.
"""

from __future__ import annotations

import numpy as np

from ..motion import Mover
from ..scenario import Scenario

__all__ = ["movers_of", "discs_for_footprints", "disc_note", "predicted_motion"]

_SHOWN = 6  # a note names this many movers, then counts the rest


def movers_of(scenario: Scenario) -> tuple[Mover, ...]:
    """Each moving obstacle as a Mover in steps of the robot's `dt`, its disc at position +
    offset (a polygon footprint is planned as its enclosing disc)."""
    dt = scenario.robot.dt
    return tuple(Mover(m.id, m.radius, np.asarray(m.times, float) / dt,
                       np.asarray(m.positions, float) + np.asarray(m.offset, float),
                       m.extrapolate)
                 for m in scenario.moving)


def discs_for_footprints(scenario: Scenario) -> list[dict]:
    """The moving obstacles given as polygons: the disc each is checked as (its radius, and
    its centre relative to the tracked point)."""
    return [{"id": m.id, "radius": m.radius, "offset": list(m.offset)}
            for m in scenario.moving if m.footprint is not None]


def disc_note(scenario: Scenario) -> str | None:
    """One sentence naming the polygon movers checked as discs, or None if there are none."""
    discs = discs_for_footprints(scenario)
    if not discs:
        return None
    named = ", ".join(f"{d['id']!r} (radius {d['radius']:.4g})" for d in discs[:_SHOWN])
    more = f" and {len(discs) - _SHOWN} more" if len(discs) > _SHOWN else ""
    one = len(discs) == 1
    return (f"moving obstacle{'' if one else 's'} {named}{more}: "
            f"{'its polygon footprint is' if one else 'their polygon footprints are'} planned "
            f"and verified as {'its' if one else 'their'} enclosing disc{'' if one else 's'}, "
            f"which may report a collision or a wait the polygon itself would not need")


def predicted_motion(mover: Mover, t_end: float) -> np.ndarray | None:
    """The mover's positions over [0, t_end] (steps) at its knots, or None if it is never
    there: its predicted motion over a run, as pictures draw it."""
    lo, hi = mover.span
    a, b = max(0.0, lo), min(t_end, hi)
    if not b > a:
        return None
    knots = mover.knots[(mover.knots > a) & (mover.knots < b)]
    return mover.track(np.concatenate([[a], knots, [b]]))
