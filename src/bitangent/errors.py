"""The exceptions bitangent raises for misuse; failure to find a path is a status, not one."""

__all__ = ["BitangentError", "ScenarioError", "PlannerError", "ConfigError"]


class BitangentError(Exception):
    """Base of every error bitangent raises on purpose."""


class ScenarioError(BitangentError, ValueError):
    """A scenario (file or dict) is malformed; the message names the field and the value."""


class PlannerError(BitangentError, ValueError):
    """A planner name or option is unknown or out of range."""


class ConfigError(BitangentError, ValueError):
    """An experiment configuration is malformed; the message names the key and the value."""
