"""Pictures of scenarios and plans.

Every function takes `ax=None` (a new figure of our own is made: pyplot is left alone) and
returns the axes it drew on.
"""

from __future__ import annotations

from matplotlib.patches import Circle as CirclePatch
from matplotlib.patches import Polygon as PolygonPatch
from matplotlib.patches import Rectangle

from ..models import prepare_obstacle
from .canvas import aspect_of, axes_or_new, new_figure
from .grids import plot_grid
from .outputs import picture_path

__all__ = ["plot_scenario", "plot_result", "compare_figure", "compare_axes", "map_figure",
           "map_axes", "tint_obstacles", "PLANNER_COLORS", "MODEL_LAYERS"]

PLANNER_COLORS = {"pst": "tab:blue", "vct": "tab:orange", "visibility": "tab:green"}
# what each planner plans round, as plot_scenario's layers: its own model and nothing else
MODEL_LAYERS = {"pst": {"hulls": True, "circles": False, "inflated": True},
                "vct": {"hulls": False, "circles": True, "inflated": False},
                "visibility": {"hulls": False, "circles": False, "inflated": False}}


def plot_scenario(scenario, ax=None, hulls: bool = True, circles: bool = True,
                  inflated: bool = True, labels: bool = True):
    """Workspace, obstacles (filled), their hulls, inflated hulls and enclosing circles."""
    ax = axes_or_new(ax)
    ws, robot = scenario.workspace, scenario.robot
    ax.add_patch(Rectangle(ws.min, ws.max[0] - ws.min[0], ws.max[1] - ws.min[1],
                           fill=False, lw=1.5, ec="black"))
    clearance = robot.clearance
    for o in scenario.obstacles:
        rec = prepare_obstacle(o, clearance)
        ax.add_patch(PolygonPatch(o.polygon, closed=True, fc="0.55", ec="0.2", lw=1, zorder=2))
        for hole in o.holes:
            ax.add_patch(PolygonPatch(hole, closed=True, fc="white", ec="0.2", lw=1, zorder=2))
        if hulls:
            ax.add_patch(PolygonPatch(rec.hull, closed=True, fill=False, ec="0.2", ls=":", lw=1))
        if inflated and clearance > 0:
            ax.add_patch(PolygonPatch(rec.inflated, closed=True, fill=False, ec="tab:red",
                                      ls="--", lw=0.8))
        if circles:
            c = rec.vct_circle
            ax.add_patch(CirclePatch((c.x, c.y), c.r, fill=False, ec="tab:orange", ls="--",
                                     lw=0.8, alpha=0.7))
        if labels:
            cx, cy = rec.mec_raw.x, rec.mec_raw.y
            ax.annotate(o.id, (cx, cy), ha="center", va="center", fontsize=7, color="black",
                        zorder=3, bbox={"boxstyle": "round,pad=0.15", "fc": "white",
                                        "ec": "none", "alpha": 0.7})
    for p, mark, name in ((robot.start, "o", "start"), (robot.goal, "*", "goal")):
        ax.plot(*p, mark, color="black", ms=9 if mark == "o" else 14, zorder=5, label=name)
        if robot.radius > 0:  # the robot's own disc, to judge its clearance by eye
            ax.add_patch(CirclePatch(p, robot.radius, fc="none", ec="black", lw=1, zorder=5))
    ax.set_xlim(ws.min[0] - 0.02 * ws.diagonal, ws.max[0] + 0.02 * ws.diagonal)
    ax.set_ylim(ws.min[1] - 0.02 * ws.diagonal, ws.max[1] + 0.02 * ws.diagonal)
    ax.set_aspect("equal")
    return ax


def plot_result(result, ax=None, color=None, tree: bool = False, label: str | None = None):
    """A planner's path, and with `tree` the tangent tree it explored."""
    ax = axes_or_new(ax)
    color = color or PLANNER_COLORS.get(result.planner, "tab:purple")
    if tree:
        for a, b in result.tree:
            ax.plot([a[0], b[0]], [a[1], b[1]], color=color, lw=0.6, alpha=0.35, zorder=3)
    if result.path:
        xs, ys = zip(*result.path)
        text = label or f"{result.planner}: {result.length:.2f}"
        ax.plot(xs, ys, "-", color=color, lw=2, zorder=4, label=text)
        ax.plot(xs[1:-1], ys[1:-1], ".", color=color, ms=5, zorder=4)
    return ax


def compare_figure(scenario, results, path, tree: bool = False, title: str | None = None):
    """One picture of the scenario with every result's path; saved to `path`. The figure
    has the workspace's shape, the legend sits outside the map, and with one result only
    that planner's model is drawn and its status is in the title."""
    path = picture_path(path)
    _save(compare_axes(scenario, results, tree, title), path)
    return path


def compare_axes(scenario, results, tree: bool = False, title: str | None = None):
    """The axes `compare_figure` draws (not saved)."""
    ax = _map_axes(scenario)
    layers = MODEL_LAYERS.get(results[0].planner, {}) if len(results) == 1 else {}
    plot_scenario(scenario, ax=ax, **layers)
    for r in results:
        plot_result(r, ax=ax, tree=tree)
    _finish(ax, title or _title(scenario, results))
    return ax


def map_figure(grid, scenario, path, results=(), title: str | None = None):
    """An imported grid (`OccupancyMap`) with its polygons over it, and any paths; saved."""
    path = picture_path(path)
    _save(map_axes(grid, scenario, results, title), path)
    return path


def map_axes(grid, scenario, results=(), title: str | None = None):
    """The axes `map_figure` draws (not saved)."""
    ax = _map_axes(scenario)
    plot_grid(grid, ax=ax)
    plot_scenario(scenario, ax=ax, hulls=False, circles=False, inflated=False, labels=False)
    tint_obstacles(ax)
    for r in results:
        plot_result(r, ax=ax)
    _finish(ax, title or _title(scenario, results))
    return ax


def tint_obstacles(ax) -> None:
    """The filled obstacle polygons made see-through red, so a grid under them shows."""
    for patch in ax.patches[1:]:  # the first is the workspace's box; holes are white
        if patch.get_fill() and patch.get_facecolor()[0] < 0.9:
            patch.set_facecolor((0.84, 0.15, 0.16, 0.35))
            patch.set_edgecolor("tab:red")


def _map_axes(scenario, width: float = 8.0):
    """Axes on a figure shaped like the workspace (room on the right for the legend)."""
    aspect = aspect_of(scenario)
    height = min(max(width * aspect, 2.5), 2.2 * width)
    return new_figure(figsize=(width + 2.2, height + 0.8)).subplots()


def _title(scenario, results) -> str:
    if len(results) != 1:
        return scenario.name
    r = results[0]
    found = f", length {r.length:.4g}" if r.path else ""
    return f"{scenario.name}: {r.planner} {r.status.value}{found}"


def _finish(ax, title: str) -> None:
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, borderaxespad=0)
    ax.set_title(title, fontsize=10)
    ax.figure.tight_layout()


def _save(ax, path: str) -> None:
    ax.figure.savefig(path, dpi=120)
