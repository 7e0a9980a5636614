"""`bitangent import-map`: a ROS map_server map (YAML + image) to a scenario file.

    bitangent import-map map.yaml --start 1 2 --goal 8 3 --robot-radius 0.2 --out s.json
    bitangent plan s.json --export path.mcap
"""

from __future__ import annotations

import json
import os
import sys

from ..errors import OutputError
from ..maps import load_map

__all__ = ["add_import_map", "cmd_import_map"]

ROBOT_SPEED, ROBOT_DT = 1.0, 0.1  # m/s and s: an indoor robot's, not Robot's 1 a step


def add_import_map(command, number) -> None:
    """The subcommand, on the parser factory `command` and the number type `number`."""
    p = command("import-map", "turn a ROS map_server map (YAML + PGM/PNG) into a scenario",
                cmd_import_map)
    p.add_argument("map", help="the map's YAML file (keys image, resolution, origin, ...)")
    p.add_argument("--start", nargs=2, type=number(-1e12), required=True, metavar=("X", "Y"),
                   help="the robot's start, in the map's world coordinates (metres)")
    p.add_argument("--goal", nargs=2, type=number(-1e12), required=True, metavar=("X", "Y"))
    p.add_argument("--robot-radius", type=number(0), default=0.0, metavar="R",
                   help="the robot's radius, metres (default 0: a point robot, whose paths "
                        "graze the walls; a warning says so)")
    p.add_argument("--robot-speed", type=number(1e-9), default=ROBOT_SPEED, metavar="V",
                   help=f"the robot's top speed, m/s (default {ROBOT_SPEED:g}), with a step "
                        f"of {ROBOT_DT:g} s")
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
    scenario = grid.scenario(tuple(args.start), tuple(args.goal), radius=args.robot_radius,
                             speed=args.robot_speed * ROBOT_DT, dt=ROBOT_DT)
    for warning in _robot_warnings(scenario):
        print(f"bitangent: warning: {warning}", file=sys.stderr)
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


def _robot_warnings(scenario) -> list[str]:
    """What `plan` would trip over: a point robot, a start or goal off the map or where the
    robot's disc meets an obstacle (an unknown cell's too, by default)."""
    from shapely import Point, Polygon, STRtree

    robot = scenario.robot
    out = [] if robot.radius else ["no --robot-radius: the scenario's robot is a point, and "
                                   "its paths graze the walls; give its radius in metres"]
    lo, hi = scenario.workspace.min, scenario.workspace.max
    shapes = [Polygon(o.polygon, o.holes) for o in scenario.obstacles]
    tree = STRtree(shapes)
    for which, (x, y) in (("start", robot.start), ("goal", robot.goal)):
        if not (lo[0] <= x <= hi[0] and lo[1] <= y <= hi[1]):
            out.append(f"the {which} ({x:g}, {y:g}) lies outside the map, which spans "
                       f"({lo[0]:g}, {lo[1]:g}) to ({hi[0]:g}, {hi[1]:g})")
            continue
        disc = Point(x, y).buffer(robot.radius) if robot.radius else Point(x, y)
        hit = [scenario.obstacles[i].id for i in tree.query(disc, "intersects")]
        if hit:
            out.append(f"the robot's disc at the {which} ({x:g}, {y:g}) meets obstacle "
                       f"{hit[0]!r}: plan finds no path from a blocked cell (is it unknown? "
                       f"--unknown free)")
    return out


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
