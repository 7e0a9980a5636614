"""The paper as printed: the literal choice of every departure that has one (docs/method.md).

`--paper-literal` (plan, simulate, experiment) selects these; an option given explicitly
(`-o`, a config's `planner_options`) still wins. Each entry names the place in the paper.

>>> literal_options("vct")["blocking"], "model" in literal_options("vct")
('paper_line', False)
>>> literal_options("visibility")
{'inflate': False, 'model': 'hull'}
"""

from __future__ import annotations

from ..planners import PLANNERS

__all__ = ["PAPER_LITERAL", "PAPER_LITERAL_POLICY", "literal_options"]

PAPER_LITERAL = {
    "blocking": "paper_line",         # eqs. 1-4: infinite line, the circle decides
    "order": "paper_center",          # eq. 5: nearest by reference point
    "tangent_rule": "paper_printed",  # §II step 4: farthest from the line, unrepaired
    "blocked": "drop",                # silent on a blocked tangent segment: nothing follows
    "closed_set": False,              # Fig. 7: the tree itself, no closed set (errata E1)
    "search": "exhaustive",           # §II.C: the shortest of all root-to-goal paths
    "shortcut": False,                # no string pulling (errata E5)
    "inflate": False,                 # §II: the robot is a point in the static stage
    "model": "hull",                  # the spec's mitre hull, were the robot inflated (§3.3)
}
# §III: the single-instant rule on the straight start-goal line (eqs. 8-15, not D6)
PAPER_LITERAL_POLICY = "paper_straight"


def literal_options(planner: str) -> dict:
    """The literal options a planner takes (each planner only those it has)."""
    specs = PLANNERS[planner].specs()
    return {k: v for k, v in PAPER_LITERAL.items() if k in specs}
