"""Occupancy grids in: ROS `map_server` maps (YAML + PGM/PNG) or arrays, as polygons.

`from_occupancy` turns a grid into an `OccupancyMap` (its obstacles, workspace and what the
import did); `load_map` reads a map_server YAML file; `OccupancyMap.scenario(start, goal)`
makes the scenario to plan on. Reading an image file needs the `maps` extra (Pillow).
"""

from .cells import FREE, MAX_CELLS, MODES, OCCUPIED, UNKNOWN, blocked, classify
from .occupancy import OccupancyMap, from_occupancy
from .rosyaml import load_map, read_map_yaml

__all__ = ["from_occupancy", "load_map", "read_map_yaml", "OccupancyMap", "classify",
           "blocked", "FREE", "OCCUPIED", "UNKNOWN", "MODES", "MAX_CELLS"]
