"""The run: plan, time among people, verify. The one path that `simulate`, the CLI and the
study share."""

from .literal import PAPER_LITERAL, PAPER_LITERAL_POLICY, literal_options
from .people import FOOTPRINTS, movers_of, predicted_motion
from .online import ONLINE_PLANNER, REPLAN
from .simulation import (POLICIES, POLICY_HELP, SimulationResult, execute, execute_online,
                         simulate)
from .verify import StaticClearance, static_clearance

__all__ = ["POLICIES", "POLICY_HELP", "REPLAN", "ONLINE_PLANNER", "SimulationResult",
           "simulate", "execute", "execute_online", "movers_of", "predicted_motion",
           "StaticClearance", "static_clearance", "PAPER_LITERAL", "PAPER_LITERAL_POLICY",
           "literal_options", "FOOTPRINTS"]
