"""The scenario: workspace, robot, static and moving obstacles; reading and writing files.

Values check themselves on creation; `load`/`loads` read JSON or YAML (safe loader only).
"""

from .builtin import BUILTIN, builtin_scenario
from .files import MAX_FILE_BYTES, load, loads
from .model import MAX_VERTICES, Box, Obstacle, Robot, Scenario, Workspace
from .moving import MovingObstacle
from .translate import translated

__all__ = ["Scenario", "Workspace", "Robot", "Obstacle", "MovingObstacle", "Box", "load",
           "loads", "builtin_scenario", "BUILTIN", "MAX_VERTICES", "MAX_FILE_BYTES", "translated"]
