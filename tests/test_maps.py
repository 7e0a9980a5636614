"""Occupancy grids in: ROS map_server maps drawn by the tests, read back as polygons in world
coordinates that hold every blocked cell, within the simplification bound; planned on by
every planner, each path judged by the oracle and against the raw cells."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from PIL import Image
from shapely.geometry import Polygon

import bitangent
from bitangent.errors import ScenarioError
from bitangent.maps import OCCUPIED, UNKNOWN, classify, from_occupancy, load_map
from bitangent.testing import assert_collision_free, cell_squares, grid_violations

FREE_PX, OCCUPIED_PX, UNKNOWN_PX = 254, 0, 205  # as map_saver writes them


def write_map(folder, pixels, resolution=0.1, origin=(0.0, 0.0, 0.0), image="map.pgm",
              **keys) -> str:
    """A map_server map: the image (PGM or PNG, by its name) and its YAML; returns the YAML."""
    Image.fromarray(np.asarray(pixels, np.uint8)).save(folder / image)
    lines = [f"image: {image}", f"resolution: {resolution}", f"origin: {list(origin)}",
             *(f"{k}: {v}" for k, v in keys.items())]
    (folder / "map.yaml").write_text("\n".join(lines) + "\n")
    return str(folder / "map.yaml")


def rooms(rows=40, cols=60) -> np.ndarray:
    """Two rooms joined by a door, walls two cells thick, and a few specks; row 0 on top."""
    px = np.full((rows, cols), FREE_PX, np.uint8)
    px[:2], px[-2:], px[:, :2], px[:, -2:] = OCCUPIED_PX, OCCUPIED_PX, OCCUPIED_PX, OCCUPIED_PX
    px[:, 29:31] = OCCUPIED_PX
    px[15:25, 29:31] = FREE_PX            # the door
    rng = np.random.default_rng(13)
    for r, c in rng.integers((4, 4), (rows - 4, 26), size=(6, 2)):
        px[r:r + 2, c:c + 3] = OCCUPIED_PX
    return px


def blocked_union(blocked, resolution, origin):
    return shapely.union_all(cell_squares(blocked, resolution, origin))


# -- world coordinates ---------------------------------------------------------------------

def test_one_cell_lands_where_ros_puts_it():
    """Row 0 is the top; the origin is the bottom-left corner; yaw turns about it."""
    px = np.full((3, 4), FREE_PX, np.uint8)
    px[0, 3] = OCCUPIED_PX  # top-right cell: x in [3, 4], y in [2, 3] cells
    m = from_occupancy(px, resolution=0.5, origin=(10, -2, math.pi / 2), simplify=0)
    got = Polygon(m.obstacles[0].polygon)
    # turned a quarter about (10, -2): (x, y) -> (10 - y, -2 + x), in metres
    want = Polygon([(10 - 1.0, -2 + 1.5), (10 - 1.0, -2 + 2.0), (10 - 1.5, -2 + 2.0),
                    (10 - 1.5, -2 + 1.5)])
    assert got.symmetric_difference(want).area < 1e-12
    assert m.workspace.min == pytest.approx((8.5, -2)) and m.workspace.max == pytest.approx((10, 0))


def test_turned_map_blocks_the_box_it_does_not_cover():
    px = np.full((10, 10), FREE_PX, np.uint8)
    m = from_occupancy(px, 1.0, (0, 0, math.pi / 6), simplify=0)
    corners = Polygon(m.cell_corners())
    assert m.obstacles and all(Polygon(o.polygon).intersection(corners).area < 1e-9
                               for o in m.obstacles)
    free = from_occupancy(px, 1.0, (0, 0, math.pi / 6), simplify=0, unknown="free")
    assert free.obstacles == ()


def test_yaml_and_array_agree(tmp_path):
    px = rooms()
    path = write_map(tmp_path, px, 0.05, (-1.5, 2.0, 0.0))
    from_file = load_map(path)
    from_array = from_occupancy(px, 0.05, (-1.5, 2.0, 0.0))
    assert from_file.obstacles == from_array.obstacles
    assert from_file.workspace == bitangent.Workspace((-1.5, 2.0), (-1.5 + 3.0, 2.0 + 2.0))


# -- every blocked cell inside, within the bound -------------------------------------------

@pytest.mark.parametrize("simplify", [0, 0.05, 0.1, 0.3])
def test_polygons_hold_every_cell_and_stay_within_the_tolerance(simplify):
    rng = np.random.default_rng(7)
    px = np.where(rng.random((30, 40)) < 0.25, OCCUPIED_PX, FREE_PX).astype(np.uint8)
    origin = (3.0, -4.0, 0.0)
    m = from_occupancy(px, 0.1, origin, simplify=simplify)
    cells = blocked_union(m.blocked, 0.1, origin)
    obstacles = shapely.union_all([Polygon(o.polygon, o.holes) for o in m.obstacles])
    assert obstacles.buffer(1e-9).covers(cells)          # containment
    assert cells.buffer(simplify + 1e-9).covers(obstacles)  # Hausdorff <= tol
    if simplify == 0:
        assert obstacles.symmetric_difference(cells).area < 1e-9
    assert m.stats["max_error"] <= simplify


def test_simplification_removes_vertices():
    px = np.full((60, 60), FREE_PX, np.uint8)
    for r in range(5, 55):  # a staircase: a diagonal wall drawn in cells
        px[r, r - 3:r + 3] = OCCUPIED_PX
    exact, simple = (from_occupancy(px, 0.05, simplify=s) for s in (0, 0.1))
    assert simple.stats["vertices"] < exact.stats["vertices"] / 5


def test_min_area_drops_specks_and_fills_small_holes():
    px = np.full((20, 20), FREE_PX, np.uint8)
    px[2, 2] = OCCUPIED_PX                       # a speck, 0.01 m^2
    px[8:16, 8:16] = OCCUPIED_PX
    px[11, 11] = FREE_PX                         # a pinhole
    m = from_occupancy(px, 0.1, simplify=0, min_area=0.02)
    assert len(m.obstacles) == 1 and m.obstacles[0].holes == () and m.stats["dropped"] == 1
    assert len(from_occupancy(px, 0.1, simplify=0).obstacles) == 2


# -- what a pixel is -----------------------------------------------------------------------

def test_unknown_cells_are_obstacles_unless_told_otherwise():
    px = np.full((10, 10), FREE_PX, np.uint8)
    px[3:6, 3:6] = UNKNOWN_PX
    assert classify(px)[4, 4] == UNKNOWN
    assert len(from_occupancy(px, 1.0).obstacles) == 1
    assert from_occupancy(px, 1.0, unknown="free").obstacles == ()


def test_modes_and_negate():
    row = np.array([[0, 100, 255, 50]], np.uint8)
    assert classify(row, "raw").tolist() == [[0, 1, 2, 2]]
    assert classify(np.array([[0, 254]], np.uint8), negate=True).tolist() == [[0, 1]]
    rgba = np.zeros((1, 2, 4), np.uint8)
    rgba[..., 3] = [255, 0]  # black and opaque; black and transparent
    assert classify(rgba, "scale").tolist() == [[OCCUPIED, UNKNOWN]]


def test_numpy_grids_as_a_robot_programmer_has_them():
    # a ROS OccupancyGrid's data is int8 with -1 unknown: unknown, not free (it was free)
    grid = np.array([[-1, 0, 100, 50]], np.int8)
    assert classify(grid, "raw").tolist() == [[UNKNOWN, 0, OCCUPIED, UNKNOWN]]
    # a boolean grid is the occupancy itself, in any mode
    mask = np.array([[True, False]])
    assert classify(mask).tolist() == classify(mask, "raw").tolist() == [[OCCUPIED, 0]]
    # a 0/1 grid or a 0..1 float image read as 0..255 pixels was all occupied: refused
    for pixels in (np.array([[0, 1]], np.uint8), np.array([[0.0, 0.5, 1.0]])):
        with pytest.raises(ScenarioError, match="every pixel lies within 0..1.*as bool"):
            classify(pixels)
    assert classify(np.zeros((2, 2), np.uint8)).tolist() == [[OCCUPIED] * 2] * 2  # all black


# -- planning on an imported map -----------------------------------------------------------

def yard(rows=30, cols=50) -> np.ndarray:
    """An open yard with a few blocks and an unknown patch; no wall round it."""
    px = np.full((rows, cols), FREE_PX, np.uint8)
    px[8:22, 12:16] = OCCUPIED_PX
    px[0:12, 30:34] = OCCUPIED_PX
    px[24:27, 30:36] = UNKNOWN_PX
    return px


@pytest.mark.parametrize("planner", sorted(bitangent.PLANNERS))
def test_every_planner_plans_on_an_imported_map(tmp_path, planner):
    origin = (-2.0, 7.0, 0.0)
    m = load_map(write_map(tmp_path, yard(), 0.1, origin, image="map.png"))
    lo = np.array(m.workspace.min)
    s = m.scenario(tuple(lo + (0.2, 2.8)), tuple(lo + (4.5, 2.6)), radius=0.12)
    r = bitangent.plan(s, planner)
    assert r.ok, r
    assert_collision_free(r.path, s)
    assert grid_violations(r.path, m.blocked, 0.1, origin, radius=0.12) == []


def test_the_exact_planner_goes_through_the_door(tmp_path):
    """Walls that enclose the rooms are one obstacle with holes: the exact planner plans
    inside (PST and VCT plan round hulls, which fill the rooms)."""
    m = load_map(write_map(tmp_path, rooms(), 0.1, (5.0, 5.0, 0.0)))
    s = m.scenario((5.6, 8.4), (10.4, 5.6), radius=0.15)
    r = bitangent.plan(s, "visibility")
    assert r.ok, r
    assert_collision_free(r.path, s)
    assert grid_violations(r.path, m.blocked, 0.1, (5.0, 5.0, 0.0), radius=0.15) == []
    assert bitangent.plan(s, "pst").status is bitangent.Status.INVALID_START


def test_a_tile_too_fine_for_the_map_is_refused_naming_one_that_fits(tmp_path):
    # 0.0001 m tiles on this 6 m map: billions of boxes (a MemoryError of 37 GiB before)
    write_map(tmp_path, rooms(), 0.1, (5.0, 5.0, 0.0))
    with pytest.raises(ScenarioError, match=r"tile: a tile of 0.0001 m cuts the map into "
                                            r"about \d+ tiles, more than 200000; give a tile "
                                            r"of at least 0.01\d* m"):
        load_map(tmp_path / "map.yaml", tile=0.0001)
    assert load_map(tmp_path / "map.yaml", tile=0.02).obstacles  # the size it names works


def test_tiles_cover_the_same_cells_and_let_pst_into_the_rooms(tmp_path):
    whole = load_map(write_map(tmp_path, rooms(), 0.1, (5.0, 5.0, 0.0)))
    tiled = load_map(tmp_path / "map.yaml", tile=0.5)
    union = shapely.union_all([Polygon(o.polygon, o.holes) for o in whole.obstacles])
    pieces = [Polygon(o.polygon, o.holes) for o in tiled.obstacles]
    assert len(pieces) > 4 * len(whole.obstacles)
    assert max(max(p.bounds[2] - p.bounds[0], p.bounds[3] - p.bounds[1]) for p in pieces) <= 0.5 + 1e-9
    assert shapely.union_all(pieces).symmetric_difference(union).area < 1e-9
    s = tiled.scenario((5.6, 8.4), (10.4, 5.6), radius=0.15)
    r = bitangent.plan(s, "pst")
    assert r.ok, r
    assert_collision_free(r.path, s)
    assert grid_violations(r.path, tiled.blocked, 0.1, (5.0, 5.0, 0.0), radius=0.15) == []


def test_the_grid_check_can_fail():
    blocked = np.zeros((5, 5), bool)
    blocked[2, 2] = True
    assert grid_violations([(0.5, 0.5), (4.5, 4.5)], blocked, 1.0)
    assert grid_violations([(0.5, 1.5), (4.5, 1.5)], blocked, 1.0, radius=0.6)
    assert not grid_violations([(0.5, 1.5), (4.5, 1.5)], blocked, 1.0, radius=0.4)
    assert grid_violations([(-0.5, -2.5), (-4.5, -2.5)], blocked, 1.0, (0, 0, math.pi))  # turned
