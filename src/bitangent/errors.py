"""Every error a user can cause is a `BitangentError`; failing to find a path is a status.

    BitangentError
    ├── ScenarioError      a scenario value or file is malformed (names field, id, value)
    ├── PlannerError       an unknown planner, or a planner option out of range
    ├── MotionError        a moving obstacle, trajectory, policy or timing value is wrong
    ├── GeometryError      a geometric routine was given nothing to work on
    ├── ConfigError        an experiment configuration is malformed (names the key)
    ├── OutputError        an output path cannot be written (missing folder, unknown format)
    └── MissingExtraError  an optional dependency is not installed (names the extra)

All but the last are also `ValueError`s; `MissingExtraError` is an `ImportError`.
"""

from __future__ import annotations

import importlib

__all__ = ["BitangentError", "ScenarioError", "PlannerError", "MotionError", "GeometryError",
           "ConfigError", "OutputError", "MissingExtraError", "require"]


class BitangentError(Exception):
    """Base of every error bitangent raises on purpose."""


class ScenarioError(BitangentError, ValueError):
    """A scenario (value, dict or file) is malformed.

    `where` says which field (`robot.radius`, `obstacles[2] (id 'crate').polygon[4]`) and
    `problem` what is wrong with it, value included; the message is `where: problem`.
    """

    def __init__(self, problem: str, where: str = ""):
        self.problem, self.where = problem, where
        super().__init__(f"{where}: {problem}" if where else problem)

    def within(self, outer: str, inner: str = "") -> ScenarioError:
        """The same problem located deeper: `outer` replaces the value's own name `inner`
        (an obstacle built in code calls itself "obstacle 'a'"; in a file it is
        "obstacles[3] (id 'a')")."""
        where = self.where
        if inner and where.startswith(inner):
            where = where[len(inner):].lstrip(".")
        joined = f"{outer}.{where}" if outer and where else outer or where
        return ScenarioError(self.problem, joined)


class PlannerError(BitangentError, ValueError):
    """A planner name or option is unknown or out of range."""


class MotionError(BitangentError, ValueError):
    """A mover, trajectory, timing policy or schedule argument is unknown or out of range."""


class GeometryError(BitangentError, ValueError):
    """A geometric routine was given an empty or degenerate input."""


class ConfigError(BitangentError, ValueError):
    """An experiment configuration is malformed; the message names the key and the value."""


class OutputError(BitangentError, ValueError):
    """An output path is refused before any work: its folder is missing, it names a folder
    (or a file where a folder goes), or its format cannot be written."""


class MissingExtraError(BitangentError, ImportError):
    """An optional dependency is missing; the message names the extra that installs it."""


def require(module: str, extra: str, purpose: str):
    """Import an optional dependency, or say which extra installs it.

    The message names the package that is missing, which may be one the dependency needs
    (matplotlib without pillow).

    >>> try:
    ...     require("no_such_module", "plot", "drawing")
    ... except MissingExtraError as e:
    ...     print(e)
    drawing needs no_such_module, which is not installed: pip install 'bitangent[plot]'
    """
    try:
        return importlib.import_module(module)
    except ImportError as e:
        wanted = module.split(".")[0]
        missing = (e.name or wanted).split(".")[0]
        why = "which" if missing == wanted else f"whose dependency {missing}"
        raise MissingExtraError(f"{purpose} needs {wanted}, {why} is not installed: "
                                f"pip install 'bitangent[{extra}]'") from None
