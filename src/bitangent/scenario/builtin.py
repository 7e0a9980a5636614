"""The scenarios shipped with the package, by name."""

from __future__ import annotations

from importlib import resources

from .files import loads
from .model import Scenario

__all__ = ["BUILTIN", "builtin_scenario"]

BUILTIN = ("demo", "crossing")


def builtin_scenario(name: str = "demo") -> Scenario:
    """A scenario shipped with the package: 'demo' (static) or 'crossing' (people)."""
    text = resources.files("bitangent").joinpath("data", f"{name}.json").read_text("utf-8")
    return loads(text, source=f"<builtin {name}>")
