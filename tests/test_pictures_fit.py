"""Pictures that fit the map: the workspace's shape, the legend outside the map, the chosen
planner's model only, the robot's disc at both ends, the status in the title; an imported
grid drawn under its polygons."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.image import AxesImage
from matplotlib.patches import Circle
from shapely.geometry import box

import bitangent
from bitangent.maps import from_occupancy
from bitangent.viz.plotting import compare_axes, map_axes

WIDE = bitangent.Scenario.from_shapely([box(8, 2, 10, 4), box(20, 1, 21, 2.5)], (1, 3), (29, 3),
                                       workspace=(0, 0, 30, 6), radius=0.4)


def drawn_box(ax):
    """The axes' size on the page, in inches."""
    ax.figure.canvas.draw()
    bbox = ax.get_window_extent()
    return bbox.width / ax.figure.dpi, bbox.height / ax.figure.dpi


def model_circles(ax) -> list:
    """VCT's circles (dashed, orange), not the robot's discs."""
    return [p for p in ax.patches if isinstance(p, Circle) and p.get_linestyle() in ("--", "dashed")]


@pytest.mark.parametrize("planner", sorted(bitangent.PLANNERS))
def test_one_planner_shows_its_own_model_and_status(planner):
    ax = compare_axes(WIDE, [bitangent.plan(WIDE, planner)])
    assert bool(model_circles(ax)) == (planner == "vct")
    dashed = [p for p in ax.patches if not isinstance(p, Circle) and p.get_linestyle() in ("--", "dashed")]
    assert bool(dashed) == (planner == "pst")  # PST's inflated hulls
    discs = [p for p in ax.patches if isinstance(p, Circle) and p.get_linestyle() in ("-", "solid")]
    assert {tuple(d.center) for d in discs} >= {(1.0, 3.0), (29.0, 3.0)}
    assert all(d.radius == 0.4 for d in discs)
    assert f"{planner} solved" in ax.get_title()


def test_a_wide_map_gets_a_wide_picture_and_the_legend_outside():
    ax = compare_axes(WIDE, [bitangent.plan(WIDE, "visibility")])
    width, height = drawn_box(ax)
    assert width / height == pytest.approx(30 / 6.4, rel=0.15)  # the aspect, margins aside
    page_width, page_height = ax.figure.get_size_inches()
    assert width * height > 0.4 * page_width * page_height  # no square canvas, mostly blank
    legend = ax.get_legend().get_window_extent()
    assert legend.x0 >= ax.get_window_extent().x1


def test_several_planners_show_every_model():
    ax = compare_axes(WIDE, [bitangent.plan(WIDE, p) for p in ("pst", "vct")])
    assert model_circles(ax)


def test_an_imported_grid_is_drawn_under_its_polygons():
    px = np.full((20, 40), 254, np.uint8)
    px[5:15, 10:14] = 0
    grid = from_occupancy(px, 0.25, (2.0, 1.0, 0.0))
    s = grid.scenario((2.5, 3.5), (11.5, 3.5), radius=0.2)
    ax = map_axes(grid, s, [bitangent.plan(s, "visibility")])
    images = [a for a in ax.get_children() if isinstance(a, AxesImage)]
    assert len(images) == 1
    image = images[0]
    assert image.get_zorder() < min(p.get_zorder() for p in ax.patches[1:])
    corners = image.get_transform().transform([(0, 0), (40, 20)])
    want = ax.transData.transform([(2.0, 1.0), (12.0, 6.0)])
    assert np.allclose(corners, want)
