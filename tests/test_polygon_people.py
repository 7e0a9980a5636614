"""The study's polygon people (`scene.people_shape: polygon`): the disc people's walks, each a
convex polygon inside its disc, recorded in the rows; judged with shapely."""

import pytest
import shapely
from shapely.geometry import Point, Polygon

from bitangent.errors import ConfigError
from bitangent.study.config import ExperimentConfig
from bitangent.study.runner import seed_rows
from bitangent.study.scenes import SceneConfig, study_scene

BASE = 20210001


@pytest.mark.parametrize("index", range(6))
def test_polygon_people_walk_as_the_disc_people_inside_their_discs(index):
    disc = study_scene(BASE, index, SceneConfig())
    polygon = study_scene(BASE, index, SceneConfig(people_shape="polygon"))
    assert polygon.people == disc.people and polygon.polygons == disc.polygons
    assert disc.shapes == () and len(polygon.shapes) == len(polygon.people)
    assert len(set(polygon.shapes)) == len(polygon.shapes)  # each person a shape of its own
    r = SceneConfig().person_radius
    for shape in polygon.shapes:
        ring = Polygon(shape)
        assert ring.is_valid and ring.area > 0.1 * r * r
        assert ring.equals(ring.convex_hull)  # convex
        assert Point(0, 0).buffer(r * (1 + 1e-9), 256).covers(ring)
    scenario = polygon.scenario(2, 6)
    for person, shape in zip(scenario.moving, polygon.shapes):
        assert shapely.equals(Polygon(person.footprint), Polygon(shape))
        assert person.radius <= r * (1 + 1e-9)


def test_rows_record_the_shape_and_the_polygon_runs_are_safe():
    cfg = ExperimentConfig(seeds=1, n_static=(2,), n_dynamic=(6,), planners=("pst",),
                           policies=("delay", "wait"), scene={"people_shape": "polygon"})
    rows = seed_rows(0, cfg)
    assert {r["people_shape"] for r in rows} == {"polygon"}
    assert all(r["dynamic_status"] == "arrived" and not r["collided"] for r in rows)


def test_an_unknown_people_shape_is_refused():
    with pytest.raises(ConfigError, match="scene.people_shape: expected one of disc, polygon"):
        SceneConfig(people_shape="square")
