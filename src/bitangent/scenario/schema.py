"""The scenario file's structure, as a JSON Schema, and readable messages for its errors."""

from __future__ import annotations

__all__ = ["SCENARIO_SCHEMA", "structure_errors"]

# The document's structure only: which keys, and which are lists or mappings. Values (points,
# numbers, rings, times) are checked by the constructors the document is mapped onto, so that
# a value built in code is refused with the same words; the mapper adds where it stood.
_ANY: dict = {}
_LIST = {"type": "array"}
_ID = {"type": ["string", "integer"]}
_NOTE = {"type": "string"}

_STATIC = {
    "type": "object",
    "properties": {"id": _ID, "polygon": _ANY, "holes": _ANY, "comment": _NOTE},
    "required": ["polygon"],
    "additionalProperties": False,
}

_MOVING = {
    "type": "object",
    "properties": {
        "id": _ID,
        "radius": _ANY,
        "polygon": _ANY,
        "observed": {"type": "array", "minItems": 2, "maxItems": 2},
        "start": _ANY,
        "velocity": _ANY,
        "track": _LIST,
        "comment": _NOTE,
    },
    "oneOf": [{"required": ["observed"]}, {"required": ["start", "velocity"]},
              {"required": ["track"]}],
    "additionalProperties": False,
}

SCENARIO_SCHEMA = {
    "type": "object",
    "properties": {
        "name": _NOTE,
        "description": _NOTE,
        "comment": _NOTE,
        "workspace": {
            "type": "object",
            "properties": {"min": _ANY, "max": _ANY, "metres_per_unit": _ANY, "comment": _NOTE},
            "required": ["min", "max"],
            "additionalProperties": False,
        },
        "robot": {
            "type": "object",
            "properties": {
                "start": _ANY, "goal": _ANY, "radius": _ANY, "speed": _ANY,
                "max_speed": _ANY, "dt": _ANY, "margin": _ANY, "static_margin": _ANY,
                "people_margin": _ANY, "max_accel": _ANY,
                "comment": _NOTE,
            },
            "required": ["start", "goal"],
            "additionalProperties": False,
        },
        "obstacles": {"type": "array", "items": _STATIC},
        "moving": {"type": "array", "items": _MOVING},
    },
    "required": ["workspace", "robot"],
    "additionalProperties": False,
}

_FORMS = "one of 'observed', 'start' with 'velocity', or 'track'"


def _where(error, data) -> str:
    """Where the error is, an obstacle or a mover named by its id as well as its place
    (`moving[0] (id 'one').observed`), as the scenario's own checks name them."""
    parts, node = [], data
    for p in error.absolute_path:
        parts.append(f"[{p}]" if isinstance(p, int) else (f".{p}" if parts else str(p)))
        try:
            node = node[p]
        except (KeyError, IndexError, TypeError):
            node = None
        if isinstance(p, int) and isinstance(node, dict) and isinstance(node.get("id"),
                                                                        (str, int)):
            parts.append(f" (id {node['id']!r})")
    return "".join(parts) or "the top level"


def _describe(error) -> str:
    if error.validator == "additionalProperties":
        allowed = sorted(error.schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        ros = ({"image", "resolution", "origin"} <= set(error.instance)
               and not error.absolute_path)  # a map_server map, not a scenario
        hint = ("; this is a ROS map_server map: make a scenario of it with "
                "`bitangent import-map`" if ros else "")
        return (f"unknown key {', '.join(map(repr, extra))} (allowed: "
                f"{', '.join(allowed)}){hint}")
    if error.validator == "oneOf":
        return f"a moving obstacle needs exactly {_FORMS}"
    if error.validator == "required":
        return error.message.replace("is a required property", "is missing")
    if error.validator in ("minItems", "maxItems"):
        most = "at least" if error.validator == "minItems" else "at most"
        return f"needs {most} {error.validator_value} points, got {len(error.instance)}"
    if error.validator == "type":
        if error.instance is None:
            empty = " (write [] for none)" if error.validator_value == "array" else ""
            return f"expected {error.validator_value}, got nothing: the field is empty{empty}"
        return f"expected {error.validator_value}, got {error.instance!r:.60}"
    return error.message


def structure_errors(data) -> list[str]:
    """Messages naming where `data` departs from the schema, most specific first."""
    import jsonschema  # imported lazily: it is the slowest import on the CLI's path

    validator = jsonschema.Draft202012Validator(SCENARIO_SCHEMA)
    errors = sorted(validator.iter_errors(data), key=lambda e: (-len(e.absolute_path), e.path))
    return [f"{_where(e, data)}: {_describe(e)}" for e in errors]
