"""An imported occupancy grid drawn under its polygons, so the conversion can be seen."""

from __future__ import annotations

import numpy as np
from matplotlib.transforms import Affine2D

from .canvas import axes_or_new

__all__ = ["plot_grid"]

SHADES = np.array([1.0, 0.0, 0.62])  # free white, occupied black, unknown grey (as ROS shows)


def plot_grid(grid, ax=None, alpha: float = 0.55):
    """The cells of an `OccupancyMap` where they lie in the world (origin and yaw applied)."""
    ax = axes_or_new(ax)
    rows, cols = grid.cells.shape
    x, y, yaw = grid.origin
    place = (Affine2D().scale(grid.resolution).rotate(yaw).translate(x, y) + ax.transData)
    ax.imshow(SHADES[grid.cells], cmap="gray", vmin=0, vmax=1, extent=(0, cols, 0, rows),
              origin="upper", interpolation="nearest", alpha=alpha, zorder=0,
              transform=place)
    return ax
