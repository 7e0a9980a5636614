"""Pictures of scenarios and plans.

Every function takes `ax=None` (a new figure of our own is made: pyplot is left alone) and
returns the axes it drew on.
"""

from __future__ import annotations

from matplotlib.patches import Circle as CirclePatch
from matplotlib.patches import Polygon as PolygonPatch
from matplotlib.patches import Rectangle

from ..models import prepare_obstacle
from .canvas import axes_or_new
from .outputs import picture_path

__all__ = ["plot_scenario", "plot_result", "compare_figure", "PLANNER_COLORS"]

PLANNER_COLORS = {"pst": "tab:blue", "vct": "tab:orange", "visibility": "tab:green"}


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
    """One picture of the scenario with every result's path; saved to `path`."""
    path = picture_path(path)
    ax = plot_scenario(scenario)
    for r in results:
        plot_result(r, ax=ax, tree=tree)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title or scenario.name)
    fig = ax.figure
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return path
