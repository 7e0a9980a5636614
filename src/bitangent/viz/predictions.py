"""An online run's own view, drawn over its frames: at each step, each person as the robot
predicted them then (faint discs `LOOK_AHEADS` seconds ahead, grown as its plans saw them,
and the predicted centre line), and the plan it chose. Only what the robot had at that step
(`result.trace`); the people's true discs are drawn by the animation itself."""

from __future__ import annotations

import math

import numpy as np
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.lines import Line2D

__all__ = ["PredictionArtists", "LOOK_AHEADS", "legend_handles", "near_distance"]

LOOK_AHEADS = (0.5, 1.0, 2.0)  # seconds after the step at which a predicted disc is drawn
# discs are drawn for the people this close to the robot (all in view are predicted; drawing
# everyone's hides the ones that matter): 8 robot radii (2.4 m for a 0.3 m robot), at least a
# tenth of the workspace's diagonal (a point robot), in the scene's own units
NEAR_RADII, NEAR_DIAGONAL = 8.0, 0.1
PLAN_COLOR = "tab:blue"
_RING = np.linspace(0.0, 2 * math.pi, 33)
_FADE = np.linspace(0.6, 0.25, len(LOOK_AHEADS))  # outline alpha, nearest first


def near_distance(scenario) -> float:
    """How close to the robot a person's predicted discs are drawn, in the scene's units."""
    (x0, y0), (x1, y1) = scenario.workspace.min, scenario.workspace.max
    return max(NEAR_RADII * scenario.robot.radius, NEAR_DIAGONAL * math.hypot(x1 - x0, y1 - y0))


def _circles(centres: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """(m, 33, 2) outlines of m circles."""
    ring = np.column_stack([np.cos(_RING), np.sin(_RING)])
    return centres[:, None, :] + radii[:, None, None] * ring[None]


class PredictionArtists:
    """The prediction discs, centre lines and chosen plan of one step, updated by `show`."""

    def __init__(self, result, ax, colors: dict):
        self.trace, self.dt, self.colors = result.trace, result.dt, colors
        self.speed = result.scenario.robot.max_speed
        self.near = near_distance(result.scenario)
        self.discs = ax.add_collection(PolyCollection([], lw=0.7, zorder=2.5))
        self.lines = ax.add_collection(LineCollection([], lw=1.0, zorder=2.6))
        self.plan, = ax.plot([], [], "--", color=PLAN_COLOR, lw=1.3, zorder=4)
        self.start, = ax.plot([], [], "o", color=PLAN_COLOR, ms=3, alpha=0.7, zorder=4)

    @property
    def artists(self) -> list:
        return [self.discs, self.lines, self.plan, self.start]

    def step_at(self, t: float):
        """The record of the step in force at time t (steps), or None."""
        if not self.trace:
            return None
        return self.trace[min(max(math.floor(t + 1e-9), 0), len(self.trace) - 1)]

    def show(self, t: float, here):
        """Draw the step in force at time t (steps), the robot at `here`; returns its record
        (None: no trace)."""
        step = self.step_at(t)
        if step is None or not len(step.people):
            self.discs.set_verts([])
            self.lines.set_segments([])
        else:
            self._people(step, here)
        self._plan(step)
        return step

    def _people(self, step, here) -> None:
        centres, radii = step.discs(LOOK_AHEADS)  # (n, k, 2), (n, k)
        rgba = np.array([self.colors.get(pid, (0.5, 0.5, 0.5, 1.0)) for pid in step.people.ids])
        now = step.discs([0.0])[0]  # the centre at the step: the last sighting extrapolated
        self.lines.set_segments(list(np.concatenate([now, centres[:, -1:]], axis=1)))
        self.lines.set_color(rgba)
        near = np.linalg.norm(now[:, 0] - here, axis=1) - step.people.radius < self.near
        edges = np.repeat(rgba[near], len(LOOK_AHEADS), axis=0)
        edges[:, 3] = np.tile(_FADE, int(near.sum()))
        faces = edges.copy()
        faces[:, 3] = 0.04
        self.discs.set_verts(list(_circles(centres[near].reshape(-1, 2),
                                           radii[near].reshape(-1))))
        self.discs.set_facecolor(faces)
        self.discs.set_edgecolor(edges)

    def _plan(self, step) -> None:
        if step is None or step.path is None:
            self.plan.set_data([], [])
            self.start.set_data([], [])
            return
        self.plan.set_data(*step.path.T)
        self.start.set_data([step.path[0, 0]], [step.path[0, 1]])


def legend_handles(hit_colors: dict, near: float) -> list:
    """Proxy artists for the legend of an online run (`near`: `near_distance`)."""
    ahead = "/".join(f"{a:g}" for a in LOOK_AHEADS)
    return [Line2D([], [], color="0.4", lw=1, label="predicted centre, next 2 s"),
            Line2D([], [], marker="o", ls="none", mfc="none", mec="0.5", ms=9,
                   label=f"predicted disc +{ahead} s (< {near:.3g} away)"),
            Line2D([], [], color=PLAN_COLOR, lw=1.3, ls="--", label="current plan"),
            *[Line2D([], [], marker="o", ls="none", mfc="none", mec=c, mew=2, ms=9,
                     label=f"{kind} overlap") for kind, c in hit_colors.items()]]
