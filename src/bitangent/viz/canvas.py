"""Figures of our own: drawn by Agg, never registered with pyplot, no global backend switch.

Needs the `plot` extra (matplotlib); `bitangent.viz` checks for it before this is imported.
"""

from __future__ import annotations

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

__all__ = ["new_figure", "axes_or_new", "aspect_of"]


def new_figure(**kwargs) -> Figure:
    """A matplotlib Figure with an Agg canvas of its own (pyplot's state is left alone)."""
    fig = Figure(**kwargs)
    FigureCanvasAgg(fig)
    return fig


def axes_or_new(ax, size=(7, 7)):
    """`ax` itself, or the axes of a new figure of our own."""
    return ax if ax is not None else new_figure(figsize=size).subplots()


def aspect_of(scenario) -> float:
    """Height over width of the scenario's workspace."""
    lo, hi = scenario.workspace.min, scenario.workspace.max
    return (hi[1] - lo[1]) / (hi[0] - lo[0])
