"""A planner's options as data: each with a type, what it allows, a default and a line of help.

The same `Option` refuses a value given in code (`get_planner("pst", max_nodes=-5)`) and one
typed on the command line (`-o max_nodes=-5`, read by `Option.read` first), with the same
words: the planner, the option, the value and what is allowed.

>>> nodes = Option("max_nodes", int, 50_000, "node budget", low=1, high=10**9)
>>> nodes.check(nodes.read("500"), "pst")
500
>>> nodes.check(nodes.read("2.5"), "pst")
Traceback (most recent call last):
...
bitangent.errors.PlannerError: planner 'pst': option max_nodes=2.5 is not allowed: expected an integer from 1 to 1000000000
>>> Option("shortcut", bool, True, "string pulling").read("Off")
False
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from numbers import Integral, Real

from ..errors import PlannerError
from ..models import HULL_MODELS

__all__ = ["Option", "INFLATE", "HULL_MODEL", "TRUE_WORDS", "FALSE_WORDS"]

TRUE_WORDS = ("true", "1", "yes", "on")     # a boolean on the command line, any case
FALSE_WORDS = ("false", "0", "no", "off")
_NONE_WORDS = ("none", "null")
_INTEGER = re.compile(r"[+-]?\d+")


@dataclass(frozen=True)
class Option:
    """One option: `kind` is bool, int, float or str; `choices` the words a str allows;
    `low`/`high` a number's range (inclusive, `low` exclusive with `low_open`); `none`, if
    given, says what None means (and allows it)."""

    name: str
    kind: type
    default: object
    help: str
    choices: tuple[str, ...] = ()
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    none: str = ""

    def allowed(self) -> str:
        """What the option takes, in words."""
        if self.kind is bool:
            return "true or false"
        if self.kind is str:
            return "one of " + ", ".join(self.choices)
        what = "an integer" if self.kind is int else "a number"
        if self.low_open:
            span = f" > {self.low:g} and <= {self.high:g}"
        else:
            span = f" from {self.low} to {self.high}"
        return what + span + (f", or none ({self.none})" if self.none else "")

    def check(self, value, planner: str):
        """The value, normalised (an int stays an int, a float option gets a float), or a
        PlannerError naming the planner, the option, the value and what is allowed."""
        if value is None and self.none:
            return None
        if self._fits(value):
            return self.kind(value)
        raise PlannerError(f"planner {planner!r}: option {self.name}={value!r} is not "
                           f"allowed: expected {self.allowed()}")

    def _fits(self, value) -> bool:
        if self.kind is bool:
            return isinstance(value, bool)
        if self.kind is str:
            return isinstance(value, str) and value in self.choices
        number = Integral if self.kind is int else Real
        if isinstance(value, bool) or not isinstance(value, number):
            return False
        v = float(value)
        above_low = v > self.low if self.low_open else v >= self.low
        return math.isfinite(v) and above_low and v <= self.high

    def read(self, text: str):
        """A value as typed on a command line, read by the option's type; text that spells
        no such value is returned as it is, for `check` to refuse by name."""
        word = text.strip().lower()
        if self.none and word in _NONE_WORDS:
            return None
        if self.kind is bool:
            return True if word in TRUE_WORDS else False if word in FALSE_WORDS else text
        if self.kind is str:
            return text
        if _INTEGER.fullmatch(text.strip()):
            return int(text)
        try:
            return float(text)  # "2.5" for an integer option, or "nan": refused by value
        except ValueError:
            return text

    def describe(self) -> str:
        """`name=default: help; what is allowed`, for --help."""
        return f"{self.name}={_spell(self.default)}: {self.help}; {self.allowed()}"


INFLATE = Option("inflate", bool, True, "grow the obstacles by the robot's clearance (§3.3); "
                                       "false plans for a point robot, unsafe for a disc")


HULL_MODEL = Option("model", str, "hull_cut", "PST's inflated hull: the mitre offset cut by "
                   "the 64-gon VCT plans on (hull_cut), or the spec's plain mitre offset "
                   "(hull, §3.3)", choices=HULL_MODELS)


def _spell(value) -> str:
    """A value as it is typed on the command line."""
    if isinstance(value, bool) or value is None:
        return {True: "true", False: "false", None: "none"}[value]
    return str(value)
