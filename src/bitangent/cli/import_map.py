"""`bitangent import-map`: a ROS map_server map (YAML + image) to a scenario file.

    bitangent import-map map.yaml --start 1 2 --goal 8 3 --robot-radius 0.2 --out s.json
    bitangent plan s.json --export path.mcap
"""

from __future__ import annotations

import json
import os

from ..errors import OutputError
from ..maps import load_map

__all__ = ["add_import_map", "cmd_import_map"]


def add_import_map(command, number) -> None:
    """The subcommand, on the parser factory `command` and the number type `number`."""
    p = command("import-map", "turn a ROS map_server map (YAML + PGM/PNG) into a scenario",
                cmd_import_map)
    p.add_argument("map", help="the map's YAML file (keys image, resolution, origin, ...)")
    p.add_argument("--start", nargs=2, type=number(-1e12), required=True, metavar=("X", "Y"),
                   help="the robot's start, in the map's world coordinates (metres)")
    p.add_argument("--goal", nargs=2, type=number(-1e12), required=True, metavar=("X", "Y"))
    p.add_argument("--robot-radius", type=number(0), default=0.0, metavar="R")
    p.add_argument("--simplify", type=number(0), metavar="TOL",
                   help="simplify the outlines within TOL metres, each still holding all "
                        "its cells (default: one cell; 0 keeps the exact cell outlines)")
    p.add_argument("--min-area", type=number(0), default=0.0, metavar="A",
                   help="fill holes and drop obstacles smaller than A square metres "
                        "(default 0: keep everything)")
    p.add_argument("--tile", type=number(0), default=0.0, metavar="SIZE",
                   help="cut the obstacles along a grid of SIZE metres, so that PST and VCT "
                        "(which plan round convex hulls) see walls, not a building that "
                        "fills its rooms (default 0: off)")
    p.add_argument("--unknown", choices=("occupied", "free"), default="occupied",
                   help="what unknown cells are (default: occupied, obstacles)")
    p.add_argument("--out", required=True, metavar="JSON", help="the scenario file to write")
    p.add_argument("--plot", metavar="PNG", help="draw the grid under the imported polygons")
    p.add_argument("--json", action="store_true", help="print the import's figures as JSON")


def cmd_import_map(args) -> int:
    out = _scenario_path(args.out)
    viz = None
    if args.plot:
        from .. import viz  # the plot extra, checked before any work

        viz.picture_path(args.plot, "--plot")
    grid = load_map(args.map, unknown=args.unknown, simplify=args.simplify,
                    min_area=args.min_area, tile=args.tile)
    scenario = grid.scenario(tuple(args.start), tuple(args.goal), radius=args.robot_radius)
    with open(out, "w", encoding="utf-8") as f:
        json.dump(scenario.to_dict(), f)
    stats = {**grid.stats, "out": out}
    if viz:
        viz.map_figure(grid, scenario, args.plot)
        stats["picture"] = args.plot
    if args.json:
        print(json.dumps(stats))
    else:
        print(_summary(grid.stats, out))
        if viz:
            print(f"picture: {args.plot}")
    return 0


def _scenario_path(path: str) -> str:
    if not path.lower().endswith(".json"):
        raise OutputError(f"--out {path}: write the scenario as a .json file")
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path) or not os.path.isdir(folder):
        raise OutputError(f"--out {path}: " + ("is a folder; give a file name"
                          if os.path.isdir(path) else f"the folder {folder} does not exist"))
    return path


def _summary(stats: dict, out: str) -> str:
    return (f"{stats['cells']} cells ({stats['occupied']} occupied, {stats['unknown']} "
            f"unknown) -> {stats['exact_polygons']} polygons, {stats['exact_vertices']} "
            f"vertices; simplified within {stats['max_error']:.4g} m: {stats['polygons']} "
            f"polygons, {stats['vertices']} vertices"
            + (f", {stats['dropped']} small ones dropped" if stats["dropped"] else "")
            + f" ({stats['seconds']:.2f} s)\nscenario: {out}")
