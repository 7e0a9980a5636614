"""What tests and benchmarks share: seeded scene generators and an independent collision check.

Like `shapely.testing`, this is for checking bitangent, not for planning with it:

* `path_violations` / `assert_collision_free`: the collision oracle. It measures a path
  against the *raw* obstacle polygons (holes included) and the workspace box with shapely,
  within a tolerance relative to the box's diagonal;
* `polyline_length`, `brute_force_length`: lengths measured without bitangent's planners;
* `make_scenario`, `rect`, `random_star`, `random_disjoint_scene`, `random_mixed_scene`: the
  tests' scene builders; `benchmark_scene`: the static benchmarks' seeded workspaces;
* `grid_violations`: a path against the raw cells of an occupancy grid (ROS's layout);
* `moved`, `mirrored`, `resolution`: a scene at another scale and place, built so that the
  comparison with the original is exact.

The rule that keeps the oracle honest: this package shares no code with what it judges. It
imports only the standard library, numpy, shapely, and from bitangent only `bitangent.scenario`
and `bitangent.errors` (the values it reads); never `bitangent.geometry`, `models`, `planners`,
`motion` or `run`. A bug in the planners' geometry cannot then hide itself here.
`tests/test_testing.py` and an import-linter contract guard the rule. Anything beyond
bitangent's core dependencies (networkx) comes through `bitangent.errors.require`, inside the
function that needs it.

>>> s = make_scenario([rect(4, -1, 6, 1)], start=(0, 0), goal=(10, 0))
>>> path_violations([(0, 0), (10, 0)], (-20, -20, 30, 20), [rect(4, -1, 6, 1)])
['path enters obstacle 0']
>>> assert_collision_free([(0, 0), (4, 1), (6, 1), (10, 0)], s)  # touching is allowed
"""

from .collision import (RELATIVE_TOL, assert_collision_free, obstacle_core, obstacle_polygons,
                        path_violations, polyline_length, raw_union)
from .grid import cell_squares, grid_violations
from .scenes import (benchmark_scene, make_scenario, random_disjoint_scene, random_mixed_scene,
                     random_star, rect)
from .shortest import brute_force_length, point_free_space
from .transforms import mirrored, moved, resolution

__all__ = [
    "path_violations", "assert_collision_free", "obstacle_core", "obstacle_polygons",
    "raw_union", "polyline_length", "RELATIVE_TOL",
    "rect", "make_scenario", "random_star", "random_disjoint_scene", "random_mixed_scene",
    "benchmark_scene",
    "brute_force_length", "point_free_space",
    "moved", "mirrored", "resolution",
    "grid_violations", "cell_squares",
]
