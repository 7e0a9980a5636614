"""Occupancy-map benchmark: real floor plans imported, then planned on by every planner.

    pip install -e '.[maps]' rtb-data scipy
    python benchmarks/maps.py                       # both maps, table on stdout
    python benchmarks/maps.py --out results/maps --figure docs/figures/maps_house.png

The maps come from `rtb-data` (PyPI; the data files of Peter Corke's Robotics Toolbox for
Python, MIT licence): `house.mat`, a 397 x 596 floor plan of a house with named places, and
`map1.mat`, a 100 x 100 grid of walls. Each is written as a ROS map_server map (a PGM and its
YAML, in a temporary folder) and read back with `bitangent.load_map`, so the benchmark goes
through the path a user's map takes. The files give no cell size: we take 5 cm for the house
(a common ROS map resolution) and 10 cm for map1.

For each map and setting (`SETTINGS`: simplification tolerance, 0 = the exact cell outlines,
then 1 and 2 cells; and the same cut into 1 m tiles, `load_map(tile=)`) it reports the import time, polygons and vertices before and after simplification, the error
bound (checked) and the largest vertex error (measured); then, for each pair of places, every
planner's status, planning time and length, and checks each path with the collision oracle
against the scenario's polygons *and* against the raw grid (no blocked cell closer to the
path than the robot's radius).
"""

from __future__ import annotations

import argparse
import csv
import itertools
import os
import sys
import tempfile
import time

import numpy as np

import bitangent
from bitangent.errors import require
from bitangent.testing import assert_collision_free, grid_violations

RADIUS = 0.15  # metres: a small indoor robot
# (simplify, in cells; tile, in metres): the exact outlines, simplified by 1 and 2 cells,
# then cut into 1 m tiles so that PST and VCT (hulls, circles) see walls, not buildings
SETTINGS = ((0, 0.0), (1, 0.0), (2, 0.0), (1, 1.0))


def rtb_maps() -> dict:
    """name -> (blocked cells with row 0 at the *bottom*, as RTB indexes them, metres per
    cell, places as (column, row) cells)."""
    io = require("scipy.io", "study", "reading the toolbox's .mat files")
    try:
        import rtbdata
    except ImportError:
        sys.exit("benchmarks/maps.py needs the floor plans: pip install rtb-data")
    folder = os.path.join(os.path.dirname(rtbdata.__file__), "data")
    house = io.loadmat(os.path.join(folder, "house.mat"), squeeze_me=True)
    places = {str(k): tuple(int(v) for v in house["places"][k].item())
              for k in house["places"].dtype.names}
    map1 = io.loadmat(os.path.join(folder, "map1.mat"), squeeze_me=True)["map"]
    return {"house": (house["floorplan"] == 1, 0.05, places),
            "map1": (map1 == 1, 0.1, {"a": (15, 50), "b": (90, 50), "c": (20, 80)})}


def write_ros_map(folder: str, blocked: np.ndarray, resolution: float) -> str:
    """The grid as map_server writes it: row 0 of the image is the top of the map."""
    image = require("PIL.Image", "maps", "writing the map image")
    pixels = np.where(blocked[::-1], 0, 254).astype(np.uint8)
    image.fromarray(pixels).save(os.path.join(folder, "map.pgm"))
    path = os.path.join(folder, "map.yaml")
    with open(path, "w") as f:
        f.write(f"image: map.pgm\nresolution: {resolution}\norigin: [0.0, 0.0, 0.0]\n"
                f"negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return path


def world(cell, resolution: float):
    return ((cell[0] + 0.5) * resolution, (cell[1] + 0.5) * resolution)


def bench_map(name, blocked, resolution, places, settings, pairs):
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        yaml_path = write_ros_map(folder, blocked, resolution)
        for cells, tile in settings:
            t0 = time.perf_counter()
            grid = bitangent.load_map(yaml_path, simplify=cells * resolution, tile=tile)
            seconds = time.perf_counter() - t0
            st = grid.stats
            head = {"map": name, "simplify_cells": cells, "tile_m": tile,
                    "import_s": round(seconds, 3),
                    "exact_polygons": st["exact_polygons"],
                    "exact_vertices": st["exact_vertices"], "polygons": st["polygons"],
                    "vertices": st["vertices"], "error_bound_m": st["max_error"],
                    "vertex_error_m": round(st["max_vertex_error"], 6)}
            print(" ".join(f"{k}={v}" for k, v in head.items()), flush=True)
            for a, b in pairs:
                s = grid.scenario(world(places[a], resolution), world(places[b], resolution),
                                  radius=RADIUS, name=f"{name} {a}->{b}")
                for planner in sorted(bitangent.PLANNERS):
                    rows.append({**head, **plan_row(s, planner, grid, resolution), "from": a,
                                 "to": b})
                    print("   ", {k: rows[-1][k] for k in ("from", "to", "planner", "status",
                                                            "plan_s", "length", "checked")},
                          flush=True)
    return rows


def plan_row(scenario, planner, grid, resolution) -> dict:
    t0 = time.perf_counter()
    r = bitangent.plan(scenario, planner)
    seconds = time.perf_counter() - t0
    checked = ""
    if r.path:
        assert_collision_free(r.path, scenario)
        problems = grid_violations(r.path, grid.blocked, resolution, grid.origin, RADIUS)
        assert not problems, problems
        checked = "oracle+grid"
    return {"planner": planner, "status": r.status.value, "plan_s": round(seconds, 3),
            "length": round(r.length, 4) if r.path else "", "checked": checked}


def figure(path: str) -> None:
    """docs/maps.md's picture: the house as a grid (before), and its polygons over the grid
    with the exact planner's path (after)."""
    viz = require("bitangent.viz", "plot", "drawing")
    from bitangent.viz.canvas import new_figure
    from bitangent.viz.plotting import tint_obstacles

    blocked, resolution, places = rtb_maps()["house"]
    with tempfile.TemporaryDirectory() as folder:
        grid = bitangent.load_map(write_ros_map(folder, blocked, resolution))
    s = grid.scenario(world(places["br3"], resolution), world(places["garage"], resolution),
                      radius=RADIUS, name="rtb-data house.mat")
    result = bitangent.plan(s, "visibility")
    before, after = new_figure(figsize=(15, 5.6)).subplots(1, 2)
    viz.plot_grid(grid, ax=before, alpha=1.0)
    before.set_title(f"before: {grid.cells.shape[1]} x {grid.cells.shape[0]} cells, "
                     f"{resolution * 100:g} cm", fontsize=10)
    viz.plot_scenario(s, ax=after, hulls=False, circles=False, inflated=False, labels=False)
    viz.plot_grid(grid, ax=after)
    tint_obstacles(after)
    viz.plot_result(result, ax=after)
    st = grid.stats
    after.set_title(f"after: {st['polygons']} polygons, {st['vertices']} vertices (within "
                    f"{st['max_error'] * 100:.2g} cm); exact path {result.length:.2f} m",
                    fontsize=10)
    for ax in (before, after):
        ax.set_xlim(s.workspace.min[0], s.workspace.max[0])
        ax.set_ylim(s.workspace.min[1], s.workspace.max[1])
        ax.set_aspect("equal")
    after.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    before.figure.tight_layout()
    before.figure.savefig(path, dpi=90)
    print(f"picture: {path}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="folder for maps.csv")
    ap.add_argument("--figure", help="also draw the house with a path (PNG)")
    args = ap.parse_args()
    maps = rtb_maps()
    rows = []
    house_pairs = [("br3", "garage"), ("kitchen", "study"), ("br1", "driveway")]
    for name, (blocked, resolution, places) in maps.items():
        pairs = house_pairs if name == "house" else list(itertools.combinations(places, 2))
        rows += bench_map(name, blocked, resolution, places, SETTINGS, pairs)
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "maps.csv"), "w", newline="") as f:
            out = csv.DictWriter(f, fieldnames=list(rows[0]))
            out.writeheader()
            out.writerows(rows)
    if args.figure:
        figure(args.figure)
    return 0


if __name__ == "__main__":
    from bitangent.errors import MissingExtraError
    try:
        sys.exit(main())
    except MissingExtraError as e:  # one line, as the CLI says it
        print(f"maps.py: error: {e}", file=sys.stderr)
        sys.exit(2)
