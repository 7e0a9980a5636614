"""What each planner plans on: obstacle preprocessing (hulls, inflation, enclosing circles)
and the exact planner's free space."""

from .freespace import FreeSpace, free_space, inflated_obstacle, rings_of
from .obstacles import MITRE_LIMIT, ObstacleRecord, inflate_convex, prepare_obstacle, regular_ngon
from .specks import without_specks

__all__ = ["ObstacleRecord", "prepare_obstacle", "inflate_convex", "regular_ngon", "MITRE_LIMIT",
           "FreeSpace", "free_space", "inflated_obstacle", "rings_of", "without_specks"]
