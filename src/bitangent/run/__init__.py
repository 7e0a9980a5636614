"""The run: plan, time among people, verify. The one path that `simulate`, the CLI and the
study share."""

from .literal import PAPER_LITERAL, PAPER_LITERAL_POLICY, literal_options
from .people import movers_of
from .simulation import SimulationResult, execute, simulate
from .verify import StaticClearance, static_clearance

__all__ = ["SimulationResult", "simulate", "execute", "movers_of", "StaticClearance",
           "static_clearance", "PAPER_LITERAL", "PAPER_LITERAL_POLICY", "literal_options"]
