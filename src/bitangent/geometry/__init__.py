"""Pure geometry on points and polygons: primitives, hulls, circles, segment tests.

Nothing here knows about scenarios, robots or planners.
"""

from .circle import Circle, min_enclosing_circle
from .frame import local_origin, shifted
from .hull import chan_hull, graham_scan, monotone_chain
from .primitives import REL_EPS, extent_tolerance, path_length
from .segments import EdgeSet

__all__ = ["Circle", "min_enclosing_circle", "chan_hull", "graham_scan", "monotone_chain",
           "EdgeSet", "path_length", "REL_EPS", "extent_tolerance",
           "local_origin", "shifted"]
