"""Pictures and animations (the `plot` extra). Nothing below this layer imports it.

Every module here imports matplotlib; importing any of them without the extra raises
`MissingExtraError` naming it, because this package's own import checks first.
"""

from ..errors import require

require("matplotlib", "plot", "drawing")

from .animation import animate, draw_run, frames_figure  # noqa: E402
from .outputs import animation_path, picture_path  # noqa: E402
from .grids import plot_grid  # noqa: E402
from .plotting import (PLANNER_COLORS, compare_figure, map_figure, plot_result,  # noqa: E402
                       plot_scenario)

__all__ = ["plot_scenario", "plot_result", "compare_figure", "map_figure", "plot_grid", "draw_run", "animate",
           "frames_figure", "PLANNER_COLORS", "picture_path", "animation_path"]
