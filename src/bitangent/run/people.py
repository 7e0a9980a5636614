"""The scenario's moving obstacles as the motion layer's movers, timed in robot steps.

A moving obstacle given as a polygon footprint is planned and verified as that polygon (its
convex hull), translating without turning, by default (`footprints="polygon"`); with
`footprints="disc"` as its enclosing disc (conservative: every overlap with the polygon is an
overlap with the disc, not the other way round), and then `discs_for_footprints` says which
and `disc_note` says so in words.
"""

from __future__ import annotations

import numpy as np

from ..errors import MotionError
from ..motion import Mover, Trajectory, clearance
from ..scenario import Scenario

__all__ = ["movers_of", "discs_for_footprints", "disc_note", "start_note", "predicted_motion",
           "FOOTPRINTS", "check_footprints", "ended_note"]

FOOTPRINTS = ("polygon", "disc")  # how a polygon footprint is planned and verified
_SHOWN = 6  # a note names this many movers, then counts the rest
SPARSE = 1.0  # seconds between a track's samples beyond which an online run says it sees little


def check_footprints(footprints: str) -> None:
    if footprints not in FOOTPRINTS:
        raise MotionError(f"footprints must be one of {', '.join(FOOTPRINTS)}, "
                          f"got {footprints!r}")


def movers_of(scenario: Scenario, footprints: str = "polygon") -> tuple[Mover, ...]:
    """Each moving obstacle as a Mover in steps of the robot's `dt`, moving its enclosing
    disc's centre (position + offset): a polygon footprint as that polygon, or as the disc
    with `footprints="disc"`."""
    check_footprints(footprints)
    dt = scenario.robot.dt
    out = []
    for m in scenario.moving:
        shape = None
        if m.footprint is not None and footprints == "polygon":
            shape = np.asarray(m.footprint, float) - np.asarray(m.offset, float)
        out.append(Mover(m.id, m.radius, np.asarray(m.times, float) / dt,
                         np.asarray(m.positions, float) + np.asarray(m.offset, float),
                         m.extrapolate, shape))
    return tuple(out)


def discs_for_footprints(scenario: Scenario, movers=None) -> list[dict]:
    """The moving obstacles given as polygons but checked as discs (`movers` made with
    `footprints="disc"`; None: as `movers_of` makes them by default): the disc each is
    checked as (its radius, and its centre relative to the tracked point)."""
    shaped = {m.id for m in (movers_of(scenario) if movers is None else movers)
              if m.shape is not None}
    return [{"id": m.id, "radius": m.radius, "offset": list(m.offset)}
            for m in scenario.moving if m.footprint is not None and m.id not in shaped]


def disc_note(scenario: Scenario, movers=None) -> str | None:
    """One sentence naming the polygon movers checked as discs, or None if there are none."""
    discs = discs_for_footprints(scenario, movers)
    if not discs:
        return None
    named = ", ".join(f"{d['id']!r} (radius {d['radius']:.4g})" for d in discs[:_SHOWN])
    more = f" and {len(discs) - _SHOWN} more" if len(discs) > _SHOWN else ""
    one = len(discs) == 1
    return (f"moving obstacle{'' if one else 's'} {named}{more}: "
            f"{'its polygon footprint is' if one else 'their polygon footprints are'} planned "
            f"and verified as {'its' if one else 'their'} enclosing disc{'' if one else 's'} "
            f"(footprints=disc), which may report a collision or a wait the polygon itself "
            f"would not need")


def sparse_note(scenario: Scenario, most: float = SPARSE) -> str | None:
    """One sentence naming the tracks whose samples are more than `most` seconds apart, for
    an online run, or None: the online robot sees a track only at its samples, as it sees a
    recording's, so between them it knows only what it predicted."""
    gaps = [(m.id, float(np.diff(m.times).max())) for m in scenario.moving
            if not m.extrapolate and len(m.times) > 1]
    sparse = [(i, g) for i, g in gaps if g > most * (1 + 1e-9)]  # 1.0000001 s is 1 s
    if not sparse:
        return None
    named = ", ".join(f"{i!r} ({g:.3g} s)" for i, g in sparse[:_SHOWN])
    more = f" and {len(sparse) - _SHOWN} more" if len(sparse) > _SHOWN else ""
    return (f"the online robot sees a track only at its samples, as a recording's, and "
            f"these tracks have samples more than {most:g} s apart (the largest gap): "
            f"{named}{more}. Between samples it knows only what it predicted; give a track's "
            f"samples at the rate a sensor would see them")


def ended_note(scenario: Scenario, until: float | None) -> str | None:
    """One sentence when every mover is a recording's track (not extrapolated) and the run
    goes on past the last one's end, `until` seconds: after it, the run was judged against
    no one (an import's --duration shorter than the run), or None."""
    tracks = [m for m in scenario.moving if not m.extrapolate]
    if until is None or not tracks or len(tracks) < len(scenario.moving):
        return None
    end = max(float(m.times[-1]) for m in tracks)
    if until <= end + scenario.robot.dt:
        return None
    return (f"the recorded people end at {end:.3g} s and the run goes on to {until:.3g} s: "
            f"after {end:.3g} s it meets no one (import a longer --duration to judge it "
            f"against the crowd)")


def start_note(scenario: Scenario, movers=None) -> str | None:
    """One sentence naming the movers that overlap the robot where it starts, at time 0 (a
    recording cut where someone stands on the chosen start), or None: no robot can avoid
    that, whatever it plans."""
    movers = movers_of(scenario) if movers is None else movers
    standing = Trajectory(np.array([0.0]), np.asarray([scenario.robot.start], float))
    gaps = [(m.id, clearance(standing, [m], scenario.robot.radius, 0.0, 0.0).min_gap)
            for m in movers]  # the exact gap at that instant (inf when absent)
    overlaps = [(i, g) for i, g in gaps if g < -scenario.tolerance]
    if not overlaps:
        return None
    named = ", ".join(f"{i!r} (gap {g:.3g})" for i, g in overlaps[:_SHOWN])
    more = f" and {len(overlaps) - _SHOWN} more" if len(overlaps) > _SHOWN else ""
    one = len(overlaps) == 1
    return (f"the robot's start overlaps moving obstacle{'' if one else 's'} {named}{more} "
            f"at time 0: no plan can avoid that collision; start elsewhere, or at another "
            f"time of the recording (--t0)")


def predicted_motion(mover: Mover, t_end: float) -> np.ndarray | None:
    """The mover's positions over [0, t_end] (steps) at its knots, or None if it is never
    there: its predicted motion over a run, as pictures draw it."""
    lo, hi = mover.span
    a, b = max(0.0, lo), min(t_end, hi)
    if not b > a:
        return None
    knots = mover.knots[(mover.knots > a) & (mover.knots < b)]
    return mover.track(np.concatenate([[a], knots, [b]]))
