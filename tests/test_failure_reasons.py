"""Every failure says why: the reason names the right obstacle, model, budget and numbers.

Each case is a scene that produces one status, checked three ways: through the API
(`PlanResult.info`), through `bitangent plan --json` and through the human summary, with the
exit code. The scenes hold decoy obstacles near the one to blame, so a reason naming the
wrong obstacle fails (each case checks the ids it must not name, too).
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import pytest

import bitangent
from bitangent.cli.main import main
from bitangent.testing import make_scenario, rect

U = [(4, -3), (7, -3), (7, 3), (4, 3), (4, 2), (6, 2), (6, -2), (4, -2)]  # opens to the left
YARD = [{"id": "U", "polygon": U}, {"id": "crate", "polygon": rect(10, -1, 12, 1)},
        {"id": "post", "polygon": rect(15, 3, 16, 4)}]
# a pen round (5, 5): openings of 0.5 (w-s) and 0.4 (w-n), closed by a 0.3 robot (needs 0.6)
PEN = [{"id": "w", "polygon": rect(0, 0, 1, 10)}, {"id": "s", "polygon": rect(1.5, 0, 10, 1)},
       {"id": "n", "polygon": rect(1.4, 9, 10, 10)}, {"id": "e", "polygon": rect(9, 1, 10, 9)},
       {"id": "decoy", "polygon": rect(-4, -4, -3, -3)}]
RING = [{"id": "ring", "polygon": rect(8, -3, 14, 3), "holes": [rect(9, -2, 13, 2)]},
        {"id": "post", "polygon": rect(3, -1, 4, 1)}]
# the ring again, and a small ring whose hole a bar fills but for a sliver thinner than the
# tolerance (hypothesis found it in test_scale_invariance, at every scale): that piece had no
# ring left, and explaining the no-path answer raised IndexError on it
SLIVER = [{"id": "ring", "polygon": rect(2, 0, 8, 4), "holes": [rect(3, 1, 7, 3)]},
          {"id": "small ring", "polygon": rect(12, -1, 16, 3), "holes": [rect(13, 0, 15, 2)]},
          {"id": "bar", "polygon": [(13, -3), (18, -3), (18, -2), (14, -2), (14, 2), (13, 2)]}]
GATE = [{"id": "gate", "polygon": rect(4, -3, 5, 3)},  # errata E4: drop cannot pass
        {"id": "upper", "polygon": rect(2, 1, 2.5, 5)},
        {"id": "lower", "polygon": rect(2, -5, 2.5, -1)}]
# a wall of blocks across the workspace: openings of 0.5 between blocks, 0.4 and 0.1 at the
# border, all closed by a 0.3 robot
WALL = [{"id": f"b{k}", "polygon": rect(5, -7.6 + 3 * k, 6, -5.1 + 3 * k)} for k in range(6)]


def _grid(n):
    return [{"id": f"g{i}{j}", "polygon": rect(4 + 3 * i, -1 + 2 * j, 5 + 3 * i, 2 * j)}
            for i in range(n) for j in range(n)]


def yard(start=(0, 0), goal=(19, 0)):
    return make_scenario(YARD, start, goal, lo=(-2, -8), hi=(20, 8), radius=0.5, margin=0.1)


@dataclass
class Case:
    name: str
    scenario: object
    planner: str
    options: dict
    status: str
    exit_code: int
    fields: dict                        # info entries that must be equal (floats approx)
    says: tuple = ()                    # the reason contains each of these
    never: tuple = ()                   # and none of these (the decoys' ids)
    check: object = field(default=None)  # more checks on info


def _pen_gaps(info):
    assert [set(g["between"]) for g in info["gaps"]] == [{"w", "s"}, {"w", "n"}]
    assert [g["width"] for g in info["gaps"]] == pytest.approx([0.5, 0.4])
    assert set(info["walls"]) == {"w", "s", "n", "e"}


def _wall_gaps(info):
    assert set(info["walls"]) == {f"b{k}" for k in range(6)} and info["border"] is True
    widths = {frozenset(g["between"]): g["width"] for g in info["gaps"]}
    assert widths[frozenset({"b0", "workspace border"})] == pytest.approx(0.4)
    assert widths[frozenset({"b5", "workspace border"})] == pytest.approx(0.1)
    assert widths[frozenset({"b2", "b3"})] == pytest.approx(0.5)
    assert max(widths.values()) == pytest.approx(info["gaps"][0]["width"])


CASES = [
    Case("goal in PST's hull only", yard(goal=(5, 0)), "pst", {}, "invalid_goal", 1,
         {"cause": "inside_obstacle", "point": "goal", "obstacles": ["U"],
          "model": "inflated convex hull", "clearance": 0.6, "inside_polygon": False,
          "polygon_distance": 1.0, "exact_accepts": True},
         ("goal", "PST's inflated convex hull of 'U'", "radius 0.5 plus static margin 0.1",
          "1 from the polygon itself", "`visibility`", "accepts it"), ("crate", "post")),
    Case("goal in VCT's circle only", yard(goal=(5, 0)), "vct", {}, "invalid_goal", 1,
         {"cause": "inside_obstacle", "obstacles": ["U"], "model": "grown enclosing circle",
          "exact_accepts": True},
         ("VCT's grown enclosing circle of 'U'",), ("crate", "post")),
    Case("start inside the crate itself", yard(start=(11, 0.5)), "visibility", {},
         "invalid_start", 1,
         {"cause": "inside_obstacle", "point": "start", "obstacles": ["crate"],
          "model": "inflated polygon", "inside_polygon": True, "polygon_distance": 0.0},
         ("start lies inside obstacle 'crate' itself",), ("'U'", "post")),
    Case("start too near the crate", yard(start=(12.3, 0)), "visibility", {}, "invalid_start",
         1, {"obstacles": ["crate"], "inside_polygon": False, "polygon_distance": 0.3},
         ("obstacle 'crate' grown by the robot's radius 0.5 plus static margin 0.1",
          "0.3 from the polygon itself"), ("'U'", "post")),
    Case("start too near the crate, PST too", yard(start=(12.3, 0)), "pst", {},
         "invalid_start", 1, {"obstacles": ["crate"], "exact_accepts": False},
         ("PST's inflated convex hull of 'crate'", "the exact planner refuses it too"),
         ("'U'", "post")),
    # outside the crate's 64-gon, inside its mitre offset: the exact planner on the mitre
    # hull (PST's model here) refuses it, the one on the default hull_cut would accept it
    Case("start by the crate's corner, PST on the mitre hull", yard(start=(12.5, 1.5)), "pst",
         {"model": "hull"}, "invalid_start", 1,
         {"obstacles": ["crate"], "exact_accepts": False, "hull_model": "hull"},
         ("PST's inflated convex hull of 'crate'", "the exact planner refuses it too"),
         ("'U'", "post")),
    Case("goal near the border", yard(goal=(19.8, 0)), "vct", {}, "invalid_goal", 1,
         {"cause": "outside_workspace", "point": "goal", "clearance": 0.6,
          "outside_by": 0.4, "border_distance": 0.2},
         ("goal lies 0.2 from the workspace border", "(0.6)", "shrunk by 0.6, by 0.4"),
         ("'U'", "crate", "post")),
    Case("start outside the workspace", yard(start=(-5, 0)), "visibility", {},
         "invalid_start", 1,
         {"cause": "outside_workspace", "point": "start", "outside_by": 3.6,
          "border_distance": -3.0},
         ("start lies outside the workspace by 3", "by 3.6 outside"), ("'U'", "crate")),
    Case("goal penned in, PST", make_scenario(PEN, (12.5, 12.5), (5, 5), lo=(-5, -5),
                                              hi=(15, 15), radius=0.3),
         "pst", {}, "no_path", 1,
         {"cause": "disconnected", "enclosed": "goal", "border": False, "needed_width": 0.6,
          "model": "inflated convex hull"},
         ("the goal's piece", "walled in by", "'w'", "'s'", "'n'", "'e'",
          "0.5 wide, between 'w' and 's'", "narrower than the 0.6"), ("decoy",), _pen_gaps),
    Case("goal penned in, exact", make_scenario(PEN, (12.5, 12.5), (5, 5), lo=(-5, -5),
                                                hi=(15, 15), radius=0.3),
         "visibility", {}, "no_path", 1,
         {"cause": "disconnected", "enclosed": "goal", "model": "inflated polygon"},
         ("0.5 wide, between 'w' and 's'", "the obstacles inflated by the robot's radius 0.3"),
         ("decoy",), _pen_gaps),
    Case("goal in a ring's hole", make_scenario(RING, (0, 0), (11, 0), lo=(-2, -8),
                                                hi=(18, 8)),
         "visibility", {}, "no_path", 1,
         {"cause": "disconnected", "enclosed": "goal", "walls": ["ring"], "border": False,
          "gaps": [], "area": 16.0},
         ("walled in by 'ring'",), ("post",)),
    Case("goal in a ring's hole, a sliver elsewhere",
         make_scenario(SLIVER, (17.6, 8.4), (6, 2), lo=(-3, -10), hi=(23, 10), radius=0.5),
         "visibility", {}, "no_path", 1,
         {"cause": "disconnected", "enclosed": "goal", "walls": ["ring"], "area": 3.0},
         ("walled in by 'ring'",), ("small ring", "bar")),
    Case("goal in the ring round a room, start in the room",  # the piece's hole walls it
         make_scenario([{"id": "room", "polygon": rect(1, 1, 9, 9),
                         "holes": [rect(2, 2, 8, 8)]}], (3, 3), (0.5, 0.5), lo=(0, 0),
                       hi=(10, 10), radius=0.2),
         "visibility", {}, "no_path", 1,
         {"cause": "disconnected", "enclosed": "goal", "walls": ["room"], "border": True},
         ("walled in by 'room' and the workspace border",), ()),
    Case("start cut off by a wall", make_scenario(WALL, (0, 0), (10, 0), lo=(-2, -8),
                                                  hi=(18, 10), radius=0.3),
         "visibility", {}, "no_path", 1, {"cause": "disconnected", "enclosed": "start"},
         ("the start's piece", "and the workspace border", "0.5 wide"), (), _wall_gaps),
    Case("tree misses the gap", make_scenario(GATE, (0, 0), (10, 0)), "pst",
         {"blocked": "drop"}, "no_path", 1,
         {"cause": "tree_incomplete", "blocked": "drop", "model": "convex hull"},
         ("PST's tangent tree found no path", "blocked=drop", "`visibility`")),
    Case("node budget, no path", make_scenario(_grid(4), (0, 0.5), (20, 3), lo=(-2, -8),
                                               hi=(25, 12), radius=0.1),
         "pst", {"max_nodes": 3}, "budget_exhausted", 1,
         {"cause": "budget", "fallback_path": False,
          "budgets": [{"budget": "nodes", "option": "max_nodes", "limit": 3, "count": 3}]},
         ("node budget ran out", "3 nodes expanded, max_nodes=3", "before a path was found")),
    Case("depth budget, fallback path", make_scenario(_grid(4), (0, 0.5), (20, 3),
                                                      lo=(-2, -8), hi=(25, 12), radius=0.1),
         "pst", {"max_depth": 2}, "budget_exhausted", 4,
         {"cause": "budget", "fallback_path": True,
          "budgets": [{"budget": "depth", "option": "max_depth", "limit": 2, "count": 1,
                       "default": False}]},
         ("depth budget cut 1 branch at max_depth=2", "may not be the tree's best"),
         ("node budget", "time budget")),
    Case("time budget", make_scenario(_grid(6), (0, 0.5), (30, 3), lo=(-2, -8), hi=(35, 14),
                                      radius=0.1),
         "vct", {"time_limit_s": 1e-6, "closed_set": False}, "budget_exhausted", 1,
         {"cause": "budget", "fallback_path": False},
         ("VCT: the time budget ran out", "time_limit_s=1e-06", "after 63 nodes"),
         ("node budget", "depth budget"),
         lambda info: (info["budgets"][0]["budget"] == "time"
                       and info["budgets"][0]["count"] > 1e-6 and len(info["budgets"]) == 1
                       and info["budgets"][0]["nodes"] == 63) or pytest.fail(str(info))),
]


def _check(case: Case, status: str, info: dict) -> None:
    assert status == case.status, info.get("reason")
    for key, want in case.fields.items():
        got = info[key]
        if isinstance(want, float):
            assert got == pytest.approx(want, abs=1e-9), key
        else:
            assert got == want, key
    for text in case.says:
        assert text in info["reason"], (text, info["reason"])
    for text in case.never:
        assert text not in info["reason"], (text, info["reason"])
    if case.check:
        case.check(info)


def _option(value) -> str:
    """An option value as a person types it: false, 1e-06, drop."""
    return str(value).lower() if isinstance(value, bool) else str(value)


def _cli(case: Case, tmp_path, *extra):
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(case.scenario.to_dict()))
    options = [a for k, v in case.options.items() for a in ("-o", f"{k}={_option(v)}")]
    return main(["plan", str(path), "--planner", case.planner, *options, *extra])


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.name)
def test_the_api_names_the_cause(case):
    r = bitangent.plan(case.scenario, case.planner, **case.options)
    _check(case, r.status.value, r.info)
    assert bool(r.path) == (case.exit_code == 4)


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.name)
def test_plan_json_names_the_cause_and_exits_by_status(case, tmp_path, capsys):
    assert _cli(case, tmp_path, "--json") == case.exit_code
    out = json.loads(capsys.readouterr().out)
    _check(case, out["status"], out["info"])


@pytest.mark.parametrize("case", CASES, ids=lambda c: c.name)
def test_plan_summary_prints_the_reason(case, tmp_path, capsys):
    assert _cli(case, tmp_path) == case.exit_code
    lines = [_clockless(line) for line in capsys.readouterr().out.splitlines()]
    reason = _clockless(bitangent.plan(case.scenario, case.planner, **case.options)
                        .info["reason"])
    assert lines[0].startswith(f"{case.planner}: {case.status}")
    if case.exit_code == 4:  # a path, then the warning that a budget cut the search short
        assert lines[1] == f"warning: {reason}"
        assert lines[2].startswith("path: ")
    else:
        assert lines[0].endswith(f": {reason}") and len(lines) == 1


def _clockless(text: str) -> str:
    """The text with the seconds a search took masked (they differ from run to run)."""
    return re.sub(r"[0-9.e+-]+ s of search", "? s of search", text)


def test_the_exact_planner_agrees_with_what_a_tree_reason_says():
    """`exact_accepts` is a claim about the exact planner: check it against it."""
    for case in CASES:
        r = bitangent.plan(case.scenario, case.planner, **case.options)
        if "exact_accepts" in r.info:
            which = r.info["point"]
            exact = bitangent.plan(case.scenario, "visibility",
                                   model=case.options.get("model", "hull_cut"))
            refused = exact.status.value == f"invalid_{which}"
            assert refused != r.info["exact_accepts"], case.name


def test_a_solved_plan_has_no_reason():
    r = bitangent.plan(yard(), "pst")
    assert r.status.value == "solved" and "reason" not in r.info and "cause" not in r.info


def test_help_gives_the_default_budgets_and_the_exit_codes(capsys):
    with pytest.raises(SystemExit):
        main(["plan", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "time_limit_s=2.0: time budget, in seconds" in text and "max_nodes=50000" in text
    assert "4 a path was found but a search budget ran out first" in text


# -- simulate: the plan's reason, and the movers checked as discs ---------------------------

CROSSING = Path(bitangent.__file__).parent / "data" / "crossing.json"
CART = [[0, 0], [1.6, 0], [1.6, 0.8], [0, 0.8]]  # enclosing disc radius sqrt(0.8^2 + 0.4^2)


def _with_cart(tmp_path) -> Path:
    doc = json.loads(CROSSING.read_text())
    doc["moving"].append({"id": "cart", "polygon": CART, "start": [12, 0.5],
                          "velocity": [0, 0.3]})
    path = tmp_path / "cart.json"
    path.write_text(json.dumps(doc))
    return path


def test_simulate_says_which_movers_are_checked_as_discs(tmp_path, capsys):
    path = _with_cart(tmp_path)
    assert main(["simulate", str(path), "--json"]) == 0  # by default, planned as the polygon
    assert json.loads(capsys.readouterr().out)["info"] == {"movers_as_discs": [], "notes": []}
    assert main(["simulate", str(path), "--json", "--footprints", "disc"]) == 0
    out = json.loads(capsys.readouterr().out)
    [disc] = out["info"]["movers_as_discs"]
    assert disc["id"] == "cart" and disc["radius"] == pytest.approx(math.hypot(0.8, 0.4))
    assert disc["offset"] == pytest.approx([0.8, 0.4])
    [note] = out["info"]["notes"]
    assert "'cart' (radius 0.8944)" in note and "enclosing disc" in note
    assert not any(name in note for name in ("ana", "ben", "cai", "dan", "eve"))
    assert main(["simulate", str(path), "--footprints", "disc"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("pst + delay: arrived") and lines[1] == f"note: {note}"


def test_simulate_without_polygon_movers_has_no_note(capsys):
    assert main(["simulate", str(CROSSING), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["info"] == {"movers_as_discs": [], "notes": []}


def test_simulate_gives_the_plan_reason(tmp_path, capsys):
    case = CASES[0]  # the goal in PST's hull of 'U'
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(case.scenario.to_dict()))
    assert main(["simulate", str(path), "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    _check(case, out["plan_status"], out["plan_info"])
    assert out["status"] == "invalid_goal" and out["info"]["notes"] == [out["plan_info"]["reason"]]
    assert main(["simulate", str(path)]) == 1
    assert capsys.readouterr().out.strip() == (f"pst + delay: invalid_goal: "
                                               f"{out['plan_info']['reason']}")


def test_simulate_exits_4_on_a_budget_cut_path(tmp_path, capsys):
    case = next(c for c in CASES if c.exit_code == 4)
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(case.scenario.to_dict()))
    assert main(["simulate", str(path), "-o", "max_depth=2"]) == 4
    lines = capsys.readouterr().out.splitlines()
    assert "arrived" in lines[0] and lines[1].startswith("warning: PST: the depth budget")


def test_a_gap_a_hair_narrower_than_the_robot_is_told_apart_from_its_width():
    # 1e-6 narrower than 2r: the sentence showed "1 wide ... narrower than the 1"
    s = make_scenario([rect(4, 0, 6, 4.5000005), rect(4, 5.4999995, 6, 10)], (1, 5), (9, 5),
                      lo=(0, 0), hi=(10, 10), radius=0.5)
    reason = bitangent.plan(s, "visibility").info["reason"]
    assert "0.999999 wide" in reason and "narrower than the 1 the robot needs" in reason


@pytest.mark.parametrize("policy", ["delay", "wait"])
def test_no_safe_schedule_says_what_was_tried_and_whom_it_meets(tmp_path, capsys, policy):
    # someone standing on the path for good: no start delay, no wait is safe; the run says so
    # in a note (it had no reason at all), names the person, and points to the online mode
    path = Path(__file__).parent / "data" / "standing_on_the_path.json"
    assert main(["simulate", str(path), "--policy", policy, "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "no_safe_schedule"
    [note] = out["info"]["notes"]
    assert f"no timing the {policy} policy tries" in note and "meets z1 at" in note
    assert "--online" in note
    assert main(["simulate", str(path), "--policy", policy]) == 1
    assert f"note: {note}" in capsys.readouterr().out
