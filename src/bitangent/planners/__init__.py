"""The planners, by name. Each says what it can do in `capabilities`.

>>> sorted(PLANNERS)
['pst', 'vct', 'visibility']
>>> get_planner("pst").capabilities.exact
False
"""

from __future__ import annotations

from ..errors import PlannerError
from .base import Capabilities, Planner, PlanResult, PreparedMap, Status
from .options import Option
from .tree_planners import PSTPlanner, VCTPlanner
from .visibility import VisibilityPlanner

__all__ = ["PLANNERS", "DEFAULT_PLANNER", "get_planner", "Planner", "PlanResult", "PreparedMap", "Status",
           "Capabilities", "Option", "PSTPlanner", "VCTPlanner", "VisibilityPlanner"]

PLANNERS: dict[str, type[Planner]] = {
    p.name: p for p in (PSTPlanner, VCTPlanner, VisibilityPlanner)
}
DEFAULT_PLANNER = "pst"  # the paper's, when none is named


def get_planner(name: str, **options) -> Planner:
    """A configured planner: `get_planner("pst", tangent_rule="paper_perpendicular")`."""
    try:
        cls = PLANNERS[name]
    except KeyError:
        raise PlannerError(f"unknown planner {name!r}; choose one of "
                           f"{', '.join(sorted(PLANNERS))}") from None
    return cls(**options)
