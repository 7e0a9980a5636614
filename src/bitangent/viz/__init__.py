"""Pictures and animations (the `plot` extra). Nothing below this layer imports it."""

from .animation import animate, draw_run, frames_figure
from .plotting import PLANNER_COLORS, compare_figure, plot_result, plot_scenario

__all__ = ["plot_scenario", "plot_result", "compare_figure", "draw_run", "animate",
           "frames_figure", "PLANNER_COLORS"]
