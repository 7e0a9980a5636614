"""The run: plan, time among people, verify. The one path that `simulate`, the CLI and the
study share."""

from .people import movers_of, predicted_motion
from .simulation import SimulationResult, execute, simulate
from .verify import StaticClearance, static_clearance

__all__ = ["SimulationResult", "simulate", "execute", "movers_of", "predicted_motion",
           "StaticClearance", "static_clearance"]
