"""Pictures of a simulated run: an animated GIF, and a panel of instants (paper Figs. 13-14).

Each drawing function takes `ax=None` (a new figure of our own is made) and returns the
axes. Static obstacles are grey, each person is a
coloured disc with its predicted motion over the run (dashed) and the points where that motion
crosses the robot's path (x); the robot is the blue disc with its trail. A moving obstacle
given as a polygon is drawn as that polygon inside a dashed circle, its enclosing disc; the
run is timed and checked with the polygon, or with the disc under `footprints="disc"`. A
shape outlined in red overlaps the robot at that instant, as the run checks it (in purple
when the run counts that person's overlap as suffered: they walked into the robot). An
online run recorded with its trace shows instead what the robot predicted and planned at
each step (`predictions`), and no motion over the run: the robot did not know it.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib import colormaps
from matplotlib.animation import FFMpegWriter, PillowWriter
from matplotlib.patches import Circle
from matplotlib.patches import Polygon as PolygonPatch
from shapely import LineString, get_coordinates

from ..errors import MotionError
from ..motion.footprint import signed_distance_at
from ..run import predicted_motion
from .canvas import aspect_of, new_figure
from .outputs import animation_path, picture_path
from .plotting import plot_scenario
from .predictions import PredictionArtists, legend_handles, near_distance

__all__ = ["draw_run", "animate", "frames_figure", "panel_figure", "frame_times"]

ROBOT_COLOR = "tab:blue"
HIT_COLOR = "red"
SUFFERED_COLOR = "darkviolet"  # an overlap the person walked into (run.crowd_metrics)


def _figure(scenario, width: float, extra: float = 0.7, box=None):
    """A new figure whose axes fit the workspace's aspect ratio (or the box's, lo and hi)."""
    aspect = aspect_of(scenario) if box is None else (box[1][1] - box[0][1]) / (
        box[1][0] - box[0][0])
    fig = new_figure(figsize=(width, min(width * aspect + extra, 2.2 * width)))
    return fig, fig.subplots()


def _around(result, metres: float | None):
    """(lo, hi): the box of the robot's motion grown by `metres`, inside the workspace;
    None for the whole workspace."""
    if metres is None:
        return None
    xy, ws = result.schedule.trajectory.positions, result.scenario.workspace
    lo = np.maximum(xy.min(axis=0) - metres, ws.min)
    return lo, np.minimum(xy.max(axis=0) + metres, ws.max)


def _need_schedule(result, what: str) -> None:
    if result.schedule is None:
        raise MotionError(f"nothing to {what}: the run has no schedule "
                             f"(status {result.status})")


def _crossings(path, motion) -> np.ndarray:
    """Points where a person's predicted motion meets the robot's path."""
    if len(path) < 2 or motion is None or len(motion) < 2:
        return np.empty((0, 2))
    return get_coordinates(LineString(path).intersection(LineString(motion)))


def _people_colors(n: int) -> list:
    cmap = colormaps["tab10"]
    palette = [cmap(i) for i in (1, 2, 3, 4, 5, 6, 8, 9, 7)]  # no blue: that is the robot
    return [palette[i % len(palette)] for i in range(n)]


class _Person:
    """One mover's artists: its disc (filled), or for a polygon footprint the polygon with
    its enclosing disc dashed round it."""

    def __init__(self, mover, ax, color, moving_obstacle, labels: bool, tol: float,
                 hit_color: str = HIT_COLOR):
        self.mover, self.color, self.tol, self.hit_color = mover, color, tol, hit_color
        polygon = moving_obstacle is not None
        self.disc = ax.add_patch(Circle((0, 0), max(mover.radius, tol), fc=color, ec=color,
                                        alpha=0.85, lw=1.5, zorder=6, fill=not polygon,
                                        ls="--" if polygon else "-"))
        self.outline = self.footprint = None
        if polygon:
            self.footprint = (np.asarray(moving_obstacle.footprint, float)
                              - np.asarray(moving_obstacle.offset, float))  # about the disc
            self.outline = ax.add_patch(PolygonPatch(self.footprint, closed=True, fc=color,
                                                     ec=color, alpha=0.85, lw=1, zorder=6))
        self.name = ax.text(0, 0, mover.id, fontsize=7, ha="center", va="bottom",
                            color="0.15", zorder=7, clip_on=True) if labels else None

    @property
    def artists(self) -> list:
        return [a for a in (self.disc, self.outline, self.name) if a is not None]

    def show(self, t: float, robot_at, robot_radius: float) -> bool:
        """Put the artists at time t (steps); True if the disc overlaps the robot's."""
        p = self.mover.position(t)
        visible = bool(np.all(np.isfinite(p)))
        for a in self.artists:
            a.set_visible(visible)
        if not visible:
            return False
        self.disc.center = tuple(p)
        if self.outline is not None:
            self.outline.set_xy(self.footprint + p)
        if self.mover.shape is None:  # as the run checks it: the disc, or the polygon
            overlap = math.dist(p, robot_at) < robot_radius + self.mover.radius - self.tol
        else:
            gap = float(signed_distance_at(np.asarray(robot_at, float) - p, self.mover.shape))
            overlap = gap < robot_radius - self.tol
        self.disc.set_edgecolor(self.hit_color if overlap else self.color)
        self.disc.set_linewidth(3.0 if overlap else 1.5)
        if self.name is not None:
            self.name.set_position((p[0], p[1] + self.mover.radius * 1.1))
        return overlap


class _RunArtists:
    """The background of a run drawn once, and the artists that move, updated by `show(t)`."""

    def __init__(self, result, ax, labels: bool, clock: bool = True, box=None,
                 legend: bool = True):
        self.result, self.ax = result, ax
        self.traj = result.schedule.trajectory
        self.robot_radius = result.scenario.robot.radius
        self.tol = result.scenario.tolerance  # touching is not overlapping, at any scale
        plot_scenario(result.scenario, ax=ax, hulls=False, circles=False, inflated=False,
                      labels=labels)
        online = bool(result.trace)
        if not online:  # an online robot never had one path over the run
            ax.plot(*np.asarray(result.path).T, "--", color=ROBOT_COLOR, lw=1, alpha=0.45,
                    zorder=3)
        colors = _people_colors(len(result.movers))
        footprints = {m.id: m for m in result.scenario.moving if m.footprint is not None}
        suffered = set(result.crowd["suffered_from"])
        self.people = []
        self.predicted = (PredictionArtists(result, ax, {m.id: c for m, c in
                                                         zip(result.movers, colors)})
                          if online else None)
        for m, c in zip(result.movers, colors):
            motion = None if online else predicted_motion(m, self.traj.arrival)
            if motion is not None:
                ax.plot(*motion.T, ":", color=c, lw=1.1, alpha=0.8, zorder=2)
                cross = _crossings(result.path, motion)
                ax.plot(*cross.T, "x", color=c, ms=7, mew=2, zorder=4)
            self.people.append(_Person(m, ax, c, footprints.get(m.id), labels, self.tol,
                                       SUFFERED_COLOR if m.id in suffered else HIT_COLOR))
        if online and legend:
            ax.legend(handles=_online_handles(result), loc="upper center",
                      bbox_to_anchor=(0.5, -0.06), ncol=3, fontsize=7, frameon=False)
        if box is not None:
            ax.set_xlim(box[0][0], box[1][0])
            ax.set_ylim(box[0][1], box[1][1])
        self.trail, = ax.plot([], [], "-", color=ROBOT_COLOR, lw=2.2, zorder=5)
        self.robot = ax.add_patch(Circle(result.path[0], max(self.robot_radius, self.tol),
                                         fc=ROBOT_COLOR, ec="navy", lw=1.5, zorder=8))
        self.clock = ax.text(0.02, 0.98, "", transform=ax.transAxes, ha="left", va="top",
                             fontsize=9, family="monospace", zorder=9, visible=clock,
                             bbox=dict(boxstyle="round", fc="white", ec="0.6", alpha=0.9))

    def show(self, t: float) -> list:
        """Put every moving artist at time t (steps); returns them."""
        traj, here = self.traj, self.traj.position(t)
        past = np.vstack([traj.positions[traj.times < t], here[None]])
        self.trail.set_data(past[:, 0], past[:, 1])
        self.robot.center = tuple(here)
        hits = [p for p in self.people if p.show(t, here, self.robot_radius)]
        self.robot.set_edgecolor(hits[0].hit_color if hits else "navy")
        moving = bool(np.any(traj.position(t + 1e-3) != here))  # waiting: the same point
        state = "at goal" if t >= traj.arrival else ("moving" if moving else "waiting")
        if hits:
            kinds = {"suffered" if p.hit_color == SUFFERED_COLOR else "CAUSED" for p in hits}
            state += f"  {'/'.join(sorted(kinds))} OVERLAP"
        step = self.predicted.show(t, here) if self.predicted is not None else None
        if step is not None:
            state += f"\n{len(step.people)} predicted; plan: {step.how}"
        dt = self.result.dt
        self.clock.set_text(f"t = {t * dt:6.2f} s  step {math.floor(t + 1e-9):3d}\n{state}")
        return self.moving

    @property
    def moving(self) -> list:
        """The artists `show` changes, in drawing order."""
        found = [self.trail, self.robot, self.clock]
        found += [a for person in self.people for a in person.artists]
        found += self.predicted.artists if self.predicted is not None else []
        return sorted(found, key=lambda a: a.get_zorder())


def _headline(result) -> str:
    """The run in one line; its clearances named by what they are to (the CLI's summary
    gives the people's, the JSON both)."""
    static = result.static_clearance.gap if result.static_clearance else None
    gaps = [f"{g:.2f} to {what}" for g, what in ((result.people_clearance, "people"),
                                                  (static, "obstacles")) if g is not None]
    return (f"{result.planner} + {result.policy}: {result.status}, delay "
            f"{result.delay_time:.3g} s, arrival {result.arrival_time:.2f} s, "
            f"clearance {', '.join(gaps) or 'none'}{', COLLIDED' if result.collided else ''}")


def draw_run(result, t: float, ax=None, labels: bool = True, around: float | None = None):
    """The run at time t (seconds): obstacles, people, predictions, robot and trail; only
    the robot's motion and `around` metres about it, when given."""
    _need_schedule(result, "draw")
    box = _around(result, around)
    if ax is None:
        _, ax = _figure(result.scenario, 7, 1.2 if result.trace else 0.7, box)
    _RunArtists(result, ax, labels, box=box).show(t / result.dt)
    return ax


def frame_times(arrival_s: float, fps: float, max_frames: int, hold_s: float = 1.0):
    """Frame instants (seconds) covering [0, arrival] in real time if they fit, sped up if not,
    then a short hold at the end. Returns (times, playback speed-up)."""
    moving = max(2, min(max_frames - math.ceil(hold_s * fps), math.ceil(arrival_s * fps) + 1))
    times = np.linspace(0.0, arrival_s, moving)
    speedup = max(1.0, arrival_s * fps / max(moving - 1, 1))
    hold = np.full(math.ceil(hold_s * fps), arrival_s)
    return np.concatenate([times, hold]), speedup


def animate(result, path: str, fps: float = 12.0, max_frames: int = 300, width: float = 6.4,
            dpi: int = 80, labels: bool = True, around: float | None = None) -> str:
    """Write the run as an animated GIF (matplotlib's PillowWriter), or as an .mp4 when
    ffmpeg is on PATH (FFMpegWriter); returns `path`. `labels` names the people; `around`
    shows only the robot's motion and that many metres about it.

    The background is drawn once and only the moving artists are drawn per frame (blitting),
    which is about five times faster than redrawing the whole figure.
    """
    _need_schedule(result, "animate")
    path = animation_path(path)
    box = _around(result, around)
    fig, ax = _figure(result.scenario, width, 1.2 if result.trace else 0.7, box)  # a legend
    fig.set_dpi(dpi)
    artists = _RunArtists(result, ax, labels=labels, box=box)
    times, speedup = frame_times(result.arrival_time, fps, max_frames)
    ax.set_title(_headline(result) + (f"\n(played {speedup:.1f}x faster)" if speedup > 1.05
                                      else ""), fontsize=8)
    fig.tight_layout()
    for a in artists.moving:
        a.set_animated(True)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    screen, image = _screen(np.asarray(canvas.buffer_rgba()), dpi)
    writer = FFMpegWriter(fps=fps) if path.lower().endswith(".mp4") else PillowWriter(fps=fps)
    with writer.saving(screen, path, dpi=dpi):
        for t in times:
            canvas.restore_region(background)
            for a in artists.show(t / result.dt):
                ax.draw_artist(a)
            image.set_data(np.array(canvas.buffer_rgba()))
            writer.grab_frame()
    return path


def _screen(first_frame: np.ndarray, dpi: int):
    """A figure that is exactly one frame's pixels, for the writer to grab."""
    h, w = first_frame.shape[:2]
    screen = new_figure(figsize=(w / dpi, h / dpi), dpi=dpi)
    image = screen.figimage(first_frame, resize=False)
    image.set_interpolation("none")  # pixels 1:1, nothing to resample
    return screen, image


def frames_figure(result, path: str, n: int = 6, ncols: int = 3, width: float = 12.0,
                  dpi: int = 110) -> str:
    """A panel of n instants evenly spaced from 0 to arrival, like the paper's Figs. 13-14."""
    path = picture_path(path)
    panel_figure(result, n, ncols, width).savefig(path, dpi=dpi)
    return path


def panel_figure(result, n: int = 6, ncols: int = 3, width: float = 12.0):
    """The figure `frames_figure` writes; an online run's legend is drawn once, below the
    maps (one under each squeezed them to a fraction of their width)."""
    _need_schedule(result, "draw")
    nrows = math.ceil(n / ncols)
    aspect = aspect_of(result.scenario)
    fig = new_figure(figsize=(width, width / ncols * aspect * nrows + 1.0), layout="constrained")
    axes = fig.subplots(nrows, ncols, squeeze=False)
    for ax, t in zip(axes.flat, np.linspace(0.0, result.arrival_time, n)):
        _RunArtists(result, ax, labels=False, clock=False, legend=False).show(t / result.dt)
        ax.set_title(f"t = {t:.1f} s", fontsize=10)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    if result.trace:
        fig.legend(handles=_online_handles(result), loc="outside lower center", ncol=5,
                   fontsize=8, frameon=False)
    fig.suptitle(f"{result.scenario.name}\n{_headline(result)}", fontsize=10)
    return fig


def _online_handles(result) -> list:
    return legend_handles({"caused": HIT_COLOR, "suffered": SUFFERED_COLOR},
                          near_distance(result.scenario))
