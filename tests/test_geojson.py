"""GeoJSON and shapely in: the same values and the same error reporting as JSON/YAML; the path
back out as a shapely LineString."""

from __future__ import annotations

import json

import pytest
from shapely.geometry import MultiPolygon, Polygon, box, mapping

import bitangent
from bitangent.cli import main
from bitangent.testing import assert_collision_free

RING = Polygon(box(3, -3, 7, 3).exterior, [box(4, -2, 6, 2).exterior])  # a frame, hole inside
PAIR = MultiPolygon([box(10, -4, 11, -1), box(10, 1, 11, 4)])


def feature(geometry, **properties):
    return {"type": "Feature", "properties": properties, "geometry": geometry}


def point(x, y, role):
    return feature({"type": "Point", "coordinates": [x, y]}, role=role)


def collection(*features, **members):
    return {"type": "FeatureCollection", "features": list(features), **members}


def test_shapely_geometries_with_holes_and_parts():
    s = bitangent.Scenario.from_shapely([RING, PAIR], (0, 0), (14, 0), radius=0.3)
    assert [o.id for o in s.obstacles] == ["feature-0", "feature-1-0", "feature-1-1"]
    assert len(s.obstacles[0].holes) == 1
    r = bitangent.plan(s, "visibility")
    assert r.ok
    assert_collision_free(r.path, s)
    assert r.geometry.geom_type == "LineString"
    assert r.geometry.length == pytest.approx(r.length)
    assert list(r.geometry.coords) == list(r.path)


def test_no_path_is_an_empty_line():
    s = bitangent.Scenario.from_shapely([box(-1, -1, 1, 1)], (0, 0), (5, 5))
    r = bitangent.plan(s, "visibility")
    assert not r.ok and r.geometry.is_empty


def test_start_and_goal_given_apart_win():
    doc = collection(feature(mapping(RING), id="frame"), point(0, 0, "start"),
                     point(14, 0, "goal"))
    s = bitangent.Scenario.from_geojson(doc, goal=(5, 0), radius=0.2)
    assert s.robot.goal == (5.0, 0.0) and s.robot.radius == 0.2
    assert s.obstacles[0].id == "frame"


def test_plan_reads_a_geojson_file(tmp_path, capsys):
    doc = collection(feature(mapping(RING), id="frame"), feature(mapping(PAIR)),
                     point(0, 0, "start"), point(14, 0, "goal"),
                     feature({"type": "LineString", "coordinates": [[0, 0], [1, 1]]},
                             role="path"),  # an export's own feature: ignored
                     robot={"radius": 0.25}, workspace={"min": [-2, -6], "max": [16, 6]})
    path = tmp_path / "map.geojson"
    path.write_text(json.dumps(doc))
    assert main(["plan", str(path), "--planner", "visibility", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    scenario = bitangent.load(path)
    assert scenario.workspace.max == (16.0, 6.0) and scenario.robot.radius == 0.25
    assert_collision_free(result["path"], scenario)


BAD = [
    (collection(point(0, 0, "start")), "no goal"),
    (collection(point(0, 0, "start"), point(1, 1, "goal"),
                feature({"type": "LineString", "coordinates": [[0, 0], [1, 1]]})),
     "features[2].geometry: an obstacle is a Polygon or MultiPolygon, got 'LineString'"),
    (collection(point(0, 0, "start"), point(9, 9, "goal"),
                feature({"type": "Polygon", "coordinates": [[[1, 1], [2, 2], [3, 3], [1, 1]]]},
                        id="flat")), "(id 'flat').polygon: the polygon has zero area"),
    (collection(feature({"type": "Polygon", "coordinates": [[[0, 0]]]}, role="start"),
                point(1, 1, "goal")), "features[0].geometry: a start or goal is a Point"),
    (collection(point(0, 0, "start"), point(1, 1, "goal"), robot={"radius": -1}),
     "robot.radius"),
    ({"type": "Feature"}, "expected a GeoJSON FeatureCollection"),
]


@pytest.mark.parametrize("doc, named", BAD)
def test_a_bad_geojson_file_exits_2_naming_the_place(tmp_path, capsys, doc, named):
    path = tmp_path / "bad.geojson"
    path.write_text(json.dumps(doc))
    assert main(["plan", str(path)]) == 2
    err = capsys.readouterr().err
    assert named in err and "bad.geojson" in err and err.count("\n") == 1, err


BERLIN = collection(feature(mapping(box(13.4050, 52.5200, 13.4056, 52.5204)), id="building"),
                    point(13.4045, 52.5202, "start"), point(13.4062, 52.5202, "goal"))


def test_a_map_in_longitude_and_latitude_is_refused_rather_than_planned_in_degrees(
        tmp_path, capsys):
    # GeoJSON's coordinates are degrees (RFC 7946); planned as metres, the path was
    # "0.00177" long and the robot 0.3 degrees wide. Refused, saying how to go on
    path = tmp_path / "block.geojson"
    path.write_text(json.dumps(BERLIN))
    code = main(["plan", str(path)])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err
    assert "features: the coordinates look like longitude and latitude degrees" in err
    assert "span 0.0017 by 0.0004" in err and '"metres_per_unit": 1' in err
    with pytest.raises(bitangent.ScenarioError, match="longitude and latitude"):
        bitangent.Scenario.from_geojson(BERLIN)


def test_a_small_map_that_says_its_unit_or_comes_from_shapely_is_planned():
    said = bitangent.Scenario.from_geojson({**BERLIN, "metres_per_unit": 1})
    assert bitangent.plan(said, "visibility").ok
    tiny = bitangent.Scenario.from_shapely([box(0.4, -0.1, 0.6, 0.1)], (0, 0), (1, 0))
    assert bitangent.plan(tiny, "visibility").ok  # shapely carries no convention: as given
    wide = collection(feature(mapping(box(4, -1, 6, 1))), point(0, 0, "start"),
                      point(10, 0, "goal"))
    assert bitangent.Scenario.from_geojson(wide).obstacles  # 10 units: not degrees
