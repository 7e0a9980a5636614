"""Foxglove's message types, as JSON Schemas for an MCAP file with JSON messages.

Foxglove recognises a channel by its schema's name (`foxglove.SceneUpdate`, ...) and then
draws it in the 3D panel; the schemas here are the parts of Foxglove's published ones that
the export fills (Foxglove reads a message by its fields, so unused optional parts are left
out). Times are `{sec, nsec}`, lengths metres, the frame "map".
"""

from __future__ import annotations

import math

__all__ = ["SCHEMAS", "FRAME", "time_of", "pose", "scene_entity", "line_loop", "cylinder"]

FRAME = "map"
LINE_LOOP = 1  # foxglove.LinePrimitive's type: 0 strip, 1 loop, 2 list

_NUMBER = {"type": "number"}
_TIME = {"type": "object", "title": "time",
         "properties": {"sec": {"type": "integer", "minimum": 0},
                        "nsec": {"type": "integer", "minimum": 0, "maximum": 999999999}}}
_VECTOR = {"type": "object", "properties": {k: _NUMBER for k in "xyz"}}
_QUATERNION = {"type": "object", "properties": {k: _NUMBER for k in "xyzw"}}
_POSE = {"type": "object", "title": "foxglove.Pose",
         "properties": {"position": _VECTOR, "orientation": _QUATERNION}}
_COLOR = {"type": "object", "title": "foxglove.Color",
          "properties": {k: _NUMBER for k in ("r", "g", "b", "a")}}
_LINE = {"type": "object", "title": "foxglove.LinePrimitive",
         "properties": {"type": {"type": "integer"}, "pose": _POSE, "thickness": _NUMBER,
                        "scale_invariant": {"type": "boolean"},
                        "points": {"type": "array", "items": _VECTOR}, "color": _COLOR,
                        "colors": {"type": "array"}, "indices": {"type": "array"}}}
_CYLINDER = {"type": "object", "title": "foxglove.CylinderPrimitive",
             "properties": {"pose": _POSE, "size": _VECTOR, "bottom_scale": _NUMBER,
                            "top_scale": _NUMBER, "color": _COLOR}}
_ENTITY = {"type": "object", "title": "foxglove.SceneEntity",
           "properties": {"timestamp": _TIME, "frame_id": {"type": "string"},
                          "id": {"type": "string"}, "lifetime": _TIME,
                          "frame_locked": {"type": "boolean"},
                          "metadata": {"type": "array"},
                          "lines": {"type": "array", "items": _LINE},
                          "cylinders": {"type": "array", "items": _CYLINDER},
                          **{k: {"type": "array"} for k in
                             ("arrows", "cubes", "spheres", "triangles", "texts", "models")}}}


def _message(name: str, **properties) -> dict:
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "$id": name,
            "title": name, "type": "object", "properties": properties}


SCHEMAS = {
    "foxglove.SceneUpdate": _message("foxglove.SceneUpdate",
                                     deletions={"type": "array"},
                                     entities={"type": "array", "items": _ENTITY}),
    "foxglove.PosesInFrame": _message("foxglove.PosesInFrame", timestamp=_TIME,
                                      frame_id={"type": "string"},
                                      poses={"type": "array", "items": _POSE}),
    "foxglove.PoseInFrame": _message("foxglove.PoseInFrame", timestamp=_TIME,
                                     frame_id={"type": "string"}, pose=_POSE),
}


def time_of(t: float) -> dict:
    ns = round(t * 1e9)
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def pose(x: float, y: float, heading: float = 0.0) -> dict:
    """A pose in the plane: at (x, y, 0), turned by `heading` about z."""
    return {"position": {"x": x, "y": y, "z": 0.0},
            "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(heading / 2),
                            "w": math.cos(heading / 2)}}


def scene_entity(t: float, entity_id: str, lines=(), cylinders=()) -> dict:
    entity = {"timestamp": time_of(t), "frame_id": FRAME, "id": entity_id,
              "lifetime": time_of(0), "frame_locked": False, "metadata": [],
              "lines": list(lines), "cylinders": list(cylinders)}
    return {**entity, **{k: [] for k in ("arrows", "cubes", "spheres", "triangles", "texts",
                                         "models")}}


def line_loop(points, color: dict, thickness: float) -> dict:
    return {"type": LINE_LOOP, "pose": pose(0.0, 0.0), "thickness": thickness,
            "scale_invariant": False, "color": color, "colors": [], "indices": [],
            "points": [{"x": float(x), "y": float(y), "z": 0.0} for x, y in points]}


def cylinder(x: float, y: float, radius: float, color: dict, height: float) -> dict:
    diameter = 2 * radius
    return {"pose": pose(x, y), "size": {"x": diameter, "y": diameter, "z": height},
            "bottom_scale": 1.0, "top_scale": 1.0, "color": color}
