"""GeoJSON and shapely in: a FeatureCollection, or shapely geometries, as a scenario document.

`Scenario.from_geojson` and `Scenario.from_shapely` use these. A FeatureCollection maps onto
a scenario document, which `Scenario.from_dict` then checks like any other file, so a
refused value is named the same way:

* each Polygon or MultiPolygon feature is a static obstacle (holes kept); its id is the
  feature's `id`, else its `properties.id`, else `feature-<index>` (a MultiPolygon's parts
  get `-0`, `-1`, ... after it);
* the Point features whose `properties.role` is "start" and "goal" are the robot's ends
  (or give them apart: `Scenario.from_geojson(data, start=..., goal=...)`);
* the robot's other fields (radius, speed, dt, ...) come from a foreign member `robot`, the
  workspace from a member `workspace` ({min, max}) or `bbox`, else from the bounds of every
  feature, padded by 5% of the larger side plus the robot's clearance; a member
  `metres_per_unit` says the coordinates' unit (the workspace's field; default metres);
* features with any other role (those an export writes: path, robot, person) are ignored.
* a plain collection (none of the members above) whose points all lie within ±180 by ±90
  and span under a unit is refused as longitude/latitude degrees (RFC 7946's coordinates):
  project it to metres, or say its unit with `metres_per_unit`.

>>> doc = {"type": "FeatureCollection", "robot": {"radius": 0.5}, "features": [
...     {"type": "Feature", "id": "crate", "properties": {}, "geometry": {"type": "Polygon",
...      "coordinates": [[[4, -1], [6, -1], [6, 1], [4, 1], [4, -1]]]}},
...     {"type": "Feature", "properties": {"role": "start"},
...      "geometry": {"type": "Point", "coordinates": [0, 0]}},
...     {"type": "Feature", "properties": {"role": "goal"},
...      "geometry": {"type": "Point", "coordinates": [10, 0]}}]}
>>> d = geojson_document(doc)
>>> d["obstacles"][0]["id"], d["robot"], d["workspace"]["min"]
('crate', {'radius': 0.5, 'start': [0, 0], 'goal': [10, 0]}, [-1.0, -2.0])
"""

from __future__ import annotations

from ..errors import ScenarioError

__all__ = ["geojson_document", "shapely_collection", "is_geojson"]

ENDS = ("start", "goal")
OWN_MEMBERS = ("robot", "workspace", "metres_per_unit")  # a file written for bitangent
DEGREES_SPAN = 1.0  # a plain GeoJSON map this small, within ±180 by ±90, is in degrees
OBSTACLE_TYPES = ("Polygon", "MultiPolygon")


def is_geojson(data) -> bool:
    return isinstance(data, dict) and data.get("type") == "FeatureCollection"


def shapely_collection(geometries, workspace=None, name: str = "scenario") -> dict:
    """A FeatureCollection of shapely Polygons and MultiPolygons (holes kept), obstacles all;
    `workspace` (xmin, ymin, xmax, ymax), if given, is its bbox."""
    from shapely.geometry import mapping

    features = [{"type": "Feature", "properties": {}, "geometry": mapping(g)}
                for g in geometries]
    collection = {"type": "FeatureCollection", "features": features, "name": name}
    if workspace is not None:
        collection["bbox"] = list(workspace)
    return collection


def geojson_document(data, start=None, goal=None, *, check_degrees: bool = True,
                     **robot) -> dict:
    """The scenario document a FeatureCollection stands for (not yet checked); without
    `check_degrees` (shapely geometries, which carry no convention) small maps within
    ±180 by ±90 are not taken for degrees."""
    features = data.get("features")
    if not isinstance(features, list):
        raise ScenarioError(f"expected a list of features, got {features!r:.60}", "features")
    ends, obstacles = {"start": start, "goal": goal}, []
    for i, feature in enumerate(features):
        where = f"features[{i}]"
        geometry, role, fid = _parts(feature, where)
        if role in ENDS:
            ends[role] = ends[role] if ends[role] is not None else _point(geometry, where)
        elif role in (None, "obstacle"):
            obstacles += _obstacles(geometry, fid if fid is not None else f"feature-{i}", where)
    for end, value in ends.items():
        if value is None:
            raise ScenarioError(f"no {end}: add a Point feature with properties.role "
                                f"{end!r}, or give it apart", "features")
    robot_doc = {**_member(data, "robot"), **robot, "start": ends["start"],
                 "goal": ends["goal"]}
    if check_degrees and not any(key in data for key in OWN_MEMBERS):
        _refuse_degrees(robot_doc, obstacles)
    workspace = _workspace(data, obstacles, robot_doc)
    if "metres_per_unit" in data:
        workspace = {**workspace, "metres_per_unit": data["metres_per_unit"]}
    return {"name": str(data.get("name", "scenario")), "robot": robot_doc,
            "workspace": workspace, "obstacles": obstacles}


def _parts(feature, where: str):
    if not isinstance(feature, dict) or feature.get("type") != "Feature":
        raise ScenarioError(f"expected a GeoJSON Feature, got {feature!r:.60}", where)
    geometry, properties = feature.get("geometry"), feature.get("properties") or {}
    if not isinstance(geometry, dict) or not isinstance(properties, dict):
        raise ScenarioError("expected a geometry and properties as objects", where)
    fid = feature.get("id", properties.get("id"))
    return geometry, properties.get("role"), None if fid is None else str(fid)


def _point(geometry: dict, where: str):
    if geometry.get("type") != "Point":
        raise ScenarioError(f"a start or goal is a Point, got {geometry.get('type')!r}",
                            f"{where}.geometry")
    return geometry.get("coordinates")


def _obstacles(geometry: dict, fid: str, where: str) -> list[dict]:
    kind, coords = geometry.get("type"), geometry.get("coordinates")
    if kind not in OBSTACLE_TYPES:
        raise ScenarioError(f"an obstacle is a Polygon or MultiPolygon, got {kind!r} (a Point "
                            f"needs properties.role 'start' or 'goal')", f"{where}.geometry")
    polygons = [coords] if kind == "Polygon" else coords
    if not isinstance(polygons, (list, tuple)) or not all(isinstance(p, (list, tuple)) and p
                                                          for p in polygons):
        raise ScenarioError(f"expected {kind} coordinates (lists of rings), got "
                            f"{coords!r:.60}", f"{where}.geometry.coordinates")
    if kind == "Polygon":
        return [_obstacle(coords, fid)]
    return [_obstacle(rings, f"{fid}-{k}") for k, rings in enumerate(polygons)]


def _obstacle(rings: list, oid: str) -> dict:
    out = {"id": oid, "polygon": rings[0]}
    if len(rings) > 1:
        out["holes"] = rings[1:]
    return out


def _member(data: dict, key: str) -> dict:
    value = data.get(key, {})
    if not isinstance(value, dict):
        raise ScenarioError(f"expected an object, got {value!r:.60}", key)
    return value


def _workspace(data: dict, obstacles: list[dict], robot: dict) -> dict:
    if "workspace" in data:
        return _member(data, "workspace")
    if "bbox" in data:
        box = data["bbox"]
        if not (isinstance(box, list) and len(box) == 4):
            raise ScenarioError(f"expected [xmin, ymin, xmax, ymax], got {box!r:.60}", "bbox")
        return {"min": box[:2], "max": box[2:]}
    xy = _all_points(robot, obstacles)
    if xy is None:
        return {"min": [0, 0], "max": [0, 0]}  # a bad point: from_dict names it
    xs, ys = xy
    pad = 0.05 * max(max(xs) - min(xs), max(ys) - min(ys)) + _clearance(robot)
    return {"min": [min(xs) - pad, min(ys) - pad], "max": [max(xs) + pad, max(ys) + pad]}


def _all_points(robot: dict, obstacles: list[dict]):
    """(xs, ys) of the start, the goal and every obstacle's outline, or None when one is not
    a pair of numbers."""
    points = [robot["start"], robot["goal"]] + [p for o in obstacles for p in o["polygon"]]
    try:
        return [float(p[0]) for p in points], [float(p[1]) for p in points]
    except (TypeError, ValueError, IndexError, KeyError):
        return None


def _refuse_degrees(robot: dict, obstacles: list[dict]) -> None:
    """Refuse a plain FeatureCollection whose points all lie within ±180 by ±90 and span
    less than DEGREES_SPAN: longitude and latitude (GeoJSON's own coordinates, RFC 7946),
    which planned as metres would give a path in degrees and a robot of degrees."""
    xy = _all_points(robot, obstacles)
    if xy is None:
        return  # a bad point: from_dict names it
    xs, ys = xy
    inside = all(abs(x) <= 180 for x in xs) and all(abs(y) <= 90 for y in ys)
    width, height = max(xs) - min(xs), max(ys) - min(ys)
    if inside and max(width, height) < DEGREES_SPAN:
        raise ScenarioError(
            f"the coordinates look like longitude and latitude degrees (GeoJSON's own, RFC "
            f"7946): all lie within ±180 by ±90 and they span {width:.3g} by {height:.3g}. "
            f"bitangent plans in the coordinates' unit, metres unless a member "
            f"\"metres_per_unit\" says otherwise. Project the map to metres first (e.g. "
            f"ogr2ogr -t_srs EPSG:<its UTM zone> out.geojson in.geojson), or, if these are "
            f"metres, add \"metres_per_unit\": 1", "features")


def _clearance(robot: dict) -> float:
    try:
        return float(robot.get("radius", 0)) + float(robot.get("static_margin", 0))
    except (TypeError, ValueError):
        return 0.0
