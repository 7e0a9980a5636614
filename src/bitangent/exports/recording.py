"""The MCAP export, for Foxglove: JSON messages with Foxglove's JSON Schemas (`foxglove`).

Topics (log and publish times are the samples' seconds from the start):

* `/obstacles` (foxglove.SceneUpdate, at t = 0): each obstacle's outline and holes, and the
  workspace's box, as line loops;
* `/plan` (foxglove.PosesInFrame, at t = 0): the planned path, each pose facing along it;
* `/robot` (foxglove.PoseInFrame): the robot at each sample (for `plan`, along the path at
  top speed);
* `/robot/disc` (foxglove.SceneUpdate): the robot's disc at each sample, as a cylinder;
* `/people` (foxglove.SceneUpdate, `simulate` only): every person present, as a cylinder of
  its radius, at each sample.
"""

from __future__ import annotations

import json
import math

from ..errors import require
from .foxglove import (FRAME, SCHEMAS, cylinder, line_loop, pose, scene_entity, time_of)

__all__ = ["write_mcap", "TOPICS"]

TOPICS = {"/obstacles": "foxglove.SceneUpdate", "/plan": "foxglove.PosesInFrame",
          "/robot": "foxglove.PoseInFrame", "/robot/disc": "foxglove.SceneUpdate",
          "/people": "foxglove.SceneUpdate"}
GREY, BLACK = {"r": 0.3, "g": 0.3, "b": 0.3, "a": 1.0}, {"r": 0, "g": 0, "b": 0, "a": 1.0}
BLUE, ORANGE = {"r": 0.12, "g": 0.47, "b": 0.71, "a": 0.9}, {"r": 1.0, "g": 0.5, "b": 0.05,
                                                               "a": 0.9}


def write_mcap(record, path: str) -> None:
    writer_module = require("mcap.writer", "maps", "writing an .mcap file")
    with open(path, "wb") as f:
        writer = writer_module.Writer(f)
        writer.start(profile="", library="bitangent")
        channels = _channels(writer)
        for topic, t, message in _messages(record):
            ns = round(t * 1e9)
            writer.add_message(channels[topic], log_time=ns, publish_time=ns,
                               data=json.dumps(message).encode())
        writer.finish()


def _channels(writer) -> dict:
    schema_ids = {name: writer.register_schema(name=name, encoding="jsonschema",
                                               data=json.dumps(schema).encode())
                  for name, schema in SCHEMAS.items()}
    return {topic: writer.register_channel(topic=topic, message_encoding="json",
                                           schema_id=schema_ids[name])
            for topic, name in TOPICS.items()}


def _messages(record):
    """(topic, t, message) in time order."""
    scenario, plan = record.scenario, record.plan
    yield "/obstacles", 0.0, _obstacles(scenario)
    yield "/plan", 0.0, {"timestamp": time_of(0), "frame_id": FRAME,
                         "poses": [pose(x, y, h) for (x, y), h in _headings(plan.path)]}
    people = {}
    for t, pid, x, y in record.people:
        people.setdefault(t, []).append((pid, x, y))
    radius = {m.id: m.radius for m in scenario.moving}
    height = 0.1 * scenario.workspace.diagonal / 10
    r = max(scenario.robot.radius, scenario.tolerance)
    for (t, x, y), heading in zip(record.robot, _sample_headings(record.robot)):
        yield "/robot", t, {"timestamp": time_of(t), "frame_id": FRAME,
                            "pose": pose(x, y, heading)}
        yield "/robot/disc", t, {"deletions": [], "entities": [
            scene_entity(t, "robot", cylinders=[cylinder(x, y, r, BLUE, height)])]}
        if record.people:
            yield "/people", t, {"deletions": [], "entities": [
                scene_entity(t, pid, cylinders=[cylinder(px, py, radius.get(pid, r), ORANGE,
                                                         height)])
                for pid, px, py in people.get(t, [])]}


def _obstacles(scenario) -> dict:
    thickness = scenario.workspace.diagonal / 500
    entities = [scene_entity(0.0, o.id, lines=[line_loop(ring, GREY, thickness)
                                               for ring in (o.polygon, *o.holes)])
                for o in scenario.obstacles]
    (x0, y0), (x1, y1) = scenario.workspace.min, scenario.workspace.max
    entities.append(scene_entity(0.0, "workspace", lines=[
        line_loop([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], BLACK, thickness)]))
    return {"deletions": [], "entities": entities}


def _headings(path):
    """Each waypoint with the heading of the leg leaving it (the last: of the leg into it)."""
    legs = [math.atan2(b[1] - a[1], b[0] - a[0]) for a, b in zip(path, path[1:])] or [0.0]
    return [(p, legs[min(i, len(legs) - 1)]) for i, p in enumerate(path)]


def _sample_headings(rows):
    return [h for _, h in _headings([(x, y) for _, x, y in rows])]
