"""The GeoJSON export: a FeatureCollection that reads back as the scenario.

Features: each obstacle (Polygon, `role` "obstacle", its id), the start and goal (Points,
`role` "start"/"goal"), the path (LineString, `role` "path", with `status`, `length`,
`planner`), and the timed samples (Points, `role` "robot" or "person", with `t` in seconds and
a person's `id`). Foreign members `name`, `robot` (its fields but the ends) and `workspace`
carry the rest (the workspace with its `metres_per_unit`), so `bitangent plan export.geojson`
plans the same map again. The roles path, robot and person are ignored on reading: the
people's points stop at the robot's arrival, so they are a record of the run, not the
scenario's people, and a run read back has none.
"""

from __future__ import annotations

import json

__all__ = ["write_geojson", "feature_collection"]


def feature_collection(record) -> dict:
    scenario, plan = record.scenario, record.plan
    features = [_feature("Polygon", [_ring(o.polygon), *map(_ring, o.holes)], role="obstacle",
                         id=o.id) for o in scenario.obstacles]
    features += [_feature("Point", list(p), role=role) for p, role in
                 ((scenario.robot.start, "start"), (scenario.robot.goal, "goal"))]
    features.append(_feature("LineString", [list(p) for p in plan.path], role="path",
                             status=record.status, plan_status=plan.status.value,
                             planner=plan.planner,
                             length=plan.length if plan.path else None))
    features += [_feature("Point", [x, y], role="robot", t=t) for t, x, y in record.robot]
    features += [_feature("Point", [x, y], role="person", id=pid, t=t)
                 for t, pid, x, y in record.people]
    robot = {k: v for k, v in scenario.robot.to_dict().items() if k not in ("start", "goal")}
    return {"type": "FeatureCollection", "name": scenario.name, "robot": robot,
            "workspace": scenario.workspace.to_dict(), "features": features}  # with its unit


def write_geojson(record, path: str) -> None:
    with open(path, "w", encoding="utf-8") as f:
        json.dump(feature_collection(record), f)


def _feature(kind: str, coordinates, **properties) -> dict:
    return {"type": "Feature", "properties": properties,
            "geometry": {"type": kind, "coordinates": coordinates}}


def _ring(points) -> list:
    return [list(p) for p in (*points, points[0])]
