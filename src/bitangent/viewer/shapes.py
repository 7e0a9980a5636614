"""What the page draws of a scenario: the obstacles, and each planner's model of them.

PST plans on inflated convex hulls, VCT on grown enclosing circles, the exact planner on the
obstacles themselves grown by the robot's clearance; each is drawn as the planner sees it.
"""

from __future__ import annotations

import numpy as np
import shapely

from ..models import inflated_obstacle, prepare_obstacle
from ..scenario import Scenario

__all__ = ["scene_shapes"]


def _rings(shape) -> list[list[list[float]]]:
    """Every ring (exteriors and holes) of a shapely polygon or multipolygon."""
    out = []
    for part in shapely.get_parts(shape):
        if part.is_empty:
            continue
        for ring in (part.exterior, *part.interiors):
            out.append(np.asarray(ring.coords)[:-1].tolist())
    return out


def scene_shapes(scenario: Scenario) -> dict:
    """{obstacles, pst, vct, exact, box}: the raw polygons (rings), PST's hulls, VCT's circles
    (x, y, r), the exact planner's grown polygons (rings), and the box the centre stays in."""
    clearance = scenario.robot.clearance
    rng = np.random.default_rng(0)  # the enclosing circle is unique; the seed orders the work
    records = [prepare_obstacle(o, clearance, rng) for o in scenario.obstacles]
    return {
        "obstacles": [{"id": o.id, "rings": [list(map(list, o.polygon)),
                                             *[list(map(list, h)) for h in o.holes]]}
                      for o in scenario.obstacles],
        "pst": [list(map(list, r.inflated)) for r in records],
        "vct": [[r.vct_circle.x, r.vct_circle.y, r.vct_circle.r] for r in records],
        "exact": [_rings(inflated_obstacle(o, clearance)) for o in scenario.obstacles],
        "box": list(scenario.workspace.shrunk(clearance)),
    }
