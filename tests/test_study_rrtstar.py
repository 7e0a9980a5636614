"""OMPL RRT* in the study (the `ompl` extra): a fixed budget and a seed per scene give the
same rows whatever the order and the number of processes; its paths pass the oracle; the
optimum bounds it, and a row below the optimum is reported."""

from __future__ import annotations

import pytest

pytest.importorskip("ompl.base")

from bitangent.study import ExperimentConfig, scene_for  # noqa: E402
from bitangent.study.rrtstar import RRTConfig, compare, rrtstar_plan, summarise  # noqa: E402
from bitangent.testing import assert_collision_free  # noqa: E402

CFG = RRTConfig(seeds=2, n_static=(4,), iterations=400, bootstrap=100)


@pytest.fixture(scope="module")
def rows():
    return compare(CFG, jobs=2)


def test_rows_repeat_with_one_process_and_in_another_order(rows):
    again = compare(CFG, jobs=1)
    strip = [{k: v for k, v in r.items() if k != "cpu_ms"} for r in rows]
    assert strip == [{k: v for k, v in r.items() if k != "cpu_ms"} for r in again]
    later = compare(RRTConfig(seeds=2, n_static=(2, 4), iterations=400, bootstrap=100), jobs=1)
    ours = [r["length"] for r in rows if r["planner"] == "rrtstar"]
    assert ours == [r["length"] for r in later if r["planner"] == "rrtstar"
                    and r["n_static"] == 4]


def test_an_rrtstar_path_is_collision_free_and_no_shorter_than_the_optimum(rows):
    summary = summarise(rows, CFG)
    check = summary["invariants"]["rrtstar_not_shorter_than_optimum"]
    assert check["holds"] and check["checked"] == 2
    scene = scene_for(1, ExperimentConfig(seeds=2)).scenario(4, 0)
    # the seed rule of the rows: base_seed + 100 * index + n_static
    plan = rrtstar_plan(scene, CFG.iterations, CFG.base_seed + 100 + 4)
    assert plan["status"] == "solved"
    assert_collision_free(plan["path"], scene)
    assert plan["length"] == next(r["length"] for r in rows if r["planner"] == "rrtstar"
                                  and r["index"] == 1)


def test_a_row_below_the_optimum_is_reported(rows):
    edited = [dict(r) for r in rows]
    rrt = next(r for r in edited if r["planner"] == "rrtstar")
    rrt["length"] = 1.0
    check = summarise(edited, CFG)["invariants"]["rrtstar_not_shorter_than_optimum"]
    assert not check["holds"] and check["examples"] == [[rrt["index"], 4]]
