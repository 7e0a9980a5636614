"""What each planner plans on: obstacle preprocessing (hulls, inflation, enclosing circles),
the exact planner's free space, and, after a failure, what in a model cut a point off."""

from .freespace import FreeSpace, free_space, inflated_obstacle, rings_of
from .obstacles import (HULL_MODELS, MITRE_LIMIT, ObstacleRecord, inflate_convex,
                        prepare_obstacle, regular_ngon)
from .separation import (BORDER, Gap, Separation, as_shapes, free_parts, holding, part_of,
                         separation)
from .specks import without_specks

__all__ = ["ObstacleRecord", "prepare_obstacle", "inflate_convex", "regular_ngon", "MITRE_LIMIT",
           "HULL_MODELS",
           "FreeSpace", "free_space", "inflated_obstacle", "rings_of",
           "Separation", "Gap", "BORDER", "as_shapes", "free_parts", "part_of", "holding",
           "separation", "without_specks"]
